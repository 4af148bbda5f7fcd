# Presets in the explorer: `o` lists the shipped and the user's presets
# and opens one, `s` saves the state under $XDG_CONFIG_HOME/vsx/presets
# (or ~/.config when that is empty), and vsx report reads the saved file
# back as the parameters shown; `vsx PRESET` starts on a preset, given by
# its path or its name. A name or typed value over its limit is refused
# naming it; a save over a link (dangling or not) asks and writes where
# the link leads; a value a preset cannot carry is refused with the reason.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color
PDIR=$XDG_CONFIG_HOME/vsx/presets

# shown_is NAME DESC KEY REPORT: the slider KEY shows the report's value
# (as the slider prints it, 6 significant digits)
shown_is() {
	w=$(awk -F '	' -v k="$3" '$1 == k { printf "%.6g", $2 }' "$4")
	NCHECK=$((NCHECK + 1))
	if [ -z "$w" ]; then
		fail "$2: the report has no $3"
		return
	fi
	grep -qE "^(> |  )$3 +$w " "$T/screen" ||
		{ fail "$2: the slider $3 does not show $w (vsx report)"; dump; }
}

# --- open ---------------------------------------------------------------------
start o 80x24 $U $X
wait_for o "tau_rms"
# leave the default first: pea, k_p 100
keys o Tab Right Tab L
slider_is o "pea, k_p L: 100" k_p "100 Nm/rad"
keys o o
see o "o: the preset list" "Open a preset"
see o "o: lists presets/default" "presets/default "
see o "o: lists presets/fig6a-sea" "presets/fig6a-sea "
see o "o: lists presets/fig9b-pea" "presets/fig9b-pea "
see_re o "o: the first entry is selected" '^ *> presets/'
NCHECK=$((NCHECK + 1))
select_entry o presets/fig6a-sea || { fail "o: cannot select presets/fig6a-sea"; dump; }
keys o Enter
status_is o "Enter: opened" '^opened presets/fig6a-sea'
see o "Enter: sea again" "[sea]"
slider_is o "fig6a-sea: k_s" k_s "50 Nm/rad"
readout_is o "fig6a-sea: readout" presets/fig6a-sea.preset
# Esc leaves the list without opening
keys o o
see o "o again: the list" "Open a preset"
keys o Down Down Escape
unseen o "Esc: the list is gone" "Open a preset"
see o "Esc: still sea" "[sea]"
readout_is o "Esc: readout unchanged" presets/fig6a-sea.preset
# u undoes the open
keys o u
see o "u after opening: pea again" "[pea]"
slider_is o "u after opening: k_p 100" k_p "100 Nm/rad"
keys o q
exited o "q" 0

# --- save ---------------------------------------------------------------------
start s 80x24 $U $X
wait_for s "tau_rms"
# sopea, k_s 123.25, k_po 100, 2.48 Hz, gravity off
keys s Tab Right Right Tab
see s "sopea" "[sopea]"
keys s = C-u
text s 123.25
keys s Enter Down L Down Left g
slider_is s "k_s typed" k_s "123.25 Nm/rad"
slider_is s "k_po L" k_po "100 Nm/rad"
slider_is s "freq_hz Left" freq_hz "2.48 Hz"
see s "g: gravity off" "gravity off"
keys s s
status_is s "s: asks for a name" '^save preset as: _'
text s mine
status_is s "typing the name" '^save preset as: mine_'
keys s Enter
status_is s "Enter: saved, with the path" "^saved $PDIR/mine\.preset"
NCHECK=$((NCHECK + 1))
[ -f "$PDIR/mine.preset" ] || fail "s mine Enter: no $PDIR/mine.preset"
NCHECK=$((NCHECK + 1))
left=
for f in "$PDIR"/* "$PDIR"/.[!.]*; do
	[ -e "$f" ] || continue
	case $f in *.preset) ;; *) left="$left ${f##*/}" ;; esac
done
[ -z "$left" ] || fail "saving left other files in $PDIR:$left"
screen s
cp "$T/screen" "$T/saved-screen"
NCHECK=$((NCHECK + 1))
if "$VSX" report "$PDIR/mine.preset" >"$T/mine" 2>"$T/err"; then
	is_topo=$(awk -F '	' '$1 == "topology" { print $2 }' "$T/mine")
	[ "$is_topo" = sopea ] || fail "vsx report mine.preset: topology '$is_topo', the screen shows [sopea]"
	for k in k_s k_po freq_hz amp_deg; do
		shown_is s "mine.preset" $k "$T/mine"
	done
	NCHECK=$((NCHECK + 1))
	grep -qE '^gravity *= *off' "$PDIR/mine.preset" || fail "mine.preset: no 'gravity = off'"
	readout_is s "the readout is vsx report mine.preset" "$PDIR/mine.preset"
