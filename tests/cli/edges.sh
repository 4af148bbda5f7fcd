# Numbers at the edges (issue 5, item 3): stiffness just above 0 and at
# 1e9 (the SEA tends to the PEA with k_p = 0 like 1/k_s), the frequency
# exactly at a natural frequency or the antiresonance of the undamped
# model (inf / -inf, midway phases, finite with damping and next to it),
# the amplitude near 90 deg and at 180, gravity off (the rigid-body mode),
# zero and near-zero inertia, -s keys that change nothing (a warning, the
# same numbers), grids with N = 1 and at or above their limits, measured
# trajectories (rounded, repeated end), and the filter of quoted text at
# the edges of its classes.
#
# At every point each line of vsx report is classified (see shape below):
# a finite number, or the documented 'nan' (a value the topology has not,
# a law without a positive stiffness) or 'inf'/'-inf' (a magnitude exactly
# at a pole or zero). 'inf' is also accepted where the true value lies
# beyond the range of a double (the power at k_s = 1e-300 is about
# 1e594 W); 'nan' never is for a value the topology has.
. tests/cli/lib.sh

# the report's keys, in order (vsx report --help, vsx(1))
KEYS="topology k_s k_pi k_po k_p freq_hz amp_deg f_n1_hz f_n2_hz f_a_hz u1 u2
mag_qo_db phase_qo_deg mag_qi_db phase_qi_deg p_avg_w p_dd_w p_peak_w e_cycle_j
k_s_antiresonance k_s_natural k_p_natural trajectory_harmonics p_pos_w p_elec_w p_joule_w
tau_rms_nm tau_peak_nm qd_peak_rads i_rms_a i_peak_a u_peak_v p_dd_elec_w drive_ok"

# Classes of a value: pos, neg, zero (finite numbers), fin (any finite),
# nneg (pos or zero), nan, inf, -inf; A|B either; anything else is the
# literal text (topology=sea, phase_qo_deg=-90). A later KEY=CLASS of a
# spec overrides an earlier one, so a case is a base plus its changes.
SEA="topology=sea k_s=pos k_pi=nan k_po=nan k_p=nan freq_hz=pos amp_deg=pos
f_n1_hz=pos f_n2_hz=pos f_a_hz=pos u1=pos u2=neg
mag_qo_db=fin phase_qo_deg=fin mag_qi_db=fin phase_qi_deg=fin
p_avg_w=pos p_dd_w=pos p_peak_w=pos e_cycle_j=pos
k_s_antiresonance=pos k_s_natural=pos k_p_natural=nan trajectory_harmonics=pos
p_pos_w=nneg p_elec_w=fin p_joule_w=nneg tau_rms_nm=nneg tau_peak_nm=nneg qd_peak_rads=pos
i_rms_a=nneg i_peak_a=nneg u_peak_v=pos p_dd_elec_w=fin drive_ok=0|1"
SOPEA="$SEA topology=sopea k_po=nneg"
SIPEA="$SEA topology=sipea k_pi=nneg"
SIOPEA="$SEA topology=siopea k_pi=nneg k_po=nneg"
PEA="$SEA topology=pea k_s=nan k_p=nneg f_n2_hz=nan f_a_hz=nan u1=nan u2=nan
mag_qi_db=nan phase_qi_deg=nan k_s_antiresonance=nan k_s_natural=nan k_p_natural=pos"
# input_inertia = off: the ideal position source, one mode, q_o/q_i only
SRC="$SEA f_n2_hz=nan f_a_hz=nan u1=nan u2=nan mag_qi_db=nan phase_qi_deg=nan
k_s_antiresonance=nan"

CLASSES='
function cls(v) {
	if (v == "nan" || v == "inf" || v == "-inf") return v
	if (v !~ /^-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?$/) return "text"
	if (v + 0 == 0) return "zero"
	return v + 0 > 0 ? "pos" : "neg"
}
function fits(v, want,   c, n, a, i) {
	c = cls(v)
	n = split(want, a, "|")
	for (i = 1; i <= n; i++) {
		if (a[i] == c || a[i] "" == v "") return 1
		if (a[i] == "fin" && (c == "pos" || c == "neg" || c == "zero")) return 1
		if (a[i] == "nneg" && (c == "pos" || c == "zero")) return 1
	}
	return 0
}
'

# shape DESC SPEC [REPORT ARGS...]: vsx report ARGS succeeds and each of
# its lines, in the documented order, is of the class SPEC gives; the
# report stays in $T/shape
shape() {
	s_desc=$1
	s_spec=$2
	shift 2
	ok report "$@" || return 1
	cp "$T/out" "$T/shape"
	check_awk "$s_desc: vsx report $*" "$CLASSES"'
	BEGIN {
		n = split(order, K, " ")
		m = split(spec, S, " ")
		for (i = 1; i <= m; i++) {
			j = index(S[i], "=")
			W[substr(S[i], 1, j - 1)] = substr(S[i], j + 1)
		}
	}
	{ G[$1] = $2; L[NR] = $1 }
	END {
		if (NR != n) { printf "%d lines, want %d; ", NR, n; bad = 1 }
		for (i = 1; i <= n; i++) {
			k = K[i]
			if (L[i] != k) { printf "line %d is %s, want %s; ", i, L[i], k; bad = 1; continue }
			if (!(k in W)) { printf "(test) no class for %s; ", k; bad = 1; continue }
			if (!fits(G[k], W[k])) { printf "%s = %s, want %s; ", k, G[k], W[k]; bad = 1 }
		}
		if (bad) print ""
		exit bad
	}' "$T/shape" -v order="$(echo $KEYS)" -v spec="$(echo $s_spec)"
}

