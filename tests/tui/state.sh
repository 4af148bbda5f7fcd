# One path for every change of state: keys that arrive in one write act
# each on the state the one before left, as keys sent apart do. g then a
# with gravity off snaps k_s to the gravity-off law (vsx report's
# k_s_natural with gravity = off: 126.869, not the gravity-on 119.381);
# u then a, a topology change then a, i then a the same; the screen of
# each burst equals that of its keys sent one by one, the readout vsx
# report's values. A snap to the value there already pushes nothing on
# the undo stack; an unknown key says so.
. tests/tui/lib.sh

U=C.UTF-8
X=xterm-256color

law() { # KEY ARGS...: the report's value of KEY for ARGS, as the status prints it
	k=$1
	shift
	"$VSX" report "$@" | awk -F '\t' -v k="$k" '$1 == k { printf "%.6g", $2 }'
}

# A case: NAME|DESC|PRE|BURST|WANT|REPORT_ARGS|KEYS. In session NAME-b
# the keys PRE (tmux names), then BURST typed in one write; in NAME-a
# PRE, then KEYS (tmux names) one by one, a pause after each; both end
# with the status WANT, the readout of REPORT_ARGS (";"-separated -s
# settings) and the same screen. All cases run at
# once, at 100x30 (where the readout has room for every item).
CASES=
add_case() {
	CASES="$CASES$1
"
}
run_cases() {
	printf '%s' "$CASES" >"$T/cases"
	while IFS='|' read -r c_name c_desc c_pre c_burst c_want c_args c_keys; do
		start "$c_name-b" 100x30 $U $X
		start "$c_name-a" 100x30 $U $X
	done <"$T/cases"
	while IFS='|' read -r c_name c_desc c_pre c_burst c_want c_args c_keys; do
		for s in "$c_name-b" "$c_name-a"; do
			wait_for "$s" tau_rms
			[ -z "$c_pre" ] || keys "$s" $c_pre
		done
	done <"$T/cases"
	sleep 0.3
	while IFS='|' read -r c_name c_desc c_pre c_burst c_want c_args c_keys; do
		text "$c_name-b" "$(printf "$c_burst")"
		for k in $c_keys; do
			keys "$c_name-a" "$k"
			sleep 0.2 # one key, then the next: apart
		done
	done <"$T/cases"
	while IFS='|' read -r c_name c_desc c_pre c_burst c_want c_args c_keys; do
		set -f
		IFS=';'
		set -- $c_args
		unset IFS
		set +f
		r_args=
		for kv; do r_args="$r_args -s $kv"; done
		for s in "$c_name-b" "$c_name-a"; do
			status_is "$s" "$c_desc ($s): the status" "$c_want"
			# shellcheck disable=SC2086
			readout_is "$s" "$c_desc ($s): the readout" $r_args
			screen "$s"
			cp "$T/screen" "$T/$s.result"
		done
		NCHECK=$((NCHECK + 1))
		cmp -s "$T/$c_name-b.result" "$T/$c_name-a.result" ||
			{ fail "$c_desc: the screens of the burst (<) and of the keys apart (>) differ"; diff "$T/$c_name-b.result" "$T/$c_name-a.result" | sed 's/^/    | /'; }
		stop "$c_name-b"
		stop "$c_name-a"
	done <"$T/cases"
}

full() { # KEY ARGS...: the report's value of KEY at full precision
	k=$1
	shift
	"$VSX" report "$@" | awk -F '\t' -v k="$k" '$1 == k { print $2 }'
}

# g a: gravity off, then the snap to the law without gravity
KG=$(law k_s_natural -s gravity=off)
NCHECK=$((NCHECK + 1))
[ "$KG" = 126.869 ] || fail "vsx report -s gravity=off: k_s_natural is $KG, the issue's 126.869"
add_case "ga|g a in one write||ga|^k_s snapped to the adjustment law: $KG *\$|gravity=off;k_s=$(full k_s_natural -s gravity=off)|g a"
# u a: gravity back on by the undo, then the snap to the gravity-on law
KN=$(law k_s_natural)
add_case "ua|g, then u a in one write|g|ua|^k_s snapped to the adjustment law: $KN *\$|k_s=$(full k_s_natural)|u a"
# Tab l Tab a: to the pea, back to its first slider (k_p), the pea's law
add_case "ta|a topology, then a in one write||\\tl\\ta|^k_p snapped to the adjustment law: $(law k_p_natural -s topology=pea) *\$|topology=pea;k_p=$(full k_p_natural -s topology=pea)|Tab l Tab a"
# i a: input inertia off, then the snap to that model's law
KI=$(law k_s_natural -s input_inertia=off)
add_case "ia|i a in one write||ia|^k_s snapped to the adjustment law: $KI *\$|input_inertia=off;k_s=$(full k_s_natural -s input_inertia=off)|i a"
run_cases

# a snap to where the slider is already: nothing to undo afterwards
start s 80x24 $U $X
wait_for s tau_rms
keys s a
status_is s "a: snapped" "^k_s snapped to the adjustment law: $KN"
keys s a
status_is s "a again: there already" "^k_s is at the adjustment law already: $KN"
keys s u
slider_is s "u after a a: back to 50, one undo" k_s "50 Nm/rad"
keys s u
status_is s "u again: the second a pushed nothing" '^nothing to undo *$'
# a key that does nothing says so
keys s Z
status_is s "Z: no such key" "^'Z': no such key here; \\? lists the keys"
keys s q
exited s "q" 0

finish
