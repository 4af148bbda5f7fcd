# vsx plot: every picture at the requested size, ASCII with --ascii,
# braille in a UTF-8 locale, no colour codes off a terminal, the same
# numbers as report in the pictures' text, --svg, errors
. tests/cli/lib.sh

for kind in bode modes power map laws drive spectrum time; do
	for size in 80x24 40x12 132x50; do
		w=${size%x*}
		h=${size#*x}
		if ok plot "$kind" --ascii --width "$w" --height "$h"; then
			NCHECK=$((NCHECK + 1))
			lines=$(wc -l <"$T/out")
			[ "$lines" -le "$h" ] || fail "plot $kind $size: $lines lines, at most $h"
			NCHECK=$((NCHECK + 1))
			wide=$(awk -v w="$w" 'length($0) > w' "$T/out" | wc -l)
			[ "$wide" -eq 0 ] || fail "plot $kind $size: $wide lines wider than $w"
			NCHECK=$((NCHECK + 1))
			LC_ALL=C grep -q '[^ -~]' "$T/out" && fail "plot $kind --ascii: bytes outside printable ASCII"
			NCHECK=$((NCHECK + 1))
			[ "$(grep -c '[^ ]' "$T/out")" -ge $((h < 24 ? h / 3 : 8)) ] ||
				fail "plot $kind $size: nearly empty"
		fi
	done
done

# braille in UTF-8, ASCII under LANG=C without --ascii
NCHECK=$((NCHECK + 1))
LC_ALL=C.UTF-8 "$VSX" plot bode --width 80 --height 24 >"$T/u8" 2>/dev/null
# braille cells are U+2800..U+28FF: bytes e2 a0..a3 ..
LC_ALL=C grep -q "$(printf '\342')[$(printf '\240-\243')]" "$T/u8" ||
	fail "plot bode in C.UTF-8: no braille cells"
NCHECK=$((NCHECK + 1))
LC_ALL=C "$VSX" plot bode --width 80 --height 24 >"$T/c" 2>/dev/null
LC_ALL=C grep -q '[^ -~]' "$T/c" && fail "plot bode under LC_ALL=C: non-ASCII output"

# colour only when asked (stdout is a file here)
NCHECK=$((NCHECK + 1))
grep -q "$(printf '\033')" "$T/c" && fail "plot to a file: ANSI escapes without --color"
ok plot bode --ascii --color --width 80 --height 24 &&
	{ NCHECK=$((NCHECK + 1)); grep -q "$(printf '\033')\[" "$T/out" || fail "plot --color: no ANSI colour"; }

# the modes picture states the report's f_n1 and u1 (4 significant digits)
ok report && cp "$T/out" "$T/rep"
ok plot modes --ascii --width 100 --height 24
want=$(awk '$1 == "f_n1_hz" { printf "%.4g", $2 }' "$T/rep")
is "plot modes shows f_n1 of report" "$(grep -o "mode 1 [0-9.]* Hz" "$T/out" | awk '{ print $3 }')" "$want"
want=$(awk '$1 == "u1" { printf "%.4g", $2 }' "$T/rep")
is "plot modes shows u1 of report" "$(grep -o 'u1=\[[-0-9.]*' "$T/out" | cut -d'[' -f2)" "$want"

# a preset and -s apply as for report
ok plot laws presets/fig9b-pea.preset --ascii --width 80 --height 20 &&
	{ NCHECK=$((NCHECK + 1)); grep -q 'k_p \[Nm/rad\]' "$T/out" || fail "plot laws fig9b: x axis is not k_p"; }
ok plot power -s topology=sipea --key k_pi --ascii --width 80 --height 30 &&
	{ NCHECK=$((NCHECK + 1)); grep -q 'over k_pi' "$T/out" || fail "plot power --key k_pi: no k_pi title"; }

# --svg FILE: well-formed SVG of the same picture: one circle for every
# braille dot of the text rendering at that size, the texts there
for kind in bode map; do
	if ok plot "$kind" --svg "$T/$kind.svg" --width 100 --height 30; then
		NCHECK=$((NCHECK + 1))
		[ -s "$T/out" ] && fail "plot $kind --svg FILE: output on standard output"
		LC_ALL=C.UTF-8 "$VSX" plot "$kind" --width 100 --height 30 --no-color >"$T/$kind.txt"
		NCHECK=$((NCHECK + 1))
		res=$(python3 - "$T/$kind.svg" "$T/$kind.txt" <<'PY' 2>&1
import sys, xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == ns + "svg", root.tag
assert (root.get("width"), root.get("height")) == ("800", "480"), root.attrib
circles = len(root.findall(".//" + ns + "circle"))
text = open(sys.argv[2], encoding="utf-8").read()
dots = sum(bin(ord(ch) - 0x2800).count("1") for ch in text if 0x2800 <= ord(ch) <= 0x28FF)
assert circles == dots, "%d circles for %d braille dots" % (circles, dots)
words = " ".join(t.text or "" for t in root.iter(ns + "text"))
for w in sys.argv[3:]:
    assert w in words, w
PY
)
		[ -z "$res" ] || fail "plot $kind --svg: $res"
	fi
done
NCHECK=$((NCHECK + 1))
grep -q 'magnitude' "$T/bode.svg" && grep -q 'f \[Hz\]' "$T/bode.svg" ||
	fail "plot bode --svg: no 'magnitude' or 'f [Hz]' text"
# "-": standard output; the file replaced whole, nothing left beside it
ok plot laws --svg - --width 60 --height 20 &&
	{ NCHECK=$((NCHECK + 1)); head -n 1 "$T/out" | grep -q '^<?xml' || fail "plot --svg -: no SVG on standard output"; }
printf 'old\n' >"$T/old.svg"
ok plot modes --svg "$T/old.svg"
NCHECK=$((NCHECK + 1))
grep -q '^old$' "$T/old.svg" && fail "plot --svg over a file: the old content is still there"
NCHECK=$((NCHECK + 1))
[ "$(ls "$T" | grep -c 'old.svg.')" -eq 0 ] || fail "plot --svg: a temporary file left: $(ls "$T")"
err 1 "cannot write $T/no/such/dir/x.svg" plot bode --svg "$T/no/such/dir/x.svg"
err 2 "--svg needs a value" plot bode --svg

# --- drive: the motor's torque over its speed against its limits -------------
# the title says what vsx report's drive_ok says: 1 drive ok, 0 over
# limit, nan (no limit set) no limits set
drive_state() {
	case $1 in
	1) echo "drive ok" ;;
	0) echo "over limit" ;;
	nan) echo "no limits set" ;;
	*) echo "drive_ok '$1'?" ;;
	esac
}
NOLIM="-s u_max=none -s tau_m_max=none -s w_m_max=none"
for set in "" "-s topology=pea" "$NOLIM" "-s u_max=none -s tau_m_max=none" \
	"-s u_max=none -s w_m_max=none -s tau_m_max=10" "-s gear_ratio=20 -s k_s=119.4"; do
	# shellcheck disable=SC2086
	ok report $set || continue
	dok=$(val drive_ok)
	want=$(drive_state "$dok")
	# shellcheck disable=SC2086
	ok plot drive $set --ascii --width 90 --height 30 || continue
	NCHECK=$((NCHECK + 1))
	grep -q "motor torque over speed: $want" "$T/out" ||
		fail "plot drive $set: the title does not say '$want' (report drive_ok $dok)"