# rval KEY: a value of the last shape's report
rval() { val "$1" "$T/shape"; }

NL='
'

# --- stiffness at its minimum ------------------------------------------------------
# k_s has a floor of 1e-6 Nm/rad (below it the power, ~1/k_s^2, leaves the
# range of a double): at the floor every value is finite, and the power and
# f_n1 scale from 1e-3 to the floor like 1/k_s^2 and sqrt(k_s)
shape "k_s = 1e-3" "$SEA" -s k_s=1e-3 && p3=$(rval p_avg_w) && f3=$(rval f_n1_hz)
shape "k_s = 1e-6 (the floor)" "$SEA" -s k_s=1e-6 && {
	near "k_s 1e-3 -> 1e-6: p_avg_w grows like 1/k_s^2" "$(rval p_avg_w)" "$(compute "$p3 * 1e6")" 1e-4
	near "k_s 1e-3 -> 1e-6: f_n1_hz shrinks like sqrt(k_s)" "$(rval f_n1_hz)" "$(compute "$f3 * sqrt(1e-3)")" 1e-4
	near "k_s = 1e-6: f_n1_hz against the independent formula" "$(rval f_n1_hz)" \
		"$(compute "fn(1, $I_O, $I_I, 1e-6, 0, 0, $G_DEF)")" 1e-9
}
# below the floor: refused, naming it
for k in 1e-12 1e-300 5e-324; do
	err_re 2 "k_s must be >= 1e-06 Nm/rad .*got $k" report -s k_s=$k
done
# and the smallest parallel stiffness, 0: the SoPEA, SiPEA and SioPEA are
# the SEA then, value for value
ok report && cp "$T/out" "$T/sea"
for t in sopea sipea siopea; do
	# the parallel springs this topology has (vsx warns of the others)
	case $t in sopea) zero="-s k_po=0" ;; sipea) zero="-s k_pi=0" ;; *) zero="-s k_pi=0 -s k_po=0" ;; esac
	# shellcheck disable=SC2086
	ok report -s topology=$t $zero || continue
	is "topology=$t with k_pi = k_po = 0: the SEA's numbers" \
		"$(grep -vE '^(topology|k_pi|k_po)	' "$T/out")" "$(grep -vE '^(topology|k_pi|k_po)	' "$T/sea")"
done

# --- stiffness at 1e9 and 1e12: the SEA tends to the PEA with k_p = 0 --------------
shape "pea, k_p = 0" "$PEA k_p=zero" -s topology=pea -s k_p=0 && cp "$T/shape" "$T/pea"
for k in 1e6 1e7 1e8 1e9 1e12; do
	shape "k_s = $k" "$SEA" -s k_s=$k || continue
	cp "$T/shape" "$T/sea-$k"
done
# the SEA's first eigenvalue without the cancellation of the general
# formula (det K = G k_s exactly): lam1 = G k_s / (I_o I_i lam2)
fn1_sea() {
	awk -v Io="$I_O" -v Ii="$I_I" -v ks="$1" -v G="$G_DEF" 'BEGIN {
		a = Io * Ii; b = -(Io * ks + Ii * (ks + G)); c = G * ks
		l2 = (-b + sqrt(b * b - 4 * a * c)) / (2 * a)
		printf "%.17g\n", sqrt(c / (a * l2)) / (2 * atan2(0, -1)) }'
}
for k in 1e6 1e9 1e12; do
	near "k_s = $k: f_n1_hz against the independent formula" "$(val f_n1_hz "$T/sea-$k")" "$(fn1_sea $k)" 1e-12
done
near "k_s = 1e9: f_a_hz = sqrt((k_s + G) / I_o) / 2 pi" "$(val f_a_hz "$T/sea-1e9")" \
	"$(compute "fa($I_O, 1e9, 0, $G_DEF)")" 1e-12
