# Keys for a class: z zooms the pane to the whole screen (the status line
# then names the selected slider, keys still work) and back; themes
# (--theme and t) use ANSI colours 0-15 only, no dim text and no yellow
# on the light background, mono none; w sweeps the selected slider (the
# frequency from the topology row) until any key stops it, one undo for
# all of it; M and --no-mouse turn the mouse capture off; the cursor (c
# , . < >) reads the curves where it is, with units: on the Bode pane the
# values of vsx bode there, snapped to f_a and f_n2 of vsx report; on
# the Laws pane snapped to the laws' stiffnesses. At 80x24, 160x48 and
# 220x60, UTF-8 and LANG=C, colour and NO_COLOR.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

rep() { # KEY ARGS...: vsx report's KEY to 4 digits, as the cursor line shows it
	k=$1
	shift
	"$VSX" report "$@" | awk -F '\t' -v k="$k" '$1 == k { printf "%#.4g", $2 }'
}

start z 80x24 $U $X
start w 160x48 C $X
start l 80x24 $U $X --theme light
start d 220x60 $U $X --theme dark
start n 80x24 C $X --no-mouse
PRE='NO_COLOR=1; export NO_COLOR' start m 80x24 $U $X
for s in z w l d n m; do wait_for $s tau_rms; done

# --- z: the pane zoomed, keys still work -------------------------------------
keys z 4 z
status_is z "z: the zoom note first, the slider" '^zoom \(z returns\) \| k_s = 50 Nm/rad \| zoom on'
unseen z "z: no header" " vsx  [sea]"
unseen z "z: no tabs" "2 Modes"
NCHECK=$((NCHECK + 1))
screen z
grep -qE '^(> |  )k_s ' "$T/screen" && { fail "z: the slider panel still drawn"; dump; }
see z "z: the map over the whole width" "k_s [Nm/rad]"
keys z Right
status_is z "z Right: k_s moves" '^zoom \(z returns\) \| k_s = 55 Nm/rad'
readout_is z "z Right: the readout" -s k_s=55
keys z z
see z "z z: the header again" " vsx  [sea]"
slider_is z "z z: the slider panel" k_s "55 Nm/rad"
keys z q
exited z "q" 0
keys w 1 z
see w "160x48, z: the Bode pane" "magnitude"
unseen w "160x48, z: not the Modes pane beside it" "mode 1 "
keys w z
see w "160x48, z z: the Modes pane beside again" "mode 1 "

