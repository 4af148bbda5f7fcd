# The explorer's first screen at 80x24 and 120x40, in a UTF-8 locale
# (braille plots) and in LANG=C and on a vt100 (plain ASCII), colour and
# NO_COLOR; the readout on the paper's default equals vsx report's.
. tests/tui/lib.sh

BRAILLE=$(printf '\342[\240\241\242\243]') # UTF-8 lead bytes of U+2800..U+28FF

# first_screen NAME DESC: what every first screen shows
first_screen() {
	see "$1" "$2: header" " vsx  [sea] pea  sopea  sipea  siopea " || return
	see_re "$1" "$2: header switches" 'gravity on  inertia on  \? help *$'
	see_re "$1" "$2: pane tabs" "1 Bode +2 Modes +3 Power +4 Map +5 Laws +6 Drive +7 Time *$"
	see "$1" "$2: the Bode pane" "magnitude"
	slider_is "$1" "$2: k_s slider, selected" k_s "50 Nm/rad"
	see_re "$1" "$2: k_s slider selected" '^> k_s '
	slider_is "$1" "$2: frequency slider" freq_hz "2.5 Hz"
	slider_is "$1" "$2: amplitude slider" amp_deg "10 deg"
	status_is "$1" "$2: status line" '^paper default: SEA, 50 Nm/rad, 2.5 Hz; \? lists the keys *$'
	readout_is "$1" "$2: readout"
}

# ascii NAME DESC: no byte >= 0x80 on the screen
ascii() {
	NCHECK=$((NCHECK + 1))
	a_n=$(LC_ALL=C tr -d '\000-\177' <"$T/screen" | wc -c)
	[ "$a_n" -eq 0 ] || { fail "$2: $a_n bytes >= 0x80 on an ASCII screen"; dump; }
}

# braille NAME DESC: braille cells on the screen
braille() {
	NCHECK=$((NCHECK + 1))
	LC_ALL=C grep -q "$BRAILLE" "$T/screen" || { fail "$2: no braille (U+28xx) on the screen"; dump; }
}

i=0
for size in 80x24 120x40; do
	for lang in C.UTF-8 C; do
		i=$((i + 1))
		d="$size LANG=$lang TERM=xterm-256color"
		start s$i "$size" "$lang" xterm-256color
		first_screen s$i "$d"
		screen s$i
		NCHECK=$((NCHECK + 1))
		[ "$(wc -l <"$T/screen")" -eq "${size#*x}" ] || fail "$d: capture has $(wc -l <"$T/screen") rows"
		if [ "$lang" = C ]; then
			ascii s$i "$d"
		else
			braille s$i "$d"
			NCHECK=$((NCHECK + 1))
			grep -q '│' "$T/screen" || fail "$d: no box-drawing divider │ in UTF-8"
		fi
		keys s$i q
		exited s$i "$d: q" 0
	done
done

# a vt100 in a UTF-8 locale: ASCII all the same
d="80x24 LANG=C.UTF-8 TERM=vt100"
start vt 80x24 C.UTF-8 vt100
first_screen vt "$d"
screen vt
ascii vt "$d"
keys vt q
exited vt "$d: q" 0

# screen-256color (tmux's and screen's own TERM): braille and the usual screen
d="80x24 LANG=C.UTF-8 TERM=screen-256color"
start sc 80x24 C.UTF-8 screen-256color
first_screen sc "$d"
keys sc q
exited sc "$d: q" 0

# colour on xterm-256color, none with NO_COLOR set or on a vt100
# (capture-pane -e: SGR 30-37 / 38 foreground colours)
colours() {
	tm capture-pane -p -e -t "=$1:" | grep -c "$(printf '\033')\[\(3[0-8]\|[0-9;]*;3[0-8]\)m"
}
start col 80x24 C.UTF-8 xterm-256color
PRE='NO_COLOR=1; export NO_COLOR' start nocol 80x24 C.UTF-8 xterm-256color
start vtcol 80x24 C vt100
for s in col nocol vtcol; do wait_for $s "tau_rms"; done
NCHECK=$((NCHECK + 1))
[ "$(colours col)" -gt 0 ] || fail "xterm-256color: no colour on the screen"
NCHECK=$((NCHECK + 1))
[ "$(colours nocol)" -eq 0 ] || fail "NO_COLOR=1: $(colours nocol) rows with colour"
NCHECK=$((NCHECK + 1))
[ "$(colours vtcol)" -eq 0 ] || fail "TERM=vt100: $(colours vtcol) rows with colour"
see nocol "NO_COLOR=1: still a full screen" "tau_rms"
for s in col nocol vtcol; do
	keys $s q
	exited $s "$s: q" 0
done

# the 80-column readout fits: the first line ends in the natural law's
# value, the second in the drive's state, as vsx report's drive_ok says
case $("$VSX" report | awk -F '\t' '$1 == "drive_ok" { print $2 }') in
1) state="drive ok" ;;
0) state="over limit" ;;
*) state=unknown ;;
esac
start fit 80x24 C.UTF-8 xterm-256color
see_re fit "80x24: the readout's first line is not cut at the right edge" \
	'^ *f_n .* k_s,n [0-9.]+( Nm/rad)? *$'
see_re fit "80x24: the readout's second line is not cut at the right edge" \
	"^ *P_avg .* I_peak [0-9.]+ A +$state *\$"
keys fit q

finish