else
	fail "vsx report $PDIR/mine.preset: $(head -c 200 "$T/err")"
fi
# the same name again asks first, Enter replaces
keys s Right s
text s mine
keys s Enter
status_is s "s mine again: asks before replacing" 'mine(\.preset)? exists'
keys s Enter
status_is s "Enter: replaced" "^saved $PDIR/mine\.preset"
NCHECK=$((NCHECK + 1))
grep -qE '^freq_hz *= *2\.5' "$PDIR/mine.preset" || fail "replaced mine.preset: freq_hz is not 2.5"
# names that are not file names are refused
keys s s
text s ../evil
keys s Enter
status_is s "s ../evil: refused, the name kept in the prompt" '^save preset as: \.\./evil_ +\(not saved'
NCHECK=$((NCHECK + 1))
[ ! -e "$XDG_CONFIG_HOME/vsx/evil.preset" ] || fail "s ../evil wrote $XDG_CONFIG_HOME/vsx/evil.preset"
keys s C-u
text s x
keys s Escape
status_is s "s x Esc: cancelled" '^cancelled'
NCHECK=$((NCHECK + 1))
[ ! -e "$PDIR/x.preset" ] || fail "s x Esc saved x.preset"
keys s q
exited s "q" 0

# --- the saved preset: listed by o, opened, and as vsx PRESET ---------------
start l 80x24 $U $X
wait_for l "tau_rms"
keys l o
see_re l "o: lists the user's preset mine, its description the saved state (2.5 Hz since the second save)" \
	'^ *(> )?mine +mine: sopea k_s=123\.25 k_po=100 2\.5 Hz g off'
NCHECK=$((NCHECK + 1))
select_entry l mine || { fail "o: cannot select mine"; dump; }
keys l Enter
status_is l "Enter on mine: opened" '^opened mine'
see l "mine: sopea" "[sopea]"
readout_is l "mine opened: readout" "$PDIR/mine.preset"
keys l q
exited l "q" 0

start a 80x24 $U $X "$PDIR/mine.preset"
status_is a "vsx mine.preset: loaded" "^loaded $PDIR/mine\.preset"
see a "vsx mine.preset: sopea" "[sopea]"
slider_is a "vsx mine.preset: k_s" k_s "123.25 Nm/rad"
slider_is a "vsx mine.preset: k_po" k_po "100 Nm/rad"
readout_is a "vsx mine.preset: readout" "$PDIR/mine.preset"
keys a q
exited a "q" 0

start f 80x24 $U $X presets/fig4-sipea.preset
see f "vsx presets/fig4-sipea.preset: sipea" "[sipea]"
readout_is f "vsx presets/fig4-sipea.preset: readout" presets/fig4-sipea.preset
keys f q
exited f "q" 0

# a preset by name, from the search path: presets/ here, the user's first
start n 80x24 $U $X fig4-sipea
see n "vsx fig4-sipea: sipea" "[sipea]"
readout_is n "vsx fig4-sipea: readout" presets/fig4-sipea.preset
keys n q
exited n "q" 0
start m 80x24 $U $X mine
see m "vsx mine (the user's): sopea" "[sopea]"
readout_is m "vsx mine: readout" "$PDIR/mine.preset"
keys m q
exited m "q" 0

# --- XDG_CONFIG_HOME empty: ~/.config -----------------------------------------
PRE='XDG_CONFIG_HOME=; export XDG_CONFIG_HOME' start e 80x24 $U $X
wait_for e "tau_rms"
keys e Right s
text e other
keys e Enter
status_is e "XDG_CONFIG_HOME empty: saved under ~/.config" "^saved $HOME/\.config/vsx/presets/other\.preset"
NCHECK=$((NCHECK + 1))
[ -f "$HOME/.config/vsx/presets/other.preset" ] || fail "XDG_CONFIG_HOME empty: no ~/.config/vsx/presets/other.preset"
NCHECK=$((NCHECK + 1))
grep -qE '^k_s *= *55' "$HOME/.config/vsx/presets/other.preset" 2>/dev/null ||
	fail "other.preset: no k_s = 55"
keys e q
exited e "q" 0

