# Shared helpers of the explorer tests; sourced by tests/tui/*.sh as
#     . tests/tui/lib.sh
# Each test script gets the vsx binary as $1 and runs from the repo root.
# It prints one FAIL line per failed check (with the screen it saw,
# indented, below it) and exits non-zero on failure.
#
# The explorer runs in a private tmux server (socket vsx-test-PID, killed
# on exit, never any other server), one detached session per case, with
# the environment cleared: PATH, HOME and XDG_CONFIG_HOME (both in a
# temporary folder) and what the case sets (LANG, TERM). Screens are read
# with capture-pane and polled until the expected text appears.
# Run by itself (make check runs it as tui/lib), this file tests its own
# helpers.

. tests/common.sh
if ! command -v tmux >/dev/null 2>&1; then
	echo "FAIL: tmux is not installed (scripts/deps.sh test installs it)"
	exit 1
fi
ROOT=$(pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/vsx-tui.XXXXXX") || exit 2
SOCK=vsx-test-$$
unset TMUX TMUX_PANE
HOME=$T/home
XDG_CONFIG_HOME=$T/config
export HOME XDG_CONFIG_HOME
mkdir -p "$HOME" "$XDG_CONFIG_HOME"
# seconds a wait gives the screen before it fails (more for slow builds)
POLL_ALL=${VSX_TUI_POLL:-5}
POLL=$POLL_ALL

cat >"$T/tmux.conf" <<'EOF'
set -s exit-empty off
set -s escape-time 0
set -g status off
set -g default-shell /bin/sh
set -g remain-on-exit off
set -g history-limit 100
EOF

# tm ARGS...: tmux on this script's own server
tm() {
	tmux -L "$SOCK" -f "$T/tmux.conf" "$@"
}

SOCK_PATH=
cleanup() {
	tmux -L "$SOCK" kill-server >/dev/null 2>&1
	# the server leaves its socket file behind
	case $SOCK_PATH in
	*/"$SOCK") rm -f "$SOCK_PATH" ;;
	esac
	rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP
if ! tm start-server; then
	echo "FAIL: cannot start a tmux server"
	exit 1
fi
SOCK_PATH=$(tm display-message -p '#{socket_path}' 2>/dev/null)

# dump: the last screen read, indented
dump() {
	sed -e 's/[[:space:]]*$//' -e 's/^/    | /' "$T/screen"
}

# --- sessions ---------------------------------------------------------------

# start_sh NAME WxH CODE: runs the shell code CODE in a new session NAME
# of that size, in the repo root, with a cleared environment (PATH, HOME,
# XDG_CONFIG_HOME, and VSX_BIN, the binary); "$0.exit" names a file for
# an exit status. The session ends when CODE does.
start_sh() {
	printf '%s\n' "$3" >"$T/$1"
	rm -f "$T/$1.exit"
	tm new-session -d -s "$1" -x "${2%x*}" -y "${2#*x}" -c "$ROOT" \
		env -i PATH="$PATH" HOME="$HOME" XDG_CONFIG_HOME="$XDG_CONFIG_HOME" \
		VSX_BIN="$VSX" sh "$T/$1"
}

# start NAME WxH LANG TERM [ARGS...]: the explorer, vsx ARGS, in a new
# session; TERM - leaves TERM unset; $PRE (shell code) runs first. The
# exit status goes to $T/NAME.exit as EXIT=N.
start() {
	s_name=$1
	s_size=$2
	s_code="LANG='$3'; export LANG"
	if [ "$4" = - ]; then
		s_code="$s_code; unset TERM"
	else
		s_code="$s_code; TERM='$4'; export TERM"
	fi
	shift 4
	s_code="$s_code
${PRE:-:}
\"\$VSX_BIN\""
	for s_a; do
		s_code="$s_code '$s_a'"
	done
	s_code="$s_code
echo \"EXIT=\$?\" >\"\$0.exit\""
	start_sh "$s_name" "$s_size" "$s_code"
}

# start_shell NAME WxH: an interactive sh (prompt 'vsx-test$ ') in a new
# session, UTF-8, TERM=xterm-256color; waits for the prompt
start_shell() {
	tm new-session -d -s "$1" -x "${2%x*}" -y "${2#*x}" -c "$ROOT" \
		env -i PATH="$PATH" HOME="$HOME" XDG_CONFIG_HOME="$XDG_CONFIG_HOME" \
		VSX_BIN="$VSX" LANG=C.UTF-8 TERM=xterm-256color 'PS1=vsx-test$ ' sh -i
	wait_for "$1" 'vsx-test$'
}

# keys NAME KEY...: tmux key names (Right, PPage, BSpace, C-u, ...)
keys() {
	k_name=$1
	shift
	tm send-keys -t "=$k_name:" "$@"
}

# text NAME STRING: types STRING literally
text() {
	tm send-keys -t "=$1:" -l -- "$2"
}

# mouse NAME B X Y M|m: an SGR (1006) mouse report, as xterm and tmux send
# them: button code B (0 the left button, 32 motion with it held) at
# column X, row Y (0-based); M press or motion, m release
mouse() {
	text "$1" "$(printf '\033[<%d;%d;%d%s' "$2" $(($3 + 1)) $(($4 + 1)) "$5")"
}

# resize NAME WxH
resize() {
	tm resize-window -t "=$1:" -x "${2%x*}" -y "${2#*x}"
}

# alive NAME: the session (and so the program in it) still runs
alive() {
	tm has-session -t "=$1" 2>/dev/null
}

# stop NAME: ends a session that a case leaves running
stop() {
	tm kill-session -t "=$1" 2>/dev/null
	:
}

# --- reading the screen -----------------------------------------------------

# screen NAME: the pane's text into $T/screen; fails when the session is gone
screen() {
	tm capture-pane -p -t "=$1:" >"$T/screen.new" 2>/dev/null &&
		mv "$T/screen.new" "$T/screen"
}

# poll NAME SECONDS COMMAND...: reads the screen until COMMAND succeeds
# (a read and a pause take about 0.1 s)
poll() {
	p_name=$1
	p_n=$(($2 * 10))
	shift 2
	while :; do
		if screen "$p_name" && "$@"; then
			return 0
		fi
		p_n=$((p_n - 1))
		[ "$p_n" -gt 0 ] || return 1
		sleep 0.05
	done
}

has() { grep -qF -- "$1" "$T/screen"; }
has_re() { grep -qE -- "$1" "$T/screen"; }
lacks() { ! grep -qF -- "$1" "$T/screen"; }

# wait_for NAME STRING [SECONDS]: until the screen contains STRING (fixed)
wait_for() {
	poll "$1" "${3:-$POLL}" has "$2"
}

# check_screen NAME SECONDS MESSAGE COMMAND...: a check that COMMAND (has,
# has_re, lacks and their argument, ...) holds of the screen within
# SECONDS; else MESSAGE fails, with the screen
check_screen() {
	cs_name=$1
	cs_secs=$2
	cs_msg=$3
	shift 3
	NCHECK=$((NCHECK + 1))
	poll "$cs_name" "$cs_secs" "$@" && return 0
	fail "$cs_msg"
	dump
	return 1
}

# see NAME DESC STRING [SECONDS]: a check that the screen shows STRING
see() {
	check_screen "$1" "${4:-$POLL}" "$2: the screen does not show '$3'" has "$3"
}

# see_re NAME DESC ERE [SECONDS]: a check that a line matches ERE
see_re() {
	check_screen "$1" "${4:-$POLL}" "$2: no line of the screen matches /$3/" has_re "$3"
}

# unseen NAME DESC STRING [SECONDS]: a check that STRING is (or soon is) gone
unseen() {
	check_screen "$1" "${4:-$POLL}" "$2: the screen still shows '$3'" lacks "$3"
}

# line_re LINE ERE: whether screen line LINE (1 = top, -1 = bottom) matches
line_re() {
	if [ "$1" -lt 0 ]; then
		l_text=$(tail -n "$((-$1))" "$T/screen" | head -n 1)
	else
		l_text=$(sed -n "$1p" "$T/screen")
	fi
	printf '%s\n' "$l_text" | grep -qE -- "$2"
}

# no_slider NAME DESC KEY: the slider panel has no KEY slider
no_slider() {
	check_screen "$1" "$POLL" "$2: the slider panel shows $3" \
		sh -c '! grep -qE "^(> |  )$0 +[-0-9]" "$1"' "$3" "$T/screen"
}

# sync NAME: waits until the keys sent so far are handled (on the main
# screen with pane 1 shown): switches to pane 5 and back
sync_main() {
	keys "$1" 5
	wait_for "$1" "characteristic frequencies"
	keys "$1" 1
	poll "$1" "$POLL" lacks "characteristic frequencies"
}

# status_is NAME DESC ERE: the status line (the bottom row) matches ERE
status_is() {
	NCHECK=$((NCHECK + 1))
	poll "$1" "$POLL" line_re -1 "$3" && return 0
	fail "$2: the status line is '$(tail -n 1 "$T/screen" | sed 's/[[:space:]]*$//')', want /$3/"
	dump
	return 1
}

# slider_is NAME DESC KEY VALUE: the slider panel shows KEY at VALUE (with
# its unit, as shown: '55 Nm/rad')
slider_is() {
	see_re "$1" "$2" "^(> |  )$3 +$4 "
}

# settled NAME: two reads of the screen 0.3 s apart are the same
settled() {
	screen "$1" && cp "$T/screen" "$T/screen.a" && sleep 0.3 && screen "$1" &&
		cmp -s "$T/screen.a" "$T/screen"
}

# exited NAME DESC STATUS [SECONDS]: the session's explorer ended with STATUS
exited() {
	NCHECK=$((NCHECK + 1))
	e_n=$((${4:-$POLL} * 15))
	while [ ! -s "$T/$1.exit" ] && [ "$e_n" -gt 0 ]; do
		sleep 0.05
		e_n=$((e_n - 1))
	done
	e_got=$(cat "$T/$1.exit" 2>/dev/null)
	[ "$e_got" = "EXIT=$3" ] && return 0
	if [ -z "$e_got" ]; then
		fail "$2: the explorer has not exited after ${4:-$POLL} s (want status $3)"
		screen "$1" && dump
	else
		fail "$2: $e_got, want EXIT=$3"
	fi
	return 1
}

# select_entry NAME ENTRY: in the open list, moves the selection to ENTRY
# (the name an entry starts with, a fixed string)
select_entry() {
	screen "$1"
	sel_from=$(grep -n '^ *> ' "$T/screen" | head -n 1 | cut -d: -f1)
	sel_to=$(awk -v e="$2 " '{ t = $0; sub(/^ *(> )?/, "", t) }
		index(t, e) == 1 { print NR; exit }' "$T/screen")
	if [ -z "$sel_from" ] || [ -z "$sel_to" ]; then
		return 1
	fi
	while [ "$sel_from" -lt "$sel_to" ]; do
		keys "$1" Down
		sel_from=$((sel_from + 1))
	done
	while [ "$sel_from" -gt "$sel_to" ]; do
		keys "$1" Up
		sel_from=$((sel_from - 1))
	done
	wait_for "$1" "> $2 "
}

# --- the readout against vsx report -----------------------------------------

# The two readout lines, 'f_n V [V] Hz  f_a V Hz  u V [V]  k_s,a V  k_s,n V
# [Nm/rad]' (pea: 'law k_p V Nm/rad'; f_n and u show their second value
# where there is one) and 'METRIC V W  dd V W  xRATIO  tau_rms V Nm  I_peak
# V A  drive ok|over limit' (spaces may vary), against a report (file 1)
# and the report of the direct drive through the same drive (file 2: the
# pea with k_p = 0): each value agrees with the report's to half a unit
# of its last printed digit (%.4g), NaN shows as '-', the ratio is left
# out where it is not finite, 'drive ok' / 'over limit' is drive_ok 1 /
# 0, neither when it is nan. METRIC is the label of -v metric (a report
# key; p_avg_w by default); dd is p_dd_w for P_avg, p_dd_elec_w for
# P_elec, else the metric of file 2. Prints what differs, exits 1 then.
# With -v partial=1 (a narrow terminal) the values shown must agree and
# no line may end in a cut-off name, but values may be missing.
cat >"$T/readout.awk" <<'EOF'
BEGIN {
	# name on the screen, report keys of its values
	n = split("f_n f_n1_hz,f_n2_hz f_a f_a_hz u u1,u2 k_s,a k_s_antiresonance " \
		  "k_s,n k_s_natural k_p k_p_natural tau_rms tau_rms_nm I_peak i_peak_a " \
		  "dd dd", a, " ")
	for (i = 1; i + 1 <= n; i += 2)
		KEYS[a[i]] = a[i + 1]
	split("p_avg_w P_avg p_pos_w P_pos p_elec_w P_elec p_joule_w P_joule", b, " ")
	for (i = 1; i in b; i += 2)
		LABEL[b[i]] = b[i + 1]
	if (metric == "")
		metric = "p_avg_w"
	KEYS[LABEL[metric]] = metric
}
function abs(x) { return x < 0 ? -x : x }
function isnan(s) { return s == "nan" || s == "-nan" }
function num(s) { return s ~ /^-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?$/ }
function want(k) {
	if (k == "dd")
		return metric == "p_avg_w" ? R["p_dd_w"] : metric == "p_elec_w" ? R["p_dd_elec_w"] : D[metric]
	if (k == "ratio") {
		if (isnan(want(metric)) || isnan(want("dd")) || want("dd") == 0)
			return "nan"
		return want(metric) / want("dd")
	}
	return R[k]
}
function sig(g,   m) {
	m = g
	sub(/^[-+]/, "", m)
	sub(/[eE].*$/, "", m)
	sub(/\./, "", m)
	sub(/^0+/, "", m)
	return length(m)
}
function bad(k, g, w) {
	nbad++
	printf "%s shows '%s', report gives %s\n", k, g, w
}
function check(k, g,   w, m, e) {
	w = want(k)
	if (w == "") { bad(k, g, "no " k); return }
	if (isnan(w)) {
		if (g != "-")
			bad(k, g, "nan (shown as -)")
		return
	}
	if (!num(g)) { bad(k, g, w); return }
	# README: 4 significant digits, their trailing zeros shown (67.00)
	if (g + 0 != 0 && sig(g) != 4) { bad(k, g " (not 4 significant digits)", w); return }
	m = abs(w + 0)
	e = m > 0 ? 10 ^ (int(log(m) / log(10) + 1000) - 1000 - 4 + 1) : 1e-300
	if (abs(g - w) > 0.5 * e * 1.01)
		bad(k, g, w)
}
# the name at field i: its values, one or (f_n, u) two where the report
# has a second
function values(i, name,   nk, ks, j, v) {
	nk = split(KEYS[name], ks, ",")
	for (j = 1; j <= nk; j++) {
		v = i + j <= NF ? $(i + j) : ""
		if (num(v) || v == "-")
			check(ks[j], v)
		else if (j == 1 || !isnan(want(ks[j])))
			bad(ks[j], "(missing)", want(ks[j]))
		if (!(num(v) || v == "-"))
			return
	}
}
function scan(   i, two) {
	for (i = 1; i <= NF; i++) {
		two = $i " " $(i + 1)
		if (($i in KEYS) && !($i in SEEN)) {
			SEEN[$i] = 1
			values(i, $i)
		} else if ($i ~ /^x/ && num(substr($i, 2))) {
			SEEN["ratio"] = 1
			check("ratio", substr($i, 2))
		} else if (two == "drive ok" || two == "over limit") {
			SEEN["drive"] = 1
			if (R["drive_ok"] != (two == "drive ok" ? 1 : 0))
				bad("drive_ok", two, R["drive_ok"])
		} else if (i == 1 && $i ~ /^P_[a-z]+$/ && $i != LABEL[metric]) {
			nbad++
			printf "the metric shown is %s, not %s\n", $i, LABEL[metric]
		}
	}
	# a line cut at the right edge: its last word is a name without its
	# value or a piece of one
	if (partial && $NF !~ /^(Hz|W|Nm|A|Nm\/rad|ok|limit|-|x?-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?)$/) {
		nbad++
		printf "the line ends in '%s', a cut-off name\n", $NF
	}
}
FILENAME == ARGV[1] { split($0, kv, "\t"); R[kv[1]] = kv[2]; next }
FILENAME == ARGV[2] { split($0, kv, "\t"); D[kv[1]] = kv[2]; next }
/^ *f_n / { l1++; scan() }
/^ *P_[a-z]+ [^ ]+ .*dd / { l2++; scan() }
END {
	if (partial)
		exit nbad > 0 || l1 + l2 == 0
	if (l1 != 1 || l2 != 1) {
		printf "readout lines not found once each (f_n line %d, metric line %d)\n", l1, l2
		exit 1
	}
	split("f_n f_a u tau_rms I_peak dd", req, " ")
	req[7] = LABEL[metric]
	for (i = 1; i in req; i++)
		if (!(req[i] in SEEN)) bad(req[i], "(missing)", want(KEYS[req[i]]))
	if (!("ratio" in SEEN) && !isnan(want("ratio")))
		bad("ratio", "(missing)", want("ratio"))
	if (!("drive" in SEEN) && !isnan(R["drive_ok"]))
		bad("drive_ok", "(missing)", R["drive_ok"])
	if (!("k_p" in SEEN) && !(("k_s,a" in SEEN) && ("k_s,n" in SEEN)))
		bad("law stiffnesses", "(missing)", "k_s,a and k_s,n, or law k_p")
	exit nbad > 0
}
EOF

readout_ok() {
	awk -v partial="${PARTIAL:-0}" -v metric="${METRIC:-p_avg_w}" -f "$T/readout.awk" \
		"$T/report" "$T/report.dd" "$T/screen" >"$T/readout.diff" 2>&1
}

# readout_is NAME DESC [REPORT ARGS...]: the readout shows the values of
# vsx report REPORT ARGS (a preset, -s KEY=VALUE...) for the metric
# $METRIC (a report key, p_avg_w if unset); polls, the screen may lag
# the key that changed them
readout_is() {
	r_name=$1
	r_desc=$2
	shift 2
	NCHECK=$((NCHECK + 1))
	if ! "$VSX" report "$@" >"$T/report" 2>"$T/report.err" ||
		! "$VSX" report "$@" -s topology=pea -s k_p=0 >"$T/report.dd" 2>"$T/report.err"; then
		fail "$r_desc: vsx report $* failed: $(head -c 200 "$T/report.err")"
		return 1
	fi
	poll "$r_name" "$POLL" readout_ok && return 0
	fail "$r_desc: the readout${PARTIAL:+ (as far as shown)} differs from vsx report $*: $(tr '\n' ';' <"$T/readout.diff")"
	dump
	return 1
}

# report_val KEY [FILE]: a value of the last vsx report
report_val() {
	awk -F '	' -v k="$1" '$1 == k { print $2 }' "${2:-$T/report}"
}

# --- run directly: the helpers' own test ------------------------------------
case $0 in
*/lib.sh | lib.sh)
	POLL=1
	start_sh fake 90x3 'printf " f_n 0.4957 1.689 Hz  f_a 1.414 Hz  u 0.7769 -1.592  k_s,a 206.1  k_s,n 119.4 Nm/rad\n"
printf " P_avg 323.0 W  dd 31.40 W  x10.29  tau_rms 83.94 Nm  I_peak 13.73 A  over limit\n"
printf "status here"
exec sleep 60'
	expect_fails 0 "see: text on the screen" see fake t "f_a 1.414 Hz"
	expect_fails 1 "see: text not on the screen" see fake t "no such text"
	expect_fails 0 "see_re: a matching line" see_re fake t '^ P_avg [0-9.]+ W'
	expect_fails 1 "unseen: text still there" unseen fake t "tau_rms"
	expect_fails 0 "status_is: the bottom line" status_is fake t '^status here$'
	expect_fails 1 "status_is: not the bottom line" status_is fake t 'P_avg'
	expect_fails 0 "readout_is: the default report" readout_is fake t
	expect_fails 1 "readout_is: another report" readout_is fake t -s k_s=55
	expect_fails 1 "readout_is: a report one digit off" readout_is fake t -s m_o=6.82
	start_sh zeros 90x3 'printf "f_n 0.4957 1.689 Hz  f_a 1.414 Hz  u 0.7769 -1.592  k_s,a 206.1  k_s,n 119.4\n"
printf "P_avg 323 W  dd 31.4 W  x10.29  tau_rms 83.94 Nm  I_peak 13.73 A  over limit\n"
exec sleep 60'
	expect_fails 1 "readout_is: trailing zeros left out (323 for 323.0)" readout_is zeros t
	expect_fails 1 "readout_is: drive ok where the report has over limit" readout_is fake t \
		-s u_max=none -s tau_m_max=none -s w_m_max=1e6
	expect_fails 1 "readout_is: over limit shown, no limit set" readout_is fake t \
		-s u_max=none -s tau_m_max=none -s w_m_max=none
	METRIC=p_elec_w
	expect_fails 1 "readout_is: P_avg shown, P_elec wanted" readout_is fake t
	METRIC=
	PARTIAL=1
	expect_fails 0 "readout_is, partial: all shown" readout_is fake t
	expect_fails 1 "readout_is, partial: another report" readout_is fake t -s k_s=55
	PARTIAL=
	# the other metrics: dd from the report (P_elec) or the direct drive's
	start_sh elec 90x3 'printf "f_n 0.4957 1.689 Hz  f_a 1.414 Hz  u 0.7769 -1.592  k_s,a 206.1  k_s,n 119.4\n"
printf "P_elec 255.5 W  dd 70.91 W  x3.603  tau_rms 83.94 Nm  I_peak 13.73 A  over limit\n"
exec sleep 60'
	METRIC=p_elec_w
	expect_fails 0 "readout_is: P_elec and p_dd_elec_w" readout_is elec t
	METRIC=p_joule_w
	expect_fails 1 "readout_is: P_elec shown, P_joule wanted" readout_is elec t
	start_sh pos 90x3 'printf "f_n 0.4957 1.689 Hz  f_a 1.414 Hz  u 0.7769 -1.592  k_s,a 206.1  k_s,n 119.4\n"
printf "P_pos 161.5 W  dd 37.31 W  x4.329  tau_rms 83.94 Nm  I_peak 13.73 A  over limit\n"
exec sleep 60'
	METRIC=p_pos_w
	expect_fails 0 "readout_is: P_pos and the direct drive's" readout_is pos t
	expect_fails 1 "readout_is: P_pos, another direct drive" readout_is pos t -s I_i=0.5
	METRIC=
	start_sh cut 60x3 'printf "f_n 0.4957 1.689 Hz f_a 1.414 Hz u 0.7769 -1.592 k_s,a\n"
printf "P_avg 323.0 W dd 31.40 W x10.29 tau_rms 83.94 Nm I_peak\n"
exec sleep 60'
	expect_fails 1 "readout_is: values missing" readout_is cut t
	PARTIAL=1
	expect_fails 1 "readout_is, partial: a cut-off line" readout_is cut t
	PARTIAL=
	expect_fails 1 "exited: a running program" exited fake t 0 1
	NCHECK=$((NCHECK + 1))
	alive fake || fail "lib.sh: alive: the session runs"
	stop fake
	NCHECK=$((NCHECK + 1))
	! alive fake || fail "lib.sh: stop: the session still runs"
	start quits 40x5 C - -s
	expect_fails 0 "start and exited: vsx -s exits 2" exited quits t 2
	finish
	;;
esac
