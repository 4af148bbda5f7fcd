#!/bin/sh
# Runs every test of `make check` and closes with one summary line.
# usage: scripts/run-tests.sh UNIT_BINARY...
set -u
pass=0
fail=0
failed=""
run() {
	name=$1
	shift
	log="$B/test-logs/$(echo "$name" | tr / _).log"
	if "$@" >"$log" 2>&1; then
		pass=$((pass + 1))
		echo "ok   $name"
	else
		fail=$((fail + 1))
		failed="$failed $name"
		echo "FAIL $name"
		sed 's/^/    /' "$log" | tail -40
	fi
}
B=${B:-build}
mkdir -p "$B/test-logs"
for t in "$@"; do
	run "unit/$(basename "$t")" "$t"
done
for t in tests/cli/*.sh tests/tui/*.sh; do
	[ -e "$t" ] || continue
	case $(basename "$t") in lib*) continue ;; esac
	run "cli/$(basename "$t" .sh)" sh "$t" "$B/vsx"
done
if [ -f man/vsx.1 ]; then
	run man-lint sh -c 'out=$(mandoc -Tlint -W warning man/vsx.1 2>&1); echo "$out"; [ -z "$out" ]'
fi
echo
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
