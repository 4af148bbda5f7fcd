# The explorer's drive: m cycles the metric of the Power and Map panes and
# of the readout (P_avg, P_pos, P_elec, P_joule and around), said in the
# status line and the help screen; the readout shows the metric, the
# direct drive's value of it, tau_rms, the peak current and drive ok /
# over limit as vsx report (and the report of the direct drive) give
# them; the tour goes back to P_avg; 6 opens the Drive pane, whose title
# says what drive_ok says.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

# drive_state ARGS...: what the Drive pane's title says for vsx report ARGS
drive_state() {
	case $("$VSX" report "$@" | awk -F '\t' '$1 == "drive_ok" { print $2 }') in
	1) echo "drive ok" ;;
	0) echo "over limit" ;;
	nan) echo "no limits set" ;;
	*) echo "(no drive_ok in vsx report $*)" ;;
	esac
}

# --- m: the metric, in the status line, the readout and the Power pane -------
start m 80x24 $U $X
readout_is m "start: the readout of P_avg"
keys m 3
see m "3: the Power pane of P_avg" "P_avg over frequency"
keys m m
status_is m "m: P_pos" '^metric: P_pos, .*\(W\) *$'
METRIC=p_pos_w readout_is m "m: the readout of P_pos"
see m "m: the Power pane of P_pos" "P_pos over frequency"
see m "m: the lower plot of P_pos" "P_pos over k_s at 2.5 Hz"
keys m m
status_is m "m m: P_elec" '^metric: P_elec, .*electrical power.*\(W\) *$'
METRIC=p_elec_w readout_is m "m m: the readout of P_elec"
see m "m m: the Power pane of P_elec" "P_elec over frequency"
unseen m "m m: no P_avg pane" "P_avg over"
# the readout follows the sliders with the metric kept
keys m Right
slider_is m "Right on k_s: 55" k_s "55 Nm/rad"
METRIC=p_elec_w readout_is m "P_elec, k_s 55: readout" -s k_s=55
keys m m
status_is m "m x3: P_joule" '^metric: P_joule, .*\(W\) *$'
METRIC=p_joule_w readout_is m "m x3: the readout of P_joule" -s k_s=55
see m "m x3: the Power pane of P_joule" "P_joule over frequency"
# the Map pane of the metric (computed on its worker thread)
keys m 4
see m "4: the Map pane of P_joule" "P_joule [W] over frequency and k_s" 20
see m "4: its key names the direct drive's" "= dd"
keys m m
status_is m "m x4: around to P_avg" "^metric: P_avg, .*\\(W\\) *\$"
see m "m x4: the Map pane of P_avg" "P_avg [W] over frequency and k_s" 20
readout_is m "m x4: the readout of P_avg" -s k_s=55
# the help screen lists m and says the metric now
keys m m m '?'
see m "?: the help lists m" "  m                 metric of Power, Map, readout"
see m "?: the help says the metric now" "Metric now: P_elec,"
keys m x
METRIC=p_elec_w readout_is m "back from help: the readout of P_elec" -s k_s=55
# u undoes parameters, not the metric
keys m u
METRIC=p_elec_w readout_is m "u: k_s back to 50, still P_elec"
# the tour explains the paper's P_avg: it goes back to it
keys m T
see m "T: the tour" "Tour 1/16"
readout_is m "T: the readout of P_avg again" presets/fig2a-sea.preset
keys m T q
exited m "q" 0

# --- 6: the Drive pane -----------------------------------------------------
start d 80x24 $U $X
wait_for d "tau_rms"
keys d 6
see d "6: the Drive pane says the state of the default drive" \
	"motor torque over speed: $(drive_state)"
see d "6: the tab, padded as the shown one" "5 Laws  6 Drive"
see d "6: the axes" "w_m [rad/s]"
see_re d "6: the curves in the legend" "with springs +.*direct drive"
see d "6: the limits in the legend" "tau_m_max, w_m_max"
see d "6: the voltage limit in the legend" "u_max"
keys d q
exited d "q" 0

# a drive within its limits (the pea of Fig. 2b), in LANG=C
start p 80x24 C xterm fig2b-pea
wait_for p "tau_rms"
readout_is p "fig2b-pea: readout" presets/fig2b-pea.preset
keys p 6
see p "fig2b-pea, 6: the Drive pane's title" \
	"motor torque over speed: $(drive_state presets/fig2b-pea.preset)"
keys p q
exited p "q" 0

# no limit set: no state in the title's place of one, none in the readout
printf '[drive]\nu_max = none\ntau_m_max = none\nw_m_max = none\n' >"$T/free.preset"
start f 80x24 $U $X "$T/free.preset"
wait_for f "tau_rms"
readout_is f "no limits: readout" "$T/free.preset"
unseen f "no limits: no drive ok" "drive ok"
unseen f "no limits: no over limit" "over limit"
keys f 6
see f "no limits, 6: the title" "motor torque over speed: $(drive_state "$T/free.preset")"
keys f q
exited f "q" 0

# --- 160x48: Drive and Time side by side (6 and the next) ------------------
start w 160x48 $U $X
wait_for w "tau_rms"
keys w 6
see w "160x48, 6: the Drive pane" "motor torque over speed"
see w "160x48, 6: the Time pane beside it" "period T = 0.4 s"
see w "160x48: the wide tabs" "  1 Bode   2 Modes   3 Power   4 Map   5 Laws   6 Drive"
keys w q
exited w "q" 0

finish
