# Resizing the explorer's terminal: down to 60x15 (one pane, saying what
# it hides), up to 200x60 (panes side by side), extreme sizes (no crash,
# q still quits); a burst of 200 key presses coalesces and settles; the
# map pane finishes and shows its map; at 70x20 the note whole, the last
# key's status after it.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

# side_by_side: one screen row holds two panes: the Bode plot's frame and
# the Modes pane's title, or the titles of the Power and Map panes
side_by_side() {
	grep -E '[┐│|+] +mode 1 |P_avg over [^ ]+ .*(P_avg \[W\]|computing)' "$T/screen" >/dev/null
}

start r 80x24 $U $X
wait_for r "tau_rms"
resize r 60x15
see r "60x15: says what it hides" "small terminal"
see_re r "60x15: names the hidden sliders" 'small terminal: sliders'
see r "60x15: the header" "[sea]"
see r "60x15: the Bode pane" "magnitude"
NCHECK=$((NCHECK + 1))
screen r
[ "$(wc -l <"$T/screen")" -eq 15 ] || fail "60x15: capture has $(wc -l <"$T/screen") rows"
NCHECK=$((NCHECK + 1))
! grep -qE '^(> |  )k_s +50' "$T/screen" || { fail "60x15: the slider panel is still drawn"; dump; }
see r "60x15: the selected slider's value in the status line" "k_s = 50 Nm/rad"
# what it hides, said in full and not cut at the right edge; the readout's
# values as far as they are shown, none cut
see r "60x15: the whole note on what is hidden" "small terminal: sliders and diagram hidden" 1
PARTIAL=1
POLL=2 # drawn in the frame that shows the note
readout_is r "60x15: readout"
PARTIAL=
POLL=$POLL_ALL
# keys still work small: the status line follows the slider
keys r Right
see r "60x15: Right moves k_s" "k_s = 55 Nm/rad"
resize r 200x60
see r "200x60: the slider panel is back" "55 Nm/rad"
slider_is r "200x60: k_s" k_s "55 Nm/rad"
unseen r "200x60: no small-terminal note" "small terminal"
NCHECK=$((NCHECK + 1))
poll r "$POLL" side_by_side || { fail "200x60: no row with two panes side by side (Bode and Modes)"; dump; }
readout_is r "200x60: readout" -s k_s=55
resize r 20x6
NCHECK=$((NCHECK + 1))
sleep 0.3
alive r && [ ! -e "$T/r.exit" ] || fail "20x6: the explorer is gone (exit: $(cat "$T/r.exit" 2>/dev/null))"
see r "20x6: still draws its header" " vsx "
resize r 300x100
NCHECK=$((NCHECK + 1))
sleep 0.3
alive r && [ ! -e "$T/r.exit" ] || fail "300x100: the explorer is gone (exit: $(cat "$T/r.exit" 2>/dev/null))"
see r "300x100: the slider panel" "55 Nm/rad"
readout_is r "300x100: readout" -s k_s=55
resize r 20x6
keys r q
exited r "20x6: q quits" 0

# the mouse after shrinking: a click where the k_s bar was at 80x24 (the
# slider panel is hidden now) is a click on the plot: k_s stays 50, so
# Right then makes it 55
start c 80x24 $U $X
wait_for c "tau_rms"
bar_row=$(grep -n '^> k_s ' "$T/screen" | cut -d: -f1)
bar_col=$(sed -n "$((bar_row + 1))p" "$T/screen" |
	awk '{ print int((index($0, "[") + index($0, "]")) / 2) }')
resize c 60x15
see c "60x15" "small terminal"
mouse c 0 "$bar_col" "$bar_row" M
mouse c 0 "$bar_col" "$bar_row" m
keys c Right
NCHECK=$((NCHECK + 1))
if ! poll c "$POLL" lacks "k_s = 50 Nm/rad" || ! has "k_s = 55 Nm/rad"; then
	fail "60x15: a click where the hidden k_s bar was, then Right: k_s is not 55"
	dump