done
# both curves in the legend, each limit set and no other; axes w_m, tau_m
legend() { grep -E -- '-o- with springs +-x- direct drive' "$T/out" | tr -s ' '; }
ok plot drive --ascii --width 100 --height 30
is "plot drive: the legend of the default drive" "$(legend)" \
	" -o- with springs -x- direct drive -^- tau_m_max, w_m_max -v- u_max"
NCHECK=$((NCHECK + 1))
grep -q 'w_m \[rad/s\]' "$T/out" && grep -q 'tau_m \[Nm\]' "$T/out" ||
	fail "plot drive: the axes are not w_m [rad/s] and tau_m [Nm]"
# shellcheck disable=SC2086
ok plot drive $NOLIM --ascii --width 100 --height 30
is "plot drive, no limits: the curves only" "$(legend)" " -o- with springs -x- direct drive"
NCHECK=$((NCHECK + 1))
grep '|' "$T/out" | grep -q '[v^]' && fail "plot drive, no limits: a limit line's glyph is drawn"
ok plot drive -s u_max=none --ascii --width 100 --height 30
is "plot drive, u_max none: the rectangle only" "$(legend)" \
	" -o- with springs -x- direct drive -^- tau_m_max, w_m_max"
ok plot drive -s tau_m_max=none -s w_m_max=none --ascii --width 100 --height 30
is "plot drive, u_max only: the voltage lines only" "$(legend)" \
	" -o- with springs -x- direct drive -^- u_max"
