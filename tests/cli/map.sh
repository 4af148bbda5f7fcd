# vsx map: header of the varied keys then p_avg_w p_dd_w, one row per grid
# point, x slowest, linear inclusive grids; agreement with report point by
# point; threads; CSV
. tests/cli/lib.sh

# grid_check DESC FILE NAXES KEY:FROM:TO:N...: the key columns enumerate
# the grids, the first varying slowest; 2 + NAXES fields a row
grid_check() {
	g_desc=$1
	g_file=$2
	shift 2
	check_awk "$g_desc: rows enumerate the grid (x slowest, ends exact)" '
	BEGIN { na = split(specs, sp, " "); total = 1
		for (a = 1; a <= na; a++) { split(sp[a], s, ":"); from[a] = s[2]; to[a] = s[3]; n[a] = s[4]; total *= n[a] } }
	NR == 1 { next }
	NF != na + 2 { print "row " NR ": " NF " fields"; exit 1 }
	{
		r = NR - 2
		for (a = na; a >= 1; a--) { idx[a] = r % n[a]; r = int(r / n[a]) }
		for (a = 1; a <= na; a++) {
			i = idx[a]
			want = i == 0 ? from[a] : i == n[a] - 1 ? to[a] : from[a] + (to[a] - from[a]) * i / (n[a] - 1)
			if ((i == 0 || i == n[a] - 1) ? $a != want : !near($a, want, 1e-14, 0)) {
				print "row " NR - 1 " column " a ": " $a ", want " want; exit 1 }
		}
		if (!($(na + 1) > 0) || !($(na + 2) > 0)) { print "row " NR - 1 ": powers " $(na + 1) " " $(na + 2); exit 1 }
	}
	END { if (NR - 1 != total) { print NR - 1 " rows, want " total; exit 1 } }' "$g_file" -v specs="$*"
}

# --- one axis -------------------------------------------------------------------------------
if ok map --x k_s:10:750:75; then
	is "map --x k_s: header" "$(sed -n 1p "$T/out")" "k_s	p_avg_w	p_dd_w"
	grid_check "map --x k_s:10:750:75" "$T/out" k_s:10:750:75
	check_awk "map: tab-separated, no blanks" '/ |\r/ { print NR ": " $0; exit 1 }' "$T/out"
	# SEA: more stiffness, less power above the resonances (Fig. 6a at 2.5 Hz)
	is "map: k_s=750 row is report -s k_s=750" "$(sed -n '$p' "$T/out")" \
		"750	$("$VSX" report -s k_s=750 | awk -F '\t' '$1 == "p_avg_w" || $1 == "p_dd_w" { printf "%s%s", s, $2; s = "\t" }')"
fi
# report p_avg_w equals the single point of the map
ok report && cp "$T/out" "$T/report"
if ok map --x k_s:50:50:1; then
	is "map --x k_s:50:50:1: two lines" "$(wc -l <"$T/out")" 2
	is "map --x k_s:50:50:1 equals report" "$(sed -n 2p "$T/out")" \
		"50	$(val p_avg_w "$T/report")	$(val p_dd_w "$T/report")"
fi
ok map --x k_s:10:20:4 &&
	check_awk "map: interior grid values with >= 10 significant digits" '
	NR == 3 || NR == 4 { s = $1; sub(/\./, "", s); if (length(s) < 10) { print $1; exit 1 } }' "$T/out"
# a descending grid and a constant one are grids too
ok map --x k_s:750:10:3 && grid_check "map --x k_s:750:10:3" "$T/out" k_s:750:10:3
ok map --x k_s:40:40:3 && grid_check "map --x k_s:40:40:3" "$T/out" k_s:40:40:3

