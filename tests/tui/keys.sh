# The explorer's keys as a person presses them, at 80x24: slider steps
# (fine, coarse, Shift), an exact value, the topology row, gravity and
# input inertia, snapping to a law, undo, the panes, pause, help, quit;
# after each change the readout equals vsx report for the same values.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

# --- sliders: fine and coarse steps, undo -----------------------------------
start k 80x24 $U $X
readout_is k "start: readout"
keys k Right
slider_is k "Right on k_s: 50 -> 55 (fine step 5)" k_s "55 Nm/rad"
status_is k "Right: status" '^k_s up *$'
readout_is k "Right on k_s: readout" -s k_s=55
keys k u
slider_is k "u after Right: back to 50" k_s "50 Nm/rad"
status_is k "u: status" '^undone \(0 more\) *$'
readout_is k "u: readout" -s k_s=50
keys k L
slider_is k "L (coarse): 50 -> 100" k_s "100 Nm/rad"
keys k PPage
slider_is k "PgUp (coarse): 100 -> 150" k_s "150 Nm/rad"
readout_is k "PgUp: readout" -s k_s=150
keys k S-Right
slider_is k "Shift+Right (coarse): 150 -> 200" k_s "200 Nm/rad"
keys k NPage
slider_is k "PgDn (coarse): 200 -> 150" k_s "150 Nm/rad"
keys k H
slider_is k "H (coarse): 150 -> 100" k_s "100 Nm/rad"
keys k S-Left
slider_is k "Shift+Left (coarse): 100 -> 50" k_s "50 Nm/rad"
keys k Left
slider_is k "Left (fine): 50 -> 45" k_s "45 Nm/rad"
status_is k "Left: status" '^k_s down *$'
keys k l
slider_is k "l (fine): 45 -> 50" k_s "50 Nm/rad"
keys k h h
slider_is k "h h (fine): 50 -> 40" k_s "40 Nm/rad"
readout_is k "h h: readout" -s k_s=40
# the bottom of the bar: 10, and no lower
keys k H H H
slider_is k "H at 40: clamped at the bar's bottom, 10" k_s "10 Nm/rad"
keys k Left
sync_main k
slider_is k "Left at 10: stays 10" k_s "10 Nm/rad"
readout_is k "k_s at 10: readout" -s k_s=10

# --- an exact value ---------------------------------------------------------
keys k =
see_re k "=: the prompt shows the key, unit and current value" '^k_s \[Nm/rad\] = 10_ '
keys k BSpace BSpace
text k 123.25
see_re k "typing: the prompt shows the text" '^k_s \[Nm/rad\] = 123.25_ '
keys k Enter
slider_is k "= 123.25 Enter: set exactly" k_s "123.25 Nm/rad"
status_is k "= 123.25 Enter: status" '^k_s = 123.25 *$'
readout_is k "= 123.25: readout" -s k_s=123.25
keys k = C-u
text k abc
keys k Enter
status_is k "= abc: refused" "^k_s: not a number: 'abc'"
slider_is k "= abc: k_s unchanged" k_s "123.25 Nm/rad"
keys k = C-u
text k -3
keys k Enter
status_is k "= -3: refused with the range" 'k_s must be > 0'
keys k = C-u
text k 99
keys k Escape
status_is k "Esc: cancelled" '^cancelled *$'
slider_is k "Esc: k_s unchanged" k_s "123.25 Nm/rad"
# Enter opens the prompt too
keys k Enter
see_re k "Enter: the prompt" '^k_s \[Nm/rad\] = 123.25_ '
keys k Escape
# the prompt offers the value as it reads back: 0.3, not 0.29999999999999999
keys k Down
see_re k "Down: the frequency slider is selected" '^> freq_hz '
keys k = C-u
text k 0.3
keys k Enter
slider_is k "freq_hz = 0.3" freq_hz "0.3 Hz"
keys k =
see_re k "= on freq_hz 0.3: the prompt shows 0.3" '^freq_hz \[Hz\] = 0\.3_ '
keys k Escape
keys k Right
slider_is k "Right on freq_hz 0.3: 0.32 (fine step 0.02)" freq_hz "0.32 Hz"
readout_is k "freq_hz 0.32: readout" -s k_s=123.25 -s freq_hz=0.32
keys k Up
see_re k "Up: k_s selected again" '^> k_s '

