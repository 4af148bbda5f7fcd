# What tests/cli/lib.sh and tests/tui/lib.sh share; sourced by both.
# Takes the vsx binary from $1 (made absolute), keeps the check counts.

VSX=${1:-}
if [ -z "$VSX" ]; then
	echo "usage: sh $0 VSX_BINARY" >&2
	exit 2
fi
case $VSX in
/*) ;;
*) VSX=$(pwd)/$VSX ;;
esac
if [ ! -x "$VSX" ]; then
	echo "$0: no executable vsx at $VSX" >&2
	exit 2
fi
NCHECK=0
NFAIL=0

fail() {
	NFAIL=$((NFAIL + 1))
	echo "FAIL: $*"
}

# finish: last line of every script
finish() {
	echo "$(basename "$0" .sh): $NCHECK checks, $NFAIL failed"
	[ "$NFAIL" -eq 0 ]
	exit $?
}

# expect_fails N DESC COMMAND...: COMMAND (a helper) records N failures;
# for the libraries' tests of their own helpers
expect_fails() {
	x_n=$1
	x_desc=$2
	shift 2
	x_got=$(NFAIL=0; "$@" >/dev/null; echo "$NFAIL")
	NCHECK=$((NCHECK + 1))
	[ "$x_got" = "$x_n" ] || { NFAIL=$((NFAIL + 1)); echo "FAIL: lib.sh: $x_desc: $x_got failures, want $x_n"; }
}
