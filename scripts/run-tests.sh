#!/bin/sh
# Runs every test of `make check` and closes with one summary line.
# usage: scripts/run-tests.sh UNIT_BINARY...
# VSX_TESTS=unit (make unit): the unit tests only
set -u
pass=0
fail=0
failed=""
# verdict NAME STATUS SECONDS LOG: counts and prints one test's result
verdict() {
	if [ "$2" = 0 ]; then
		pass=$((pass + 1))
		echo "ok   $1 ($3 s)"
	else
		fail=$((fail + 1))
		failed="$failed $1"
		echo "FAIL $1 ($3 s)"
		sed 's/^/    /' "$4" | tail -40
	fi
}
run() {
	name=$1
	shift
	log="$B/test-logs/$(echo "$name" | tr / _).log"
	t0=$(date +%s)
	"$@" >"$log" 2>&1
	verdict "$name" $? $(($(date +%s) - t0)) "$log"
}
B=${B:-build}
mkdir -p "$B/test-logs"
for t in "$@"; do
	run "unit/$(basename "$t")" "$t"
done
if [ "${VSX_TESTS:-all}" = unit ]; then
	echo
	echo "$pass passed, $fail failed"
	[ "$fail" -eq 0 ]
	exit
fi
# the command-line tests in two lanes at once (no terminal, each in its
# own temporary directory; the largest files, the longest tests, dealt
# out in turn) and beside them the explorer's, one after the other in a
# third lane (their tmux sessions mostly wait on the screen); all
# reported in order
# name FILE: tests/cli/x.sh -> cli/x
name() { n=${1%.sh}; echo "${n#tests/}"; }
logof() { echo "$B/test-logs/$(name "$1" | tr / _).log"; }
lane() {
	for t in "$@"; do
		log=$(logof "$t")
		date +%s >"$log.t0"
		sh "$t" "$B/vsx" >"$log" 2>&1
		echo $? >"$log.rc"
	done
}
report() {
	log=$(logof "$1")
	[ -f "$log.rc" ] || echo 1 >"$log.rc"
	secs=$(($(date -r "$log.rc" +%s) - $(cat "$log.t0" 2>/dev/null || date +%s)))
	verdict "$(name "$1")" "$(cat "$log.rc")" "$secs" "$log"
	rm -f "$log.rc" "$log.t0"
}
one="" two="" k=0
for t in $(ls -S tests/cli/*.sh 2>/dev/null); do
	if [ $((k % 2)) = 0 ]; then one="$one $t"; else two="$two $t"; fi
	k=$((k + 1))
done
tui=$(ls tests/tui/*.sh 2>/dev/null)
# shellcheck disable=SC2086 # the lists are words
lane $one &
# shellcheck disable=SC2086
lane $two &
# shellcheck disable=SC2086
lane $tui &
wait
for t in tests/cli/*.sh $tui; do
	[ -e "$t" ] || continue
	report "$t" # lib.sh, run by itself, tests its own helpers
done
if [ -f man/vsx.1 ]; then
	run man-lint sh -c 'out=$(mandoc -Tlint -W warning man/vsx.1 2>&1); echo "$out"; [ -z "$out" ]'
fi
# fuzzing: FUZZ_TIME seconds per harness of tests/fuzz (0: none)
skip=0
FUZZ_TIME=${FUZZ_TIME:-5}
if [ "$FUZZ_TIME" != 0 ] && [ -n "$(ls tests/fuzz/fuzz_*.c 2>/dev/null)" ]; then
	B=$B sh scripts/fuzz.sh build >"$B/test-logs/fuzz-build.log" 2>&1
	st=$?
	if [ "$st" -eq 77 ]; then
		skip=$((skip + 1))
		echo "skip fuzz: $(sed -n "s/^fuzz: skipped: //p" "$B/test-logs/fuzz-build.log" | head -n 1)"
	elif [ "$st" -ne 0 ]; then
		fail=$((fail + 1))
		echo "FAIL fuzz-build"
		sed 's/^/    /' "$B/test-logs/fuzz-build.log" | tail -40
	else
		for f in tests/fuzz/fuzz_*.c; do
			n=${f##*/fuzz_}
			n=${n%.c}
			run "fuzz/$n" sh scripts/fuzz.sh run "$n" "$FUZZ_TIME"
		done
	fi
fi
# make asan: any report the sanitizers wrote fails the run
if [ -n "${SANITIZER_LOG_DIR:-}" ]; then
	run sanitizer-logs sh -c 'for f in "$1"/*; do [ -f "$f" ] || continue; echo "--- $f"; head -60 "$f"; bad=1; done; [ -z "${bad:-}" ]' sh "$SANITIZER_LOG_DIR"
fi
echo
if [ "$skip" -gt 0 ]; then
	echo "$pass passed, $fail failed, $skip skipped"
else
	echo "$pass passed, $fail failed"
fi
[ "$fail" -eq 0 ]
