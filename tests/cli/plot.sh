# vsx plot: every picture at the requested size, ASCII with --ascii,
# braille in a UTF-8 locale, no colour codes off a terminal, the same
# numbers as report in the pictures' text, errors
. tests/cli/lib.sh

for kind in bode modes power map laws spectrum; do
	for size in 80x24 40x12 132x50; do
		w=${size%x*}
		h=${size#*x}
		if ok plot "$kind" --ascii --width "$w" --height "$h"; then
			NCHECK=$((NCHECK + 1))
			lines=$(wc -l <"$T/out")
			[ "$lines" -le "$h" ] || fail "plot $kind $size: $lines lines, at most $h"
			NCHECK=$((NCHECK + 1))
			wide=$(awk -v w="$w" 'length($0) > w' "$T/out" | wc -l)
			[ "$wide" -eq 0 ] || fail "plot $kind $size: $wide lines wider than $w"
			NCHECK=$((NCHECK + 1))
			LC_ALL=C grep -q '[^ -~]' "$T/out" && fail "plot $kind --ascii: bytes outside printable ASCII"
			NCHECK=$((NCHECK + 1))
			[ "$(grep -c '[^ ]' "$T/out")" -ge $((h < 24 ? h / 3 : 8)) ] ||
				fail "plot $kind $size: nearly empty"
		fi
	done
done

# braille in UTF-8, ASCII under LANG=C without --ascii
NCHECK=$((NCHECK + 1))
LC_ALL=C.UTF-8 "$VSX" plot bode --width 80 --height 24 >"$T/u8" 2>/dev/null
# braille cells are U+2800..U+28FF: bytes e2 a0..a3 ..
LC_ALL=C grep -q "$(printf '\342')[$(printf '\240-\243')]" "$T/u8" ||
	fail "plot bode in C.UTF-8: no braille cells"
NCHECK=$((NCHECK + 1))
LC_ALL=C "$VSX" plot bode --width 80 --height 24 >"$T/c" 2>/dev/null
LC_ALL=C grep -q '[^ -~]' "$T/c" && fail "plot bode under LC_ALL=C: non-ASCII output"

# colour only when asked (stdout is a file here)
NCHECK=$((NCHECK + 1))
grep -q "$(printf '\033')" "$T/c" && fail "plot to a file: ANSI escapes without --color"
ok plot bode --ascii --color --width 80 --height 24 &&
	{ NCHECK=$((NCHECK + 1)); grep -q "$(printf '\033')\[" "$T/out" || fail "plot --color: no ANSI colour"; }

# the modes picture states the report's f_n1 and u1 (4 significant digits)
ok report && cp "$T/out" "$T/rep"
ok plot modes --ascii --width 100 --height 24
want=$(awk '$1 == "f_n1_hz" { printf "%.4g", $2 }' "$T/rep")
is "plot modes shows f_n1 of report" "$(grep -o "mode 1 [0-9.]* Hz" "$T/out" | awk '{ print $3 }')" "$want"
want=$(awk '$1 == "u1" { printf "%.4g", $2 }' "$T/rep")
is "plot modes shows u1 of report" "$(grep -o 'u1=\[[-0-9.]*' "$T/out" | cut -d'[' -f2)" "$want"

# a preset and -s apply as for report
ok plot laws presets/fig9b-pea.preset --ascii --width 80 --height 20 &&
	{ NCHECK=$((NCHECK + 1)); grep -q 'k_p \[Nm/rad\]' "$T/out" || fail "plot laws fig9b: x axis is not k_p"; }
ok plot power -s topology=sipea --key k_pi --ascii --width 80 --height 30 &&
	{ NCHECK=$((NCHECK + 1)); grep -q 'over k_pi' "$T/out" || fail "plot power --key k_pi: no k_pi title"; }

# errors
err 2 "unknown picture 'frob'" plot frob
err 2 "name a picture" plot
err 2 "--width must be a whole number" plot bode --width 0
err 2 "k_pi has no effect on topology sea" plot laws --key k_pi
err 2 "unknown key 'k_x'" plot bode -s k_x=1

finish