# --- topology row -----------------------------------------------------------
keys k Tab
status_is k "Tab: the topology row" '^topology row'
keys k Right
see k "Tab Right: pea" " vsx   sea [pea] sopea "
status_is k "Tab Right: status" '^topology pea *$'
slider_is k "pea: a k_p slider" k_p "50 Nm/rad"
no_slider k "pea: no k_s slider" k_s
readout_is k "pea: readout" -s topology=pea -s k_s=123.25 -s freq_hz=0.32
keys k Right
see k "Right: sopea" "[sopea]"
slider_is k "sopea: k_s" k_s "123.25 Nm/rad"
slider_is k "sopea: k_po" k_po "50 Nm/rad"
readout_is k "sopea: readout" -s topology=sopea -s k_s=123.25 -s freq_hz=0.32
keys k Right
see k "Right: sipea" "[sipea]"
slider_is k "sipea: k_pi" k_pi "50 Nm/rad"
no_slider k "sipea: no k_po slider" k_po
keys k Right
see k "Right: siopea" "[siopea]"
slider_is k "siopea: k_pi" k_pi "50 Nm/rad"
slider_is k "siopea: k_po" k_po "50 Nm/rad"
readout_is k "siopea: readout" -s topology=siopea -s k_s=123.25 -s freq_hz=0.32
keys k Right
see k "Right from siopea: around to sea" "[sea]"
keys k Left
see k "Left from sea: around to siopea" "[siopea]"
keys k Tab
status_is k "Tab again: back to the slider Tab left" '^k_s selected *$'
see_re k "Tab again: k_s selected, as before the first Tab" '^> k_s '
keys k u
see k "u: back to sea" "[sea]"
no_slider k "u to sea: no k_pi slider" k_pi
# five more undo the topology changes (siopea sipea sopea pea sea), the
# sixth the frequency step 0.3 -> 0.32
keys k u u u u u u
slider_is k "u x6: freq_hz 0.3 again" freq_hz "0.3 Hz"
see k "u x6: sea" "[sea]"
readout_is k "u x6: readout" -s k_s=123.25 -s freq_hz=0.3
keys k q
exited k "q" 0

# --- gravity, input inertia, snapping, undo ---------------------------------
start g 80x24 $U $X
wait_for g "tau_rms"
keys g g
see g "g: gravity off in the header" "gravity off  inertia on  ? help"
status_is g "g: status" '^gravity off'
readout_is g "g: readout" -s gravity=off
keys g i
see g "i: input inertia off in the header" "gravity off  inertia off  ? help"
status_is g "i: status" '^input inertia off'
readout_is g "g i: readout" -s gravity=off -s input_inertia=off
keys g g
see g "g again: gravity on" "gravity on  inertia off  ? help"
keys g i
see g "i again: input inertia on" "gravity on  inertia on  ? help"
readout_is g "g i g i: the default readout"
# the laws at 2.5 Hz: k_s,a 206.09, k_s,n 119.38; the natural one is nearer 50
"$VSX" report >"$T/default"
KSN=$(report_val k_s_natural "$T/default")
KSN6=$(printf '%.6g' "$KSN")
FN2=$(printf '%.6g' "$(report_val f_n2_hz "$T/default")")
keys g a
status_is g "a on k_s 50: snapped to the natural law ($KSN6)" \
	"^k_s snapped to the adjustment law: $KSN6 *\$"
# a snapped value has more digits than six show: the slider rounds it as
# the readout does, so that both say the same
KSN4=$(printf '%.4g' "$KSN")
slider_is g "a: the slider, in the readout's digits" k_s "$KSN4 Nm/rad"
see_re g "a: the readout's k_s,n, as the slider" "k_s,n $KSN4( |\$)"
readout_is g "a: readout" -s k_s="$KSN"
NCHECK=$((NCHECK + 1))
screen g
awk '/^ *P_avg / { if (!($2 + 0 < $5 + 0)) { print; exit 1 } ; found = 1 } END { exit !found }' \
	"$T/screen" || fail "a: P_avg is not below the direct drive's (dd): $(grep '^ *P_avg' "$T/screen")"
