#!/bin/sh
# Runs the command-line tests with every vsx call under valgrind (memcheck):
# tests/cli/*.sh get a wrapper script as their binary, which runs
#     valgrind --error-exitcode=1 --leak-check=full --show-leak-kinds=all ...
# with valgrind's report in a log file of its own per call, so that the
# tests' checks of stderr and exit status stay as they are. A call is clean
# when its log is empty: no memory error, no leak of any kind, not even
# still-reachable memory (so every FFTW plan is destroyed and the planner
# cleaned up at exit). Ends with one line 'N passed, M failed'.
# usage: scripts/valgrind-tests.sh VSX_BINARY   (B: the build directory)
set -u
vsx=${1:?usage: scripts/valgrind-tests.sh VSX_BINARY}
case $vsx in /*) ;; *) vsx=$(pwd)/$vsx ;; esac
B=${B:-build}
case $B in /*) ;; *) B=$(pwd)/$B ;; esac
if ! command -v valgrind >/dev/null 2>&1; then
	echo "valgrind: not installed (scripts/deps.sh test installs it)" >&2
	exit 1
fi
dir=$B/valgrind
rm -rf "$dir"
mkdir -p "$dir/logs"
wrap=$dir/vsx
cat >"$wrap" <<EOF
#!/bin/sh
exec valgrind -q --error-exitcode=1 --leak-check=full --show-leak-kinds=all \\
	--errors-for-leak-kinds=all --track-origins=yes --num-callers=30 \\
	--log-file='$dir/logs/vg.%p.log' '$vsx' "\$@"
EOF
chmod +x "$wrap"

pass=0
fail=0
for t in tests/cli/*.sh; do
	[ -e "$t" ] || continue
	name=$(basename "$t" .sh)
	# lib.sh runs its own helper tests when run by itself
	mkdir -p "$dir/logs.$name"
	rm -f "$dir"/logs/*.log
	log=$dir/$name.out
	sh "$t" "$wrap" >"$log" 2>&1
	rc=$?
	mv "$dir"/logs/*.log "$dir/logs.$name/" 2>/dev/null
	bad=$(find "$dir/logs.$name" -name '*.log' -size +0c | sort)
	calls=$(find "$dir/logs.$name" -name '*.log' | wc -l)
	if [ "$rc" -eq 0 ] && [ -z "$bad" ] && [ "$calls" -gt 0 ]; then
		pass=$((pass + 1))
		echo "ok   valgrind/$name ($calls calls)"
	else
		fail=$((fail + 1))
		echo "FAIL valgrind/$name (exit status $rc, $calls calls)"
		tail -20 "$log" | sed 's/^/    /'
		for f in $bad; do
			echo "    --- $f"
			head -60 "$f" | sed 's/^/    /'
		done
	fi
done
echo
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
