# The pictures' fixes as the explorer shows them (issue 11, section 5), at
# 100x30 and 80x24, UTF-8 and LANG=C (NO_COLOR there): the Bode pane
# shows both letters of two lines in one column (SioPEA, k_s 10: f_a
# just below f_n2, in the order vsx report gives), the Power pane labels
# 0.1 0.2 0.5 1 2 on its frequency axis and keeps A for f above and B
# for the stiffness below, the Map pane has its shade bar with values
# and a legend for the contour and the current point, the Modes pane a
# rest and a swing row for each mode and the scale; ASCII legends show
# the glyphs the plots draw.
. tests/tui/lib.sh

X=xterm-256color
printf '[model]\ntopology = siopea\n[stiffness]\nk_s = 10\n' >"$T/sio10.preset"

# the order of f_a and f_n2 on the axis, from vsx report
"$VSX" report "$T/sio10.preset" >"$T/sio10" || fail "vsx report sio10.preset failed"
FA=$(report_val f_a_hz "$T/sio10")
FN2=$(report_val f_n2_hz "$T/sio10")
if awk -v a="$FA" -v b="$FN2" 'BEGIN { exit !(a < b) }'; then TAGS=DC; else TAGS=CD; fi

for case in "100x30 C.UTF-8" "80x24 C.UTF-8" "100x30 C"; do
	size=${case% *}
	lang=${case#* }
	if [ "$lang" = C ]; then
		PRE="NO_COLOR=1; export NO_COLOR"
		mark=: now="& now" contour="~ P_avg = P_dd"
	else
		PRE=
		mark=┆ now="+ now" contour="• P_avg = P_dd"
	fi
	name=b$(printf '%s' "$size$lang" | tr -c 'a-zA-Z0-9' _)

	# Bode: f_a ($FA Hz) and f_n2 ($FN2 Hz) fall in one column
	start "$name" "$size" "$lang" $X "$T/sio10.preset"
	see "$name" "$size $lang, sio10: the Bode pane" "magnitude"
	see_re "$name" "$size $lang, sio10: both letters on the frame, $TAGS" "B[^A-Z]*$TAGS[^A-Z]*A"
	see "$name" "$size $lang, sio10: C and D in the legend" "C$mark f_n2"
	stop "$name"

	start "$name" "$size" "$lang" $X
	wait_for "$name" "tau_rms"
	# Power: the frequency axis labelled at 0.1 0.2 0.5 1 2, letters apart
	keys "$name" 3
	see_re "$name" "$size $lang, 3: the frequency axis' labels" "0\\.1 +0\\.2 +0\\.5 +1 +2( |\$)"
	see "$name" "$size $lang, 3: A is f, above" "A$mark f"
	see "$name" "$size $lang, 3: B is k_s, below" "B$mark k_s"
	# Map: the shade bar with its values in W, the contour and now keyed
	keys "$name" 4
	see_re "$name" "$size $lang, 4: the shade bar with values in W" \
		"W [0-9.e+-]+\\[[^]]+\\][0-9.e+-]+"
	see "$name" "$size $lang, 4: the contour in the legend" "$contour"
	see "$name" "$size $lang, 4: the current point in the legend" "$now"
	if [ "$lang" = C ]; then
		see "$name" "$size $lang, 4: a law as the map draws it" "ooo antiresonance law"
	fi
	# Modes: rest and swing for each mode, and the scale of the bars
	keys "$name" 2
	see_re "$name" "$size $lang, 2: mode 1 at rest" "^.{0,40} rest +"
	see_re "$name" "$size $lang, 2: a swing row" " swing +"
	if [ "$size" = 100x30 ]; then
		see_re "$name" "$size $lang, 2: the bars' scale" " scale +-[0-9.]+ .* 0\\.0 .* [0-9.]+"
		NCHECK=$((NCHECK + 1))
		screen "$name"
		[ "$(grep -c ' rest ' "$T/screen")" -eq 2 ] ||
			{ fail "$size $lang, 2: not a rest row for each of the two modes"; dump; }
	fi
	# ASCII: the legends show the glyphs drawn
	if [ "$lang" = C ]; then
		keys "$name" 1
		see "$name" "$size $lang, 1: a curve's legend as drawn" "'o. q_o/tau_i"
		see "$name" "$size $lang, 1: a marker line's legend as drawn" "A: f"
	fi
	keys "$name" q
	exited "$name" "$size $lang: q" 0
done
PRE=
finish