ok plot drive -s u_max=none -s w_m_max=none --ascii --width 100 --height 30
is "plot drive, tau_m_max only" "$(legend)" " -o- with springs -x- direct drive -^- tau_m_max"
# a limit far beyond the motion: said, not drawn off the curves' scale
ok plot drive -s w_m_max=1e6 -s u_max=none --ascii --width 100 --height 30
is "plot drive, w_m_max 1e6: off the frame" "$(legend)" \
	" -o- with springs -x- direct drive -^- tau_m_max, w_m_max (w_m_max off the frame)"
err 2 "--metric applies to the power and map pictures, not drive" plot drive --metric p_elec_w

# --- --metric: the power and map pictures of another figure -----------------
ok plot power --width 80 --height 30 && cp "$T/out" "$T/p_avg"
ok plot power --metric p_avg_w --width 80 --height 30
NCHECK=$((NCHECK + 1))
cmp -s "$T/out" "$T/p_avg" || fail "plot power --metric p_avg_w differs from the default picture"
ok plot power --metric p_elec_w --ascii --width 80 --height 30
NCHECK=$((NCHECK + 1))
grep -q 'P_elec over frequency' "$T/out" && grep -q 'P_elec over k_s at 2.5 Hz' "$T/out" ||
	fail "plot power --metric p_elec_w: the titles do not name P_elec"
NCHECK=$((NCHECK + 1))
grep -q -- '-o- P_elec  *-x- direct drive' "$T/out" || fail "plot power --metric p_elec_w: no P_elec in the legend"
NCHECK=$((NCHECK + 1))
grep -q 'P_avg' "$T/out" && fail "plot power --metric p_elec_w: P_avg still named"
ok plot power --metric tau_rms_nm --ascii --width 80 --height 30
NCHECK=$((NCHECK + 1))
grep -q '^Nm  *tau_rms over frequency' "$T/out" || fail "plot power --metric tau_rms_nm: no Nm axis, no tau_rms title"
ok plot map --width 80 --height 24 && cp "$T/out" "$T/m_avg"
ok plot map --metric p_avg_w --width 80 --height 24
NCHECK=$((NCHECK + 1))
cmp -s "$T/out" "$T/m_avg" || fail "plot map --metric p_avg_w differs from the default picture"
ok plot map --metric p_joule_w --ascii --width 100 --height 30
NCHECK=$((NCHECK + 1))
grep -q 'P_joule \[W\] over frequency and k_s' "$T/out" && grep -q 'shade P_joule .* P_joule = dd' "$T/out" ||
	fail "plot map --metric p_joule_w: the title or key does not name P_joule"
# the drive's friction counts in its figures: no warning, another picture
ok plot power --metric p_elec_w --ascii --width 80 --height 30 && cp "$T/out" "$T/p_elec"
ok plot power --metric p_elec_w -s d_fric=2 --ascii --width 80 --height 30
NCHECK=$((NCHECK + 1))
cmp -s "$T/out" "$T/p_elec" && fail "plot power --metric p_elec_w: d_fric changes nothing"
# the metrics --help names are those the option takes (--complete metrics)
ok --complete metrics plot && cp "$T/out" "$T/metrics"
ok plot --help
is "plot --help names the metrics --metric takes" \
	"$(tr '\n' ' ' <"$T/out" | sed 's/.*default p_avg_w; \([^)]*\)).*/p_avg_w \1/' | tr -s ' ,' ' ')" \
	"$(tr '\n' ' ' <"$T/metrics" | sed 's/ $//')"