# the differences SEA - PEA of p_avg_w and f_n1_hz over k_s = 1e6 ... 1e9:
# k_s times the difference is the same number at each (to 1e-3), so the
# difference shrinks like 1/k_s, and keeps its sign (a smooth approach)
for key in p_avg_w f_n1_hz; do
	w=$(val $key "$T/pea")
	rows=
	for k in 1e6 1e7 1e8 1e9; do
		rows="$rows$k $(val $key "$T/sea-$k")$NL"
	done
	NCHECK=$((NCHECK + 1))
	msg=$(printf '%s' "$rows" | awk -v w="$w" '
	{ d = ($2 - w) * $1; s = s sprintf(" k_s=%s: (SEA-PEA)*k_s=%.6g", $1, d)
	  if ($2 == "" || $2 == "nan" || $2 == "inf") bad = 1
	  if (NR == 1) d0 = d
	  else if (d * d0 <= 0 || (d - d0) / d0 > 1e-3 || (d0 - d) / d0 > 1e-3) bad = 1 }
	END { if (NR != 4 || d0 == 0) bad = 1; if (bad) print s; exit bad }') ||
		fail "SEA -> PEA (k_p = 0): $key - $w does not shrink like 1/k_s:$msg"
done
# at the largest k_s (1e12) the SEA's output side is the PEA's to 1e-9
for key in f_n1_hz mag_qo_db phase_qo_deg p_avg_w p_dd_w p_peak_w; do
	near "k_s = 1e12: $key as the PEA's with k_p = 0" "$(val $key "$T/sea-1e12")" "$(val $key "$T/pea")" 1e-9 1e-9
done

# --- the frequency exactly at f_n1, f_n2, f_a of the undamped model ----------------
# resonance SPEC "K=V ...": one configuration, its report's classes and
# its -s settings. Its f_n1_hz, f_n2_hz and f_a_hz, fed back to bode and
# report: a pole gives inf magnitudes with the phase midway (q_o: -90 at
# f_n1, -270 at f_n2; q_i: -90), the zero of q_i/tau_i at f_a gives -inf
# for q_i and q_o/tau_i = -1/k_s there. With damping the same frequencies
# give finite magnitudes (the awk model's), and 1e-12 off them the
# undamped ones are finite.
resonance() {
	r_spec=$1
	r_set=$2
	set --
	for r_kv in $r_set; do set -- "$@" -s "$r_kv"; done
	shape "$r_set" "$r_spec" "$@" || return
	cp "$T/shape" "$T/res"
	r_topo=$(val topology "$T/res")
	r_ks=$(val k_s "$T/res")
	r_kpi=$(val k_pi "$T/res")
	r_kpo=$(val k_po "$T/res")
	r_kp=$(val k_p "$T/res")
	[ "$r_kpi" = nan ] && r_kpi=0
	[ "$r_kpo" = nan ] && r_kpo=0
	r_src=0
	case " $r_set " in *" input_inertia=off "*) r_src=1 ;; esac
	# the dampers each topology has (vsx ignores the others)
	case $r_topo in sipea) r_dpi=0.5 r_dpo=0 ;; sopea) r_dpi=0 r_dpo=0.5 ;;
	siopea) r_dpi=0.5 r_dpo=0.5 ;; *) r_dpi=0 r_dpo=0 ;; esac
	r_G=$G_DEF
	case " $r_set " in *" gravity=off "*) r_G=0 ;; esac
	for r_k in f_n1_hz f_n2_hz f_a_hz; do
		F=$(val $r_k "$T/res")
		case $F in nan) continue ;; 0)
			# the rigid-body mode: at 0 Hz, where no grid can go
			continue ;;
		esac
		# the exact row, undamped
		case $r_k in
		f_n1_hz) want_o="inf	-90" ;;
		f_n2_hz) want_o="inf	-270" ;;
		f_a_hz) want_o="$(compute "-20 * log($r_ks) / log(10)")	-180" ;;
		esac
		case $r_k in f_a_hz) want_i="-inf	-90" ;; *) want_i="inf	-90" ;; esac
		[ "$r_topo" = pea ] || [ $r_src = 1 ] && want_i="nan	nan"
		if ok bode "$@" --from "$F" --to "$F" --points 1; then
			row=$(sed -n 2p "$T/out")
			NCHECK=$((NCHECK + 1))
			printf '%s\n' "$row" | awk -F '\t' -v f="$F" -v w="$F	$want_o	$want_i" "$AWKLIB"'
			{ n = split(w, W, "\t")
			  if (NF != 5 || $1 != f) exit 1
			  for (i = 2; i <= 5; i++)
				if (!(W[i] ~ /^-?[0-9]/ ? near($i, W[i], 1e-12, 0) : $i == W[i])) exit 1 }' ||
				fail "$r_set: bode at $r_k = $F exactly: '$row', want '$F	$want_o	$want_i'"
		fi
		# the report at freq_hz = F (freq_hz is at most 1000 Hz): the same
		# magnitudes, the power finite, the law for this frequency gives
		# back the stiffness in use
		if awk -v f="$F" 'BEGIN { exit !(f <= 1000) }'; then
			case $r_k in
			f_a_hz) r_mag="mag_qo_db=fin mag_qi_db=-inf phase_qo_deg=-180 phase_qi_deg=-90" ;;
			f_n1_hz) r_mag="mag_qo_db=inf mag_qi_db=inf phase_qo_deg=-90 phase_qi_deg=-90" ;;
			f_n2_hz) r_mag="mag_qo_db=inf mag_qi_db=inf phase_qo_deg=-270 phase_qi_deg=-90" ;;
			esac
			[ "$r_topo" = pea ] || [ $r_src = 1 ] && r_mag="$r_mag mag_qi_db=nan phase_qi_deg=nan"
			# the law not aimed at this frequency may lack a positive stiffness
			r_law="k_s_antiresonance=pos|nan k_s_natural=pos|nan"
			[ "$r_topo" = pea ] && r_law="k_p_natural=pos"
			[ $r_src = 1 ] && [ "$r_topo" != pea ] && r_law="k_s_natural=pos"
			# the laws are ill-conditioned where k_s is large (k_s = -A B / (A + B)
			# with A + B -> 0): a relative 1e-16 in F costs about k_s * 1e-16 / 23
			r_tol=1e-9
			awk -v k="$r_ks" 'BEGIN { exit !(k > 1e6) }' && r_tol=1e-6
			if shape "$r_set, freq_hz = $r_k" "$r_spec $r_mag $r_law" "$@" -s freq_hz="$F"; then
				if [ "$r_topo" = pea ]; then
					near "$r_set, freq_hz = $r_k: k_p_natural is k_p" "$(rval k_p_natural)" "$r_kp" "$r_tol"
				elif [ $r_k = f_a_hz ]; then
					near "$r_set, freq_hz = f_a_hz: k_s_antiresonance is k_s" "$(rval k_s_antiresonance)" "$r_ks" "$r_tol"
				else
					near "$r_set, freq_hz = $r_k: k_s_natural is k_s" "$(rval k_s_natural)" "$r_ks" "$r_tol"
				fi
			fi
		fi
		# 1e-12 off the pole or zero: finite, and more than 100 dB above
		# (below) the value 1e-3 off
		F2=$(compute "$F * (1 + 1e-12)")
		F3=$(compute "$F * (1 + 1e-3)")
		if ok bode "$@" --from "$F2" --to "$F3" --points 2; then
			check_awk "$r_set: bode 1e-12 and 1e-3 off $r_k: finite, the peak (notch) 1e-12 off" '
			NR == 1 { next }
			{ if ($2 !~ /^-?[0-9]/ || ($4 !~ /^-?[0-9]/ && $4 != "nan")) { print $0; exit 1 } }
			NR == 2 { o = $2; i = $4 }
			NR == 3 {
				if (k == "f_a_hz" && i != "nan" && i - $4 > -100) { print "mag_qi_db " i " and " $4; exit 1 }
				if (k != "f_a_hz" && o - $2 < 100) { print "mag_qo_db " o " and " $2; exit 1 }
			}
			END { if (NR != 3) { print NR " lines"; exit 1 } }' "$T/out" -v k=$r_k
		fi
		# damped (every damper the topology has, 0.5 Nm s/rad): finite, as the model
		case $r_topo in
		sea) r_damp="-s d_s=0.5" ;; pea) r_damp="-s d_p=0.5" ;;
		sopea) r_damp="-s d_s=0.5 -s d_po=0.5" ;; sipea) r_damp="-s d_s=0.5 -s d_pi=0.5" ;;
		*) r_damp="-s d_s=0.5 -s d_pi=0.5 -s d_po=0.5" ;;
		esac
		# shellcheck disable=SC2086
		if ok bode "$@" $r_damp --from "$F" --to "$F" --points 1; then
			check_awk "$r_set: bode at $r_k = $F with damping 0.5: finite, as the model" '
			NR == 2 {
				if (topo == "pea") { tf_pea($1, Io, src ? 0 : Ii, kp, G, 0.5); MQI = "nan" }
				else if (src) { tf_src($1, Io, ks, kpo, G, 0.5, dpo); MQI = "nan" }
				else tf($1, Io, Ii, ks, kpi, kpo, G, 0.5, dpi, dpo)
				if ($2 !~ /^-?[0-9]/ || !near($2, MQO, 0, 1e-6)) { print "mag_qo_db " $2 ", want " MQO; exit 1 }
				if (MQI == "nan" ? $4 != "nan" : ($4 !~ /^-?[0-9]/ || !near($4, MQI, 0, 1e-6))) {
					print "mag_qi_db " $4 ", want " MQI; exit 1 }
				if ($3 !~ /^-?[0-9]/ || ($5 !~ /^-?[0-9]/ && MQI != "nan")) { print "phase: " $0; exit 1 }
			}' "$T/out" -v Io="$I_O" -v Ii="$I_I" -v G="$r_G" -v topo="$r_topo" -v src=$r_src \
				-v ks="$r_ks" -v kpi="$r_kpi" -v kpo="$r_kpo" -v kp="$r_kp" \
				-v dpi="$r_dpi" -v dpo="$r_dpo"
		fi
	done
}
resonance "$SEA" "topology=sea"
resonance "$SOPEA" "topology=sopea"
resonance "$SIPEA" "topology=sipea"
resonance "$SIOPEA" "topology=siopea k_s=222 k_pi=17 k_po=95"
resonance "$SEA f_n1_hz=zero" "topology=sea gravity=off"
resonance "$SEA" "topology=sea k_s=1e9"
resonance "$PEA" "topology=pea"
resonance "$SRC" "topology=sea input_inertia=off"
resonance "$PEA" "topology=pea input_inertia=off"

