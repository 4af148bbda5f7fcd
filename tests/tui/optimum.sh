# O: the stiffness sliders to the global optimum of the metric m chose,
# within their bars (10..750 Nm/rad), computed on a worker; the sliders
# show vsx optimize's point for the same parameters, the status line
# what was optimised and the metric there (vsx optimize's value), and
# where the optimum is at an end of a bar, not unique (ties) or not
# determined along a key (a flat direction), as vsx optimize's notes
# say; u undoes it. The Map pane's legend has the optimum of its plane,
# the Laws pane's the optimal curve. At 80x24 and 160x48, UTF-8 and
# LANG=C.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

# opt ARGS...: vsx optimize ARGS into $T/opt, its notes into $T/opt.err
opt() {
	"$VSX" optimize "$@" >"$T/opt" 2>"$T/opt.err" ||
		fail "vsx optimize $*: $(head -c 200 "$T/opt.err")"
}
optval() { awk -F '\t' -v k="$1" '$1 == k { print $2 }' "$T/opt"; }

# The screen shows value G of a value W to 6 significant digits (%.6g);
# G agrees with W to the display's rounding (half a unit of the 6th
# digit) plus REL relative: 1e-5 for a point (the optimiser's stated
# accuracy of the minimiser, vsx(1)), 1e-6 for the metric's value.
near6() {
	awk -v g="$1" -v w="$2" -v rel="$3" 'function abs(x) { return x < 0 ? -x : x }
	BEGIN {
		m = abs(w); e = m > 0 ? int(log(m) / log(10) + 1000) - 1000 : 0
		exit !(abs(g - w) <= 0.5 * 10 ^ (e - 5) * 1.01 + rel * m)
	}'
}

# slider_shown KEY: the value the slider panel shows for KEY
slider_shown() {
	sed -n "s/^[> ] $1  *\([-0-9.e+]*\) .*/\1/p" "$T/screen" | head -n 1
}

# slider_near NAME DESC KEY: the slider shows vsx optimize's KEY
slider_near() {
	sn_want=$(optval "$3")
	NCHECK=$((NCHECK + 1))
	screen "$1"
	sn_got=$(slider_shown "$3")
	near6 "$sn_got" "$sn_want" 1e-5 && return 0
	fail "$2: the $3 slider shows '$sn_got', vsx optimize gives $sn_want"
	dump
}

# status_value NAME DESC LABEL KEY: the status line's "LABEL V" is vsx
# optimize's KEY
status_value() {
	sv_want=$(optval "$4")
	sv_got=$(tail -n 1 "$T/screen" | sed -n "s/.*[:,] $3 \([-0-9.e+]*\) .*/\1/p")
	NCHECK=$((NCHECK + 1))
	near6 "$sv_got" "$sv_want" 1e-6 && return 0
	fail "$2: the status line gives $3 '$sv_got', vsx optimize $4 $sv_want"
	dump
}

start a 80x24 $U $X
start c 80x24 C $X
start w 160x48 $U $X
start f 160x48 C $X
for s in a c w f; do wait_for $s tau_rms; done

# --- 80x24, UTF-8: the SEA's k_s, undo, at the optimum already ----------------
keys a O
status_is a "O: the sea's optimum" '^optimum of P_avg over k_s 10\.\.750: k_s [0-9.]+ Nm/rad, P_avg [0-9.e-]+ W$'
opt --vary k_s:10:750
slider_near a "O, the sea" k_s
status_value a "O, the sea" P_avg p_avg_w
readout_is a "O: the readout of the optimum" -s k_s="$(optval k_s)"
keys a O
status_is a "O again: there already" '^at the optimum of P_avg over k_s 10\.\.750: k_s '
keys a u
slider_is a "u: k_s back" k_s "50 Nm/rad"
status_is a "u: one change undone (O again pushed nothing)" '^undone \(0 more\)'
# without gravity both laws cancel the power: two optima, the narrow
# status line says so before the point
keys a g O
status_is a "g O: the sea's two optima" '^optimum of P_avg over k_s 10\.\.750 \(not unique: 1 more point as low\): k_s [0-9.]+'
opt -s gravity=off --vary k_s:10:750
slider_near a "g O, the sea without gravity" k_s
NCHECK=$((NCHECK + 1))
[ "$(grep -c 'the optimum is not unique' "$T/opt.err")" = 1 ] || fail "vsx optimize: not one other point as low"
keys a u u
slider_is a "u u: k_s back" k_s "50 Nm/rad"
# a change while it computes (the two keys in one write: handled before
# the result can be): the result is for another state, not applied
keys a Down
text a "Ol"
status_is a "O then freq_hz up: not applied" '^optimum not applied: the state changed while it was computed; O again$'
slider_is a "not applied: k_s as it was" k_s "50 Nm/rad"
slider_is a "not applied: freq_hz up" freq_hz "2.52 Hz"
keys a u Up
slider_is a "u: freq_hz back" freq_hz "2.5 Hz"
keys a '?'
see a "?: the help has O" "O                 the stiffness sliders to the optimum of the metric"
keys a q
keys a q
exited a "q" 0