# --- a preset folder with a path of some 800 characters: saved, listed,
# opened as the file it is (the list cut such paths at 700 once)
DEEP=$T/deep/$(printf '%0250d' 0 | tr 0 d)/$(printf '%0250d' 0 | tr 0 e)/$(printf '%0250d' 0 | tr 0 f)
mkdir -p "$DEEP"
PRE="XDG_CONFIG_HOME='$DEEP'; export XDG_CONFIG_HOME" start d 200x30 $U $X
wait_for d "tau_rms"
keys d Right s
text d deep
keys d Enter
status_is d "a deep folder: saved" "^saved $T/deep/d"
NCHECK=$((NCHECK + 1))
[ -f "$DEEP/vsx/presets/deep.preset" ] || fail "a deep folder: no deep.preset in it"
keys d Left o
see d "a deep folder: the list" "Open a preset"
NCHECK=$((NCHECK + 1))
select_entry d deep || { fail "a deep folder: cannot select deep"; dump; }
keys d Enter
status_is d "a deep folder: opened" '^opened deep: deep: sea k_s=55 2\.5 Hz, saved from the vsx explorer'
slider_is d "a deep folder: k_s as saved" k_s "55 Nm/rad"
keys d q
exited d "q" 0

# --- lengths: a name over its limit, a value over the prompt's --------------
# refused with the limit named, never cut to fit
N64=$(printf '%064d' 0 | tr 0 n)
start n 120x30 $U $X
wait_for n "tau_rms"
# a refused name stays in the prompt, to be mended
start w 250x30 $U $X
wait_for w "tau_rms"
keys w s
text w "$N64$N64${N64}abc"
keys w Enter
status_is w "s with 195 characters (past the prompt's 127): refused, counted, kept" \
	"^save preset as: ${N64}n{63}\\.\\.\\. \\(68 more\\)_ +\\(not saved: a name of at most 64 characters please, got 195\\)"
keys w Escape q
exited w "q" 0
keys n s
text n "${N64}x"
keys n Enter
status_is n "s with 65 characters: refused, the limit named, the name kept" \
	"^save preset as: ${N64}x_ +\\(not saved: a name of at most 64"
NCHECK=$((NCHECK + 1))
[ -z "$(ls "$PDIR" | grep '^nnnnnnnn')" ] || fail "a name over the limit saved: $(ls "$PDIR")"
keys n BSpace Enter
status_is n "BSpace Enter: the 64 characters kept saved" "^saved $PDIR/$N64\\.preset"
keys n s
text n "my name"
keys n Enter
status_is n "a blank in the name: refused, the name kept" \
	'^save preset as: my name_ +\(not saved: a name of letters, digits, - _ \. please\)'
keys n BSpace BSpace BSpace BSpace BSpace
text n "_name"
keys n Enter
status_is n "mended: saved" "^saved $PDIR/my_name\\.preset"
# an exact value of 130 digits: refused, not read as its first 127
keys n = C-u
text n "$(printf '1%0129d' 0)"
keys n Enter
status_is n "= with 130 characters: refused, the limit named" \
	'^k_s: not set: a value of at most 127 characters please, got 130'
slider_is n "= with 130 characters: k_s unchanged" k_s "50 Nm/rad"
keys n q
exited n "q" 0

# --- links: a save asks first and replaces the file a link leads to ---------
mkdir -p "$T/elsewhere"
cp presets/fig4-sipea.preset "$T/elsewhere/linked.preset"
ln -s "$T/elsewhere/linked.preset" "$PDIR/viaLink.preset"
ln -s ../nowhere/dangling.preset "$PDIR/dangling.preset"
mkdir -p "$XDG_CONFIG_HOME/vsx/nowhere"
start k 200x30 $U $X
wait_for k "tau_rms"
keys k Right s
text k viaLink
keys k Enter
status_is k "s over a link: asks, naming where it leads" \
	"^viaLink\.preset exists, a link to $T/elsewhere/linked\.preset: Enter replaces that file"
keys k Enter
status_is k "Enter: saved where the link leads" "^saved $T/elsewhere/linked\.preset \(linked from"
NCHECK=$((NCHECK + 1))
[ -L "$PDIR/viaLink.preset" ] || fail "s over a link: the link was replaced by a file"
NCHECK=$((NCHECK + 1))
grep -qE '^k_s *= *55$' "$T/elsewhere/linked.preset" || fail "s over a link: the linked preset is not updated"
keys k s
text k dangling
keys k Enter
status_is k "s over a dangling link: asks too" \
	"^dangling\.preset exists, a link to $PDIR/\.\./nowhere/dangling\.preset \(not there\): Enter writes it there"