# --- two and three axes, every mappable key ----------------------------------------------------
# every_point DESC [ARGS]: each row of the last map against vsx report
# ARGS -s KEY=VALUE for the row's keys
every_point() {
	ep_desc=$1
	shift
	ep_base="$*"
	awk -F '\t' 'NR == 1 { for (i = 1; i <= NF - 2; i++) h[i] = $i; next }
	{ s = ""; for (i = 1; i <= NF - 2; i++) s = s " -s " h[i] "=" $i; print s "\t" $0 }' \
		"$T/out" >"$T/ep.in"
	NCHECK=$((NCHECK + 1))
	: >"$T/ep"
	while IFS='	' read -r sets row; do
		# shellcheck disable=SC2086
		"$VSX" report $ep_base $sets >"$T/pt" || { echo "report $ep_base$sets failed" >>"$T/ep"; break; }
		keys=${row%	*}
		keys=${keys%	*}
		want="$keys	$(val p_avg_w "$T/pt")	$(val p_dd_w "$T/pt")"
		# keys exact; powers to 1e-12: a map sizes its sampling for the
		# largest amplitude of its grid, a report for its own
		printf '%s\n%s\n' "$row" "$want" | awk -F '\t' '
			NR == 1 { for (i = 1; i <= NF; i++) a[i] = $i; n = NF; next }
			{ if (NF != n) exit 1
			  for (i = 1; i <= NF - 2; i++) if ($i != a[i]) exit 1
			  for (i = NF - 1; i <= NF; i++) {
				d = $i - a[i]; if (d < 0) d = -d; m = $i < 0 ? -$i : $i
				if (d > 1e-12 * m) exit 1 } }' ||
			{ echo "row '$row', report$sets says '$want'" >>"$T/ep"; break; }
	done <"$T/ep.in"
	[ ! -s "$T/ep" ] || fail "$ep_desc: $(head -c 300 "$T/ep")"
}
if ok map -s topology=siopea --x k_s:10:750:3 --y k_pi:10:750:3 --z k_po:10:750:3; then
	is "map 3 axes: header" "$(sed -n 1p "$T/out")" "k_s	k_pi	k_po	p_avg_w	p_dd_w"
	grid_check "map siopea 3x3x3" "$T/out" k_s:10:750:3 k_pi:10:750:3 k_po:10:750:3
	every_point "map siopea 3x3x3 against report" -s topology=siopea
fi
if ok map -s topology=sopea --x k_po:5:600:4 --y k_s:30:90:3; then
	is "map 2 axes: header in axis order" "$(sed -n 1p "$T/out")" "k_po	k_s	p_avg_w	p_dd_w"
	grid_check "map sopea k_po x k_s" "$T/out" k_po:5:600:4 k_s:30:90:3
	every_point "map sopea k_po x k_s against report" -s topology=sopea
fi
if ok map --x freq_hz:0.1:3.5:5 --y amp_deg:2:30:3; then
	is "map trajectory axes: header" "$(sed -n 1p "$T/out")" "freq_hz	amp_deg	p_avg_w	p_dd_w"
	grid_check "map freq_hz x amp_deg" "$T/out" freq_hz:0.1:3.5:5 amp_deg:2:30:3
	every_point "map freq_hz x amp_deg against report"
	check_awk "map: p_dd_w varies with the trajectory" 'NR > 1 { d[$3] = 1 } END { for (k in d) n++; if (n < 15) { print n " distinct p_dd_w"; exit 1 } }' "$T/out"
fi
if ok map -s topology=pea --x k_p:10:750:4 --y freq_hz:1:3:3; then
	grid_check "map pea k_p x freq_hz" "$T/out" k_p:10:750:4 freq_hz:1:3:3
	every_point "map pea k_p x freq_hz against report" -s topology=pea
fi
if ok map -s topology=sipea --x freq_hz:0.5:3:2 --y k_pi:10:750:3 --z k_s:100:700:2; then
	grid_check "map sipea freq_hz x k_pi x k_s" "$T/out" freq_hz:0.5:3:2 k_pi:10:750:3 k_s:100:700:2
	every_point "map sipea freq_hz x k_pi x k_s against report" -s topology=sipea
fi
# non-sine trajectories map over stiffness and frequency
ok map -s trajectory=harmonics -s harmonics=10/0,3/40 --x freq_hz:1:3:3 --y k_s:50:250:2 &&
	every_point "map harmonics against report" -s trajectory=harmonics -s harmonics=10/0,3/40
# the p_dd_w column is the direct drive whatever the stiffness
ok map -s topology=siopea --x k_s:10:750:5 --y k_pi:10:750:5 &&
	check_awk "map: p_dd_w constant over stiffness" 'NR > 1 && $4 != d { print "row " NR ": " $4 " != " d; exit 1 }' \
		"$T/out" -v d="$(val p_dd_w "$T/report")"