# --- gravity off: the rigid-body mode ------------------------------------------
# f_n1 = 0 exactly, its mode shape u1 = 1 (both inertias alike); the same
# with G = 0 through m_o, g or l; the parallel springs of the SiPEA and
# the PEA hold the link (no rigid-body mode) unless they are 0
shape "gravity=off" "$SEA f_n1_hz=zero" -s gravity=off && {
	cp "$T/shape" "$T/g0"
	is "gravity=off: u1 of the rigid-body mode" "$(rval u1)" 1
}
for kv in m_o=0 g=0 l=0; do
	ok report -s $kv && is "report -s $kv: as gravity=off, line for line" "$(cat "$T/out")" "$(cat "$T/g0")"
done
shape "gravity=off, sopea k_po=0" "$SOPEA f_n1_hz=zero" -s gravity=off -s topology=sopea -s k_po=0
shape "gravity=off, siopea k_pi=k_po=0" "$SIOPEA f_n1_hz=zero" -s gravity=off -s topology=siopea -s k_pi=0 -s k_po=0
shape "gravity=off, sipea (k_pi holds it)" "$SIPEA" -s gravity=off -s topology=sipea
shape "gravity=off, pea k_p=0" "$PEA k_p=zero f_n1_hz=zero" -s gravity=off -s topology=pea -s k_p=0 &&
	near "gravity=off, pea k_p=0: k_p_natural = (I_i + I_o) w^2" "$(rval k_p_natural)" \
		"$(compute "law_p(2.5, $I_O, $I_I, 0)")" 1e-12