keys k Enter
status_is k "Enter: the link's target written" "^saved $PDIR/\.\./nowhere/dangling\.preset"
NCHECK=$((NCHECK + 1))
[ -L "$PDIR/dangling.preset" ] && grep -qE '^k_s *= *55$' "$XDG_CONFIG_HOME/vsx/nowhere/dangling.preset" ||
	fail "s over a dangling link: the link or its new target is wrong"
keys k q
exited k "q" 0

# --- values a preset cannot carry: not saved, the reason in the status line --
# a trajectory file in a folder 'runs ;b' (' ;' starts an INI comment) and
# one whose folder name has a line break (it would add lines)
for d in 'runs ;b' "$(printf 'line\nbreak')"; do
	mkdir -p "$T/$d"
	printf '0\n1\n2\n1\n0\n-1\n-2\n-1\n' >"$T/$d/q.csv"
	printf '[trajectory]\ntrajectory = file\ntrajectory_file = q.csv\n' >"$T/$d/p.preset"
done
# unsaved NAME FOLDER WHY: vsx FOLDER/p.preset, s NAME: refused with WHY
# (an ERE), NAME.preset not written
unsaved() {
	start "$1" 200x30 $U $X "$T/$2/p.preset"
	wait_for "$1" "tau_rms"
	keys "$1" s
	text "$1" "$1"
	keys "$1" Enter
	status_is "$1" "s with trajectory_file in '$2': refused, the reason named" \
		"^NOT SAVED: trajectory_file '$T/$(printf '%s' "$2" | tr '\n' '?' |
			sed 's/[?.]/\\&/g')/q\\.csv' cannot be saved in a preset: $3"
	NCHECK=$((NCHECK + 1))
	[ ! -e "$PDIR/$1.preset" ] || fail "a preset that cannot read back was saved: $1.preset"
	keys "$1" q
	exited "$1" "q" 0
}
unsaved semi 'runs ;b' "';' after a blank would start a comment"
unsaved nl "$(printf 'line\nbreak')" 'a line break would end it'

# a measured trajectory: the status line says what its band limit kept;
# a trajectory file that is refused refuses the preset, at the start and
# in the list
awk 'BEGIN { for (i = 0; i <= 1000; i++) printf "%.3f\n", 10 * sin(2 * atan2(0, -1) * (i % 1000) / 1000) }' \
	>"$T/meas.csv"
printf '# measured\n[trajectory]\ntrajectory = file\ntrajectory_file = %s\n' "$T/meas.csv" \
	>"$T/meas.preset"
start meas 120x30 $U $X "$T/meas.preset"
status_is meas "vsx PRESET with a trajectory file: the band in the status line" \
	"^loaded .*meas\\.preset; meas\\.csv: 1 of 499 harmonics kept \\(floor 0\\.001 deg\\), repeated end dropped"
readout_is meas "a measured sine: the readout as vsx report" "$T/meas.preset"
keys meas q
exited meas "q" 0
awk 'BEGIN { for (i = 0; i < 100; i++) printf "%.2f\n", i / 10 }' >"$T/ramp.csv"
printf '# a ramp\n[trajectory]\ntrajectory = file\ntrajectory_file = %s\n' "$T/ramp.csv" >"$PDIR/ramp.preset"
NCHECK=$((NCHECK + 1))
"$VSX" "$PDIR/ramp.preset" </dev/null >"$T/out" 2>"$T/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "^vsx: .*ramp.csv: the ends do not join" "$T/err" ||
	fail "vsx ramp.preset: exit status $rc, stderr '$(head -c 200 "$T/err")'"
start ramp 120x30 $U $X
wait_for ramp "tau_rms"
keys ramp o
NCHECK=$((NCHECK + 1))
select_entry ramp ramp || { fail "o: cannot select the user's ramp"; dump; }
keys ramp Enter
status_is ramp "o, a preset whose trajectory is refused: not opened" \
	"^NOT OPENED: .*ramp\\.csv: the ends do not join"
see ramp "not opened: still the default" "[sea]"
readout_is ramp "not opened: the readout of the default" presets/default.preset
keys ramp q
exited ramp "q" 0
rm -f "$PDIR/ramp.preset"

# a preset that does not load: exit status 2 before the screen is touched
NCHECK=$((NCHECK + 1))
"$VSX" "$T/no-such.preset" </dev/null >"$T/out" 2>"$T/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q '^vsx: ' "$T/err" ||
	fail "vsx no-such.preset: exit status $rc, stderr '$(head -c 200 "$T/err")'"

finish
