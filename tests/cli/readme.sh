# The README's worked examples are true: every indented block that starts
# with "$ vsx" is run as written (in a scratch folder with the shipped
# presets and this vsx on PATH) and must print exactly the lines shown
# under its commands ("..." as the last line: and more). Blocks that name
# the user's own files (~/) are left out.
. tests/cli/lib.sh

mkdir -p "$T/bin" "$T/run"
ln -s "$VSX" "$T/bin/vsx"
ln -s "$(pwd)/presets" "$T/run/presets"

# block files: $T/blocks/N.cmd (the commands) and N.want (the lines shown)
mkdir -p "$T/blocks"
awk -v dir="$T/blocks" '
	function flush() { if (n) { close(cmd); close(want) } n = 0 }
	/^    \$ / {
		if (!n) {
			nb++
			cmd = dir "/" nb ".cmd"
			want = dir "/" nb ".want"
			printf "" > want
			n = 1
		}
		print substr($0, 7) > cmd
		next
	}
	n && /^    / { print substr($0, 5) > want; next }
	{ flush() }
	END { flush() }
' README.md

nblocks=0
for c in "$T"/blocks/*.cmd; do
	[ -e "$c" ] || continue
	grep -q '^vsx ' "$c" || continue
	grep -q '~/' "$c" && continue
	nblocks=$((nblocks + 1))
	w=${c%.cmd}.want
	(cd "$T/run" && PATH="$T/bin:$PATH" LC_ALL=C sh "$c") >"$T/got" 2>&1
	# a last line "..." stands for the rest of the output
	if [ "$(tail -n 1 "$w")" = "..." ]; then
		n=$(($(wc -l <"$w") - 1))
		head -n "$n" "$w" >"$w.head"
		mv "$w.head" "$w"
		head -n "$n" "$T/got" >"$T/got.head"
		mv "$T/got.head" "$T/got"
	fi
	NCHECK=$((NCHECK + 1))
	if ! diff "$w" "$T/got" >"$T/diff"; then
		fail "README: '$(head -n 1 "$c")' prints otherwise than the README shows:"
		head -n 20 "$T/diff" | sed 's/^/    /'
	fi
done
NCHECK=$((NCHECK + 1))
[ "$nblocks" -ge 10 ] || fail "README: only $nblocks example blocks found"

finish
