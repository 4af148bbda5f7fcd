# Panes side by side: a blank column between them, from the tabs' row to
# the readout, and a title on each pane's first row; at 220x60 (four
# panes: 3 Power, 4 Map, 5 Laws, 6 Drive) and 160x48 (two: 1 Bode,
# 2 Modes), in UTF-8 and under LANG=C.
. tests/tui/lib.sh

X=xterm-256color

# gutter_ok COLS ROWS NX NY: the screen's panes (as the layout puts them:
# the slider panel 34 columns and its bar, the panes from row 2 down to
# the readout's two rows and the status line) have a blank column between
# them, and text on each pane's first row
gutter_ok() {
	python3 - "$T/screen" "$1" "$2" "$3" "$4" <<'PY'
import sys
rows = open(sys.argv[1], encoding="utf-8", errors="replace").read().split("\n")
cols, nrows, nx, ny = map(int, sys.argv[2:])
rows = [r.ljust(cols) for r in rows[:nrows]]
left, top, bottom = 35, 2, nrows - 3
w = (cols - left - (nx - 1)) // nx
h = (bottom - top) // ny
bad = []
for k in range(1, nx):
    g = left + k * w + (k - 1)
    for r in range(top, top + ny * h):
        if rows[r][g] != " ":
            bad.append("row %d column %d: %r" % (r, g, rows[r][g]))
for j in range(ny):
    for k in range(nx):
        c = left + k * (w + 1)
        if not rows[top + j * h][c:c + w].strip():
            bad.append("pane %d,%d: no title on row %d" % (k, j, top + j * h))
sys.exit("; ".join(bad[:3]) if bad else 0)
PY
}

for lang in C.UTF-8 C; do
	start p4 220x60 $lang $X
	keys p4 3
	see p4 "220x60 $lang, 3: the Drive pane among four" "motor torque over speed"
	see_re p4 "220x60 $lang: the map computed" "(\\]|@)"
	NCHECK=$((NCHECK + 1))
	screen p4 && res=$(gutter_ok 220 60 2 2 2>&1) || fail "220x60 $lang: $res"
	# the power pane's tag on its right frame no longer runs into the
	# map's y labels (it read "A100")
	unseen p4 "220x60 $lang: a tag against a label" "A100"
	stop p4

	start p2 160x48 $lang $X
	see p2 "160x48 $lang: the Bode pane" "magnitude"
	see p2 "160x48 $lang: the Modes pane beside it, with its title" "mode shapes"
	NCHECK=$((NCHECK + 1))
	screen p2 && res=$(gutter_ok 160 48 2 1 2>&1) || fail "160x48 $lang: $res"
	stop p2
done
finish
