# The explorer and its terminal: without one (stdin or stdout not a tty)
# and on TERM=dumb or no TERM it refuses with status 2 and names vsx
# report; SIGTERM, SIGINT (^C) and SIGHUP end it with the terminal
# restored (the shell's prompt back, icanon and echo on).
. tests/tui/lib.sh

# refused DESC FILE_STATUS FILE_ERR: status 2 and a hint naming vsx report
refused() {
	NCHECK=$((NCHECK + 1))
	r_st=$(cat "$2" 2>/dev/null)
	if [ "$r_st" != "EXIT=2" ]; then
		fail "$1: ${r_st:-no exit status}, want EXIT=2"
	elif ! grep -q '^vsx: ' "$3"; then
		fail "$1: no 'vsx: ' message on stderr: $(head -c 200 "$3")"
	elif ! grep -qF 'vsx report' "$3"; then
		fail "$1: the message does not name vsx report: $(head -c 200 "$3")"
	fi
}

# outside tmux: stdin and stdout a pipe
echo | "$VSX" >"$T/out" 2>"$T/err"
echo "EXIT=$?" >"$T/pipe.exit"
refused "echo | vsx | cat" "$T/pipe.exit" "$T/err"
NCHECK=$((NCHECK + 1))
[ ! -s "$T/out" ] || fail "echo | vsx: wrote on stdout: $(head -c 100 "$T/out")"

# in a pane: one end a tty, the other not; TERM dumb, empty, unset
start_sh in 80x24 'LANG=C.UTF-8 TERM=xterm-256color; export LANG TERM
echo | "$VSX_BIN" 2>"$0.err"; echo "EXIT=$?" >"$0.exit"'
start_sh out 80x24 'LANG=C.UTF-8 TERM=xterm-256color; export LANG TERM
"$VSX_BIN" >"$0.out" 2>"$0.err"; echo "EXIT=$?" >"$0.exit"'
start_sh dumb 80x24 'LANG=C.UTF-8 TERM=dumb; export LANG TERM
"$VSX_BIN" 2>"$0.err"; echo "EXIT=$?" >"$0.exit"'
start_sh empty 80x24 'LANG=C.UTF-8 TERM=; export LANG TERM
"$VSX_BIN" 2>"$0.err"; echo "EXIT=$?" >"$0.exit"'
start_sh unset 80x24 'LANG=C.UTF-8; export LANG; unset TERM
"$VSX_BIN" 2>"$0.err"; echo "EXIT=$?" >"$0.exit"'
start_sh unknown 80x24 'LANG=C.UTF-8 TERM=no-such-terminal-vsx; export LANG TERM
"$VSX_BIN" 2>"$0.err"; echo "EXIT=$?" >"$0.exit"'
for s in in out dumb empty unset unknown; do
	n=0
	while [ ! -s "$T/$s.exit" ] && [ $n -lt 50 ]; do
		sleep 0.1
		n=$((n + 1))
	done
done
refused "echo | vsx (stdout a tty)" "$T/in.exit" "$T/in.err"
refused "vsx >file (stdin a tty)" "$T/out.exit" "$T/out.err"
refused "TERM=dumb vsx" "$T/dumb.exit" "$T/dumb.err"
refused "TERM= vsx" "$T/empty.exit" "$T/empty.err"
refused "vsx without TERM" "$T/unset.exit" "$T/unset.err"
# a TERM without a terminfo entry: refused too, saying so
NCHECK=$((NCHECK + 1))
[ "$(cat "$T/unknown.exit" 2>/dev/null)" = EXIT=2 ] && grep -q '^vsx: .*no-such-terminal-vsx' "$T/unknown.err" ||
	fail "TERM=no-such-terminal-vsx: $(cat "$T/unknown.exit" 2>/dev/null), stderr '$(head -c 200 "$T/unknown.err")'"
NCHECK=$((NCHECK + 1))
grep -qF 'TERM=dumb' "$T/dumb.err" || fail "TERM=dumb: the message does not name the terminal: $(head -c 200 "$T/dumb.err")"

# signals: an interactive shell runs the explorer; the signal ends it and
# the shell's prompt and tty modes come back
STTY_CHECK='stty -a | tr " " "\n" | grep -E "^-?(icanon|echo)$" | sed "s/^/STTY:/"'
# ends_restored NAME DESC: after the explorer ended, the prompt and modes
ends_restored() {
	NCHECK=$((NCHECK + 1))
	if ! poll "$1" "$POLL" line_re_last 'EXIT=[0-9]+ vsx-test\$$'; then
		fail "$2: the shell prompt does not come back"
		dump
		return
	fi
	text "$1" "$STTY_CHECK"
	keys "$1" Enter
	see_re "$1" "$2: icanon on again" '^STTY:icanon$'
	see_re "$1" "$2: echo on again" '^STTY:echo$'
	unseen "$1" "$2: no -icanon, -echo" 'STTY:-'
}
# line_re_last ERE: the last non-blank lines of the screen, joined, match
line_re_last() {
	grep -v '^[[:space:]]*$' "$T/screen" | tail -n 2 | tr '\n' ' ' | sed 's/[[:space:]]*$//' |
		grep -qE -- "$1"
}
# run_vsx NAME: starts the explorer in the shell, its pid in $T/NAME.pid
run_vsx() {
	rm -f "$T/$1.pid"
	text "$1" "sh -c 'echo \$\$ >$T/$1.pid; exec \"\$VSX_BIN\"'; echo EXIT=\$?"
	keys "$1" Enter
	wait_for "$1" "P_avg/P_dd"
}

for sig in TERM INT HUP; do
	name=sig$sig
	start_shell $name 80x24
	run_vsx $name
	NCHECK=$((NCHECK + 1))
	pid=$(cat "$T/$name.pid" 2>/dev/null)
	if [ -z "$pid" ]; then
		fail "SIG$sig: the explorer did not start"
		screen $name && dump
		continue
	fi
	if [ $sig = INT ]; then
		keys $name C-c # as a person does: ^C at the terminal
	else
		kill -$sig "$pid"
	fi
	ends_restored $name "SIG$sig"
	kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
	stop $name
done

# and while a map computes on the worker thread (pane 4 at 200x60)
start_shell map 200x60
run_vsx map
keys map 4
kill -TERM "$(cat "$T/map.pid")"
ends_restored map "SIGTERM over the map pane"
stop map

finish