keys g u
slider_is g "u after a: k_s 50 again" k_s "50 Nm/rad"
readout_is g "u after a: the default readout"
keys g u u u u u
status_is g "u with nothing left: says so" '^nothing to undo *$'
# the frequency slider snaps to the nearest characteristic frequency
keys g Down
keys g a
status_is g "a on freq_hz 2.5: snapped to the nearest, f_n2 ($FN2)" \
	"^freq_hz snapped to the characteristic frequency: $FN2 *\$"
# the amplitude has no law
keys g Down a
status_is g "a on amp_deg: no law" '^no adjustment law for amp_deg'
slider_is g "a on amp_deg: unchanged" amp_deg "10 deg"

# --- panes, pause -----------------------------------------------------------
keys g 2
see_re g "2: the Modes pane, mode 1" 'mode 1 +(f_n1 +)?[0-9.]+ Hz'
see_re g "2: the Modes pane, mode 2" 'mode 2 +(f_n2 +)?[0-9.]+ Hz' 
unseen g "2: no Bode magnitude" "magnitude"
see g "2: the animation runs" "space pauses the animation"
# the animation moves: the [I_o] row changes within a second
NCHECK=$((NCHECK + 1))
screen g
grep -F '[I_o]' "$T/screen" >"$T/anim.a"
poll g 2 sh -c 'grep -F "[I_o]" "$0" | cmp -s - "$1"; [ $? -ne 0 ]' "$T/screen" "$T/anim.a" ||
	fail "2: the mode animation does not move"
keys g Space
status_is g "space: paused" '^animation paused *$'
see g "space: the pane says paused" "animation paused (space runs it)"
NCHECK=$((NCHECK + 1))
sleep 0.3
settled g || { fail "space: the paused screen still changes"; dump; }
keys g Space
status_is g "space again: running" '^animation running *$'
keys g 3
see g "3: the Power pane" "P_avg over frequency"
unseen g "3: no mode shapes" "mode 2 "
keys g 4
see g "4: the Map pane" "over frequency and k_s"
unseen g "4: no power over frequency" "P_avg over frequency "
keys g 5
see g "5: the Laws pane" "characteristic frequencies"
keys g 1
see g "1: the Bode pane" "magnitude"
unseen g "1: no laws pane" "characteristic frequencies"

# --- help -------------------------------------------------------------------
keys g '?'
see g "?: the help screen" "vsx explorer: keys"
# every key in the key column: help lines are indented, key and
# description in turn, separated by two or more spaces; a key field names
# keys separated by spaces, '/' or ' or '
screen g
awk '/^  / {
	n = split($0, seg, /   */)
	for (i = 2; i <= n; i += 2) {
		m = split(seg[i], k, /[ \/]/)
		for (j = 1; j <= m; j++)
			print k[j]
	}
}' "$T/screen" >"$T/helpkeys"
missing=0
for k in Up Down k j Left Right h l Shift+Left H L PgUp PgDn = Enter Tab \
	a g i 1 2 3 4 5 6 7 m space u s o mouse ^L '?' q T P x X , . '<' '>' c z w t M; do
	NCHECK=$((NCHECK + 1))
	grep -qxF -- "$k" "$T/helpkeys" || { fail "?: the help screen does not list the key $k"; missing=1; }
done
[ "$missing" -eq 0 ] || dump
see_re g "?: help says how to return (at 80x24)" "[Aa]ny key returns" 1
# the longest lines whole at 80 columns, not cut at the edge
see_re g "?: the snap's line whole at 80x24" "f_n1 f_n2 f_a\\) *\$"
see_re g "?: the cursor's line whole at 80x24" "< / >  to a peak or notch *\$"
see_re g "?: the tour's line whole at 80x24" "f folds the text, T or Esc ends *\$"
keys g x
see_re g "x on help: back to the main screen" " 1 Bode +2 Modes"
unseen g "x on help: help gone" "vsx explorer: keys"
keys g F1
see g "F1: the help screen" "vsx explorer: keys"
keys g Space
unseen g "space on help: returns" "vsx explorer: keys"
keys g q
exited g "q" 0

