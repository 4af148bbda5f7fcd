# Shell completion: the bash function of completions/vsx.bash driven as
# bash drives it (COMP_WORDS split at '=' and ':' as bash splits them,
# COMP_CWORD), its words against the names the README and vsx(1)
# document; every option it offers is one the command takes; vsx
# --complete's own errors; and make install / make uninstall of the
# completion files (staged with DESTDIR: nothing is left behind).
. tests/cli/lib.sh

# the keys and values as documented (README "Presets", vsx(1))
KEYS="topology k_s k_pi k_po k_p d_s d_pi d_po d_p m_o g l I_o I_i freq_hz amp_deg periods
trajectory harmonics trajectory_file trajectory_harmonics gear_ratio eta_gear k_t R_a regen
tau_fric d_fric tau_m_max w_m_max u_max gravity input_inertia"
sorted() { printf '%s\n' $1 | LC_ALL=C sort | tr '\n' ' '; }

cat >"$T/drive.bash" <<'EOF'
# drive.bash WORD...: the sorted replies of _vsx with the cursor at the
# end of the last word
. completions/vsx.bash
[ -n "${BREAKS+set}" ] && COMP_WORDBREAKS=$BREAKS
COMP_WORDS=("$@")
COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
COMPREPLY=()
_vsx
printf '%s\n' "${COMPREPLY[@]}" | LC_ALL=C sort | tr '\n' ' '
EOF

# comp DESC WANT WORD...: _vsx for vsx WORD... offers exactly WANT (words,
# any order)
comp() {
	c_desc=$1
	c_want=$(sorted "$2")
	shift 2
	c_got=$(cd "$ROOT_DIR" && bash "$T/drive.bash" "$VSX" "$@" 2>"$T/comp.err")
	NCHECK=$((NCHECK + 1))
	[ "$c_got" = "$c_want" ] || fail "completion of vsx $*|: got '$c_got', want '$c_want' ($c_desc)"
	[ -s "$T/comp.err" ] && fail "completion of vsx $*|: stderr: $(head -c 200 "$T/comp.err")"
}
ROOT_DIR=$(pwd)
if ! command -v bash >/dev/null 2>&1; then
	echo "complete: bash not found, the completion cases skipped"
else
	comp "commands" "report" re
	comp "commands and global options" "--help --tour --version --theme --no-mouse" --
	comp "--theme: the themes" "auto dark light mono" --theme ""
	comp "--theme l" "light" --theme l
	comp "-s: every key, = to follow" "$(printf '%s= ' $KEYS)" report -s ""
	comp "-s: the stiffnesses and the torque constant" "k_s= k_pi= k_po= k_p= k_t=" report -s k_
	comp "--set: the same keys" "k_s= k_pi= k_po= k_p= k_t=" bode --set k_
	comp "-s topology=: the five" "sea pea sopea sipea siopea" report -s topology =
	comp "-s topology=si" "sipea siopea" report -s topology = si
	comp "-s gravity=: on and off" "on off" laws -s gravity = ""
	comp "-s input_inertia=o" "on off" plot bode -s input_inertia = o
	comp "-s trajectory=: the three" "sine harmonics file" map -s trajectory = ""
	comp "-s k_s=: a number, nothing to offer" "" report -s k_s = ""
	comp "--set=topology=s: the option's own =" "sea sopea sipea siopea" report --set = topology = s
	comp "--x: the keys a grid varies, : to follow" "k_s: k_pi: k_po: k_p: freq_hz: amp_deg: gear_ratio:" \
		map --x ""
	comp "--y f" "freq_hz:" map --x k_s : 1 : 2 : 3 --y f
	comp "--z=k_p" "k_p: k_pi: k_po:" map --z = k_p
	comp "--x k_s:1: numbers" "" map --x k_s : 1
	comp "--axis: the keys a grid varies, : to follow" "k_s: k_pi: k_po: k_p: freq_hz: amp_deg: gear_ratio:" \
		map --x k_s : 1 : 2 : 3 --axis ""
	comp "--axis=f" "freq_hz:" map --axis = f
	comp "--shard: K/N, nothing to offer" "" map --x k_s : 1 : 2 : 3 --shard ""
	comp "plot: the eight pictures" "bode modes power map laws drive spectrum time" plot ""
	comp "plot --pin: presets by name" "fig6a-sea fig6b-pea" plot bode --pin fig6
	comp "plot --metric p_: the power figures" "p_avg_w p_peak_w p_pos_w p_elec_w p_joule_w" \
		plot power --metric p_
	comp "plot --metric=i: the currents" "i_rms_a i_peak_a" plot map --metric = i
	comp "optimize --vary: the keys a range varies, : to follow" \
		"k_s: k_pi: k_po: k_p: freq_hz: amp_deg: gear_ratio:" optimize --vary ""
	comp "optimize --over f" "freq_hz:" optimize --vary k_s : 10 : 750 --over f
	comp "optimize --robust: a number" "" optimize --robust ""
	comp "optimize --metric p_j" "p_joule_w" optimize --metric p_j
	comp "optimize's long options" "--help --set --format --metric --vary --robust --over" optimize --
	comp "plot --key" "k_s k_pi k_po k_p" plot power --key ""
	comp "--format" "tsv csv" report --format ""
	comp "map --format: npy too" "tsv csv npy" map --format ""
	comp "--metric p_e" "p_elec_w" map --metric p_e
	comp "--metric, the next of a list" "p_avg_w,p_dd_w p_avg_w,p_dd_elec_w" map --metric p_avg_w,p_dd
	comp "--format=c" "csv" bode --format = c
	comp "report's options" "--help -h -s --set --format" report -
	comp "map's long options" "--help --set --format --x --y --z --axis --shard --threads --metric" map --
	comp "plot's --w" "--width" plot map --w
	comp "batch's options" "--help -h -o --output --format" batch -
	comp "presets by name (presets/ of the source tree)" "fig6a-sea fig6b-pea" report fig6
	comp "batch: presets by name" "fig9a-sea fig9b-pea" batch fig9
	comp "the explorer: presets by name" "fig6a-sea fig6b-pea" fig6
	comp "a preset file by its path" "presets/fig2a-sea.preset presets/fig2b-pea.preset" report presets/fig2
	comp "--from: a number" "" bode --from ""
	# the user's presets are offered too, a name in both places once
	mkdir -p "$T/config/vsx/presets"
	printf '[stiffness]\nk_s = 60\n' >"$T/config/vsx/presets/mine-sea.preset"
	printf '[stiffness]\nk_s = 70\n' >"$T/config/vsx/presets/default.preset"
	XDG_CONFIG_HOME=$T/config
	export XDG_CONFIG_HOME
	comp "a preset in the user's folder" "mine-sea" report mine
	comp "a name in the user's folder and presets/: once" "default" report def
	unset XDG_CONFIG_HOME
	# COMP_WORDBREAKS without '=' (as some set it): bash does not split
	# there, and the whole word is replied
	BREAKS=$(printf ' \t\n"'"'"'><;|&(:')
	export BREAKS
	comp "no '=' break: whole words" "--z=k_p: --z=k_pi: --z=k_po:" map --z=k_p
	unset BREAKS
