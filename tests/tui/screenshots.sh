# The README's screenshots of the explorer are its screen today: each
# indented block after the sentence that names its size, locale and keys
# is the capture of vsx started so, line for line (trailing blanks
# aside). A change of the screen makes this fail until the screenshot is
# retaken (the same keys, capture-pane, indented by four).
. tests/tui/lib.sh

X=xterm-256color

# block INTRO: the README's indented block after the line starting INTRO,
# without its indentation
block() {
	awk -v intro="$1" '
	!found && index($0, intro) == 1 { found = 1; next }
	found == 1 && /^    / { in_block = 1; sub(/^    /, ""); sub(/[ \t]+$/, ""); print; next }
	found == 1 && in_block { exit }' README.md
}

same_screen() {
	sed -e 's/[[:space:]]*$//' "$T/screen" | cmp -s - "$T/want"
}

# case NAME WxH LANG INTRO KEYS...: vsx at that size and locale, the keys
# sent one by one, against the block after INTRO
shot() {
	c_name=$1
	c_size=$2
	c_lang=$3
	c_intro=$4
	shift 4
	block "$c_intro" >"$T/want"
	NCHECK=$((NCHECK + 1))
	if [ ! -s "$T/want" ]; then
		fail "README: no screenshot after '$c_intro'"
		return
	fi
	start "$c_name" "$c_size" "$c_lang" $X
	wait_for "$c_name" "tau_rms"
	for k; do
		keys "$c_name" "$k"
		sleep 0.3
	done
	# the map computes on a worker: wait for the screen to settle on it
	if ! poll "$c_name" "$POLL" same_screen; then
		fail "README's screenshot after '$c_intro' is not the screen today (retake it):"
		sed -e 's/[[:space:]]*$//' "$T/screen" | diff "$T/want" - | head -n 20 | sed 's/^/    | /'
	fi
	stop "$c_name"
}

shot a 100x30 C.UTF-8 'This is `vsx` in a 100x30 terminal'
shot b 80x24 C 'The same screen with the Map pane' 4
shot c 100x30 C.UTF-8 'The SEA pinned and the PEA live' P Tab Right Tab 3
finish