# the SioPEA cube of Fig. 8, its corners against an independent power
if ok map -s topology=siopea --x k_s:10:750:75 --y k_pi:10:750:75 --z k_po:10:750:75 --format csv; then
	is "map cube: rows" "$(wc -l <"$T/out")" 421876
	awk -F , '$1 == 10 && $2 == 10 && $3 == 10 || $1 == 750 && $2 == 750 && $3 == 750 ||
		$1 == 10 && $2 == 750 && $3 == 10 || $1 == 380 && $2 == 10 && $3 == 750 { print $1, $2, $3, $4 }' \
		"$T/out" >"$T/corners"
	is "map cube: the corners are there" "$(wc -l <"$T/corners")" 4
	while read -r a b c got; do
		near "map cube: p_avg_w at k_s=$a k_pi=$b k_po=$c, dense-sample inverse dynamics" "$got" \
			"$(nth 1 "$(awk_power siopea "$a" "$b" "$c" 0 "$I_O" "$I_I" "$G_DEF" 2.5 10/0 50000)")" 1e-4
	done <"$T/corners"
fi

# --- threads do not change a byte --------------------------------------------------------------
ok map -s topology=siopea --x k_s:10:750:9 --y k_pi:10:750:8 --z freq_hz:0.5:3:7 && cp "$T/out" "$T/m0"
for n in 1 2 3 8; do
	ok map -s topology=siopea --x k_s:10:750:9 --y k_pi:10:750:8 --z freq_hz:0.5:3:7 --threads $n &&
		{ NCHECK=$((NCHECK + 1)); cmp -s "$T/out" "$T/m0" || fail "map --threads $n differs from the default"; }
done

# --- up to six axes: --x --y --z, then each --axis -------------------------------------------------
G6="-s topology=siopea --x k_s:10:750:3 --y freq_hz:0.5:3:2 --axis k_pi:10:750:2 --axis amp_deg:5:20:2 --axis k_po:10:750:3 --axis gear_ratio:50:100:2"
# shellcheck disable=SC2086
if ok map $G6 --metric p_avg_w,p_elec_w; then
	is "map, six axes: header" "$(sed -n 1p "$T/out")" \
		"k_s	freq_hz	k_pi	amp_deg	k_po	gear_ratio	p_avg_w	p_elec_w"
	grid_check "map, six axes" "$T/out" k_s:10:750:3 freq_hz:0.5:3:2 k_pi:10:750:2 amp_deg:5:20:2 \
		k_po:10:750:3 gear_ratio:50:100:2
	# a row against report at its parameters
	row=$(sed -n 100p "$T/out")
	set -- $row
	ok report -s topology=siopea -s k_s="$1" -s freq_hz="$2" -s k_pi="$3" -s amp_deg="$4" \
		-s k_po="$5" -s gear_ratio="$6" &&
		is "map, six axes: row 99 is report's p_avg_w and p_elec_w" "$7	$8" \
			"$(val p_avg_w "$T/out")	$(val p_elec_w "$T/out")"
fi
# --axis alone, and after --x: the same table as --x --y --z
ok map -s topology=sipea --x k_s:10:750:4 --y k_pi:10:750:3 --z freq_hz:1:2:2 && cp "$T/out" "$T/xyz"
ok map -s topology=sipea --axis k_s:10:750:4 --axis k_pi:10:750:3 --axis freq_hz:1:2:2 &&
	{ NCHECK=$((NCHECK + 1)); cmp -s "$T/out" "$T/xyz" || fail "map --axis x3 differs from --x --y --z"; }
ok map -s topology=sipea --x k_s:10:750:4 --axis k_pi:10:750:3 --axis freq_hz:1:2:2 &&
	{ NCHECK=$((NCHECK + 1)); cmp -s "$T/out" "$T/xyz" || fail "map --x --axis --axis differs from --x --y --z"; }
err 2 "map: at most 6 axes (--x, --y, --z and --axis), got 7" map $G6 --axis k_p:1:2:2
err 2 "--axis: at most 6 axes in a map" map --axis k_s:1:2:2 --axis k_s:1:2:2 --axis k_s:1:2:2 \
	--axis k_s:1:2:2 --axis k_s:1:2:2 --axis k_s:1:2:2 --axis k_s:1:2:2
err 2 "grid: k_s given twice" map --x k_s:1:2:2 --axis k_s:3:4:2
err 2 "--axis: grid must be KEY:FROM:TO:N" map --axis k_s:1:2
err 2 "map: --y needs --x" map --y k_s:1:2:2 --axis k_pi:1:2:2
warns "-s k_pi=3 has no effect: --axis varies k_pi" map -s topology=sipea -s k_pi=3 --x k_s:1:2:2 --axis k_pi:1:2:2