# --- 80x24, LANG=C: the SoPEA's two springs, P_pos ----------------------------
keys c Tab l l Tab m
status_is c "m: P_pos" '^metric: P_pos'
keys c O
status_is c "O: the sopea's optimum" '^optimum of P_pos over k_s k_po 10\.\.750: k_s [0-9.]+, k_po [0-9.]+ Nm/rad'
opt -s topology=sopea --vary k_s:10:750 --vary k_po:10:750 --metric p_pos_w
slider_near c "O, the sopea" k_s
slider_near c "O, the sopea" k_po
# the Map pane's plane is k_s x k_po: its optimum is where O went
keys c 4
see c "4: the current point at the map's optimum" "& now, at the optimum"
keys c 1 u
slider_is c "u: k_s back" k_s "50 Nm/rad"
slider_is c "u: k_po back" k_po "50 Nm/rad"
keys c q
exited c "q" 0

# --- 160x48: the SioPEA's three springs; ties with gravity off ----------------
keys w Tab h Tab O
status_is w "O: the siopea's optimum" '^optimum of P_avg over k_pi k_s k_po 10\.\.750: k_pi [0-9.]+, k_s [0-9.]+, k_po [0-9.]+ Nm/rad, P_avg'
opt -s topology=siopea --vary k_s:10:750 --vary k_pi:10:750 --vary k_po:10:750
for k in k_s k_pi k_po; do slider_near w "O, the siopea" $k; done
status_value w "O, the siopea" P_avg p_avg_w
# the ends vsx optimize notes, and no other
for k in k_s k_pi k_po; do
	NCHECK=$((NCHECK + 1))
	if grep -q "$k = [0-9.e+-]* is an end" "$T/opt.err"; then
		has_re "[;,] $k(, k_[a-z]+)* at an end of (its|their) bars?" || { fail "siopea: the status does not say $k is at an end"; dump; }
	else
		! has_re "[;,] $k(, k_[a-z]+)* at an end" || { fail "siopea: the status says $k is at an end, vsx optimize does not"; dump; }
	fi
done
keys w g O
status_is w "g O: not unique" '^optimum of P_avg over k_pi k_s k_po 10\.\.750 \(not unique: [0-9]+ more points? as low\): k_pi '
opt -s topology=siopea -s gravity=off --vary k_s:10:750 --vary k_pi:10:750 --vary k_po:10:750
NCHECK=$((NCHECK + 1))
grep -q "the optimum is not unique" "$T/opt.err" || fail "vsx optimize does not find the ties the status line shows"
keys w u u u
see w "u u u: gravity on again" "g gravity on"
slider_is w "u u u: k_pi back" k_pi "50 Nm/rad"
# the panes: the map's optimum and the laws' optimal curve in the legends
keys w 4
see w "4: the map's optimum in its legend" "O optimum"
keys w 5
see_re w "5: the optimal curve in the Laws pane's legend" 'optimal k_(s|pi|po) \(P_avg\)'
keys w q
exited w "q" 0

# --- 160x48, LANG=C: a flat direction (the SiPEA without gravity) -------------
keys f Tab l l l Tab g O
status_is f "O: k_pi not determined" '^optimum of P_avg over k_pi k_s 10\.\.750 (\(not unique: [0-9]+ more points? as low\) )?\(k_pi not determined: as low from 10 to 750\): k_pi '
opt -s topology=sipea -s gravity=off --vary k_s:10:750 --vary k_pi:10:750
NCHECK=$((NCHECK + 1))
grep -q "k_pi is not determined: p_avg_w stays within 1e-06 of its optimum for k_pi from 10 to 750" "$T/opt.err" ||
	fail "vsx optimize does not find k_pi flat from 10 to 750: $(cat "$T/opt.err")"
slider_near f "O, the sipea" k_s
keys f 4
see f "4: the flat direction in the map's legend" "optimum flat in k_pi"
keys f q
exited f "q" 0

finish
