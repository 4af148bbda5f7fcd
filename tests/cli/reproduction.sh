# docs/reproduction.md: re-runs every checked command of the document and
# fails if a number it states is stale.
#
# The convention, stated at the top of the document: a fenced code block
# whose info string is `repro` holds one claim check,
#
#     ```repro
#     $ COMMAND                  first line of the command, after "$ "
#     MORE COMMAND LINES         (optional) continue it, up to the => line
#     => TOKEN TOKEN ...         what the command prints, blank-separated
#     ```
#
# The command runs with sh from the repo root, with this vsx first on the
# PATH. It must exit 0 with nothing on stderr. Its output, all lines joined
# by blanks, must have as many tokens as the => line; a numeric token of the
# document is compared with the output's at the document's number of
# significant digits (both rounded with printf %.{n-1}e; a document "0" wants
# exactly zero), any other token (nan, a word) must be equal.
. tests/cli/lib.sh

DOC=docs/reproduction.md
# the document has this many checks or more; fewer means the parser broke
MIN_CHECKS=40

# same(GOT, WANT): the comparison described above
SAMELIB='
function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
function nsig(s,   m) {
	m = s; sub(/[eE].*/, "", m); gsub(/[-+.]/, "", m); sub(/^0+/, "", m)
	return length(m)
}
function same(g, w,   n, f) {
	if (!isnum(w)) return g == w
	if (!isnum(g)) return 0
	n = nsig(w)
	if (n == 0) return g + 0 == 0
	f = "%." (n - 1) "e"
	return sprintf(f, g) == sprintf(f, w)
}
# sameline(GOT, WANT): token by token
function sameline(g, w,   gt, wt, ng, nw, j) {
	ng = split(g, gt); nw = split(w, wt)
	if (ng != nw) return 0
	for (j = 1; j <= nw; j++) if (!same(gt[j], wt[j])) return 0
	return 1
}
'

# --- the comparison itself ---------------------------------------------------
check_awk "reproduction: the comparison rounds to the document's digits" "$SAMELIB"'
BEGIN {
	split("0.49571037403344154|0.496|1;0.49571037403344154|0.497|0;" \
	      "0.49571037403344154|0.4957|1;7926|7926|1;7925|7926|0;" \
	      "426.3757375576421|426.4|1;426.3757375576421|426|1;426.3757375576421|427|0;" \
	      "-39.99965088734487|-40.00|1;-39.99965088734487|-39.99|0;" \
	      "0|0|1;1e-20|0|0;nan|nan|1;nan|0.5|0;0.5|nan|0;" \
	      "224.99999999999997|225|1;3.2e-06|3.20e-06|1;0.0271|2.71e-2|1;" \
	      "first 3 other 0|first 3 other 0|1;first 3 other 1|first 3 other 0|0;" \
	      "first 3|first 3 other 0|0;second 3|first 3|0;1 2 3|1 2|0", cases, ";")
	for (c in cases) {
		split(cases[c], f, "|")
		if (sameline(f[1], f[2]) != f[3] + 0) {
			print "sameline(\"" f[1] "\", \"" f[2] "\") = " sameline(f[1], f[2]) ", want " f[3]
			bad = 1
		}
	}
	exit bad
}' /dev/null

# --- split the document into checks -------------------------------------------
if [ ! -f "$DOC" ]; then
	fail "$DOC: missing"
	finish
fi
NBLOCK=$(awk -v dir="$T" '
function bad(msg) { printf "%s:%d: %s\n", FILENAME, NR, msg > (dir "/parse-errors"); err = 1 }
/^```repro[ \t]*$/ {
	if (inb) bad("repro block inside a repro block")
	inb = 1; st = 0; n++; start = NR; next
}
inb && /^```/ {
	if (st != 2) bad("repro block from line " start " has no \"=> \" line")
	inb = 0; close(dir "/cmd." n); next
}
inb {
	if (st == 0) {
		if ($0 !~ /^\$ /) bad("repro block must start with \"$ \"")
		printf "%s\n", substr($0, 3) > (dir "/cmd." n)
		print start > (dir "/line." n); close(dir "/line." n)
		st = 1
	} else if (st == 1 && /^=> /) {
		print substr($0, 4) > (dir "/want." n); close(dir "/want." n)
		st = 2
	} else if (st == 1) {
		print > (dir "/cmd." n)
	} else bad("text after the \"=> \" line")
}
END { if (inb) bad("unclosed repro block"); print n + 0 }' "$DOC")
if [ -s "$T/parse-errors" ]; then
	while IFS= read -r line; do fail "$line"; done <"$T/parse-errors"
fi
NCHECK=$((NCHECK + 1))
[ "$NBLOCK" -ge "$MIN_CHECKS" ] || fail "$DOC: $NBLOCK repro blocks, want at least $MIN_CHECKS"

# --- run them ---------------------------------------------------------------
mkdir "$T/bin" && ln -s "$VSX" "$T/bin/vsx" || exit 2
PATH=$T/bin:$PATH
export PATH
i=1
while [ "$i" -le "$NBLOCK" ]; do
	if [ -f "$T/cmd.$i" ] && [ -f "$T/want.$i" ]; then
		where="$DOC:$(cat "$T/line.$i")"
		NCHECK=$((NCHECK + 1))
		sh "$T/cmd.$i" >"$T/out" 2>"$T/err"
		rc=$?
		got=$(tr '\n' ' ' <"$T/out")
		want=$(cat "$T/want.$i")
		if [ "$rc" -ne 0 ] || [ -s "$T/err" ]; then
			fail "$where: exit status $rc, stderr: $(head -c 300 "$T/err")"
		elif ! awk -v g="$got" -v w="$want" "$SAMELIB"'BEGIN { exit !sameline(g, w) }'; then
			fail "$where: the command prints '$got', the document says '$want'"
		fi
	fi
	i=$((i + 1))
done
finish