shape "gravity=off, pea k_p=50" "$PEA" -s gravity=off -s topology=pea
shape "gravity=off, input_inertia=off" "$SRC" -s gravity=off -s input_inertia=off
# towards 0 Hz the rigid-body mode's magnitude rises 40 dB a decade and
# stays finite, the phase -180 from the start
if ok bode -s gravity=off --from 1e-6 --to 1e-5 --points 2; then
	check_awk "gravity=off: bode at 1e-6 and 1e-5 Hz: finite, -40 dB/decade, -180 deg" '
	NR == 1 { next }
	{ for (i = 2; i <= 5; i++) if ($i !~ /^-?[0-9]/) { print $0; exit 1 }
	  if ($3 != -180 || $5 != -180) { print "phase " $0; exit 1 }
	  if (NR == 3 && (abs($2 - m2 + 40) > 1e-6 || abs($4 - m4 + 40) > 1e-6)) { print "slope " $0; exit 1 }
	  m2 = $2; m4 = $4 }' "$T/out"
fi

# --- the amplitude near 90 deg and at 180 -------------------------------------------
# gravity's torque G sin(q_o) peaks at 90 deg and the pendulum turns over
# at 180: the power is finite and continuous there, as the dense-sample
# inverse dynamics gives it
for a in 89.999 90 90.001 179.999 180; do
	shape "amp_deg = $a" "$SEA" -s amp_deg=$a && cp "$T/shape" "$T/amp-$a"
done
NCHECK=$((NCHECK + 1))
awk -v a="$(val p_avg_w "$T/amp-89.999")" -v b="$(val p_avg_w "$T/amp-90")" -v c="$(val p_avg_w "$T/amp-90.001")" \
	'BEGIN { exit !(a < b && b < c && (c - a) / b < 1e-4) }' ||
	fail "amp_deg 89.999, 90, 90.001: p_avg_w not continuous and rising: $(val p_avg_w "$T/amp-89.999") $(val p_avg_w "$T/amp-90") $(val p_avg_w "$T/amp-90.001")"
for a in 90 180; do
	pw=$(awk_power sea 50 0 0 0 "$I_O" "$I_I" "$G_DEF" 2.5 "$a/0" 20000)
	near "amp_deg = $a: p_avg_w as the dense-sample inverse dynamics" "$(val p_avg_w "$T/amp-$a")" "$(nth 1 "$pw")" 1e-6
	near "amp_deg = $a: p_dd_w as the dense-sample inverse dynamics" "$(val p_dd_w "$T/amp-$a")" "$(nth 2 "$pw")" 1e-6
	shape "pea, amp_deg = $a" "$PEA" -s topology=pea -s amp_deg=$a && {
		pw=$(awk_power pea 0 0 0 50 "$I_O" "$I_I" "$G_DEF" 2.5 "$a/0" 20000)
		near "pea, amp_deg = $a: p_avg_w as the dense-sample inverse dynamics" "$(rval p_avg_w)" "$(nth 1 "$pw")" 1e-6
	}
	shape "siopea, amp_deg = $a" "$SIOPEA" -s topology=siopea -s amp_deg=$a
	shape "gravity=off, amp_deg = $a" "$SEA f_n1_hz=zero" -s gravity=off -s amp_deg=$a
done
shape "harmonics 90/0,90/0 (peak 180 deg)" "$SEA amp_deg=nan" \
	-s trajectory=harmonics -s harmonics=90/0,90/0

