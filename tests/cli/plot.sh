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

# --svg FILE: the picture drawn from the data, not from the cells: no
# braille dot as a circle, one line per curve in each plot (q_o/tau_i in
# cyan, q_i/tau_i in yellow, magnitude and phase), one path per frame with
# its ticks; the texts there
SVGREAD="python3 tests/cli/svgread.py"
for kind in bode map; do
	if ok plot "$kind" --svg "$T/$kind.svg" --width 100 --height 30; then
		NCHECK=$((NCHECK + 1))
		[ -s "$T/out" ] && fail "plot $kind --svg FILE: output on standard output"
		NCHECK=$((NCHECK + 1))
		res=$(python3 - "$T/$kind.svg" <<'PY' 2>&1
import sys, xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == ns + "svg", root.tag
assert (root.get("width"), root.get("height")) == ("800", "480"), root.attrib
assert not root.findall(".//" + ns + "circle"), "braille dots drawn as circles"
fonts = root.find(ns + "g").get("font-family")
assert fonts.endswith("monospace") and "," in fonts, fonts
PY
)
		[ -z "$res" ] || fail "plot $kind --svg: $res"
	fi
done
$SVGREAD stats "$T/bode.svg" >"$T/stats"
is "plot bode --svg: one line per curve and plot (q_o/tau_i)" "$(awk '$2 == "#138d90" { print $3 }' "$T/stats")" 2
is "plot bode --svg: one line per curve and plot (q_i/tau_i)" "$(awk '$2 == "#b7950b" { print $3 }' "$T/stats")" 2
is "plot bode --svg: a frame path per plot, and no other ink of the frame's" \
	"$(awk '$1 == "frames" { f = $2 } $2 == "#1a1a1a" { n = $3 } END { print f, n }' "$T/stats")" "2 2"
