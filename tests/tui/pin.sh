# The pin: P keeps the state on the screen to compare with. Its curves
# stay on every pane as "pin ..." entries of their own (dotted, a glyph
# of their own, so also in ASCII and without colour), it survives a
# topology switch (the SEA pinned, the PEA live), the readout's pin line
# gives its metric and the live/pinned ratio (vsx report's values of
# both); x swaps live and pinned, X unpins, u undoes each. At 80x24,
# 160x48 and 220x60, UTF-8 and LANG=C, colour and NO_COLOR.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

# pin_line_is NAME DESC METRIC_LABEL REPORT_KEY PIN_ARGS -- LIVE_ARGS: the
# pin line shows the pinned report's value of the metric and the ratio of
# the live report's to it, each to the readout's 4 digits
pin_line_is() {
	p_name=$1
	p_desc=$2
	p_label=$3
	p_key=$4
	shift 4
	p_pin=
	while [ "$1" != -- ]; do
		p_pin="$p_pin $1"
		shift
	done
	shift
	# shellcheck disable=SC2086
	p_want=$("$VSX" report $p_pin | awk -F '\t' -v k="$p_key" '$1 == k { print $2 }')
	p_live=$("$VSX" report "$@" | awk -F '\t' -v k="$p_key" '$1 == k { print $2 }')
	NCHECK=$((NCHECK + 1))
	poll "$p_name" "$POLL" has_re "^pin " || { fail "$p_desc: no pin line"; dump; return; }
	grep '^pin ' "$T/screen" | awk -v l="$p_label" -v w="$p_want" -v lv="$p_live" '
	function abs(x) { return x < 0 ? -x : x }
	function near(g, w) { return abs(g - w) <= 0.5 * 10 ^ (int(log(abs(w)) / log(10) + 1000) - 1003) * 1.01 }
	{
		for (i = 1; i < NF; i++) {
			if ($i == l) { got = $(i + 1); seen++ }
			if ($i == "live/pin") { ratio = $(i + 1); rseen++ }
		}
	}
	END {
		if (!seen) { print "no " l " on the pin line"; exit 1 }
		if (!near(got, w)) { print l " shows " got ", the pinned report " w; exit 1 }
		if (!rseen) { print "no live/pin ratio"; exit 1 }
		if (!near(ratio, lv / w)) { print "live/pin shows " ratio ", the reports give " lv / w; exit 1 }
	}' >"$T/pin.diff" || { fail "$p_desc: $(cat "$T/pin.diff")"; dump; }
}

start a 80x24 $U $X
PRE='NO_COLOR=1; export NO_COLOR' start c 80x24 C $X
start w 160x48 $U $X
start h 220x60 C $X
for s in a c w h; do wait_for $s tau_rms; done