# --- themes: the colours a capture shows --------------------------------------
# sgr NAME: the SGR sequences on the screen (capture-pane -e)
sgr() {
	tm capture-pane -p -e -t "=$1:" | grep -o "$(printf '\033')\[[0-9;]*m" | tr -d '\033' | sort -u
}
# theme_ok NAME DESC BG [yellow]: no dim (2), no yellow (33, 93, 38;5;3
# or 11) unless the fourth argument allows it, no colour over 15 (38;5;N,
# 48;5;N with N > 15), the background BG (regular expression of a code;
# - none)
theme_ok() {
	NCHECK=$((NCHECK + 1))
	sgr "$1" | tr ';[m' '   ' >"$T/sgr"
	t_bad=$(awk -v bg="$3" -v yellow="${4:-}" '
	{
		for (i = 1; i <= NF; i++) {
			c = $i
			if (c == 2) print "dim"
			if ((c == 38 || c == 48) && $(i + 1) == 5) {
				if ($(i + 2) > 15) print "colour " $(i + 2)
				if (c == 38 && ($(i + 2) == 3 || $(i + 2) == 11) && !yellow) print "yellow"
				i += 2
				continue
			}
			if ((c == 33 || c == 93) && !yellow) print "yellow"
			if (c ~ /^(4[0-7]|10[0-7])$/) seen = 1
			if (bg != "-" && c ~ ("^(" bg ")$")) have = 1
		}
	}
	END {
		if (bg == "-" && seen) print "a background colour"
		if (bg != "-" && !have) print "not the background " bg
	}' "$T/sgr" | sort -u | tr '\n' ' ')
	[ -z "$t_bad" ] || { fail "$2: $t_bad"; sgr "$1" | tr '\n' ' ' | sed 's/^/    /'; echo; }
}
theme_ok l "--theme light" '107|47'
keys l 7
see l "--theme light: the Time pane" "torques over t"
theme_ok l "--theme light, the Time pane" '107|47'
keys l t
status_is l "t after light: mono" '^theme mono'
NCHECK=$((NCHECK + 1))
[ -z "$(sgr l | grep -E '\[(3[0-8]|9[0-7]|4[0-8]|10[0-7])')" ] ||
	fail "theme mono: colours on the screen: $(sgr l | tr '\n' ' ')"
keys l t
status_is l "t after mono: auto" '^theme auto'
theme_ok l "theme auto (the terminal's own background)" -
keys l t
status_is l "t after auto: dark" '^theme dark'
theme_ok l "theme dark (yellow on black)" '40' yellow
keys l q
exited l "q" 0
theme_ok d "220x60 --theme dark" '40' yellow
keys d 1 P Tab l Tab
see d "220x60 dark, a pin: its legend" "pin q_o/tau_i"
theme_ok d "220x60 dark with a pin" '40' yellow
keys d q
exited d "q" 0
# the default on xterm-256color: auto; with NO_COLOR: mono
theme_ok w "160x48 default theme" -
NCHECK=$((NCHECK + 1))
[ -z "$(sgr m | grep -E '\[(3[0-8]|9[0-7]|4[0-8]|10[0-7])')" ] ||
	fail "NO_COLOR=1: colours on the screen: $(sgr m | tr '\n' ' ')"

# --- w: the sweep, any key stops it ---------------------------------------------
keys m Tab w
status_is m "Tab w: the frequency sweeps" '^sweeping freq_hz from 0\.1 to 3\.5 Hz and back'
NCHECK=$((NCHECK + 1))
poll m 5 sh -c '! grep -qE "^  freq_hz +2\.5 Hz" "$1"' sh "$T/screen" ||
	{ fail "w: freq_hz does not move off 2.5 Hz"; dump; }
keys m x
status_is m "x: the sweep stopped" '^sweep stopped at freq_hz = [0-9.]+ Hz'
NCHECK=$((NCHECK + 1))
settled m || { fail "x: the screen still changes after the sweep stopped"; dump; }
screen m
f=$(sed -n 's/^sweep stopped at freq_hz = \([0-9.]*\) Hz.*/\1/p' "$T/screen")
slider_is m "x: the slider where it stopped" freq_hz "$f Hz"
readout_is m "x: the readout there" -s freq_hz="$f"
unseen m "x stops only: nothing pinned" "pin sea"
keys m u
slider_is m "u: one undo back to 2.5 Hz" freq_hz "2.5 Hz"
keys m u
status_is m "u again: nothing more" '^nothing to undo'
keys m Down w
status_is m "w on k_s: k_s sweeps" '^sweeping k_s from 10 to 750 Nm/rad'
keys m Space
status_is m "space: stops it" '^sweep stopped at k_s = '
keys m q
exited m "q" 0

# --- M and --no-mouse: the mouse capture off and on ------------------------------
mouse_modes() { tm display-message -p -t "=$1:" '#{mouse_any_flag}#{mouse_button_flag}'; }
NCHECK=$((NCHECK + 1))
[ "$(mouse_modes n)" = 00 ] || fail "--no-mouse: the mouse modes are $(mouse_modes n), want 00"
keys n M
status_is n "--no-mouse, M: on" '^mouse on'
NCHECK=$((NCHECK + 1))
poll n "$POLL" sh -c '[ "$(tmux -L "$1" -f "$2" display-message -p -t "=n:" "#{mouse_any_flag}#{mouse_button_flag}")" = 11 ]' \
	sh "$SOCK" "$T/tmux.conf" || fail "M: the mouse modes are $(mouse_modes n), want 11"
keys n M
status_is n "M again: off" '^mouse off: the terminal selects text again'
NCHECK=$((NCHECK + 1))
[ "$(mouse_modes n)" = 00 ] || fail "M M: the mouse modes are $(mouse_modes n), want 00"
keys n q
exited n "q" 0

# --- the cursor on the Bode and the Laws panes ------------------------------------
keys w 1 '>'
see_re w "160x48, >: the cursor at f_a" "^cursor f $(rep f_a_hz) Hz:"
keys w '>'
see_re w "> again: at f_n2" "^cursor f $(rep f_n2_hz) Hz:"
keys w '<' '<' '<'
see_re w "< < <: at f_n1" "^cursor f $(rep f_n1_hz) Hz:"
keys w '<'
status_is w "< at the first: none left" '^no peak or notch left of the cursor'
keys w . . . .
NCHECK=$((NCHECK + 1))
poll w "$POLL" has_re '^cursor f [0-9.]+ Hz:  q_o/tau_i ' || { fail ". . . .: no cursor line"; dump; }
F=$(sed -n 's/^cursor f \([0-9.]*\) Hz:.*/\1/p' "$T/screen")
# the shown f is rounded to 4 digits: vsx bode at both ends of what it
# may be, each value shown between them (to half its last digit)
H=$(awk -v f="$F" 'BEGIN { printf "%.17g", 0.5 * 10 ^ (int(log(f) / log(10) + 1000) - 1003) }')
"$VSX" bode --from "$(awk -v f="$F" -v h="$H" 'BEGIN { printf "%.17g", f - h }')" \
	--to "$(awk -v f="$F" -v h="$H" 'BEGIN { printf "%.17g", f + h }')" --points 2 >"$T/bode"
NCHECK=$((NCHECK + 1))
awk -F '\t' -v line="$(grep '^cursor f' "$T/screen")" '
function abs(x) { return x < 0 ? -x : x }
function unit(v) { return v == 0 ? 1e-300 : 10 ^ (int(log(abs(v)) / log(10) + 1000) - 1003) }
NR > 1 {
	for (c = 2; c <= 5; c++) {
		if (NR == 2 || $c < lo[c]) lo[c] = $c
		if (NR == 2 || $c > hi[c]) hi[c] = $c
	}
}
END {
	n = split(line, w, " +")
	for (i = 1; i < n; i++) {
		if (w[i] == "q_o/tau_i") got[2] = w[i + 1]
		if (w[i] == "q_i/tau_i") got[4] = w[i + 1]
		if (w[i] == "phase") got[(4 in got) ? 5 : 3] = w[i + 1]
	}
	for (c = 2; c <= 5; c++) {
		if (!(c in got)) { print "column " c " not shown"; bad = 1; continue }
		u = unit(got[c])
		if (got[c] < lo[c] - 0.5 * u || got[c] > hi[c] + 0.5 * u) {
			print "column " c ": " got[c] " outside vsx bode " lo[c] " .. " hi[c]; bad = 1
		}
	}
	exit bad
}' "$T/bode" >"$T/bode.diff" ||
	{ fail "cursor at $F Hz against vsx bode: $(cat "$T/bode.diff")"; dump; }
keys w 5
see_re w "5: the cursor line on the Laws pane" '^cursor k_s [0-9.]+ Nm/rad:  f_n1 '
keys w '<'
see_re w "5, <: the cursor at the antiresonance law" "^cursor k_s $(rep k_s_antiresonance) Nm/rad:"
keys w '<'
see_re w "5, < <: at the natural law" "^cursor k_s $(rep k_s_natural) Nm/rad:"
keys w 2 .
status_is w "2 .: the Modes pane has no x axis" '^the Modes pane has no x axis for the cursor'
unseen w "2: no cursor line" "cursor k_s"
keys w q
exited w "q" 0

finish
