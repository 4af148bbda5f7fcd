#!/bin/sh
# Benchmark (not a test): the SioPEA power cube of Fig. 8, 75 x 75 x 75 at
# 2.5 Hz, by vsx and by a vectorised numpy reference (bench/map_numpy.py),
# each writing the whole table to a file. Checks that the two tables agree
# and prints the ratio numpy_time / vsx_time.
#
# usage: bench/map_vs_numpy.sh [VSX_BINARY]      (default build/vsx)
# environment:
#   VSX_RUNS=5        vsx runs, the fastest counts
#   NUMPY_RUNS=2      numpy runs, the fastest counts
#   NUMPY_SAMPLES=1024  samples per period in the numpy reference: the
#                     smallest power of two whose plain mean of |P| is
#                     within 1e-4 of the converged value on this cube
#                     (worst about 3e-5; 512 gives 1.3e-4)
#   NUMPY_BLOCK=5     k_pi values per numpy block: 5 keeps the temporaries
#                     in cache; 75 (one slab per k_s) is about 2x slower
#   TOL=1e-4          relative tolerance of the agreement check (the
#                     accuracy the issue asks of vsx's P_avg; the numpy
#                     reference itself is within about 3e-5 at 1024 samples)
#
# vsx_time is the wall time of the whole `vsx map ... > file` process;
# numpy_time is compute plus np.savetxt measured inside Python (interpreter
# start and `import numpy` excluded, which favours numpy). Exit status 1
# when the tables disagree, 2 on a set-up error.
set -u
VSX=${1:-build/vsx}
VSX_RUNS=${VSX_RUNS:-5}
NUMPY_RUNS=${NUMPY_RUNS:-2}
NUMPY_SAMPLES=${NUMPY_SAMPLES:-1024}
NUMPY_BLOCK=${NUMPY_BLOCK:-5}
TOL=${TOL:-1e-4}
PY=/usr/bin/python3
HERE=$(dirname "$0")

[ -x "$VSX" ] || { echo "bench: no vsx binary at $VSX (run make first)" >&2; exit 2; }
"$PY" -c 'import numpy' 2>/dev/null ||
	{ echo "bench: $PY cannot import numpy (apt-get install python3-numpy)" >&2; exit 2; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/vsx-bench.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.4f", b - a }'; }
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (b == "" || a + 0 < b + 0) ? a : b }'; }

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
echo "job: vsx map -s topology=siopea --x k_s:10:750:75 --y k_pi:10:750:75 --z k_po:10:750:75 > file"

best_vsx=""
i=0
while [ "$i" -lt "$VSX_RUNS" ]; do
	t0=$(now)
	"$VSX" map -s topology=siopea --x k_s:10:750:75 --y k_pi:10:750:75 --z k_po:10:750:75 \
		>"$tmp/vsx.tsv" || { echo "bench: vsx map failed" >&2; exit 2; }
	t1=$(now)
	best_vsx=$(min "$(elapsed "$t0" "$t1")" "$best_vsx")
	i=$((i + 1))
done
echo "vsx:   best of $VSX_RUNS: $best_vsx s ($(wc -l <"$tmp/vsx.tsv") lines, $(wc -c <"$tmp/vsx.tsv") bytes)"

# OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE are set on this machine for old
# OpenBLAS builds and slow a current numpy: unset both for numpy's runs only
best_np=""
i=0
while [ "$i" -lt "$NUMPY_RUNS" ]; do
	line=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$PY" "$HERE/map_numpy.py" run \
		"$tmp/numpy.tsv" --samples "$NUMPY_SAMPLES" --block "$NUMPY_BLOCK") || { echo "bench: numpy reference failed" >&2; exit 2; }
	echo "numpy: run $((i + 1)): $line"
	total=$(echo "$line" | sed -n 's/.*total_s=\([0-9.]*\).*/\1/p')
	best_np=$(min "$total" "$best_np")
	i=$((i + 1))
done
echo "numpy: best of $NUMPY_RUNS: $best_np s (compute + np.savetxt, $NUMPY_SAMPLES samples per period)"

echo "check: vsx against numpy, relative tolerance $TOL"
"$PY" "$HERE/map_numpy.py" compare "$tmp/vsx.tsv" "$tmp/numpy.tsv" "$TOL" >"$tmp/check.txt"
agree=$?
sed 's/^/  /' "$tmp/check.txt"

ratio=$(awk -v a="$best_np" -v b="$best_vsx" 'BEGIN { printf "%.1f", a / b }')
echo "ratio numpy_time / vsx_time = $best_np / $best_vsx = $ratio (issue target: >= 20)"
if [ "$agree" -ne 0 ]; then
	echo "bench: the tables DISAGREE beyond $TOL (see above)"
	exit 1
fi