# --- the frequency at its smallest -------------------------------------------------
# a trajectory that hardly moves: the power tends to 0 (like f^3 and f),
# nothing is nan but the laws (no positive stiffness that slow)
# (freq_hz has a floor of 1e-6 Hz; below it is refused)
shape "freq_hz = 1e-6 (the floor)" "$SEA k_s_antiresonance=nan" -s freq_hz=1e-6
for f in 1e-300 5e-324; do
	err_re 2 "freq_hz must be >= 1e-06 Hz .*got $f" report -s freq_hz=$f
done

# --- zero inertia: refused; near-zero inertia: no nan --------------------------------
err_re 2 "I_i must be > 0 kg m\^2, got 0" report -s I_i=0
err_re 2 "I_i must be > 0 kg m\^2, got 0" report -s I_i=0 -s input_inertia=off
err_re 2 "I_o must be > 0 kg m\^2, got -0" report -s I_o=-0
err_re 2 "I_i must be > 0" bode -s I_i=0
err_re 2 "I_o must be > 0" map -s I_o=0 --x k_s:10:20:2
printf '[model]\nm_o = 2\nI_i = 0\n' >"$T/zero-ii.preset"
err 2 "zero-ii.preset:3: I_i must be > 0 kg m^2, got 0" report "$T/zero-ii.preset"
printf '[model]\nI_o = 0.0\n' >"$T/zero-io.preset"
err 2 "zero-io.preset:2: I_o must be > 0 kg m^2, got 0" laws "$T/zero-io.preset"
err 2 "grid: I_o cannot be varied" map --x I_o:0:1:2
# the inertias have a floor of 1e-9 kg m^2: at it every value is finite
# (the output mode runs off to a high frequency), below it refused
shape "I_o = 1e-9 (the floor)" "$SEA k_s_antiresonance=nan k_s_natural=nan" -s I_o=1e-9
shape "I_i = 1e-9 (the floor)" "$SEA" -s I_i=1e-9
for k in I_o I_i; do
	for v in 1e-300 5e-324; do
		err_re 2 "$k must be >= 1e-09 kg m\^2 .*got $v" report -s $k=$v
	done
done

# --- measured trajectories: a rounded sine is the sine ---------------------------------
# One period of 10 sin deg at 2.5 Hz written with 2, 3 and 6 decimals on
# 64, 1000 and 100000 lines, with and without the first sample repeated
# as the last: P_avg within 1e-3 of the exact sine's (the dense-sample
# inverse dynamics of lib.sh), and the note on stderr says one harmonic
# was kept. Without a band limit the rounding, differentiated four
# times, gave up to 1.3e12 W.
p_sine=$(nth 1 "$(awk_power sea 50 0 0 0 "$I_O" "$I_I" "$G_DEF" 2.5 10/0 20000)")
for d in 2 3 6; do
	for n in 64 1000 100000; do
		for rep in 0 1; do
			awk -v d=$d -v n=$n -v r=$rep 'BEGIN { for (i = 0; i < n + r; i++)
				printf "%.*f\n", d, 10 * sin(2 * atan2(0, -1) * (i % n) / n) }' >"$T/rounded.csv"
			okn report -s trajectory=file -s trajectory_file="$T/rounded.csv" || continue
			near "rounded sine, $d decimals, $n lines, end repeated $rep: p_avg_w" \
				"$(val p_avg_w)" "$p_sine" 1e-3
			NCHECK=$((NCHECK + 1))
			grep -q " 1 of [0-9]* harmonics kept (up to 1)" "$T/err" ||
				fail "rounded sine, $d decimals, $n lines: note: $(cat "$T/err")"
			if [ $rep = 1 ]; then
				NCHECK=$((NCHECK + 1))
				grep -qF "(the last repeats the first: dropped)" "$T/err" ||
					fail "rounded sine, $n lines, end repeated: no note of the drop: $(cat "$T/err")"
			fi
		done
	done
done
# the band can be set: trajectory_harmonics = 1 keeps the fundamental
# alone, as a noise floor would
awk 'BEGIN { for (i = 0; i < 1000; i++) printf "%.3f\n", 10 * sin(2 * atan2(0, -1) * i / 1000) }' >"$T/rounded.csv"
okn report -s trajectory=file -s trajectory_file="$T/rounded.csv" -s trajectory_harmonics=1 &&
	near "trajectory_harmonics=1: p_avg_w" "$(val p_avg_w)" "$p_sine" 1e-3
