#!/bin/sh
# Benchmark (not a test), make bench: the SioPEA power cube of Fig. 8,
# 75 x 75 x 75 at 2.5 Hz, by vsx and by a vectorised numpy reference
# (bench/map_numpy.py), each writing the whole table to a file, as text
# and as .npy; then the computation alone in-process (bench/map_bench.c),
# and the accuracy of p_avg_w and of the drive's means over a sample of
# the cube and of harmonics maps against bench/accuracy.py's reference. Prints the ratios
# numpy_time / vsx_time for TSV and npy, the computation time, ns a
# formatted number and the worst relative errors, in one run; then the
# explorer's latency and bytes table (bench/tui_latency.py).
#
# usage: bench/map_vs_numpy.sh [VSX_BINARY [MAP_BENCH]]
#        (default build/vsx build/bench/map_bench)
# environment:
#   VSX_RUNS=5        vsx runs of each format, the fastest counts
#   NUMPY_RUNS=2      numpy runs of each format, the fastest counts
#   NUMPY_SAMPLES=1024  samples per period in the numpy reference: the
#                     smallest power of two whose plain mean of |P| is
#                     within 1e-4 of the converged value on this cube
#                     (worst about 3e-5; 512 gives 1.3e-4)
#   NUMPY_BLOCK=5     k_pi values per numpy block: 5 keeps the temporaries
#                     in cache; 75 (one slab per k_s) is about 2x slower
#   TOL=1e-4          relative tolerance of the agreement check (the
#                     accuracy the issue asks of vsx's P_avg; the numpy
#                     reference itself is within about 3e-5 at 1024 samples)
#   ACC_STRIDE=2003   every ACC_STRIDE-th row of the cube goes to the
#                     accuracy reference (211 rows), plus the valley row
#                     k_s 40, k_pi 700, k_po 170
#   DRIVE_STRIDE=8011 the same for the drive's means (53 rows and the
#                     valley), with the default drive and friction and
#                     regeneration added ($DRIVE below)
#
# vsx_time is the wall time of the whole `vsx map ... > file` process;
# numpy_time is compute plus np.savetxt (or np.save) measured inside
# Python (interpreter start and `import numpy` excluded, which favours
# numpy). Exit status 1 when the tables disagree or the explorer's
# benchmark fails, 2 on a set-up error.
set -u
VSX=${1:-build/vsx}
MAP_BENCH=${2:-build/bench/map_bench}
VSX_RUNS=${VSX_RUNS:-5}
NUMPY_RUNS=${NUMPY_RUNS:-2}
NUMPY_SAMPLES=${NUMPY_SAMPLES:-1024}
NUMPY_BLOCK=${NUMPY_BLOCK:-5}
TOL=${TOL:-1e-4}
ACC_STRIDE=${ACC_STRIDE:-2003}
DRIVE_STRIDE=${DRIVE_STRIDE:-8011}
DRIVE="-s tau_fric=0.4 -s d_fric=0.05 -s regen=0.5"
DRIVE_REF="--drive tau_fric=0.4,d_fric=0.05,regen=0.5"
DMETRIC=p_pos_w,p_elec_w,p_joule_w,tau_rms_nm,i_rms_a
PY=/usr/bin/python3
HERE=$(dirname "$0")
CUBE="-s topology=siopea --x k_s:10:750:75 --y k_pi:10:750:75 --z k_po:10:750:75"

[ -x "$VSX" ] || { echo "bench: no vsx binary at $VSX (run make first)" >&2; exit 2; }
[ -x "$MAP_BENCH" ] || { echo "bench: no $MAP_BENCH (make bench builds it)" >&2; exit 2; }
"$PY" -c 'import numpy' 2>/dev/null ||
	{ echo "bench: $PY cannot import numpy (apt-get install python3-numpy)" >&2; exit 2; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/vsx-bench.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.4f", b - a }'; }
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (b == "" || a + 0 < b + 0) ? a : b }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a / b }'; }

echo "machine: $(nproc) cores, $(uname -m); vsx: $("$VSX" --version)"
echo "numpy: $("$PY" -c 'import numpy; print(numpy.__version__)')," \
	"BLAS: $(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$PY" -c '
