# The explorer sends nothing while nothing moves, and while the mode
# animation runs only the Modes pane's swinging rows (tests/tui/idle.py,
# in a pty of 200x60; python3 comes with scripts/deps.sh test).
. tests/common.sh

out=$(python3 tests/tui/idle.py "$VSX" 2>&1)
st=$?
printf '%s\n' "$out" | grep -v '^checks [0-9]*$'
NCHECK=$(printf '%s\n' "$out" | sed -n 's/^checks \([0-9]*\)$/\1/p')
NCHECK=${NCHECK:-0}
NFAIL=$(printf '%s\n' "$out" | grep -c '^FAIL')
if [ "$st" -ne 0 ] && [ "$NFAIL" -eq 0 ]; then
	fail "tests/tui/idle.py ended with status $st"
fi
finish