err 2 "--metric must be one of p_avg_w, p_peak_w, p_pos_w, p_elec_w" plot power --metric bogus
err 2 "did you mean 'p_elec_w'" plot map --metric p_elek_w
err 2 "got 'p_dd_w'" plot power --metric p_dd_w
err 2 "--metric needs a value" plot power --metric
err 2 "--metric applies to the power and map pictures, not bode" plot bode --metric p_elec_w

# --- time: the motion over one period -----------------------------------------
# the period in the title is 1 / freq_hz; the plots the height holds, power
# first, then torques, angles, current, voltage
ok plot time -s freq_hz=1.6 --ascii --width 80 --height 45
NCHECK=$((NCHECK + 1))
grep -q 'over t \[s\], period T = 0.625 s' "$T/out" || fail "plot time at 1.6 Hz: no 'over t [s], period T = 0.625 s'"
for title in angles torques 'power (hatched: P < 0, given back)' 'motor current' 'motor voltage'; do
	NCHECK=$((NCHECK + 1))
	grep -q "$title" "$T/out" || fail "plot time, 45 rows: no '$title' plot"
done
for unit in deg Nm W A V; do
	NCHECK=$((NCHECK + 1))
	grep -q "^$unit  " "$T/out" || fail "plot time, 45 rows: no y axis in $unit"
done
NCHECK=$((NCHECK + 1))
grep -q -- '-o- q_o  *-x- q_i' "$T/out" && grep -q -- '-o- P  *-x- direct drive' "$T/out" ||
	fail "plot time: the legends do not name q_o, q_i, P and the direct drive"
ok plot time --ascii --width 80 --height 19
NCHECK=$((NCHECK + 1))
grep -q 'torques' "$T/out" && grep -q 'power' "$T/out" && ! grep -q 'angles' "$T/out" ||
	fail "plot time, 19 rows: not the torques and the power alone"
NCHECK=$((NCHECK + 1))
grep -q '^Nm .*torques over t \[s\], period T = 0.4 s' "$T/out" || fail "plot time, 19 rows: the torques' title is not the top one"

# --- --pin PRESET: the comparison, the pinned state's curves as ghosts --------
printf '[stiffness]\nk_s = 300\n[trajectory]\nfreq_hz = 1.5\n' >"$T/sea300.preset"
for kind in bode modes power map laws drive time; do
	pin=fig2b-pea
	want="pin q_o/tau_i"
	case $kind in
	modes)
		ok report presets/fig2b-pea.preset
		want="pin pea: one mode, f_n1 $(val f_n1_hz | awk '{ printf "%.4g", $1 }')"
		;;
	power) want="-^- pin P_avg" ;;
	map) pin=$T/sea300.preset want="-^- pin" ;;
	laws) want="-v- pin f_n1" ;;
	drive) want="-s- pin with springs" ;;
	time) want="pin tau_i" ;;
	esac
	if ok plot "$kind" --pin "$pin" --ascii --width 100 --height 40; then
		NCHECK=$((NCHECK + 1))
		grep -qF -- "$want" "$T/out" || fail "plot $kind --pin $pin: no '$want'"
	fi
done
# the pin changes nothing else: without it the legend has no pin
ok plot bode --ascii --width 100 --height 40
NCHECK=$((NCHECK + 1))
grep -q 'pin' "$T/out" && fail "plot bode without --pin: a pin in the picture"
err 2 "--pin nosuch:" plot bode --pin nosuch
err 2 "--pin needs a value" plot bode --pin
err 2 "--pin applies to bode, modes, power, map, laws, drive and time, not spectrum" \
	plot spectrum --pin fig2b-pea

# errors
err 2 "unknown picture 'frob'" plot frob
err 2 "name a picture" plot
err 2 "--width must be a whole number" plot bode --width 0
err 2 "k_pi has no effect on topology sea" plot laws --key k_pi
err 2 "unknown key 'k_x'" plot bode -s k_x=1

finish
