/* The main screen's frame: where each part goes for the state and the
 * terminal's size, and where the mouse can click. Pure: the same state
 * gives the same frame. */
#include <stdio.h>
#include <string.h>

#include "tui.h"

static int cursor_shown(const app *a, int which)
{
	double x;
	return a->cursor_on && cursor_x(a, which, &x);
}

/* the lines under the pane, from the bottom: status, cursor, pin, the
 * motion's line, the model's line */
static void readout_rows(const app *a, layout *l)
{
	int row = a->rows - 1;
	l->cursor_row = l->pin_row = -1;
	if (a->rows >= 14 && cursor_shown(a, a->pane))
		l->cursor_row = --row;
	if (a->rows >= 14 && a->s.pinned)
		l->pin_row = --row;
	l->nreadout = a->rows >= 12 ? 2 : 1;
	l->readout_row = row - l->nreadout;
	l->tour_rows = 0;
	if (tour_step() >= 0) {
		int room = a->rows - 16;
		l->tour_rows = tour_rows(a);
		if (l->tour_rows > room)
			l->tour_rows = room > 2 ? room : 0;
	}
	l->tour_row = l->readout_row - l->tour_rows;
}

static void header_boxes(layout *l)
{
	int col = 6;
	for (int t = 0; t < VSX_NTOPOLOGY; t++) {
		int w = (int)strlen(vsx_topology_names[t]) + 2; /* "[sea]" or " sea " */
		l->topo[t] = (hit_box){ 0, col, l->header ? w : 0 };
		col += w;
	}
}

/* the sliders under the diagram, three rows apart or two where that
 * leaves one out; each bar between the ends of its range */
static void slider_boxes(const app *a, layout *l)
{
	int spacing = SLIDER_TOP + 3 * (a->nsliders - 1) + 2 <= l->tour_row ? 3 : 2;
	int row = SLIDER_TOP;
	for (int i = 0; i < MAX_SLIDERS; i++) {
		l->slider_row[i] = -1;
		l->bar[i] = (hit_box){ 0, 0, 0 };
	}
	for (int i = 0; l->left && i < a->nsliders && row + 1 < l->tour_row; i++, row += spacing) {
		const vsx_slider *s = &a->sliders[i];
		char lo[16], hi[16];
		layout_ends(s, lo, hi);
		int col = 2 + (int)strlen(lo) + 2;
		int bw = LEFT_W - 1 - col - 2 - (int)strlen(hi) - 1;
		l->slider_row[i] = row;
		if (bw >= 4)
			l->bar[i] = (hit_box){ row + 1, col, bw };
	}
	l->switches_row = row < l->tour_row && l->left ? row : -1;
}

void layout_ends(const vsx_slider *s, char lo[16], char hi[16])
{
	snprintf(lo, 16, "%4g", s->lo);
	snprintf(hi, 16, "%-4g", s->hi);
}

int layout_tab(const app *a, const layout *l, int i, int padded, char *buf, size_t len)
{
	int cur = (i - a->pane + NPANES) % NPANES < l->npanes;
	snprintf(buf, len, padded || cur ? " %d %s " : "%d %s", i + 1, pane_names[i]);
	return cur;
}

/* " 1 Bode   2 Modes ...", or where that is too wide "1 Bode 2 Modes ..."
 * with only the shown tabs padded, moved left as far as it needs */
static void tabs(const app *a, layout *l)
{
	char t[32];
	int need = 0, pane_col = l->left ? LEFT_W + 1 : 0;
	for (int i = 0; i < NPANES; i++)
		need += (int)strlen(pane_names[i]) + 5; /* " 1 Bode " and a blank */
	l->tabs_pad = pane_col + need <= a->cols;
	if (l->tabs_pad) {
		l->tabs_col = pane_col + 1;
		return;
	}
	need = 0;
	for (int i = 0; i < NPANES; i++)
		need += (int)(layout_tab(a, l, i, 0, t, sizeof t), strlen(t)) + 1;
	l->tabs_col = a->cols - need + 1 < pane_col ? a->cols - need + 1 : pane_col;
	if (l->tabs_col < 0)
		l->tabs_col = 0;
}

static void panes(const app *a, layout *l)
{
	int row = l->header ? 2 : 0, col = l->left ? LEFT_W + 1 : 0;
	int w = a->cols - col, h = l->tour_row - row;
	int nx = !a->zoom && w >= 116 ? 2 : 1;
	int ny = nx == 2 && h >= 44 ? 2 : 1;
	l->npanes = nx * ny;
	/* a column between panes side by side */
	int pw = (w - (nx - 1)) / nx, ph = h / ny;
	for (int k = 0; k < l->npanes; k++) {
		l->pane[k].which = (a->pane + k) % NPANES;
		l->pane[k].row = row + (k / nx) * ph;
		l->pane[k].col = col + (k % nx) * (pw + 1);
		l->pane[k].w = pw;
		l->pane[k].h = ph;
	}
}

void layout_main(const app *a, layout *l)
{
	memset(l, 0, sizeof *l);
	l->header = !a->zoom;
	l->left = l->header && a->cols >= 80 && a->rows >= 24;
	readout_rows(a, l);
	header_boxes(l);
	panes(a, l);
	tabs(a, l);
	slider_boxes(a, l);
	l->divider_row = l->tabs_col < LEFT_W + 1 ? 2 : 1;
}