# --- 80x24, UTF-8: pin, switch the topology, swap, unpin, undo ----------------
keys a P
status_is a "P: pinned" '^pinned sea at 2.5 Hz: its curves stay, dotted'
pin_line_is a "P: the pin line" P_avg p_avg_w -- -s k_s=50
see a "P: the Bode pane's legend has the pin" "pin q_o/tau_i"
keys a Tab l Tab
see a "Tab l Tab: the pea live" "[pea]"
readout_is a "the pea live: its readout" -s topology=pea
pin_line_is a "the pea live, the sea pinned" P_avg p_avg_w -- -s topology=pea
see_re a "the pin line names the sea" '^pin sea k_s=50 2\.5 Hz'
see a "the Bode pane: the pinned sea's q_i/tau_i" "pin q_i/tau_i"
keys a 3
see a "3: the Power pane has the pin" "pin P_avg"
keys a 5
see a "5: the Laws pane has the pin" "pin f_n1"
keys a 6
see a "6: the Drive pane has the pin" "pin with springs"
keys a 7
see a "7: the Time pane has the pin" "pin tau_i"
keys a 2
see_re a "2: the Modes pane says the pin's modes" 'pin sea: f_n 0\.4957 1\.689 Hz'
keys a m m
status_is a "m m: P_elec" '^metric: P_elec'
pin_line_is a "P_elec: the pin line follows the metric" P_elec p_elec_w -- -s topology=pea
keys a m m 1 x
status_is a "x: swapped" '^swapped: live sea at 2\.5 Hz, pinned pea at 2\.5 Hz'
see a "x: the sea live again" "[sea]"
readout_is a "x: the sea's readout" -s k_s=50
see_re a "x: the pea on the pin line" '^pin pea k_p=50 2\.5 Hz'
pin_line_is a "x: the pin line" P_avg p_avg_w -s topology=pea -- -s k_s=50
keys a X
status_is a "X: unpinned" '^unpinned *$'
unseen a "X: no pin line" "pin pea"
unseen a "X: no pin in the legend" "pin q_o/tau_i"
keys a u
see_re a "u after X: the pin again" '^pin pea k_p=50'
keys a u
see_re a "u after x: the pea live, the sea pinned" '^pin sea k_s=50'
see a "u after x: the pea" "[pea]"
keys a u u
see a "u u: back to the sea" "[sea]"
unseen a "u u: no pin" "pin sea"
keys a u
status_is a "u: nothing more to undo" '^nothing to undo'
keys a x
status_is a "x with nothing pinned" '^nothing pinned: P pins the state'
keys a P P
status_is a "P P: pinned already" '^pinned already'
keys a q
exited a "q" 0

# --- 80x24, LANG=C and NO_COLOR: the pin as its own legend entry --------------
keys c Right P Left Left
slider_is c "k_s 45 live, 55 pinned" k_s "45 Nm/rad"
see c "ASCII: the pin's legend entry" ". ^ . pin q_o/tau_i"
see_re c "the pin line: k_s 55" '^pin sea k_s=55 2\.5 Hz'
pin_line_is c "k_s 45 live, 55 pinned" P_avg p_avg_w -s k_s=55 -- -s k_s=45
keys c q
exited c "q" 0

# --- 160x48 and 220x60: the whole pin line, the panes side by side ------------
keys w P Tab l l Tab 3
see w "160x48: the sopea live" "[sopea]"
see_re w "160x48: the pin line with f_a" '^pin sea k_s=50 2\.5 Hz  P_avg 323\.0 W  live/pin [0-9.e-]+  f_n 0\.4957 1\.689 Hz  f_a 1\.414 Hz'
pin_line_is w "160x48: sea pinned, sopea live" P_avg p_avg_w -- -s topology=sopea
see w "160x48: the Power pane's pin" "pin P_avg"
see w "160x48: the Map beside it" "k_po [Nm/rad]"
keys w q
exited w "q" 0
keys h P Right L
slider_is h "220x60: Right L, k_s 100" k_s "100 Nm/rad"
see h "220x60, ASCII: the Bode pane's pin" ". ^ . pin q_o/tau_i"
see h "220x60, ASCII: the Power pane's pin" "pin P_avg"
see h "220x60, ASCII: the Map pane's pin in the legend" "^ pin"
# and on the map itself (the lower right pane), inside its frame: a
# one-point line had no cell in ASCII
NCHECK=$((NCHECK + 1))
screen h
awk 'NR > 31 && substr($0, 128) ~ /[|+][^|]*\^[^|]*[|]/ { f = 1 } END { exit !f }' "$T/screen" ||
	{ fail "220x60, ASCII: no pin point ^ inside the Map's frame"; dump; }
pin_line_is h "220x60: k_s 100 live, 50 pinned" P_avg p_avg_w -- -s k_s=100
keys h 5
see h "220x60, 5: the Laws pane's pin" "pin f_n1"
see h "220x60, 5: the Time pane's pin beside it" "pin P"
keys h q
exited h "q" 0

finish
