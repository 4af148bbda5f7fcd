# The guided tour (vsx --tour, key T): every step shows its title, loads
# its preset (the readout equals vsx report of that preset with the
# step's extra settings), selects its slider and shows its pane; n and p
# walk, n at the end and p at the start stay put, Esc and T leave it, T
# starts it again at step 1; f folds the text and shows it again; at
# 80x24 the text box leaves the readout in view; without the shipped
# presets the explorer says so and runs on.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

# step|title|preset|-s setting or empty|slider|text of its pane|topology
STEPS="1|A series elastic actuator (SEA)|fig2a-sea||k_s|magnitude|sea
2|Without gravity: a rigid-body mode|fig2a-sea|gravity=off|k_s|magnitude|sea
3|Without input inertia|fig2a-sea|input_inertia=off|k_s|dB re rad/rad|sea
4|A parallel elastic actuator (PEA)|fig2b-pea||k_p|magnitude|pea
5|SoPEA: serial and output parallel springs|fig3-sopea||k_po|magnitude|sopea
6|SiPEA: serial and input parallel springs|fig4-sipea||k_pi|magnitude|sipea
7|SioPEA: all three springs|fig5-siopea||k_po|magnitude|siopea
8|Mode shapes|fig2a-sea||k_s|mode 1|sea
9|SEA power over frequency and stiffness (Fig. 6a)|fig6a-sea||k_s|over frequency and k_s|sea
10|Tuning the stiffness|fig6a-sea||k_s|P_avg over k_s|sea
11|PEA power (Fig. 6b)|fig6b-pea||k_p|over frequency and k_p|pea
12|SiPEA power at 2.5 Hz (Fig. 7a)|fig7a-sipea||k_pi|k_pi [Nm/rad]|sipea
13|SoPEA power at 2.5 Hz (Fig. 7b)|fig7b-sopea||k_po|k_po [Nm/rad]|sopea
14|SioPEA power (Fig. 8)|fig8-siopea||k_po|k_pi [Nm/rad]|siopea
15|Adjustment laws of the SEA (Fig. 9a)|fig9a-sea||k_s|characteristic frequencies|sea
16|The PEA's law (Fig. 9b)|fig9b-pea||k_p|characteristic frequencies|pea"
N=16

# check_step NAME LINE: the screen shows the step of LINE (of $STEPS)
check_step() {
	c_name=$1
	IFS='|' read -r c_k c_title c_preset c_set c_slider c_pane c_topo <<EOF
$2
EOF
	c_what="step $c_k ($c_preset${c_set:+ with $c_set})"
	see "$c_name" "$c_what: title" "Tour $c_k/$N: $c_title" || return 1
	see "$c_name" "$c_what: topology" "[$c_topo]"
	see_re "$c_name" "$c_what: the slider to watch is selected" "^> $c_slider "
	see "$c_name" "$c_what: its pane" "$c_pane" 10
	if [ -n "$c_set" ]; then
		readout_is "$c_name" "$c_what: readout" "presets/$c_preset.preset" -s "$c_set"
	else
		readout_is "$c_name" "$c_what: readout" "presets/$c_preset.preset"
	fi
}

# --- vsx --tour: all steps forward, then back ---------------------------------
start t 120x40 $U $X --tour
printf '%s\n' "$STEPS" >"$T/steps"
first=1
while IFS= read -r line; do
	[ "$first" = 1 ] || keys t n
	first=0
	check_step t "$line"