# a time column that spans another period than freq_hz's is computed
# at freq_hz, and the note says so
awk 'BEGIN { for (i = 0; i < 100; i++) printf "%.4f,%.6f\n", i / 100, 10 * sin(2 * atan2(0, -1) * i / 100) }' >"$T/onehz.csv"
okn report -s trajectory=file -s trajectory_file="$T/onehz.csv" && {
	near "a 1 s period in the time column, freq_hz 2.5: p_avg_w" "$(val p_avg_w)" "$p_sine" 1e-3
	NCHECK=$((NCHECK + 1))
	grep -qF "its time column spans 1 s, the motion is computed at freq_hz = 2.5 Hz (0.4 s)" "$T/err" ||
		fail "time column of 1 s: no note: $(cat "$T/err")"
}
# --- -s keys that change nothing: one warning each, the numbers unchanged --------
# unused WARNING EXTRA ARGS...: vsx ARGS EXTRA prints exactly what vsx ARGS
# prints, exits 0, and its stderr is the one line 'vsx: warning: WARNING'
unused() {
	u_w=$1
	u_x=$2
	shift 2
	ok "$@" || return
	cp "$T/out" "$T/u-base"
	# shellcheck disable=SC2086
	warns "$u_w" "$@" $u_x || return
	is "vsx $* $u_x: the same output as without it" "$(cmp -s "$T/out" "$T/u-base" && echo same)" same
	is "vsx $* $u_x: the one warning" "$(cat "$T/err")" "vsx: warning: $u_w"
}
# a spring the topology lacks, the same words from every command
for c in report bode laws "plot bode" "plot laws"; do
	# shellcheck disable=SC2086
	unused "-s k_pi=300 has no effect on topology sea" "-s k_pi=300" $c
done
unused "-s k_s=5 has no effect on topology pea" "-s k_s=5" report -s topology=pea
unused "-s d_po=2 has no effect on topology sipea" "-s d_po=2" bode -s topology=sipea
unused "-s k_p=9 has no effect on topology siopea" "-s k_p=9" map -s topology=siopea --x k_s:10:20:2
# judged against the final topology, wherever the -s stands
unused "-s k_pi=300 has no effect on topology sea" "-s topology=sipea -s k_pi=300 -s topology=sea" report
ok report -s k_pi=300 -s topology=sipea && is "-s k_pi=300 before -s topology=sipea: used" "$(val k_pi)" 300
# a key of another trajectory, of gravity, of the input inertia
unused "-s amp_deg=20 has no effect with trajectory = harmonics" "-s amp_deg=20" \
	report -s trajectory=harmonics -s harmonics=10/0
unused "-s harmonics=5/0 has no effect with trajectory = sine" "-s harmonics=5/0" report
unused "-s m_o=3 has no effect with gravity = off" "-s m_o=3" report -s gravity=off
unused "-s l=2 has no effect with gravity = off" "-s l=2" laws -s gravity=off
unused "-s I_i=3 has no effect with input_inertia = off" "-s I_i=3" bode -s input_inertia=off
# a key the command does not use
unused "-s freq_hz=1 has no effect on vsx bode (its frequencies are --from to --to)" "-s freq_hz=1" bode
unused "-s amp_deg=20 has no effect on vsx laws (the laws are of the undamped model, over --from to --to)" \
	"-s amp_deg=20" laws --points 5
unused "-s d_s=2 has no effect on vsx laws (the laws are of the undamped model, over --from to --to)" \
	"-s d_s=2" laws --points 5
unused "-s d_s=2 has no effect on vsx map (the power is computed without damping)" "-s d_s=2" map --x k_s:10:20:2
unused "-s d_p=1 has no effect on vsx plot power (the power is computed without damping)" "-s d_p=1" \
	plot power -s topology=pea
unused "-s freq_hz=1 has no effect on vsx plot modes (the modes are of the undamped model)" "-s freq_hz=1" plot modes
unused "-s amp_deg=20 has no effect on vsx plot bode (of the trajectory only its frequency is drawn)" \
	"-s amp_deg=20" plot bode
unused "-s d_s=2 has no effect on vsx plot laws (the laws and the optimum are of the undamped model)" \
	"-s d_s=2" plot laws
unused "-s k_s=5 has no effect: --x varies k_s" "-s k_s=5" map --x k_s:10:20:2
unused "-s freq_hz=1 has no effect: --y varies freq_hz" "-s freq_hz=1" map --x k_s:10:20:2 --y freq_hz:1:2:2
unused "-s periods=3 has no effect: the orbit is periodic, no output depends on periods" "-s periods=3" report
# no warning where the key is used, nor for the keys of a preset (a preset
# written by vsx holds every key)
ok report -s d_s=1 -s freq_hz=1 -s amp_deg=20
ok report -s topology=pea -s k_p=80 -s d_p=1
ok plot bode -s freq_hz=1 -s d_s=1
ok plot power -s amp_deg=20
ok report presets/default.preset
ok report -s gravity=off -s gravity=on -s m_o=3
# --- the text filter at its edges ---------------------------------------------------
# a value quoted in a message passes the one filter (vsx_text_sanitize):
# at each edge of a class, the code point inside becomes '?' (one per
# maximal invalid byte run), its neighbour outside stays; in a UTF-8
# locale. Columns: code point, its bytes, what the message must show.
LC_SAVE=${LC_ALL-unset}
LC_ALL=C.UTF-8
export LC_ALL
while read -r _cp bytes shown; do
	b=$(printf "$bytes")
	w=$(printf "$shown")
	err 2 "got '1$w'" report -s "m_o=1$b"