# --- shards: the K-th of N contiguous row blocks, the header in shard 1 ------------------------------
# 19 x 2 = 38 rows: 3, 7 and 50 do not divide it (50 shards: some empty)
SH="-s topology=sipea --x k_s:10:750:19 --y k_pi:10:750:2"
# shellcheck disable=SC2086
ok map $SH && cp "$T/out" "$T/whole"
for n in 1 3 7 50; do
	: >"$T/cat"
	k=1
	while [ "$k" -le "$n" ]; do
		# shellcheck disable=SC2086
		ok map $SH --shard "$k/$n" && cat "$T/out" >>"$T/cat"
		[ "$k" -eq 1 ] && is "map --shard 1/$n: the header first" "$(sed -n 1p "$T/out")" "k_s	k_pi	p_avg_w	p_dd_w"
		if [ "$k" -eq 2 ]; then
			NCHECK=$((NCHECK + 1))
			grep -q k_s "$T/out" && fail "map --shard 2/$n: a header"
		fi
		k=$((k + 1))
	done
	NCHECK=$((NCHECK + 1))
	cmp -s "$T/cat" "$T/whole" || fail "map: shards 1..$n concatenated differ from the whole map"
done
# shard sizes differ by one row at most: 38 rows in 7 are 5 or 6 each
# shellcheck disable=SC2086
ok map $SH --shard 4/7 && is "map --shard 4/7: 5 rows of 38" "$(wc -l <"$T/out")" 5
# a grid of several blocks (560000 points) in shards
BIG="-s topology=sipea --x k_s:10:750:800 --y k_pi:10:750:700"
# shellcheck disable=SC2086
ok map $BIG && mv "$T/out" "$T/bigwhole"
: >"$T/cat"
for k in 1 2 3; do
	# shellcheck disable=SC2086
	ok map $BIG --shard "$k/3" && cat "$T/out" >>"$T/cat"
done
NCHECK=$((NCHECK + 1))
cmp -s "$T/cat" "$T/bigwhole" || fail "map: three shards of 560000 points differ from the whole map"
rm -f "$T/cat" "$T/bigwhole"
for bad in 0/3 4/3 1/0 junk 1/ /3 2 -1/3 1/3x 1.5/3 1/1000000001; do
	err 2 "map: --shard must be K/N" map --x k_s:1:2:2 --shard "$bad"
done
err 2 "--shard needs a value" map --x k_s:1:2:2 --shard=

# --- CSV, presets, -s ------------------------------------------------------------------------------
ok map --x k_s:10:750:5 && cp "$T/out" "$T/m1"
if ok map --x k_s:10:750:5 --format csv; then
	is "map --format csv: header" "$(sed -n 1p "$T/out")" "k_s,p_avg_w,p_dd_w"
	NCHECK=$((NCHECK + 1))
	tr ',' '\t' <"$T/out" | cmp -s - "$T/m1" || fail "map --format csv: not the TSV table with commas"
fi
printf '[model]\ntopology = sipea\n[stiffness]\nk_pi = 300\n[trajectory]\nfreq_hz = 1.5\n' >"$T/m.preset"
ok map -s topology=sipea -s k_pi=300 -s freq_hz=1.5 --x k_s:10:750:5 && cp "$T/out" "$T/m2"
ok map "$T/m.preset" --x k_s:10:750:5 && { NCHECK=$((NCHECK + 1)); cmp -s "$T/out" "$T/m2" || fail "map PRESET differs from map -s ..."; }
# the axis overrides the preset's and -s's value of its key (and vsx warns)
warns "-s k_s=3 has no effect: --x varies k_s" map "$T/m.preset" -s k_s=3 --x k_s:10:750:5 && { NCHECK=$((NCHECK + 1)); cmp -s "$T/out" "$T/m2" ||
	fail "map: -s k_s changed a map over k_s"; }
ok map "$T/m.preset" -s k_pi=1 -s k_pi=300 --x k_s:10:750:5 && { NCHECK=$((NCHECK + 1)); cmp -s "$T/out" "$T/m2" ||
	fail "map PRESET -s k_pi=1 -s k_pi=300: the later -s did not win"; }

finish
