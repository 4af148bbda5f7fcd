#!/bin/sh
# Installs the Debian packages vsx needs when they are missing.
# usage: scripts/deps.sh build|test|bench
set -eu
kind=${1:-build}

need=""
have_pc() { pkg-config --exists "$1" 2>/dev/null; }
command -v pkg-config >/dev/null 2>&1 || need="$need pkg-config"
command -v cc >/dev/null 2>&1 || need="$need gcc"
have_pc fftw3 || need="$need libfftw3-dev"
have_pc inih || need="$need libinih-dev"
have_pc ncursesw || need="$need libncurses-dev"
if [ "$kind" = test ] || [ "$kind" = bench ]; then
	have_pc cmocka || need="$need libcmocka-dev"
	command -v tmux >/dev/null 2>&1 || need="$need tmux"
	command -v mandoc >/dev/null 2>&1 || need="$need mandoc"
	command -v python3 >/dev/null 2>&1 || need="$need python3"
fi
if [ "$kind" = bench ]; then
	/usr/bin/python3 -c 'import numpy' 2>/dev/null || need="$need python3-numpy"
fi
[ -z "$need" ] && exit 0

echo "vsx: installing missing Debian packages:$need" >&2
if [ "$(id -u)" = 0 ]; then
	SUDO=
elif command -v sudo >/dev/null 2>&1; then
	SUDO=sudo
else
	echo "vsx: need root or sudo to install:$need" >&2
	echo "vsx: run as root: apt-get install$need" >&2
	exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >&2 || true
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $need >&2
