# vsx map --format npy: a NumPy .npy file (format 1.0) that numpy loads,
# its fields the TSV header's names, its values the TSV's parsed as
# doubles, exactly; every shard a .npy of its rows; no binary to a
# terminal; the other commands refuse npy
. tests/cli/lib.sh
PY=/usr/bin/python3
"$PY" -c 'import numpy' 2>/dev/null || { fail "npy: $PY cannot import numpy (scripts/deps.sh test installs python3-numpy)"; finish; }

# npy_check DESC NPY TSV: the .npy against the TSV table, by numpy
npy_check() {
	NCHECK=$((NCHECK + 1))
	"$PY" - "$2" "$3" >"$T/py" 2>&1 <<'PYEOF' || fail "$1: $(head -c 400 "$T/py")"
import sys
import numpy as np
npy, tsv = sys.argv[1], sys.argv[2]
raw = open(npy, "rb").read()
assert raw[:8] == b"\x93NUMPY\x01\x00", "magic and version 1.0: %r" % raw[:8]
hlen = raw[8] | raw[9] << 8
assert (10 + hlen) % 64 == 0, "data at %d, not a multiple of 64" % (10 + hlen)
assert raw[10 + hlen - 1:10 + hlen] == b"\n", "header not ended by a newline"
a = np.load(npy)
lines = open(tsv).read().splitlines()
names = lines[0].split("\t")
assert a.dtype.names == tuple(names), "fields %r, header %r" % (a.dtype.names, names)
for n in names:
    assert a.dtype[n] == np.dtype("<f8"), "field %s is %s" % (n, a.dtype[n])
assert a.shape == (len(lines) - 1,), "shape %r for %d rows" % (a.shape, len(lines) - 1)
assert len(raw) == 10 + hlen + 8 * len(names) * a.shape[0], "%d bytes" % len(raw)
for i, line in enumerate(lines[1:]):
    for n, cell in zip(names, line.split("\t")):
        want = float(cell)
        got = float(a[n][i])
        assert got == want or (got != got and want != want), \
            "row %d %s: npy %r, TSV %s" % (i + 1, n, got, cell)
PYEOF
}

for g in "--x k_s:10:750:5" \
	"-s topology=siopea --x k_s:10:750:7 --y k_pi:10:750:5 --z freq_hz:0.5:3:3" \
	"-s topology=sipea --x k_s:10:750:3 --axis k_pi:0.1:0.9:9 --axis amp_deg:1:30:2 --metric p_elec_w,tau_peak_nm,i_rms_a"; do
	# shellcheck disable=SC2086
	ok map $g && mv "$T/out" "$T/m.tsv" &&
		ok map $g --format npy && mv "$T/out" "$T/m.npy" &&
		npy_check "map $g --format npy" "$T/m.npy" "$T/m.tsv"
done

# shards: each a .npy of its rows, in order the whole array
SH="-s topology=sipea --x k_s:10:750:19 --y k_pi:10:750:2"
# shellcheck disable=SC2086
ok map $SH --format npy && mv "$T/out" "$T/whole.npy"
for k in 1 2 3 4 5 6 7; do
	# shellcheck disable=SC2086
	ok map $SH --format npy --shard "$k/7" && mv "$T/out" "$T/s$k.npy"
done
NCHECK=$((NCHECK + 1))
"$PY" -c '
import sys
import numpy as np
whole = np.load(sys.argv[1])
parts = [np.load(f) for f in sys.argv[2:]]
assert [len(p) for p in parts] == [k * 38 // 7 - (k - 1) * 38 // 7 for k in range(1, 8)], [len(p) for p in parts]
cat = np.concatenate(parts)
assert cat.dtype == whole.dtype and cat.tobytes() == whole.tobytes()
' "$T/whole.npy" "$T"/s1.npy "$T"/s2.npy "$T"/s3.npy "$T"/s4.npy "$T"/s5.npy "$T"/s6.npy "$T"/s7.npy \
	>"$T/py" 2>&1 || fail "map --format npy --shard K/7: $(head -c 300 "$T/py")"

# binary never to a terminal (script(1) gives vsx one)
if command -v script >/dev/null 2>&1; then
	NCHECK=$((NCHECK + 1))
	script -qec "$VSX map --x k_s:10:750:5 --format npy; echo status=\$?" /dev/null </dev/null >"$T/tty" 2>&1
	grep -q "vsx: map: --format npy writes binary, not to a terminal" "$T/tty" && grep -q "status=2" "$T/tty" ||
		fail "map --format npy to a terminal: $(head -c 300 "$T/tty")"
	NCHECK=$((NCHECK + 1))
	grep -q NUMPY "$T/tty" && fail "map --format npy wrote binary to a terminal"
else
	echo "npy: no script(1), the terminal case skipped"
fi

# the other commands print no table numpy could take: refused
for c in report bode laws "optimize --vary k_s:10:750"; do
	# shellcheck disable=SC2086
	err 2 "${c%% *}: --format npy is for map's table alone; give tsv or csv" $c --format npy
done
err 2 "batch: --format npy is for map's table alone" batch --format npy presets/fig6a-sea.preset
err 2 "--format must be tsv, csv or npy, got 'npz' (did you mean 'npy'?)" map --x k_s:1:2:2 --format npz
err 2 "--format must be tsv or csv, got 'npz'" report --format npz

finish
