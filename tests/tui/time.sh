# The Time pane (7): the motion over one period at the current point.
# The period in its title is 1 / freq_hz and follows the slider; the
# plots it shows are as many as its height holds, power first (80x24:
# torques and power; 160x48: angles to current; zoomed at 220x60 all
# five); the cursor reads q_o, q_i, tau_i, P, the direct drive's tau_o
# and P_dd, the current and the voltage at its instant, and > and <
# snap to where a curve turns. With gravity off the SEA's motion is a
# sine: q_o = A sin wt, q_i = (1 - I_o w^2 / k_s) q_o, and P = tau_i q_i'
# turns at t = T/8, 3T/8, ..., q_o at T/4, 3T/4 (written out here).
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

start a 80x24 $U $X
start b 160x48 C $X
start c 220x60 $U $X
for s in a b c; do wait_for $s tau_rms; done

# --- 80x24: the torques and the power; the period follows freq_hz ------------
keys a 7
see_re a "7: the tab, shown" "5 Laws 6 Drive +7 Time *$"
see a "7: the torques, on top with the period" "torques over t [s], period T = 0.4 s"
see a "7: the power, hatched where negative" "power (hatched: P < 0, given back)"
see a "7: the direct drive beside P, dashed as a reference" "─o─ P   ┄x┄ direct drive"
unseen a "7 at 80x24: no angles plot" "angles"
keys a Down Left
slider_is a "Down Left: 2.48 Hz" freq_hz "2.48 Hz"
T248=$(awk 'BEGIN { printf "%.4g", 1 / 2.48 }')
see a "2.48 Hz: the period" "period T = $T248 s"

# the cursor with gravity off: the sine's closed form
keys a g Right c
status_is a "c: the cursor on" '^cursor on'
NCHECK=$((NCHECK + 1))
poll a "$POLL" has_re '^cursor t [0-9.]+ s:' || { fail "c: no cursor line"; dump; }
sine_ok() { # the cursor line against the closed form at freq_hz $1
	grep '^cursor t' "$T/screen" | awk -v f="$1" -v I_o=0.93 -v k_s=50 '
	function abs(x) { return x < 0 ? -x : x }
	{
		t = $3; A = 10; w = 2 * 3.141592653589793 * f
		for (i = 4; i < NF; i++) v[$i] = $(i + 1)
		qo = A * sin(w * t)
		# t is shown to 4 digits: q_o may be off by its slope times half the last unit
		tol = A * w * 0.5 * 10 ^ (int(log(t) / log(10) + 1000) - 1003) + 0.01
		r = 1 - I_o * w * w / k_s
		if (abs(v["q_o"] - qo) > tol) { print "q_o " v["q_o"] ", want " qo " (t " t ")"; bad = 1 }
		if (abs(v["q_i"] - r * v["q_o"]) > 0.002 * abs(r * v["q_o"]) + 0.01) {
			print "q_i " v["q_i"] ", want " r " q_o = " r * v["q_o"]; bad = 1
		}
		if (!("P" in v) || !("tau_i" in v)) { print "no P or tau_i on the line"; bad = 1 }
	}
	END { exit bad }' >"$T/sine.diff"
}
NCHECK=$((NCHECK + 1))
screen a
sine_ok 2.5 || { fail "cursor, gravity off, 2.5 Hz: $(cat "$T/sine.diff")"; dump; }
keys a . . .
status_is a ". . .: the cursor moves" '^cursor right'
NCHECK=$((NCHECK + 1))
screen a
sine_ok 2.5 || { fail "cursor after . . .: $(cat "$T/sine.diff")"; dump; }
# from the middle (t = T/2 = 0.2 s): P turns next at 5T/8, then q_o at 3T/4
snap_at() { # the cursor's t within 1/200 of the period of WANT
	grep '^cursor t' "$T/screen" | awk -v w="$1" '{ d = $3 - w; if (d < 0) d = -d; exit !(d <= 0.002) }'
}
keys a c c
keys a '>'
NCHECK=$((NCHECK + 1))
poll a "$POLL" snap_at 0.25 || { fail "> from T/2: not at 5T/8 = 0.25 s, where P turns"; dump; }
keys a '>'
NCHECK=$((NCHECK + 1))
poll a "$POLL" snap_at 0.3 || { fail "> again: not at 3T/4 = 0.3 s, where q_o turns"; dump; }
keys a '<'
NCHECK=$((NCHECK + 1))
poll a "$POLL" snap_at 0.25 || { fail "< back: not at 5T/8 = 0.25 s"; dump; }
keys a c
unseen a "c again: the cursor line is gone" "cursor t "
keys a q
exited a "q" 0

# --- 160x48, ASCII: four plots, the drive's current among them -----------------
keys b 7
see b "160x48: the angles" "angles over t [s], period T = 0.4 s"
see b "160x48: q_o and q_i" "'o. q_o   'x. q_i"
see b "160x48: the motor current" "motor current"
see b "160x48: the time axis" "t [s]"
unseen b "160x48: no fifth plot" "motor voltage"
see b "160x48: the Bode pane beside it (7, then 1)" "magnitude"
keys b q
exited b "q" 0

# --- 220x60, zoomed: all five, the voltage last ----------------------------------
keys c 7 z
see c "220x60, z: the voltage too" "motor voltage"
unseen c "220x60, z: no other pane" "magnitude"
keys c q
exited c "q" 0

finish
