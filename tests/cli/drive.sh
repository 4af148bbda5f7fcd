# The drive (docs/model.md#drive): vsx report's drive keys against the
# contract's formulas evaluated densely in awk (awk_drive in lib.sh), the
# closed forms of an ideal drive and of friction on a sine, drive_ok at
# limits just above and below the peaks, and vsx map --metric and batch's
# map_metric against vsx report point by point.
. tests/cli/lib.sh

DKEYS="p_pos_w p_elec_w p_joule_w tau_rms_nm tau_peak_nm qd_peak_rads i_rms_a i_peak_a u_peak_v p_dd_elec_w"
PI=$(compute 'pi_()')

# against DESC REF ARGS...: vsx report ARGS's drive keys against the ten
# numbers REF (awk_drive's order); averages to 1e-6, peaks to 1e-4 (awk
# samples them)
against() {
	a_desc=$1
	a_ref=$2
	shift 2
	ok report "$@" || return
	a_k=0
	for key in $DKEYS; do
		a_k=$((a_k + 1))
		case $key in *peak*) tol=1e-4 ;; *) tol=1e-6 ;; esac
		near "$a_desc: $key" "$(val "$key")" "$(nth $a_k "$a_ref")" $tol 1e-12
	done
}

# --- against the formulas, densely sampled ---------------------------------------
# the sine: q_o' = 0 on cell boundaries of the awk grid (N divisible by 4)
N=100000
DRV="50 0.75 0.231 0.844"
against "default drive, sea k_s=50" \
	"$(awk_drive sea 50 0 0 0 $I_O $I_I $G_DEF 2.5 10/0 $N $DRV 0 0 0)"
against "sea k_s=200, friction, eta 0.8, regen 0.5" \
	"$(awk_drive sea 200 0 0 0 $I_O $I_I $G_DEF 2.5 10/0 $N 50 0.8 0.231 0.844 0.5 2 0.5)" \
	-s k_s=200 -s tau_fric=2 -s d_fric=0.5 -s eta_gear=0.8 -s regen=0.5
against "pea k_p=100, friction, eta 0.7, regen 0.3" \
	"$(awk_drive pea 0 0 0 100 $I_O $I_I $G_DEF 2.5 10/0 $N 50 0.7 0.231 0.844 0.3 1 0.3)" \
	-s topology=pea -s k_p=100 -s tau_fric=1 -s d_fric=0.3 -s eta_gear=0.7 -s regen=0.3
against "siopea, Coulomb friction, gear 30, 1.5 Hz" \
	"$(awk_drive siopea 80 300 120 0 $I_O $I_I $G_DEF 1.5 10/0 $N 30 0.75 0.231 0.844 0 3 0)" \
	-s topology=siopea -s k_s=80 -s k_pi=300 -s k_po=120 -s tau_fric=3 -s freq_hz=1.5 \
	-s gear_ratio=30
# two harmonics: q_i' = 0 off the grid, so no jump there (eta = 1, no
# Coulomb friction) for the midpoint sums to stay exact
against "sopea, harmonics, viscous friction, eta 1" \
	"$(awk_drive sopea 30 0 60 0 $I_O $I_I $G_DEF 1 10/0,3/40 $N 50 1 0.231 0.844 0.4 0 1)" \
	-s topology=sopea -s k_s=30 -s k_po=60 -s trajectory=harmonics -s harmonics=10/0,3/40 \
	-s d_fric=1 -s freq_hz=1 -s eta_gear=1 -s regen=0.4

# --- closed forms -------------------------------------------------------------------
# an ideal drive (R_a = 0, eta = 1, no friction): regen = 1 recovers all
# of a conservative periodic motion (mean P_e = 0); regen = 0 pays
# mean max(P, 0) = p_avg_w / 2
IDEAL="-s R_a=0 -s eta_gear=1 -s tau_fric=0 -s d_fric=0"
for t in sea pea sopea sipea siopea; do
	# shellcheck disable=SC2086
	ok report -s topology=$t $IDEAL -s regen=1 || continue
	p=$(val p_avg_w)
	near "$t, ideal drive, regen 1: p_elec_w = 0" "$(val p_elec_w)" 0 0 "$(compute "1e-12 * $p")"
	# shellcheck disable=SC2086
	ok report -s topology=$t $IDEAL -s regen=0 || continue
	near "$t, ideal drive, regen 0: p_elec_w = p_avg_w / 2" "$(val p_elec_w)" "$(compute "$p / 2")" 1e-10
	near "$t: p_pos_w = p_avg_w / 2" "$(val p_pos_w)" "$(compute "$p / 2")" 1e-10
	is "$t, ideal drive: p_joule_w" "$(val p_joule_w)" 0