# --- the mouse (SGR reports, as xterm and tmux send them) ---------------------
start m 80x24 $U $X
wait_for m "tau_rms"
screen m
# the k_s bar: the row below '> k_s', the cells between '[' and ']'
bar_row=$(grep -n '^> k_s ' "$T/screen" | cut -d: -f1)
bar_line=$(sed -n "$((bar_row + 1))p" "$T/screen")
bar_l=$(printf '%s\n' "$bar_line" | awk '{ print index($0, "[") }')
bar_r=$(printf '%s\n' "$bar_line" | awk '{ print index($0, "]") - 2 }')
NCHECK=$((NCHECK + 1))
if [ -z "$bar_row" ] || [ "$bar_l" -le 0 ] || [ "$bar_r" -le "$bar_l" ]; then
	fail "mouse: no k_s bar on the screen"
	dump
else
	# 0-based: the first cell is at bar_l, the last at bar_r
	mouse m 0 "$bar_r" "$bar_row" M
	mouse m 0 "$bar_r" "$bar_row" m
	slider_is m "click on the bar's right end: 750" k_s "750 Nm/rad"
	readout_is m "click: readout" -s k_s=750
	mouse m 0 "$bar_l" "$bar_row" M
	mouse m 0 "$bar_l" "$bar_row" m
	slider_is m "click on the bar's left end: 10" k_s "10 Nm/rad"
	# drag from the left end to the middle cell: the value follows on the
	# fine grid, 10 + f (750 - 10) rounded to 5, f = cell / (cells - 1)
	mid=$(((bar_l + bar_r) / 2))
	want=$(awk -v c=$((mid - bar_l)) -v n=$((bar_r - bar_l)) \
		'BEGIN { v = 10 + c / n * 740; printf "%d", int(v / 5 + 0.5) * 5 }')
	mouse m 0 "$bar_l" "$bar_row" M
	mouse m 32 "$mid" "$bar_row" M
	slider_is m "drag to the middle cell: $want" k_s "$want Nm/rad"
	mouse m 0 "$mid" "$bar_row" m
	readout_is m "drag: readout" -s k_s="$want"
	keys m u
	slider_is m "u after the drag: 10" k_s "10 Nm/rad"
fi
# a click on a topology name in the header
screen m
pea_col=$(head -n 1 "$T/screen" | awk '{ print index($0, " pea ") }')
mouse m 0 "$pea_col" 0 M
mouse m 0 "$pea_col" 0 m
see m "click on pea in the header: pea" "[pea]"
status_is m "click on pea: status" '^topology pea'
keys m q
exited m "q" 0

# --- small things: what Up/Down selected, a value off the bar, the order ---
start v 80x24 $U $X
wait_for v "tau_rms"
keys v l
status_is v "l: k_s up" '^k_s up *$'
keys v j
status_is v "j after l: the status says what j did, not k_s up" '^freq_hz selected *$'
keys v k
status_is v "k: k_s selected" '^k_s selected *$'
# typed values beyond the bar's ends (10 and 750): an arrow at that end
keys v = C-u
text v 900
keys v Enter
slider_is v "= 900: the value" k_s "900 Nm/rad"
see_re v "= 900: the bar ends in >" '^ +10 \[=+>\] 750'
keys v = C-u
text v 5
keys v Enter
see_re v "= 5: the bar starts with <" '^ +10 \[<-+\] 750'
keys v = C-u
text v 750
keys v Enter
see_re v "= 750, the bar's end: no arrow" '^ +10 \[=+\|\] 750'
# the SioPEA's sliders in the order of its diagram's springs, left to right
keys v Tab Left Tab
see v "siopea" "[siopea]"
NCHECK=$((NCHECK + 1))
screen v
diag=$(awk 'NR <= 4 && /k_pi/ && /k_po/ {
	line = $0; out = ""
	while (match(line, /k_(pi|s|po)( |$)/)) {
		out = out substr(line, RSTART, RLENGTH - (substr(line, RSTART + RLENGTH - 1, 1) == " ")) " "
		line = substr(line, RSTART + RLENGTH)
	}
	print out; exit
}' "$T/screen")
sliders=$(awk '/^(> |  )k_(pi|s|po) / { sub(/^(> |  )/, ""); printf "%s ", $1 }' "$T/screen")
[ -n "$diag" ] && [ "$diag" = "$sliders" ] ||
	{ fail "siopea: the diagram's springs ($diag) and the sliders ($sliders) in another order"; dump; }
keys v q
exited v "q" 0

finish