try:
    import threadpoolctl
    info = threadpoolctl.threadpool_info()
    print("; ".join("%s %s %s" % (i.get("internal_api"), i.get("version"), i.get("architecture", ""))
                    for i in info) or "no OpenBLAS/MKL/BLIS loaded (reference BLAS; the map uses none)")
except ImportError:
    print("threadpoolctl not installed")
')"
echo "job: vsx map $CUBE [--format npy] > file"

# vsx_best FORMAT_ARGS OUT: the fastest of VSX_RUNS whole-process runs
vsx_best() {
	best=""
	i=0
	while [ "$i" -lt "$VSX_RUNS" ]; do
		rm -f "$2"
		t0=$(now)
		# shellcheck disable=SC2086
		"$VSX" map $CUBE $1 >"$2" || { echo "bench: vsx map failed" >&2; exit 2; }
		t1=$(now)
		best=$(min "$(elapsed "$t0" "$t1")" "$best")
		i=$((i + 1))
	done
	echo "$best"
}

# numpy_best OUT [--npy]: the fastest of NUMPY_RUNS compute + save times
# (OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE are set on this machine for old
# OpenBLAS builds and slow a current numpy: unset for numpy's runs only)
numpy_best() {
	best=""
	i=0
	while [ "$i" -lt "$NUMPY_RUNS" ]; do
		line=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$PY" "$HERE/map_numpy.py" run \
			"$@" --samples "$NUMPY_SAMPLES" --block "$NUMPY_BLOCK") ||
			{ echo "bench: numpy reference failed" >&2; exit 2; }
		echo "numpy: run $((i + 1)): $line" >&2
		best=$(min "$(echo "$line" | sed -n 's/.*total_s=\([0-9.]*\).*/\1/p')" "$best")
		i=$((i + 1))
	done
	echo "$best"
}

vsx_tsv=$(vsx_best "" "$tmp/vsx.tsv") || exit 2
echo "vsx:   TSV best of $VSX_RUNS: $vsx_tsv s ($(wc -l <"$tmp/vsx.tsv") lines, $(wc -c <"$tmp/vsx.tsv") bytes)"
np_tsv=$(numpy_best "$tmp/numpy.tsv") || exit 2
echo "numpy: TSV best of $NUMPY_RUNS: $np_tsv s (compute + np.savetxt, $NUMPY_SAMPLES samples per period)"
vsx_npy=$(vsx_best "--format npy" "$tmp/vsx.npy") || exit 2
echo "vsx:   npy best of $VSX_RUNS: $vsx_npy s ($(wc -c <"$tmp/vsx.npy") bytes)"
np_npy=$(numpy_best "$tmp/numpy.npy" --npy) || exit 2
echo "numpy: npy best of $NUMPY_RUNS: $np_npy s (compute + np.save)"

echo "check: vsx against numpy, relative tolerance $TOL; vsx's .npy against its TSV"
"$PY" "$HERE/map_numpy.py" compare "$tmp/vsx.tsv" "$tmp/numpy.tsv" "$TOL" >"$tmp/check.txt"
agree=$?
"$PY" -c '
import sys
import numpy as np
a = np.load(sys.argv[1])
t = np.loadtxt(sys.argv[2], skiprows=1)
same = all((a[n] == t[:, c]).all() for c, n in enumerate(a.dtype.names))
print("vsx .npy: %d rows, fields %s, %s the TSV values" % (len(a), ",".join(a.dtype.names),
      "equal to" if same else "DIFFERENT FROM"))
sys.exit(0 if same else 1)' "$tmp/vsx.npy" "$tmp/vsx.tsv" >>"$tmp/check.txt" || agree=1
sed 's/^/  /' "$tmp/check.txt"

echo "computation in-process (the cube, best of 7, vsx_map_run; vsx_fmt_double over p_avg_w):"
"$MAP_BENCH" --threads 2 --runs 7 | sed 's/^/  /'
"$MAP_BENCH" --threads 1 --runs 5 | sed 's/^/  /'