done
# eta = 1: p_joule = R_a / (k_t n)^2 tau_rms^2, I = tau_a / (k_t n)
ok report -s eta_gear=1 -s k_s=120 && {
	near "eta 1: p_joule_w = R_a/(k_t n)^2 tau_rms^2" "$(val p_joule_w)" \
		"$(compute "0.844 / (0.231 * 50) ^ 2 * $(val tau_rms_nm) ^ 2")" 1e-12
	near "eta 1: i_peak_a = tau_peak / (k_t n)" "$(val i_peak_a)" \
		"$(compute "$(val tau_peak_nm) / (0.231 * 50)")" 1e-12
}
# friction on the PEA's sine q_i = q_o = A sin(w t): mean P_a gains
# tau_fric 2 A w / pi + d_fric A^2 w^2 / 2, which an ideal motor with
# regen = 1 draws exactly; the peak speed is A w
for f in "1.5 0" "0 0.7" "2 0.4"; do
	set -- $f
	# shellcheck disable=SC2086
	ok report -s topology=pea $IDEAL -s regen=1 -s tau_fric=$1 -s d_fric=$2 || continue
	A=$(compute "10 * $PI / 180")
	W=$(compute "2 * $PI * 2.5")
	near "pea, friction $1 Nm and $2 Nm s/rad: p_elec_w" "$(val p_elec_w)" \
		"$(compute "$1 * 2 * $A * $W / $PI + $2 * $A * $A * $W * $W / 2")" 1e-10
	near "pea: qd_peak_rads = A w" "$(val qd_peak_rads)" "$(compute "$A * $W")" 1e-12
done

# --- drive_ok ----------------------------------------------------------------------------
NONE="-s tau_m_max=none -s w_m_max=none -s u_max=none"
# shellcheck disable=SC2086
ok report $NONE && {
	is "no limits: drive_ok" "$(val drive_ok)" nan
	tm=$(compute "$(val i_peak_a) * 0.231")
	wm=$(compute "$(val qd_peak_rads) * 50")
	up=$(val u_peak_v)
	for lim in "tau_m_max $tm" "w_m_max $wm" "u_max $up"; do
		set -- $lim
		# shellcheck disable=SC2086
		ok report $NONE -s "$1=$(compute "$2 * (1 + 1e-9)")" &&
			is "$1 just above the peak: drive_ok" "$(val drive_ok)" 1
		# shellcheck disable=SC2086
		ok report $NONE -s "$1=$(compute "$2 * (1 - 1e-9)")" &&
			is "$1 just below the peak: drive_ok" "$(val drive_ok)" 0
	done
}
err 2 "tau_m_max must be > 0 Nm, got 0" report -s tau_m_max=0
err 2 "u_max must be a finite number or none, got 'off'" report -s u_max=off

# --- the map's metrics are the report's, point by point -------------------------------
ok map -s topology=sipea -s tau_fric=1 --x k_s:20:400:3 --y gear_ratio:30:60:2 \
	--metric p_elec_w,p_avg_w,i_peak_a,p_dd_elec_w && {
	cp "$T/out" "$T/map"
	is "map --metric: the header" "$(head -n 1 "$T/map")" \
		"$(printf 'k_s\tgear_ratio\tp_elec_w\tp_avg_w\ti_peak_a\tp_dd_elec_w')"
	tail -n +2 "$T/map" >"$T/rows"
	while IFS='	' read -r ks n pe pa ip pd; do
		ok report -s topology=sipea -s tau_fric=1 -s k_s="$ks" -s gear_ratio="$n" || continue
		is "map at k_s $ks, n $n: p_elec_w" "$pe" "$(val p_elec_w)"
		is "map at k_s $ks, n $n: p_avg_w" "$pa" "$(val p_avg_w)"
		is "map at k_s $ks, n $n: i_peak_a" "$ip" "$(val i_peak_a)"
		is "map at k_s $ks, n $n: p_dd_elec_w" "$pd" "$(val p_dd_elec_w)"
	done <"$T/rows"
}
# keys of the drive where nothing shows the drive: one warning each
warns "-s gear_ratio=30 has no effect on vsx bode (the drive is not in the frequency response)" \
	bode -s gear_ratio=30 --points 3
