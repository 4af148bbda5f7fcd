#!/bin/sh
# Installs the Debian packages vsx needs when they are missing.
# test: also cmocka, tmux, mandoc, python3, rsvg-convert (librsvg2-bin);
# valgrind and clang with libFuzzer as optional packages.
# usage: scripts/deps.sh build|test|bench
set -eu
kind=${1:-build}

need=""
have_pc() { pkg-config --exists "$1" 2>/dev/null; }
command -v pkg-config >/dev/null 2>&1 || need="$need pkg-config"
command -v cc >/dev/null 2>&1 || need="$need gcc"
have_pc fftw3 || need="$need libfftw3-dev"
have_pc inih || need="$need libinih-dev"
have_pc nlopt || need="$need libnlopt-dev"
have_pc ncursesw || need="$need libncurses-dev"
if [ "$kind" = test ] || [ "$kind" = bench ]; then
	have_pc cmocka || need="$need libcmocka-dev"
	command -v tmux >/dev/null 2>&1 || need="$need tmux"
	command -v mandoc >/dev/null 2>&1 || need="$need mandoc"
	command -v python3 >/dev/null 2>&1 || need="$need python3"
	# rsvg-convert: tests/cli/plot.sh renders vsx plot's SVG with it
	command -v rsvg-convert >/dev/null 2>&1 || need="$need librsvg2-bin"
	# the .npy tests and the benchmarks load with numpy
	/usr/bin/python3 -c 'import numpy' 2>/dev/null || need="$need python3-numpy"
fi

# optional, for the test kind: valgrind (make valgrind), clang with
# libFuzzer (the fuzz step of make check); if they cannot be installed,
# this only warns and the fuzz step is skipped
want=""
fuzzer_links() {
	d=$(mktemp -d "${TMPDIR:-/tmp}/vsx-deps.XXXXXX") || return 1
	printf '%s\n' '#include <stddef.h>' '#include <stdint.h>' \
		'int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);' \
		'int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }' \
		>"$d/f.c"
	clang -fsanitize=fuzzer,address,undefined -o "$d/f" "$d/f.c" >/dev/null 2>&1
	r=$?
	rm -rf "$d"
	return $r
}
if [ "$kind" = test ]; then
	command -v valgrind >/dev/null 2>&1 || want="$want valgrind"
	if ! command -v clang >/dev/null 2>&1; then
		want="$want clang libclang-rt-14-dev"
	elif ! fuzzer_links; then
		# libFuzzer of the clang that is there
		v=$(clang -dumpversion 2>/dev/null | cut -d. -f1)
		want="$want libclang-rt-${v:-14}-dev"
	fi
fi
[ -z "$need$want" ] && exit 0

if [ "$(id -u)" = 0 ]; then
	SUDO=
elif command -v sudo >/dev/null 2>&1; then
	SUDO=sudo
else
	if [ -n "$want" ]; then
		echo "vsx: need root or sudo to install (optional, for make valgrind and fuzzing):$want" >&2
	fi
	[ -z "$need" ] && exit 0
	echo "vsx: need root or sudo to install:$need" >&2
	echo "vsx: run as root: apt-get install$need" >&2
	exit 1
fi
export DEBIAN_FRONTEND=noninteractive
echo "vsx: installing missing Debian packages:$need$want" >&2
$SUDO apt-get update -qq >&2 || true
if [ -n "$need" ]; then
	# shellcheck disable=SC2086
	$SUDO apt-get install -y -qq --no-install-recommends $need >&2
fi
# one at a time: a package this release lacks leaves the others installed
for p in $want; do
	$SUDO apt-get install -y -qq --no-install-recommends "$p" >&2 ||
		echo "vsx: could not install $p (make valgrind needs valgrind; without clang and libclang-rt the fuzz step is skipped)" >&2
done