echo "accuracy of p_avg_w against bench/accuracy.py (4096 samples a period, its own zeros):"
awk -v k="$ACC_STRIDE" 'NR == 1 || (NR - 2) % k == 0' "$tmp/vsx.tsv" >"$tmp/acc.tsv"
"$VSX" map -s topology=siopea --x k_s:40:40:1 --y k_pi:700:700:1 --z k_po:170:170:1 | sed 1d >>"$tmp/acc.tsv"
printf '  cube, every %sth row and the valley (%s rows): ' "$ACC_STRIDE" "$(($(wc -l <"$tmp/acc.tsv") - 1))"
"$PY" "$HERE/accuracy.py" "$tmp/acc.tsv" siopea | tr '\n' ' '
echo
HARM=10/0,0/0,2/0,0/0,1/0
"$VSX" map -s topology=siopea -s trajectory=harmonics -s harmonics=$HARM \
	--x k_s:10:750:7 --y k_pi:10:750:7 --z k_po:10:750:7 >"$tmp/harm.tsv"
printf '  harmonics %s (quarter wave), 7^3 grid: ' "$HARM"
"$PY" "$HERE/accuracy.py" "$tmp/harm.tsv" siopea --harmonics "$HARM" | tr '\n' ' '
echo
HARM2=10/0,3/30,2/-70
"$VSX" map -s topology=siopea -s trajectory=harmonics -s harmonics=$HARM2 \
	--x k_s:10:750:7 --y k_pi:10:750:7 --z k_po:10:750:7 >"$tmp/harm2.tsv"
printf '  harmonics %s (no symmetry), 7^3 grid: ' "$HARM2"
"$PY" "$HERE/accuracy.py" "$tmp/harm2.tsv" siopea --harmonics "$HARM2" | tr '\n' ' '
echo
echo "accuracy of the drive's means ($DMETRIC; default drive with $DRIVE) against bench/accuracy.py:"
# shellcheck disable=SC2086
"$VSX" map $CUBE $DRIVE --metric $DMETRIC | awk -v k="$DRIVE_STRIDE" 'NR == 1 || (NR - 2) % k == 0' >"$tmp/drive.tsv"
# shellcheck disable=SC2086
"$VSX" map -s topology=siopea $DRIVE --x k_s:40:40:1 --y k_pi:700:700:1 --z k_po:170:170:1 \
	--metric $DMETRIC | sed 1d >>"$tmp/drive.tsv"
printf '  cube, every %sth row and the valley (%s rows): ' "$DRIVE_STRIDE" "$(($(wc -l <"$tmp/drive.tsv") - 1))"
# shellcheck disable=SC2086
"$PY" "$HERE/accuracy.py" "$tmp/drive.tsv" siopea $DRIVE_REF
for h in "$HARM" "$HARM2"; do
	# shellcheck disable=SC2086
	"$VSX" map -s topology=siopea -s trajectory=harmonics -s harmonics="$h" $DRIVE \
		--x k_s:10:750:3 --y k_pi:10:750:3 --z k_po:10:750:3 --metric $DMETRIC >"$tmp/dharm.tsv"
	printf '  harmonics %s, 3^3 grid: ' "$h"
	# shellcheck disable=SC2086
	"$PY" "$HERE/accuracy.py" "$tmp/dharm.tsv" siopea --harmonics "$h" $DRIVE_REF
done
echo "explorer in a pty (bench/tui_latency.py): key to screen, main thread's CPU a key, bytes a key, idle bytes a second:"
tui=0
"$PY" "$HERE/tui_latency.py" "$VSX" || tui=1

echo "ratio numpy_time / vsx_time: TSV $np_tsv / $vsx_tsv = $(ratio "$np_tsv" "$vsx_tsv")," \
	"npy $np_npy / $vsx_npy = $(ratio "$np_npy" "$vsx_npy") (issue targets: >= 40; npy <= 25 ms)"
if [ "$agree" -ne 0 ]; then
	echo "bench: the tables DISAGREE (see above)"
	exit 1
fi
if [ "$tui" -ne 0 ]; then
	echo "bench: bench/tui_latency.py failed (see above)"
	exit 1
fi
