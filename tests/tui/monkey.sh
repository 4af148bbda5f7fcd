# A seeded monkey test of the explorer (issue 5, item 6): 10,000 random
# keys, from the explorer's key set (? help screen) and random printable
# characters, arrows, PgUp/PgDn, Shift+arrows, Tab, Enter, Esc, Backspace,
# digits, in batches sent through one tmux send-keys call each, with
# resizes between 20x6 and 200x60 in between. After each batch the screen
# must settle: a capture-pane returns and shows the header row ('vsx ...'),
# the help screen, the open list or a zoomed pane; the explorer still
# runs; and it still answers: Esc Esc ? shows the help screen, Esc the
# main screen again. At the end Esc Esc q exits with status 0.
#
# Never sent: q and Q (they quit), ^C, ^Z and ^\ (signals: terminal.sh).
# The run is reproducible: the seed is logged, VSX_MONKEY_SEED=N repeats
# it; VSX_MONKEY_KEYS sets the number of keys (default 10000).
. tests/tui/lib.sh

# a server of its own, vsx-monkey-PID (lib.sh started vsx-test-PID: that
# one goes, and cleanup on exit kills this one only)
tm kill-server >/dev/null 2>&1
case $SOCK_PATH in */"$SOCK") rm -f "$SOCK_PATH" ;; esac
SOCK=vsx-monkey-$$
if ! tm start-server; then
	echo "FAIL: cannot start a tmux server on socket $SOCK"
	exit 1
fi
SOCK_PATH=$(tm display-message -p '#{socket_path}' 2>/dev/null)

SEED=${VSX_MONKEY_SEED:-$(($(date +%s) % 1000000))}
NKEYS=${VSX_MONKEY_KEYS:-10000}
BATCH=250
echo "monkey: seed $SEED, $NKEYS keys in batches of $BATCH (VSX_MONKEY_SEED=$SEED repeats this run)"
T0=$(date +%s)

# the plan, one line per step: 'K key...' a batch of tmux key names, or
# 'R WxH' a resize; the first and last resizes are the extremes
awk -v seed="$SEED" -v n="$NKEYS" -v b="$BATCH" 'BEGIN {
	srand(seed)
	# the explorer key set, from its help screen and the open list
	ns = split("Up Down Left Right k j h l H L PPage NPage S-Left S-Right " \
		   "Tab Enter = a g i m 1 2 3 4 5 6 7 Space T n p u s o ? F1 C-l C-u " \
		   "P x X z t w M , . < > c f " \
		   "Escape BSpace Home End", K, " ")
	# printable ASCII but q and Q; ; needs escaping for tmux
	np = 0
	for (c = 33; c < 127; c++) {
		ch = sprintf("%c", c)
		if (ch == "q" || ch == "Q") continue
		P[++np] = ch == ";" ? "\\;" : ch
	}
	sent = 0; step = 0
	while (sent < n) {
		m = n - sent < b ? n - sent : b
		line = "K"
		for (i = 0; i < m; i++) {
			r = rand()
			if (r < 0.55) k = K[int(rand() * ns) + 1]
			else if (r < 0.70) k = int(rand() * 10) ""
			else if (r < 0.97) k = P[int(rand() * np) + 1]
			else k = "Space"
			line = line " " k
		}
		print line
		sent += m
		step++
		if (step == 2) print "R 20x6"
		else if (step == 5) print "R 200x60"
		else if (step % 4 == 0) printf "R %dx%d\n", 20 + int(rand() * 181), 6 + int(rand() * 55)
	}
	print "R 80x24"
}' >"$T/plan"

# header NAME: the screen is the explorer's: its header row, the help
# screen or the open list on the first row; or a pane zoomed to the whole
# screen (z), which says so first on the bottom row, or a prompt there
header() {
	head -n 1 "$T/screen" | grep -qE '(^ *vsx )|vsx explorer|Open a preset' ||
		zoomed "$T/screen"
}
# zoomed FILE: the bottom row of a zoomed screen: the note or a prompt
zoomed() {
	grep -v '^[[:space:]]*$' "$1" | tail -n 1 |
		grep -qE '^(zoom \(z returns\)|save preset as:|[a-z_]+ \[[^]]*\] = |.*\.preset exists)'
}
# main_again: the help screen gone and the explorer's screen there, in
# one capture (a capture can catch tmux half way through a large frame)
main_again() {
	! grep -q "vsx explorer: keys" "$T/screen" && header
}
# running NAME: the session is there and the explorer has not exited
running() {
	alive "$1" && [ ! -s "$T/$1.exit" ]
}

start m 80x24 C.UTF-8 xterm-256color
NCHECK=$((NCHECK + 1))
wait_for m "tau_rms" || { fail "the explorer did not start"; dump; finish; }

step=0
nk=0
size=80x24
set -f
while read -r kind rest; do
	step=$((step + 1))
	if [ "$kind" = R ]; then
		size=$rest
		resize m "$size"
		what="resize to $size"
	else
		# shellcheck disable=SC2086
		tm send-keys -t "=m:" -- $rest
		nk=$((nk + $(printf '%s\n' "$rest" | wc -w)))
		what="batch $step (keys $nk so far)"
	fi
	NCHECK=$((NCHECK + 1))
	if ! running m; then
		fail "after $what: the explorer is gone ($(cat "$T/m.exit" 2>/dev/null || echo 'no exit status')); seed $SEED"
		[ "$kind" = K ] && printf '    last keys: %s\n' "$rest"
		break
	fi
	NCHECK=$((NCHECK + 1))
	if ! poll m "$POLL" header; then
		fail "after $what: the screen does not settle on the explorer's header, help or open screen ($size); seed $SEED"
		dump
		[ "$kind" = K ] && printf '    last keys: %s\n' "$rest"
		break
	fi
	NCHECK=$((NCHECK + 1))
	rows=$(wc -l <"$T/screen")
	[ "$rows" -eq "${size#*x}" ] || fail "after $what: the capture has $rows rows, the window ${size#*x}"
	# still answering: out of any prompt or screen, the help, and back
	keys m Escape
	sleep 0.06
	keys m Escape
	sleep 0.06
	keys m '?'
	NCHECK=$((NCHECK + 1))
	if ! wait_for m "vsx explorer: keys"; then
		fail "after $what: Esc Esc ? does not show the help screen ($size); seed $SEED"
		dump
		[ "$kind" = K ] && printf '    last keys: %s\n' "$rest"
		break
	fi
	keys m Escape
	NCHECK=$((NCHECK + 1))
	if ! poll m "$POLL" main_again; then
		fail "after $what: Esc from the help screen does not return to the main screen ($size); seed $SEED"
		dump
		break
	fi
done <"$T/plan"
set +f

NCHECK=$((NCHECK + 1))
[ "$nk" -eq "$NKEYS" ] || fail "sent $nk of $NKEYS keys"
if running m; then
	keys m Escape
	sleep 0.06
	keys m Escape
	sleep 0.06
	keys m q
	exited m "Esc Esc q after $nk random keys (seed $SEED)" 0
fi
echo "monkey: $nk keys, $(($(date +%s) - T0)) s"
finish
