# The explorer under valgrind (memcheck) in one session: start, every
# pane (the map computed on its worker thread, the power sweeps, both also
# of the drive's metrics, the Time pane), keys
# that change the parameters, a pin and its ghosts, the cursor and its
# snap, a zoom, a theme, a sweep, a typed value, the open list, a save, the
# help and the tour, a resize, quit; valgrind must report no error (an
# uninitialised byte read, an invalid access). Leaks are left to make
# asan (LeakSanitizer): ncurses keeps memory to the end by design.
# Skipped with a message without valgrind, and for a binary built with
# the sanitizers (make asan), which valgrind cannot run.
. tests/tui/lib.sh

if ! command -v valgrind >/dev/null 2>&1; then
	echo "valgrind: skipped: valgrind is not installed (scripts/deps.sh test installs it)"
	finish
fi
if grep -q __asan_init "$VSX"; then
	echo "valgrind: skipped: $VSX is built with AddressSanitizer"
	finish
fi
# valgrind slows vsx down some 20 times
POLL=60

start_sh v 80x24 'LANG=C.UTF-8 TERM=xterm-256color; export LANG TERM
valgrind -q --error-exitcode=99 --log-file="$0.vg" "$VSX_BIN"; echo "EXIT=$?" >"$0.exit"'
see v "under valgrind: started" "tau_rms"
keys v Right L 2 3
see v "pane 3" "P_avg over frequency"
keys v 4
see v "pane 4: the map, computed: its shade bar" "█]"
keys v m m
see v "m m: pane 4, the map of P_elec" "P_elec [W] over"
keys v 3
see v "m m: pane 3 of P_elec" "P_elec over frequency"
keys v m 6
see v "pane 6: the drive" "motor torque over speed"
keys v m 7 P Tab l Tab
see v "pane 7 with a pin: the ghosts" "pin tau_i"
keys v c '>' z t
see v "z: the cursor line" "cursor t "
keys v z t t t Down w
see v "w: the sweep" "sweeping freq_hz"
keys v x X
keys v 5 g i Down = C-u
text v 1.25
keys v Enter Tab Right Tab a u
see v "pane 5" "characteristic frequencies"
keys v o
see v "o: the list" "Open a preset"
keys v Down Enter s
text v vg-saved
keys v Enter
see_re v "s: saved" "saved .*vg-saved\.preset"
resize v 120x40
keys v '?'
see v "help" "quit"
keys v Escape T n
see v "tour" "Tour 2/"
keys v T q
exited v "q under valgrind" 0 "$POLL"
NCHECK=$((NCHECK + 1))
[ ! -s "$T/v.vg" ] || fail "valgrind reports: $(head -n 30 "$T/v.vg")"

finish