warns "-s R_a=1 has no effect on vsx map (no --metric of the drive is asked for)" \
	map --x k_s:1:2:2 -s R_a=1
ok map --x k_s:1:2:2 -s R_a=1 --metric p_elec_w
warns "--x gear_ratio changes none of the columns (p_avg_w, p_dd_w)" map --x gear_ratio:10:20:2
# without --metric: today's two columns
ok map --x k_s:10:20:2 && is "map: the default columns" "$(head -n 1 "$T/out")" \
	"$(printf 'k_s\tp_avg_w\tp_dd_w')"
err 2 "--metric: unknown metric 'p_elc_w' (did you mean 'p_elec_w'?)" map --x k_s:1:2:2 --metric p_elc_w
err 2 "--metric needs a value" map --x k_s:1:2:2 --metric ""
# batch: map_metric in [output]
printf '[output]\noutputs = map\nmap_x = k_s:50:150:3\nmap_metric = p_joule_w, tau_rms_nm\n' >"$T/m.preset"
mkdir -p "$T/b"
ok batch "$T/m.preset" -o "$T/b" && {
	is "batch map_metric: the header" "$(head -n 1 "$T/b/m-map.tsv")" \
		"$(printf 'k_s\tp_joule_w\ttau_rms_nm')"
	ok report -s k_s=100 &&
		is "batch map_metric at k_s 100" "$(sed -n 3p "$T/b/m-map.tsv")" \
			"$(printf '100\t%s\t%s' "$(val p_joule_w)" "$(val tau_rms_nm)")"
}
# --- the claims of the shipped drive presets ------------------------------------
# drive-sea-joule: p_avg_w is least near the antiresonance law (206.09),
# p_elec_w near the natural-frequency law (119.38), a hundred times apart
mkdir -p "$T/dp"
ok batch presets/drive-sea-joule.preset -o "$T/dp" && {
	check_awk "drive-sea-joule: the minima" '
	NR > 1 { if (a == "" || $2 < a) { a = $2; ka = $1 } if (e == "" || $3 < e) { e = $3; ke = $1 }
		 if ($1 == ka) ea = $3 }
	END { if (ka < 204 || ka > 208) { print "p_avg_w least at k_s " ka; exit 1 }
	      if (ke < 118 || ke > 121) { print "p_elec_w least at k_s " ke; exit 1 }
	      if (ea < 50 * e) { print "p_elec_w at the mechanical optimum " ea ", best " e; exit 1 } }' \
		"$T/dp/drive-sea-joule-map.tsv"
}
# drive-regen: regen 1 against 0 (the values its comment gives)
ok report presets/drive-regen.preset && near "drive-regen: p_elec_w" "$(val p_elec_w)" 146.38 1e-4
ok report presets/drive-regen.preset -s regen=0 &&
	near "drive-regen, regen 0: p_elec_w" "$(val p_elec_w)" 255.51 1e-4
# drive-ideal: p_elec_w = p_pos_w = p_avg_w / 2, no limits
ok report presets/drive-ideal.preset && {
	near "drive-ideal: p_elec_w = p_avg_w / 2" "$(val p_elec_w)" "$(compute "$(val p_avg_w) / 2")" 1e-10
	is "drive-ideal: drive_ok" "$(val drive_ok)" nan
}

printf '[output]\noutputs = map\nmap_x = k_s:50:150:3\nmap_metric = p_avg\n' >"$T/bad.preset"
err 2 "bad.preset:4: map_metric: unknown metric 'p_avg'" batch "$T/bad.preset" -o "$T/b2"

finish