done <"$T/steps"
# n at the last step stays there and says so
keys t n
status_is t "n at the last step" "end of the tour"
see t "n at the last step: still step 16" "Tour 16/16:"
# p walks back
keys t p
check_step t "$(sed -n 15p "$T/steps")"
keys t p
check_step t "$(sed -n 14p "$T/steps")"
# Esc leaves the tour, the explorer stays on the step's parameters
keys t Escape
unseen t "Esc: the tour's box is gone" "Tour 14/16"
status_is t "Esc: status" "tour left; T starts it again"
readout_is t "Esc: the parameters stay" presets/fig8-siopea.preset
# T starts it again at step 1; p there stays at step 1
keys t T
check_step t "$(sed -n 1p "$T/steps")"
keys t p
see t "p at step 1: still step 1" "Tour 1/16:"
# T leaves it too; q quits
keys t T
unseen t "T in the tour: the box is gone" "Tour 1/16"
keys t q
exited t "q after the tour" 0

# --- 80x24: the box and the readout both in view -------------------------------
start s 80x24 $U $X --tour
see s "80x24: step 1 title" "Tour 1/16: A series elastic actuator"
readout_is s "80x24: readout under the tour's box" presets/fig2a-sea.preset
# f folds the text to its title row: step 1's Bode pane gets its phase
# plot back; f again shows the text; the fold holds across steps
see s "80x24: step 1's text" "A motor (inertia I_i)"
unseen s "80x24: step 1 with its text: no room for the phase" "phase"
keys s f
status_is s "f: folded" '^tour text folded: f shows it'
unseen s "f: the text folded away" "A motor (inertia I_i)"
see s "f: the title row says how to get it back" "Tour 1/16: A series elastic actuator (SEA) (f shows the text)"
see s "f: the Bode pane's phase plot in the rows gained" "phase"
readout_is s "f: the readout still there" presets/fig2a-sea.preset
keys s n
see s "f n: step 2, still folded" "Tour 2/16: Without gravity: a rigid-body mode (f shows the text)"
keys s f p
see s "f p: the text back, step 1" "A motor (inertia I_i)"
keys s n n n
see s "80x24: n n n: step 4" "Tour 4/16: A parallel elastic actuator"
readout_is s "80x24: step 4 readout" presets/fig2b-pea.preset
keys s q
exited s "80x24: q" 0

# --- every step's text keeps a number with its unit on one line ("0 Hz",
# not "0" at a line's end and "Hz" at the next one's start), at widths
# where the words fell that way (100: "0 / Hz", 84: in the PEA's step)
for size in 100x30 84x24; do
	start w $size $U $X --tour
	for k in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16; do
		[ "$k" -gt 1 ] && keys w n
		see w "$size: step $k" "Tour $k/16:"
		NCHECK=$((NCHECK + 1))
		awk '/ Tour [0-9]+\/16:/ { box = 1; next }
			box && prev ~ /[0-9]$/ && $0 ~ /^ (Hz|dB|deg|Nm|W|rad|s)([ \/.,;:)]|$)/ { bad = 1 }
			{ prev = $0 } END { exit bad }' "$T/screen" ||
			{ fail "$size, step $k: a number and its unit on two lines"; dump; }
	done
	stop w
done

# --- without the shipped presets: a message, the explorer runs on --------------
# (from an empty folder; skipped where the installed ones exist)
if [ -d /usr/local/share/vsx/presets ] || [ -d /usr/share/vsx/presets ]; then
	echo "tour: skipped the missing-presets case: presets are installed on this machine"
else
	mkdir -p "$T/empty"
	PRE="cd '$T/empty'" start m 100x30 $U $X --tour
	# where it looked: the installed folder, then presets/ here
	NOPE="^tour: no fig2a-sea\.preset in /.*/share/vsx/presets or presets"
	status_is m "no presets: status" "$NOPE"
	readout_is m "no presets: the explorer runs on the default"
	keys m T
	status_is m "no presets: T again" "$NOPE"
	# the open list says where it looked too (the user's folder first)
	keys m o
	status_is m "no presets: o" "^no presets in $XDG_CONFIG_HOME/vsx/presets, /.*/share/vsx/presets or presets"
	see m "no presets: o stays on the main screen" "tau_rms"
	keys m q
	exited m "no presets: q" 0
fi

finish