# the curve's points are the data: mapped back through the tick labels'
# places (log f, linear dB) they are vsx bode's at its log-spaced
# frequencies (the view's grid, 2 x 100 - 12 points) or at f_n1, f_n2, f_a
ok bode --points 188 && cp "$T/out" "$T/bode.tsv"
ok report && cp "$T/out" "$T/rep"
extra="$(val f_n1_hz "$T/rep") $(val f_n2_hz "$T/rep") $(val f_a_hz "$T/rep")"
for c in "#138d90 2" "#b7950b 4"; do
	$SVGREAD curve "$T/bode.svg" 0 "${c% *}" 1 0 >"$T/pts"
	NCHECK=$((NCHECK + 1))
	res=$(awk -v col="${c#* }" -v extra="$extra" '
	NR == FNR { if (FNR > 1) { f[++n] = $1; m[n] = $col }; next }
	{
		np++
		best = 0; d = 1e9
		for (i = 1; i <= n; i++) { r = $1 / f[i] - 1; r = r < 0 ? -r : r; if (r < d) { d = r; best = i } }
		if (d < 1e-4) {
			e = $2 - m[best]; e = e < 0 ? -e : e
			if (e > 0.01) { printf "f %g: %g dB, vsx bode %g\n", $1, $2, m[best]; bad++ }
			hit++
			next
		}
		split(extra, x, " "); ok = 0
		for (k in x) { r = $1 / x[k] - 1; if (r < 1e-4 && r > -1e-4) ok = 1 }
		if (!ok) { printf "f %g: not a frequency of the data\n", $1; bad++ }
	}
	END { if (np < 150 || hit < 150) printf "only %d points, %d on the grid\n", np, hit; else if (!bad) print "" }
	' "$T/bode.tsv" "$T/pts" | head -3)
	[ -z "$res" ] || fail "plot bode --svg, the ${c% *} curve: $res"
done
# it renders (rsvg-convert, Debian librsvg2-bin): a PNG of 800 x 480 whose
# pixel on a point of the q_o/tau_i curve is its cyan
if command -v rsvg-convert >/dev/null 2>&1; then
	for kind in bode map; do
		NCHECK=$((NCHECK + 1))
		rsvg-convert "$T/$kind.svg" -o "$T/$kind.png" 2>"$T/rsvg.err" ||
			fail "rsvg-convert $kind.svg: $(head -c 200 "$T/rsvg.err")"
		is "rsvg-convert $kind.svg: the size" "$($SVGREAD png "$T/$kind.png")" "800 480"
	done
	mid=$(python3 - "$T/bode.svg" <<'PY'
import re, sys
pts = re.search(r'<polyline points="([^"]*)"[^>]*stroke="#138d90"', open(sys.argv[1]).read()).group(1).split()
x, y = map(float, pts[len(pts) // 3].split(","))
print(int(x), int(y))
PY
)
	# shellcheck disable=SC2086
	set -- $($SVGREAD png "$T/bode.png" $mid)
	NCHECK=$((NCHECK + 1))
	# #138d90 is (19, 141, 144); anti-aliasing blends it with white a little
	[ "$3" -lt 120 ] && [ "$4" -gt 100 ] && [ "$5" -gt 100 ] ||
		fail "rsvg-convert bode.svg: the pixel at $mid on the q_o curve is ($3, $4, $5), not cyan"
else
	NCHECK=$((NCHECK + 1))
	fail "rsvg-convert is not installed (scripts/deps.sh test installs librsvg2-bin)"
fi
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
legend() { grep -E -- "'o. with springs +'x. direct drive" "$T/out" | tr -s ' '; }
ok plot drive --ascii --width 100 --height 30
is "plot drive: the legend of the default drive" "$(legend)" \
	" 'o. with springs 'x. direct drive '^. tau_m_max, w_m_max 'v. u_max"
NCHECK=$((NCHECK + 1))
grep -q 'w_m \[rad/s\]' "$T/out" && grep -q 'tau_m \[Nm\]' "$T/out" ||
	fail "plot drive: the axes are not w_m [rad/s] and tau_m [Nm]"
# shellcheck disable=SC2086
ok plot drive $NOLIM --ascii --width 100 --height 30
is "plot drive, no limits: the curves only" "$(legend)" " 'o. with springs 'x. direct drive"
NCHECK=$((NCHECK + 1))
grep '|' "$T/out" | grep -q '[v^]' && fail "plot drive, no limits: a limit line's glyph is drawn"
ok plot drive -s u_max=none --ascii --width 100 --height 30
is "plot drive, u_max none: the rectangle only" "$(legend)" \
	" 'o. with springs 'x. direct drive '^. tau_m_max, w_m_max"
ok plot drive -s tau_m_max=none -s w_m_max=none --ascii --width 100 --height 30
is "plot drive, u_max only: the voltage lines only" "$(legend)" \
	" 'o. with springs 'x. direct drive '^. u_max"
ok plot drive -s u_max=none -s w_m_max=none --ascii --width 100 --height 30
is "plot drive, tau_m_max only" "$(legend)" " 'o. with springs 'x. direct drive '^. tau_m_max"
# a limit far beyond the motion: said, not drawn off the curves' scale
ok plot drive -s w_m_max=1e6 -s u_max=none --ascii --width 100 --height 30
is "plot drive, w_m_max 1e6: off the frame" "$(legend)" \
	" 'o. with springs 'x. direct drive '^. tau_m_max, w_m_max (w_m_max off the frame)"
err 2 "--metric applies to the power, map and laws pictures, not drive" plot drive --metric p_elec_w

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
grep -q -- "'o. P_elec  *' x ' direct drive" "$T/out" || fail "plot power --metric p_elec_w: no P_elec in the legend"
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
grep -q 'P_joule \[W\] over frequency and k_s' "$T/out" && grep -q '~ P_joule = dd' "$T/out" ||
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
err 2 "--metric applies to the power, map and laws pictures, not bode" plot bode --metric p_elec_w

# --- the pictures' fixes (issue: pictures that mislead) ---------------------
# cols TEXT-FILE: python prints facts about a picture's text by columns
# (a code point a column), PY the script on standard input
cols() { python3 - "$@" 2>&1; }

# Bode: two marker lines a cell apart show both letters: SioPEA at k_s 10
# has f_a 1.507 and f_n2 1.527; D sits at the cell of f_a by hand
# (data area from the frame's corners, 2 dots a cell, log 0.1..10), C on
# the next cell to its right
ok report -s topology=siopea -s k_s=10 && cp "$T/out" "$T/rep"
LC_ALL=C.UTF-8 "$VSX" plot bode -s topology=siopea -s k_s=10 --width 66 --height 20 >"$T/b.txt"
NCHECK=$((NCHECK + 1))
res=$(cols "$T/b.txt" "$(val f_a_hz "$T/rep")" "$(val f_n2_hz "$T/rep")" <<'PY'
import math, sys
rows = open(sys.argv[1], encoding="utf-8").read().split("\n")
top = rows[1]
c0, c1 = top.index("\u250c"), top.index("\u2510")
n = c1 - c0 - 1
def cell(f):
    return c0 + 1 + int(round(math.log10(float(f) / 0.1) / 2 * (2 * n - 1))) // 2
d = cell(sys.argv[2])
want_c = max(cell(sys.argv[3]), d + 1)
assert top[d] == "D", "D not at f_a's column %d: %r" % (d, top)
assert top[want_c] == "C", "C not at column %d: %r" % (want_c, top)
PY
)
[ -z "$res" ] || fail "plot bode siopea k_s=10: $res"

# Power: the upper axis (0.1 to 3.5 Hz, under two decades) labels 0.1 0.2
# 0.5 1 2; both plots label decades alike (1e-2, 1e2, 0.1 1 10); the
# letters apart (A f above, B k_s below); the direct drive dashed in both
LC_ALL=C.UTF-8 "$VSX" plot power --width 100 --height 30 >"$T/p.txt"
NCHECK=$((NCHECK + 1))
res=$(cols "$T/p.txt" <<'PY'
import re, sys
rows = open(sys.argv[1], encoding="utf-8").read().split("\n")
bottoms = [i for i, r in enumerate(rows) if "\u2514" in r]
tops = [i for i, r in enumerate(rows) if "\u250c" in r]
assert len(tops) == 2 and len(bottoms) == 2, "not two plots"
assert rows[bottoms[0] + 1].split() == ["0.1", "0.2", "0.5", "1", "2"], rows[bottoms[0] + 1]
for t, b in zip(tops, bottoms):
    labels = [r.split("\u2524")[0].strip() for r in rows[t + 1:b] if "\u2524" in r]
    labels = [l for l in labels if l]
    assert len(labels) >= 2, "too few y labels %r" % labels
    for l in labels:
        assert re.fullmatch(r"0\.1|1|10|[1-9]e-?[0-9]+", l), "y label %r not in the 1e5 form" % l
assert "A" in rows[tops[0]] and "A" not in rows[tops[1]] and "B" in rows[tops[1]], "letters"
text = "\n".join(rows)
assert text.count("\u2504x\u2504 direct drive") == 2, "direct drive not dashed in both legends"
assert "A\u2506 f" in text and "B\u2506 k_s" in text, "the marker lines' legend"
PY
)
[ -z "$res" ] || fail "plot power: $res"
# the PEA's direct drive: a dashed line of its own at P_dd (report),
# read back through the lower plot's log ticks
ok report -s topology=pea && cp "$T/out" "$T/rep"
ok plot power -s topology=pea --svg "$T/pea.svg"
is "plot power pea --svg: the direct drive dashed in both plots" \
	"$(grep -c 'stroke="#1a1a1a" stroke-width="1.6" stroke-linejoin="round" stroke-dasharray="6 4"' "$T/pea.svg")" 2
$SVGREAD curve "$T/pea.svg" 1 "#1a1a1a" 0 1 >"$T/pts"
NCHECK=$((NCHECK + 1))
awk -v w="$(val p_dd_w "$T/rep")" '{ n++; r = $2 / w - 1; if (r > 1e-3 || r < -1e-3) bad++ }
	END { exit !(n == 2 && !bad) }' "$T/pts" ||
	fail "plot power pea --svg: the direct drive is not a line at p_dd_w $(val p_dd_w "$T/rep"): $(cat "$T/pts")"

# Map: a shade bar under it, each glyph a fifth of the log range from the
# map's least to its largest value (vsx map on the same grid: 100 - 10
# by 30 - 7 points), the values at the glyphs' ends to 2 digits
ok map --x freq_hz:0.1:3.5:90 --y k_s:10:750:23 && cp "$T/out" "$T/map.tsv"
for mode in braille ascii; do
	if [ $mode = braille ]; then
		LC_ALL=C.UTF-8 "$VSX" plot map --width 100 --height 30 >"$T/m.txt"
		glyphs=" |\u2591|\u2592|\u2593|\u2588"
	else
		"$VSX" plot map --ascii --width 100 --height 30 >"$T/m.txt"
		glyphs=" .|:-|=+|*#|%@"
	fi
	NCHECK=$((NCHECK + 1))
	res=$(awk 'NR > 1 && $3 > 0 { if (!n++ || $3 < lo) lo = $3; if ($3 > hi) hi = $3 }
		END { printf "%.17g %.17g", lo, hi }' "$T/map.tsv" | {
		read -r lo hi
		cols "$T/m.txt" "$lo" "$hi" "$glyphs" <<'PY'
import re, sys
bar = open(sys.argv[1], encoding="utf-8").read().rstrip("\n").split("\n")[-1]
lo, hi = float(sys.argv[2]), float(sys.argv[3])
glyphs = sys.argv[4].encode().decode("unicode_escape").split("|")
m = re.fullmatch(r" W (\S+?)" + "".join(r"\[(.{%d})\](\S+?)" % len(g) for g in glyphs) + r" \(log\)", bar)
assert m, "no bar: %r" % bar
parts = m.groups()
vals, marks = [float(v) for v in parts[0::2]], list(parts[1::2])
assert marks == glyphs, "glyphs %r, want %r" % (marks, glyphs)
for k, v in enumerate(vals):
    want = lo * (hi / lo) ** (k / 5)
    assert abs(v / want - 1) < 0.05, "bar value %d: %g, want %g" % (k, v, want)
PY
	})
	[ -z "$res" ] || fail "plot map $mode: the shade bar: $res"
done
# ASCII: the law lines are chains of their glyphs (no ' , ; over the
# shading), the legend shows the glyphs drawn; the contour and the point
NCHECK=$((NCHECK + 1))
res=$(cols "$T/m.txt" <<'PY'
import sys
rows = open(sys.argv[1]).read().split("\n")
frame = [i for i, r in enumerate(rows) if r.strip().startswith("+-")]
area = [r[r.index("|") + 1:r.rindex("|")] for r in rows[frame[0] + 1:frame[1]] if "|" in r]
inside = "".join(a[1:] if a[:1] == "|" else a for a in area)
for ch in "',;":
    assert ch not in inside, "%r in the map's area" % ch
for ch in "ox~&":
    assert ch in inside, "%r not in the map's area" % ch
text = "\n".join(rows)
for entry in ("ooo antiresonance law", "xxx natural law", "~ P_avg = P_dd", "& now"):
    assert entry in text, "legend without %r" % entry
PY
)
[ -z "$res" ] || fail "plot map --ascii: $res"
# SVG: the values on the viridis scale, its ends (#440154, #fde725) at the
# map's least and largest cells; greys without colour
ok plot map --svg "$T/m.svg" --width 100 --height 30
ok plot map --svg "$T/mg.svg" --width 100 --height 30 --no-color
NCHECK=$((NCHECK + 1))
grep -q 'fill="#440154"' "$T/m.svg" && grep -q 'fill="#fde725"' "$T/m.svg" ||
	fail "plot map --svg: no viridis ends"
NCHECK=$((NCHECK + 1))
grep -q 'fill="#f0f0f0"' "$T/mg.svg" && grep -q 'fill="#303030"' "$T/mg.svg" &&
	! grep -q 'fill="#440154"' "$T/mg.svg" || fail "plot map --svg --no-color: not greys"

# --- the optimum: the map's mark, the laws' optimal curve --------------------
# The map marks the optimum of its plane O: vsx optimize over the map's two
# axes (the sliders' ranges: k_s, k_po, k_pi 10..750), the other keys held;
# on a frequency plane (the SEA's, the PEA's) over the stiffness only, at
# the frequency set (OM_X: the mark's x, the optimum's y); read back from
# the SVG through the tick labels,
# which stand on whole cells, so to half a cell (a mark's place is the
# point's braille dot, within half a cell too).
optmark() { # DESC OPTIMIZE_ARGS -- PLOT_ARGS
	om_desc=$1
	shift
	om_opt=
	while [ "$1" != -- ]; do
		om_opt="$om_opt $1"
		shift
	done
	shift
	: >"$T/om.tsv"
	[ -z "${OM_X:-}" ] || printf 'freq_hz\t%s\n' "$OM_X" >"$T/om.tsv"
	# shellcheck disable=SC2086
	"$VSX" optimize $om_opt >>"$T/om.tsv" 2>/dev/null
	ok plot map "$@" --svg "$T/om.svg" --width 100 --height 30 || return
	$SVGREAD marks "$T/om.svg" 0 O 0 0 >"$T/om.pts"
	NCHECK=$((NCHECK + 1))
	res=$(awk -F '\t' 'NR == FNR { v[++n] = $2; next }
	{
		split($0, m, " ")
		marks++
		ex = m[1] - v[1]; ey = m[2] - v[2]
		if ((ex < 0 ? -ex : ex) <= m[3] / 2 && (ey < 0 ? -ey : ey) <= m[4] / 2)
			hit++
		else
			other = other sprintf(" (%g, %g)", m[1], m[2])
	}
	END {
		if (n < 2) print "vsx optimize gave no point"
		else if (!hit) printf "no O at (%g, %g), marks at%s\n", v[1], v[2], other
	}' "$T/om.tsv" "$T/om.pts")
	[ -z "$res" ] || fail "plot map $om_desc: $res"
	NCHECK=$((NCHECK + 1))
	grep -q '>optimum' "$T/om.svg" || fail "plot map $om_desc: no optimum in the legend"
	if [ -n "${OM_X:-}" ]; then
		NCHECK=$((NCHECK + 1))
		grep -q ">optimum at $OM_X Hz<" "$T/om.svg" ||
			fail "plot map $om_desc: the legend does not say 'optimum at $OM_X Hz'"
	fi
}
OM_X=2.5
optmark "(sea, at its 2.5 Hz)" --vary k_s:10:750 --
OM_X=1.5
optmark "(pea at 1.5 Hz)" -s topology=pea -s freq_hz=1.5 --vary k_p:10:750 -- \
	-s topology=pea -s freq_hz=1.5
OM_X=
optmark "(sopea, P_elec)" -s topology=sopea --vary k_s:10:750 --vary k_po:10:750 \
	--metric p_elec_w -- -s topology=sopea --metric p_elec_w
optmark "(siopea, the slice at k_po 300)" -s topology=siopea -s k_po=300 --vary k_s:10:750 \
	--vary k_pi:10:750 -- -s topology=siopea -s k_po=300
# ties: each point as low is marked, the legend says so (the SoPEA
# without gravity: a valley through the plane)
ok plot map -s topology=sopea -s gravity=off --ascii --width 100 --height 30
NCHECK=$((NCHECK + 1))
grep -qE 'O optimum, not unique: [0-9]+ more as low' "$T/out" ||
	fail "plot map, sopea without gravity: the legend does not say the optimum is not unique"
# The laws picture's optimal curve: vsx optimize --over the freq_hz
# slider's range at 35 values, the stiffness over its slider's range; its
# line's points (blue, #2058b0) to half a cell of the 100 x 30 picture
# (the scale's: 740 Nm/rad over 90 columns), at those frequencies (3.5 Hz
# may be the frame's top, where svgread.py leaves points out as clipped)
optcurve() { # DESC KEY ARGS...
	oc_desc=$1
	oc_key=$2
	shift 2
	"$VSX" optimize "$@" --vary "$oc_key:10:750" --over freq_hz:0.1:3.5:35 >"$T/oc.tsv" 2>/dev/null
	ok plot laws "$@" --key "$oc_key" --svg "$T/oc.svg" --width 100 --height 30 || return
	$SVGREAD curve "$T/oc.svg" 0 "#2058b0" 0 0 >"$T/oc.pts"
	NCHECK=$((NCHECK + 1))
	res=$(awk -F '\t' 'NR == FNR { if (FNR > 1) { f[++n] = $1; k[n] = $2 }; next }
	function abs(x) { return x < 0 ? -x : x }
	{
		split($0, p, " ")
		np++
		best = 0
		for (i = 1; i <= n; i++) if (abs(p[2] - f[i]) < 0.01) best = i
		if (!best) { printf "a point at %g Hz, not one of the 35 frequencies\n", p[2]; exit }
		seen[best] = 1
		if (abs(p[1] - k[best]) > 740 / 90 / 2) { printf "at %g Hz %g, vsx optimize %g\n", f[best], p[1], k[best]; exit }
	}
	END { for (i = 1; i < n; i++) if (!(i in seen)) { printf "no point at %g Hz\n", f[i]; exit } }
	' "$T/oc.tsv" "$T/oc.pts")
	[ -z "$res" ] || fail "plot laws $oc_desc: the optimal $oc_key: $res"
	NCHECK=$((NCHECK + 1))
	grep -q ">optimal $oc_key (" "$T/oc.svg" || fail "plot laws $oc_desc: no optimal $oc_key in the legend"
}
optcurve "(sea)" k_s
optcurve "(pea, P_joule)" k_p -s topology=pea --metric p_joule_w
optcurve "(sipea, k_pi)" k_pi -s topology=sipea

# Spectrum: the table (--format tsv, csv) against the closed form of a sine
# without gravity: q_o = A sin wt, tau_o = I_o q_o'', the spring
# k_s (q_i - q_o) = tau_o, tau_i = I_i q_i'' + tau_o; harmonic 1 only
ok plot spectrum -s gravity=off --format tsv && cp "$T/out" "$T/sp.tsv"
is "plot spectrum --format tsv: header" "$(head -n 1 "$T/sp.tsv")" \
	"$(printf 'harmonic\tf_hz\tq_o_deg\ttau_o_nm\ttau_i_nm')"
NCHECK=$((NCHECK + 1))
awk -v io="$I_O" -v ii="$I_I" 'BEGIN { pi = atan2(0, -1); w = 2 * pi * 2.5; A = 10 * pi / 180
	to = io * w * w * A; ti = w * w * A * (ii * (1 - io * w * w / 50) + io); if (ti < 0) ti = -ti }
	NR == 1 { next }
	$1 == 1 { ok1 = ($2 == 2.5) && ($3 - 10 < 1e-9 && 10 - $3 < 1e-9) &&
		($4 / to - 1 < 1e-9 && 1 - $4 / to < 1e-9) && ($5 / ti - 1 < 1e-9 && 1 - $5 / ti < 1e-9)
		if (!ok1) printf "harmonic 1: %s, want 10 %.10g %.10g\n", $0, to, ti; next }
	$3 > 1e-9 || $4 > 1e-9 || $5 > 1e-9 { printf "harmonic %s not 0: %s\n", $1, $0 }
	$2 != $1 * 2.5 { printf "harmonic %s at %s Hz\n", $1, $2 }
	END { if (NR < 10) print "too few rows" }' "$T/sp.tsv" >"$T/bad"
[ -s "$T/bad" ] && fail "plot spectrum --format tsv: $(head -n 3 "$T/bad")"
ok plot spectrum -s gravity=off --format csv
is "plot spectrum --format csv: the same table" "$(tr ',' '\t' <"$T/out")" "$(cat "$T/sp.tsv")"
err 2 "--format prints the table of the spectrum picture, not of bode" plot bode --format tsv
err 2 "one of them" plot spectrum --format tsv --svg "$T/x.svg"
# the picture: a panel of deg and one of Nm, stems at the harmonics (tau_o
# 0.12 f left of them, tau_i right), the axis to the last harmonic above
# 1e-6 of its series' largest and half a harmonic more
ok plot spectrum --format tsv && cp "$T/out" "$T/sp.tsv"
last=$(awk 'NR > 1 { for (c = 3; c <= 5; c++) { v[NR, c] = $c; if ($1 > 0 && $c > m[c]) m[c] = $c } }
	END { for (r = 2; r <= NR; r++) for (c = 3; c <= 5; c++) if (r > 2 && v[r, c] > 1e-6 * m[c]) L = r - 2
	print L }' "$T/sp.tsv")
LC_ALL=C.UTF-8 "$VSX" plot spectrum --width 100 --height 30 >"$T/s.txt"
NCHECK=$((NCHECK + 1))
res=$(cols "$T/s.txt" "$last" <<'PY'
import sys
rows = open(sys.argv[1], encoding="utf-8").read().split("\n")
last = int(sys.argv[2])
assert rows[0].startswith("deg"), "the first panel is not deg: %r" % rows[0]
nm = [r for r in rows if r.startswith("Nm")]
assert len(nm) == 1, "no Nm panel"
ticks = [float(t) for i, r in enumerate(rows) if "\u2514" in r for t in rows[i + 1].split()]
assert ticks and max(ticks) <= (last + 0.5) * 2.5 and max(ticks) >= (last - 1) * 2.5, \
    "x axis to %g Hz, the last harmonic that matters %d (%g Hz)" % (max(ticks), last, last * 2.5)
PY
)
[ -z "$res" ] || fail "plot spectrum: $res"
ok plot spectrum --svg "$T/s.svg"
for c in "#138d90 4 -0.3" "#b7950b 5 0.3"; do
	set -- $c
	NCHECK=$((NCHECK + 1))
	$SVGREAD pieces "$T/s.svg" 1 "$1" | awk '$1 != $3 { print "a stem not vertical:", $0 }' >"$T/bad"
	$SVGREAD curve "$T/s.svg" 1 "$1" 0 1 >"$T/pts"
	awk -v col="$2" -v dx="$3" 'NR == FNR { if (FNR > 1 && $1 > 0) { v[$1] = $col; if ($col > m) m = $col }; next }
		{ k = ($1 - dx) / 2.5; r = int(k + 0.5); if (r - k > 1e-3 || k - r > 1e-3) print "a stem at", $1, "Hz"
		  else if ($2 / v[r] - 1 > 1e-3 || 1 - $2 / v[r] > 1e-3) print "harmonic", r, $2, "want", v[r]
		  seen[r] = 1 }
		END { for (r in v) if (v[r] > 1e-6 * m && !seen[r]) print "no stem at harmonic", r }' \
		"$T/sp.tsv" "$T/pts" >>"$T/bad"
	[ -s "$T/bad" ] && fail "plot spectrum --svg, stems of $1: $(head -n 3 "$T/bad")"
done

# Modes: a still shows each mode at its largest swing, the chain of the
# diagram (ground, springs, inertias) at rest and swinging: both inertias
# moved, the same way in phase (u > 0), opposite ways in antiphase
for t in sea sopea sipea siopea pea; do
	ok report -s topology=$t && cp "$T/out" "$T/rep"
	"$VSX" plot modes -s topology=$t --ascii --width 80 --height 20 >"$T/mo.txt"
	NCHECK=$((NCHECK + 1))
	res=$(cols "$T/mo.txt" $t "$(val u1 "$T/rep")" "$(val u2 "$T/rep")" <<'PY'
import re, sys
rows = open(sys.argv[1]).read().split("\n")
t, u = sys.argv[2], [sys.argv[3], sys.argv[4]]
shape = {"sea": r"\[I_i\]-[-/\\]*-\[I_o\]", "pea": r"\|-[-/\\]*-\[I_i\+I_o\]",
         "sopea": r"\[I_i\]-[-/\\]*-\[I_o\]-[-/\\]*-\|", "sipea": r"\|-[-/\\]*-\[I_i\]-[-/\\]*-\[I_o\]",
         "siopea": r"\|-[-/\\]*-\[I_i\]-[-/\\]*-\[I_o\]-[-/\\]*-\|"}[t]
rest = [i for i, r in enumerate(rows) if r.startswith(" rest")]
assert len(rest) == (1 if t == "pea" else 2), "%d rest rows" % len(rest)
for k, i in enumerate(rest):
    for r in (rows[i], rows[i + 1]):
        assert re.search(shape + r"\s*$", r), "not the diagram's chain: %r" % r
    if t == "pea":
        assert rows[i + 1].index("[I_i+I_o]") != rows[i].index("[I_i+I_o]"), "pea at rest"
        continue
    di = rows[i + 1].index("[I_i]") - rows[i].index("[I_i]")
    do = rows[i + 1].index("[I_o]") - rows[i].index("[I_o]")
    assert di > 0 and do != 0, "mode %d not swung: %d %d" % (k + 1, di, do)
    assert (do > 0) == (float(u[k]) > 0), "mode %d: output moved %d, u %s" % (k + 1, do, u[k])
PY
)
	[ -z "$res" ] || fail "plot modes $t: $res"
done
# the scale reads the bars: the input's amplitude 1 ends under the label 1
"$VSX" plot modes --ascii --width 80 --height 20 >"$T/mo.txt"
NCHECK=$((NCHECK + 1))
res=$(cols "$T/mo.txt" <<'PY'
import re, sys
rows = open(sys.argv[1]).read().split("\n")
inp = [r for r in rows if r.startswith(" input")][0]
scale = [r for r in rows if r.startswith(" scale")][0]
m = [x for x in re.finditer(r"\S+", scale) if x.group() in ("1", "1.0")][0]
mid = m.start() + (len(m.group()) - 1) // 2
assert abs(inp.rindex("#") - mid) <= 1, "input bar ends at %d, label 1 at %d" % (inp.rindex("#"), mid)
labels = scale.split()[1:]
assert labels[0] == "-" + labels[-1], "not symmetric: %r" % labels
PY
)
[ -z "$res" ] || fail "plot modes: the scale: $res"
# input inertia off: the diagram's names, the input held, the output swinging
"$VSX" plot modes -s input_inertia=off --ascii --width 80 --height 20 >"$T/mo.txt"
NCHECK=$((NCHECK + 1))
res=$(cols "$T/mo.txt" <<'PY'
import sys
rows = open(sys.argv[1]).read().split("\n")
assert "[I]" not in "".join(rows), "[I], which the diagram does not name"
i = [k for k, r in enumerate(rows) if r.startswith(" rest")][0]
assert rows[i + 1].index("[I_i]") == rows[i].index("[I_i]"), "the input moved"
assert rows[i + 1].index("[I_o]") != rows[i].index("[I_o]"), "the output did not swing"
PY
)
[ -z "$res" ] || fail "plot modes input_inertia=off: $res"

# the PEA's one natural frequency is f_n in the Bode and the Laws legends
for kind in bode laws; do
	ok plot $kind -s topology=pea --ascii --width 80 --height 20
	NCHECK=$((NCHECK + 1))
	grep -q ' f_n\( \|$\)' "$T/out" && ! grep -q 'f_n1' "$T/out" ||
		fail "plot $kind pea: not f_n in the legend: $(grep -n 'f_n' "$T/out")"
done

# ASCII marker lines are drawn as their legend shows them: ':' down a
# vline (under its tag on the top frame), '- - -' along an hline
"$VSX" plot bode --ascii --width 80 --height 40 >"$T/a.txt"
"$VSX" plot laws --ascii --width 80 --height 20 >"$T/l.txt"
NCHECK=$((NCHECK + 1))
res=$(cols "$T/a.txt" "$T/l.txt" <<'PY'
import sys
rows = open(sys.argv[1]).read().split("\n")
c = rows[1].index("A")
bottom = [i for i, r in enumerate(rows) if r.lstrip().startswith("++")][0]
col = [r[c] for r in rows[2:bottom]]  # the magnitude's area: where no curve crosses, ':'
assert col.count(":") >= len(col) - 4, "under A: %r" % col
rows = open(sys.argv[2]).read().split("\n")
r = [r for r in rows if r.endswith("A")][0]
inside = r[r.index("|") + 1:-1] if "|" in r else r
assert inside.count("- ") >= len(inside) // 3, "the hline of A: %r" % r
PY
)
[ -z "$res" ] || fail "plot --ascii marker lines: $res"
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
grep -q -- "'o. q_o  *'x. q_i" "$T/out" && grep -q -- "'o. P  *' x ' direct drive" "$T/out" ||
	fail "plot time: the legends do not name q_o, q_i, P and the direct drive (dashed)"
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
		want="pin pea: one mode, f_n $(val f_n1_hz | awk '{ printf "%.4g", $1 }')"
		;;
	power) want=". ^ . pin P_avg" ;;
	map) pin=$T/sea300.preset want="^ pin" ;;
	laws) want=". v . pin f_n1" ;;
	drive) want=". s . pin with springs" ;;
	time) want="pin tau_i" ;;
	esac
	if ok plot "$kind" --pin "$pin" --ascii --width 100 --height 40; then
		NCHECK=$((NCHECK + 1))
		grep -qF -- "$want" "$T/out" || fail "plot $kind --pin $pin: no '$want'"
	fi
done
# with a pin, the power's two plots give each line the same marker
if ok plot power --pin fig2b-pea --ascii --width 100 --height 30; then
	NCHECK=$((NCHECK + 1))
	[ "$(grep -c -- "' x ' direct drive   \. ^ \. pin P_avg" "$T/out")" -eq 2 ] ||
		fail "plot power --pin: the two legends mark the direct drive and the pin differently"
fi
# the map's pin is a point inside the frame, in ASCII too
if ok plot map --pin "$T/sea300.preset" --ascii --width 100 --height 40; then
	NCHECK=$((NCHECK + 1))
	grep -qE '^ *[0-9]* *[|+][^|]*\^[^|]*[|]' "$T/out" || fail "plot map --pin, ASCII: no pin point ^ inside the frame"
fi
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
