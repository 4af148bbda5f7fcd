# The shipped presets: each one loads, default.preset is the built-in
# default, batch runs them all and writes what their [output] asks for
. tests/cli/lib.sh

NCHECK=$((NCHECK + 1))
[ -f presets/default.preset ] || fail "presets/default.preset is missing"
ok report && cp "$T/out" "$T/builtin"
if [ -f presets/default.preset ]; then
	ok report presets/default.preset && { NCHECK=$((NCHECK + 1)); cmp -s "$T/out" "$T/builtin" ||
		fail "vsx report presets/default.preset differs from the built-in default"; }
fi
n=0
for p in presets/*.preset; do
	[ -e "$p" ] || continue
	n=$((n + 1))
	ok report "$p"
	ok bode "$p" --points 3
	ok laws "$p" --points 3
done
NCHECK=$((NCHECK + 1))
[ "$n" -ge 2 ] || fail "presets/: $n presets, want default.preset and one per paper figure"

# batch over every shipped preset: one file per preset and kind, as said
if ok batch presets/*.preset -o "$T/all"; then
	cp "$T/out" "$T/said"
	for f in "$T"/all/*; do
		NCHECK=$((NCHECK + 1))
		grep -qF "$f" "$T/said" || fail "batch wrote $(basename "$f") without saying so"
		NCHECK=$((NCHECK + 1))
		[ -s "$f" ] || fail "batch wrote an empty $(basename "$f")"
	done
	for p in presets/*.preset; do
		s=$(basename "$p" .preset)
		NCHECK=$((NCHECK + 1))
		ls "$T/all/$s"-* >/dev/null 2>&1 || fail "batch wrote nothing for $p"
		kinds=$(sed -n 's/^outputs *= *//p' "$p" | tr ',' ' ')
		for k in $kinds; do
			NCHECK=$((NCHECK + 1))
			ls "$T/all/$s-$k".* >/dev/null 2>&1 || fail "batch: $p asks for $k, no $s-$k file"
		done
	done
fi

finish