fi
keys c q
exited c "q" 0

# started at extreme sizes: every pane drawn, then q
for size in 20x6 300x100 1x1; do
	start x$size "$size" $U $X
	if [ "$size" = 1x1 ]; then
		sleep 0.5 # no room for any text
	else
		see x$size "$size: the header" "vsx"
	fi
	keys x$size 2 3 4 5 1 Right
	sleep 0.3
	NCHECK=$((NCHECK + 1))
	alive x$size || fail "$size: the explorer is gone after 2 3 4 5 1 Right (exit: $(cat "$T/x$size.exit" 2>/dev/null))"
	keys x$size q
	exited x$size "$size: q quits" 0
done

# a held key: 200 Right presses at once coalesce, k_s stops at 750
start b 80x24 $U $X
wait_for b "tau_rms"
set --
i=0
while [ $i -lt 200 ]; do
	set -- "$@" Right
	i=$((i + 1))
done
keys b "$@"
slider_is b "200 x Right: k_s clamped at 750" k_s "750 Nm/rad"
NCHECK=$((NCHECK + 1))
poll b "$POLL" settled b || { fail "200 x Right: the screen does not settle"; dump; }
readout_is b "200 x Right: readout" -s k_s=750
keys b Left
slider_is b "Left after the burst: 745" k_s "745 Nm/rad"
# the same burst over the map pane, a map key (the amplitude) changing
keys b 4 Down Down
see_re b "4: the amplitude slider selected" '^> amp_deg '
keys b "$@"
slider_is b "200 x Right on amp_deg over the map: 45" amp_deg "45 deg"
NCHECK=$((NCHECK + 1))
poll b 10 lacks "computing the map" || { fail "the map after the burst: still computing after 10 s"; dump; }
see b "the map after the burst: its title" "over frequency and k_s"
keys b q
exited b "q" 0

# the map pane shows the map once the worker is done, each time: toggling
# gravity restarts it; a map that finishes between two frames must still
# be drawn (not stay at 'computing')
start m 80x24 $U $X
wait_for m "tau_rms"
keys m 4
see m "4: the map" "over frequency and k_s"
poll m 10 lacks "computing the map"
i=0
while [ $i -lt 6 ]; do
	i=$((i + 1))
	keys m g
	if [ $((i % 2)) -eq 1 ]; then want="gravity off"; else want="gravity on "; fi
	wait_for m "$want"
	NCHECK=$((NCHECK + 1))
	if ! poll m 3 lacks "computing the map"; then
		fail "g #$i over the map pane: still 'computing' 3 s later (the map is not redrawn when done)"
		dump
		break
	fi
done
keys m q
exited m "q" 0

# 70x20: the note on what is hidden whole, what the last key did after it,
# and the readout's units not cut
start h 70x20 C.UTF-8 xterm-256color
wait_for h "tau_rms"
keys h Right
status_is h "70x20, Right: the slider, the note whole, then k_s up" \
	'^k_s = 55 Nm/rad \| small terminal: sliders and diagram hidden \| k_s up *$'
PARTIAL=1
readout_is h "70x20: readout, no unit or value cut" -s k_s=55
PARTIAL=
keys h q
exited h "q" 0

# 40x20: too narrow for the note and the status whole: never a bare "|"
# at the end; z puts "zoom" first
start n 40x20 C.UTF-8 xterm-256color
wait_for n "f_n"
keys n Down
status_is n "40x20, Down: the slider and what Up/Down selected" '^freq_hz = 2\.5 Hz \| freq_hz selected *$'
keys n z
status_is n "40x20, z: zoom, the slider, no bare |" '^zoom \(z returns\) \| freq_hz = 2\.5 Hz( \| zoom on)? *$'
keys n q
exited n "q" 0

finish