fi

# every option the completion offers is one the command takes
for c in report bode map laws batch plot optimize; do
	ok --complete options "$c" || continue
	for o in $(cat "$T/out"); do
		case $c in plot) set -- plot bode ;; *) set -- "$c" ;; esac
		run "$@" "$o" </dev/null
		NCHECK=$((NCHECK + 1))
		grep -q "unknown option" "$T/err" && fail "vsx --complete options $c offers $o, which vsx $c refuses: $(head -c 200 "$T/err")"
	done
done
ok --complete options && is "vsx --complete options: vsx's own" "$(sorted "$(cat "$T/out")")" "$(sorted "--help -h --version --tour --theme --no-mouse")"
ok --complete keys && is "vsx --complete keys: the documented keys" "$(sorted "$(cat "$T/out")")" "$(sorted "$KEYS")"
ok --complete values amp_deg && is "vsx --complete values amp_deg: a number, no words" "$(cat "$T/out")" ""
ok --complete values no_such_key && is "vsx --complete values of no key: nothing" "$(cat "$T/out")" ""
err 2 "--complete: commands, options" --complete
err 2 "got 'bogus'" --complete bogus

# --- make install and make uninstall of the completion files -------------------
if command -v make >/dev/null 2>&1; then
	# a make of our own, not the one running the tests (its jobserver and
	# command-line variables are in MAKEFLAGS)
	B=$(dirname "$VSX")
	S=$T/stage
	for f in MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES; do unset $f; done
	if make -s install-files B="$B" DESTDIR="$S" PREFIX=/usr >"$T/make.out" 2>&1; then
		for f in usr/share/bash-completion/completions/vsx usr/share/zsh/site-functions/_vsx \
			usr/bin/vsx usr/share/man/man1/vsx.1 usr/share/vsx/presets/fig6a-sea.preset; do
			NCHECK=$((NCHECK + 1))
			[ -f "$S/$f" ] || fail "make install DESTDIR=\$T/stage PREFIX=/usr: no $f"
		done
		is "installed bash completion is completions/vsx.bash" \
			"$(cmp -s completions/vsx.bash "$S/usr/share/bash-completion/completions/vsx" && echo same)" same
		is "installed zsh completion is completions/_vsx" \
			"$(cmp -s completions/_vsx "$S/usr/share/zsh/site-functions/_vsx" && echo same)" same
	else
		NCHECK=$((NCHECK + 1))
		fail "make install-files: $(tail -5 "$T/make.out")"
	fi
	make -s uninstall DESTDIR="$S" PREFIX=/usr >"$T/make.out" 2>&1
	is "make uninstall leaves no file behind" "$(cd "$S" && find . -type f | sort | tr '\n' ' ')" ""
fi

finish