done <<'EOF'
U+001F \037 ?
U+0020-x \040x \040x
U+007E \176 \176
U+007F \177 ?
U+0080 \302\200 ?
U+009F \302\237 ?
U+00A0 \302\240 \302\240
U+07FF \337\277 \337\277
U+07FF-overlong \340\237\277 ???
U+0800 \340\240\200 \340\240\200
U+D7FF \355\237\277 \355\237\277
U+D800 \355\240\200 ???
U+DFFF \355\277\277 ???
U+E000 \356\200\200 \356\200\200
U+FFFF-overlong \360\217\277\277 ????
U+10000 \360\220\200\200 \360\220\200\200
U+10FFFF \364\217\277\277 \364\217\277\277
U+110000 \364\220\200\200 ????
raw-0x80 \200 ?
raw-0x9F \237 ?
raw-0xC1 \301\277 ??
raw-0xF5 \365\200 ??
EOF
if [ "$LC_SAVE" = unset ]; then unset LC_ALL; else LC_ALL=$LC_SAVE; fi

# --- grids: N = 1, and the limits -------------------------------------------------------
# N = 1 with FROM = TO: one finite row, at the edges of the ranges too
ok map --x k_s:1e12:1e12:1 && check_awk "map --x k_s:1e12:1e12:1: one finite row" \
	'NR == 2 && ($1 != 1000000000000 || $2 !~ /^[0-9]/ || $3 !~ /^[0-9]/) { exit 1 } END { exit NR != 2 }' "$T/out"
ok map --x amp_deg:180:180:1 && check_awk "map --x amp_deg:180:180:1: one finite row" \
	'NR == 2 && ($1 != 180 || $2 !~ /^[0-9]/ || $3 !~ /^[0-9]/) { exit 1 } END { exit NR != 2 }' "$T/out"
ok laws --from 1000000 --to 1000000 --points 1 && check_awk "laws at 1e6 Hz, one point: one finite row" \
	'NR == 2 && ($1 != 1000000 || $2 !~ /^[0-9]/ || $3 !~ /^[0-9]/ || $4 != "nan") { exit 1 } END { exit NR != 2 }' "$T/out"
# the limits are named: 100000 per axis, 1e15 per grid, 1000000 points
err 2 "N = 100001 exceeds the limit of 100000 points per axis" map --x k_s:1:2:100001
err 2 "N = 100001 exceeds the limit of 100000 points per axis" map -s topology=sipea --x k_s:1:2:2 --y k_pi:1:2:100001
err 2 "grid of 2000000000000000 points exceeds the limit of 1000000000000000 points" \
	map -s topology=siopea --x k_s:1:2:100000 --y k_pi:1:2:100000 --z k_po:1:2:100000 --axis freq_hz:1:2:2
for c in bode laws; do
	err 2 "--points must be a whole number from 1 to 1000000, got '1000001'" $c --points 1000001
done
# at the limits: accepted, every row there and finite
ok map --x k_s:1:2:100000 && check_awk "map N = 100000: 100000 finite rows" '
	NR > 1 && ($2 !~ /^[0-9]/ || $3 !~ /^[0-9]/) { print NR ": " $0; exit 1 }
	END { if (NR != 100001) { print NR - 1 " rows"; exit 1 } }' "$T/out"
# the grids at the whole-grid and point limits take seconds here and many
# minutes under valgrind (scripts/valgrind-tests.sh): only on request
if [ "${VSX_TEST_LIMITS:-0}" = 0 ]; then
	echo "edges: skipped the runs at the limits (a 4000000-point map, 1000000-point bode and laws); VSX_TEST_LIMITS=1 runs them"
	finish
fi
ok map -s topology=sipea --x k_s:10:750:2000 --y k_pi:0:750:2000 && check_awk "map 2000 x 2000 (the 4000000 limit): finite rows" '
	NR > 1 && ($3 !~ /^[0-9]/ || $4 !~ /^[0-9]/) { print NR ": " $0; exit 1 }
	END { if (NR != 4000001) { print NR - 1 " rows"; exit 1 } }' "$T/out"
ok bode --points 1000000 && check_awk "bode --points 1000000: 1000000 finite rows" '
	NR > 1 && ($2 !~ /^-?[0-9]/ || $3 !~ /^-?[0-9]/ || $4 !~ /^-?[0-9]/ || $5 !~ /^-?[0-9]/) { print NR ": " $0; exit 1 }
	END { if (NR != 1000001) { print NR - 1 " rows"; exit 1 } }' "$T/out"
ok laws --points 1000000 && check_awk "laws --points 1000000: 1000000 rows, finite or nan" '
	NR > 1 { for (i = 1; i <= 4; i++) if ($i !~ /^[0-9]/ && $i != "nan") { print NR ": " $0; exit 1 }
		 if ($4 != "nan") { print NR ": k_p_natural for the sea: " $0; exit 1 } }
	END { if (NR != 1000001) { print NR - 1 " rows"; exit 1 } }' "$T/out"

finish
