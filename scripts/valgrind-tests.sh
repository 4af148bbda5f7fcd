#!/bin/sh
# Runs the command-line tests with every vsx call under valgrind (memcheck):
# each tests/cli/*.sh gets a wrapper program as its binary, which runs
#     valgrind --error-exitcode=1 --leak-check=full --show-leak-kinds=all ...
# with valgrind's report in a log file of its own per call, so that the
# tests' checks of stderr and exit status stay as they are. A call is clean
# when its log is empty: no memory error, no leak of any kind, not even
# still-reachable memory (so every FFTW plan is destroyed and the planner
# cleaned up at exit). The scripts run VALGRIND_JOBS at a time (default:
# the number of processors). VALGRIND_EVERY=N (default 1) runs only the
# first and then every Nth vsx call of each script under valgrind, the
# others directly: a sample that CI can afford. Ends with one line
# 'N passed, M failed'.
# usage: scripts/valgrind-tests.sh VSX_BINARY   (B: the build directory)
set -u
B=${B:-build}
case $B in /*) ;; *) B=$(pwd)/$B ;; esac
export B
dir=$B/valgrind

# --one VSX TEST: one test script, its result in $dir/NAME.result
if [ "${1:-}" = --one ]; then
	vsx=$2
	t=$3
	name=$(basename "$t" .sh)
	d=$dir/$name
	mkdir -p "$d/logs"
	every=${VALGRIND_EVERY:-1}
	# the wrapper is a small program, not a script: a test may read its
	# binary as data (a binary file for the preset reader)
	cat >"$d/wrap.c" <<EOF
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

int main(int argc, char **argv)
{
	const char *vsx = "$vsx", *count = "$d/count";
	long n = 0;
	FILE *f = fopen(count, "r");
	if (f) {
		if (fscanf(f, "%ld", &n) != 1)
			n = 0;
		fclose(f);
	}
	n++;
	f = fopen(count, "w");
	if (f) {
		fprintf(f, "%ld\\n", n);
		fclose(f);
	}
	char **av = calloc((size_t)argc + 16, sizeof *av);
	if (!av)
		return 125;
	int k = 0, vg = (n - 1) % $every == 0;
	if (vg) {
		av[k++] = "valgrind";
		av[k++] = "-q";
		av[k++] = "--error-exitcode=1";
		av[k++] = "--leak-check=full";
		av[k++] = "--show-leak-kinds=all";
		av[k++] = "--errors-for-leak-kinds=all";
		av[k++] = "--num-callers=30";
		av[k++] = "--log-file=$d/logs/vg.%p.log";
	}
	av[k++] = (char *)vsx;
	for (int i = 1; i < argc; i++)
		av[k++] = argv[i];
	if (vg)
		execvp("valgrind", av);
	else
		execv(vsx, av);
	perror(av[0]);
	return 126;
}
EOF
	cc -O1 -o "$d/vsx" "$d/wrap.c" || exit 1
	start=$(date +%s)
	sh "$t" "$d/vsx" >"$d/out" 2>&1
	rc=$?
	secs=$(($(date +%s) - start))
	bad=$(find "$d/logs" -type f -name '*.log' -size +0c | sort)
	calls=$(find "$d/logs" -type f -name '*.log' | wc -l)
	all=$(cat "$d/count" 2>/dev/null || echo 0)
	{
		if [ "$rc" -eq 0 ] && [ -z "$bad" ] && [ "$calls" -gt 0 ]; then
			echo "ok   valgrind/$name ($calls of $all calls, ${secs}s)"
		else
			echo "FAIL valgrind/$name (exit status $rc, $calls of $all calls, ${secs}s)"
			tail -20 "$d/out" | sed 's/^/    /'
			for f in $bad; do
				echo "    --- $f"
				head -60 "$f" | sed 's/^/    /'
			done
		fi
	} >"$dir/$name.result"
	exit 0
fi

vsx=${1:?usage: scripts/valgrind-tests.sh VSX_BINARY}
case $vsx in /*) ;; *) vsx=$(pwd)/$vsx ;; esac
if ! command -v valgrind >/dev/null 2>&1; then
	echo "valgrind: not installed (scripts/deps.sh test installs it)" >&2
	exit 1
fi
jobs=${VALGRIND_JOBS:-$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 2)}
rm -rf "$dir"
mkdir -p "$dir"
# lib.sh, run by itself, tests its own helpers
ls -S tests/cli/*.sh | xargs -P "$jobs" -n 1 sh "$0" --one "$vsx"
pass=0
fail=0
for t in tests/cli/*.sh; do
	r=$dir/$(basename "$t" .sh).result
	if [ -f "$r" ] && head -n 1 "$r" | grep -q '^ok '; then
		pass=$((pass + 1))
	else
		fail=$((fail + 1))
	fi
	cat "$r" 2>/dev/null || echo "FAIL valgrind/$(basename "$t" .sh) (no result)"
done
echo
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
