/* The frame with its ticks, the tick labels, title, axis labels and
 * legend of a plot; and the clipped output all drawing goes through. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/plot.h"
#include "internal.h"

void pl_put(const pl_ctx *c, int col, int row, const char *ch, int fg, unsigned attr)
{
	if (col < 0 || row < 0 || col >= c->cols || row >= c->rows)
		return;
	long long gc = c->col0 + col, gr = c->row0 + row;
	if (gc < 0 || gr < 0 || gc >= c->g->cols || gr >= c->g->rows)
		return;
	vsx_grid_put(c->g, (int)gc, (int)gr, ch, strlen(ch), c->color ? fg : 0, attr);
}

void pl_shade(const pl_ctx *c, int col, int row, int level)
{
	long long gc = c->col0 + col, gr = c->row0 + row;
	if (col < 0 || row < 0 || col >= c->cols || row >= c->rows || gc < 0 || gr < 0 ||
	    gc >= c->g->cols || gr >= c->g->rows)
		return;
	c->g->cells[gr * c->g->cols + gc].shade = (unsigned char)level;
}

void pl_flag(const pl_ctx *c, int col, int row)
{
	long long gc = c->col0 + col, gr = c->row0 + row;
	if (!c->rec || col < 0 || row < 0 || col >= c->cols || row >= c->rows || gc < 0 ||
	    gr < 0 || gc >= c->g->cols || gr >= c->g->rows)
		return;
	c->g->cells[gr * c->g->cols + gc].attr |= VSX_ATTR_VEC;
}

/* UTF-8 text from col, cut at column maxcol; returns the end column */
int pl_text(const pl_ctx *c, int col, int row, const char *s, int maxcol, int fg,
	    unsigned attr)
{
	if (!s)
		return col;
	while (*s && col < maxcol && col < c->cols) {
		size_t len;
		char ch[8] = "?";
		if (vsx_utf8_next(s, &len) >= 0 && len < sizeof ch) {
			memcpy(ch, s, len);
			ch[len] = '\0';
		}
		pl_put(c, col++, row, ch, fg, attr);
		s += len;
	}
	return col;
}

typedef struct {
	const char *h, *v, *tl, *tr, *bl, *br, *ytick, *xtick;
} pl_box;

static const pl_box box_ascii = { "-", "|", "+", "+", "+", "+", "+", "+" };
static const pl_box box_utf8 = { "\u2500", "\u2502", "\u250c", "\u2510", "\u2514", "\u2518",
				 "\u2524", "\u252c" };

static int mantissa(double v)
{
	double e = floor(log10(v) + 1e-9);
	return (int)lround(v / pow(10, e));
}

static int tick_drawn(const vsx_tick *t, int level)
{
	if (t->major || t->label[0] || level == 0)
		return 1;
	if (level == 1) {
		int m = mantissa(t->v);
		return m == 2 || m == 5;
	}
	return 0;
}

/* which minor ticks to draw: 0 all, 1 only 2 and 5, 2 none, so that
 * a minor tick has two cells of frame to either neighbour */
static int minor_level(const vsx_plot *p, const pl_layout *L, const vsx_tick *t, int n, int isx)
{
	for (int level = 0; level < 2; level++) {
		int prev = -1000000, prev_major = 1, ok = 1;
		for (int i = 0; i < n && ok; i++) {
			if (!tick_drawn(&t[i], level))
				continue;
			int cell = isx ? pl_x_cell(p, L, t[i].v) : pl_y_cell(p, L, t[i].v);
			if (abs(cell - prev) < 3 && !(t[i].major && prev_major))
				ok = 0;
			prev = cell;
			prev_major = t[i].major;
		}
		if (ok)
			return level;
	}
	return 2;
}

/* the recorded frame: its rectangle through the middle of the border
 * cells and the ticks, outward, as one path */
static void record_frame(const pl_ctx *c, const vsx_plot *p, const pl_layout *L, int lx, int ly)
{
	vec_pb b = { 0 };
	double x0 = c->col0 + L->in_col - 0.5, x1 = c->col0 + L->in_col + L->in_cols + 0.5;
	double y0 = c->row0 + L->in_row - 0.5, y1 = c->row0 + L->in_row + L->in_rows + 0.5;
	vec_move(&b, x0, y0);
	vec_line(&b, x1, y0);
	vec_line(&b, x1, y1);
	vec_line(&b, x0, y1);
	vec_line(&b, x0, y0);
	for (int i = 0; i < L->nyt; i++)
		if (tick_drawn(&L->yt[i], ly)) {
			double y = c->row0 + L->in_row + pl_y_at(p, L, L->yt[i].v);
			vec_move(&b, x0, y);
			vec_line(&b, x0 - (L->yt[i].major ? 0.5 : 0.3), y);
		}
	for (int i = 0; i < L->nxt; i++)
		if (tick_drawn(&L->xt[i], lx)) {
			double x = c->col0 + L->in_col + pl_x_at(p, L, L->xt[i].v);
			vec_move(&b, x, y1);
			vec_line(&b, x, y1 + (L->xt[i].major ? 0.25 : 0.15));
		}
	vec_path(c->g, &b, 0, VEC_THIN);
}

void pl_draw_frame(const pl_ctx *c, const vsx_plot *p, const pl_layout *L)
{
	const pl_box *b = p->mode == VSX_CANVAS_BRAILLE ? &box_utf8 : &box_ascii;
	unsigned at = c->rec ? VSX_ATTR_VEC : 0;
	int top = L->in_row - 1, bot = L->in_row + L->in_rows;
	int left = L->in_col - 1, right = L->in_col + L->in_cols;
	for (int k = L->in_col; k < right; k++) {
		pl_put(c, k, top, b->h, 0, at);
		pl_put(c, k, bot, b->h, 0, at);
	}
	for (int r = L->in_row; r < bot; r++) {
		pl_put(c, left, r, b->v, 0, at);
		pl_put(c, right, r, b->v, 0, at);
	}
	pl_put(c, left, top, b->tl, 0, at);
	pl_put(c, right, top, b->tr, 0, at);
	pl_put(c, left, bot, b->bl, 0, at);
	pl_put(c, right, bot, b->br, 0, at);

	int ly = minor_level(p, L, L->yt, L->nyt, 0);
	int last_row = -1;
	for (int i = 0; i < L->nyt; i++) {
		const vsx_tick *t = &L->yt[i];
		if (!tick_drawn(t, ly))
			continue;
		int row = L->in_row + pl_y_cell(p, L, t->v);
		pl_put(c, left, row, b->ytick, 0, at);
		if (!t->label[0] || !L->ylab_w || row == last_row)
			continue;
		pl_text(c, L->ylab_w - vsx_utf8_cols(t->label), row, t->label, L->ylab_w, 0, at);
		if (c->rec)
			vec_text(c->g, (double)(c->col0 + L->ylab_w),
				 c->row0 + L->in_row + pl_y_at(p, L, t->v), -1, t->label, 0, 0, 0);
		last_row = row;
	}
	int lx = minor_level(p, L, L->xt, L->nxt, 1);
	int end = -2;
	for (int i = 0; i < L->nxt; i++) {
		const vsx_tick *t = &L->xt[i];
		if (!tick_drawn(t, lx))
			continue;
		int col = L->in_col + pl_x_cell(p, L, t->v);
		pl_put(c, col, bot, b->xtick, 0, at);
		if (!t->label[0] || L->xtick_row < 0)
			continue;
		int len = vsx_utf8_cols(t->label);
		int start = col - (len - 1) / 2;
		if (start > c->cols - len)
			start = c->cols - len;
		if (start < 0)
			start = 0;
		if (len > c->cols || start < end + 2)
			continue; /* would touch the previous label */
		end = pl_text(c, start, L->xtick_row, t->label, c->cols, 0, at);
		if (c->rec) {
			double x = L->in_col + pl_x_at(p, L, t->v);
			x = fmax(len / 2.0, fmin(c->cols - len / 2.0, x));
			vec_text(c->g, c->col0 + x, c->row0 + L->xtick_row + 0.5, 0, t->label, 0, 0,
				 0);
		}
	}
	if (c->rec)
		record_frame(c, p, L, lx, ly);
}

void pl_draw_texts(const pl_ctx *c, const vsx_plot *p, const pl_layout *L)
{
	int C = c->cols;
	if (L->ylabel_row >= 0)
		pl_text(c, 0, L->ylabel_row, p->ylabel, C, 0, 0);
	if (L->title_row >= 0) {
		int tw = vsx_utf8_cols(p->title);
		int min = L->title_row == L->ylabel_row ? vsx_utf8_cols(p->ylabel) + 2 : 0;
		int start = L->in_col + (L->in_cols - tw) / 2;
		if (start > C - tw)
			start = C - tw;
		if (start < min)
			start = min;
		pl_text(c, start, L->title_row, p->title, C, 0, VSX_ATTR_BOLD);
	}
	if (L->xlabel_row >= 0) {
		int xw = vsx_utf8_cols(p->xlabel);
		int start = L->in_col + (L->in_cols - xw) / 2;
		if (start > C - xw)
			start = C - xw;
		if (start < 0)
			start = 0;
		pl_text(c, start, L->xlabel_row, p->xlabel, C, 0, 0);
	}
}

void pl_draw_legend(const pl_ctx *c, const vsx_plot *p, const pl_layout *L)
{
	if (L->legend_rows < 1)
		return;
	int start = L->in_col - 1;
	if (pl_legend_rows(p, start, c->cols) > L->legend_rows)
		start = 0;
	int row = 0, x = start, first = 1;
	for (int i = 0; i < p->nitems; i++) {
		const pl_item *it = &p->items[i];
		if (!pl_in_legend(p, i))
			continue;
		char sample[32];
		pl_item_sample(p, i, sample, sizeof sample);
		int w = vsx_utf8_cols(sample) + 1 + vsx_utf8_cols(it->label);
		if (!first && x + 3 + w <= c->cols) {
			x += 3;
		} else if (!first) {
			row++;
			x = start;
		}
		first = 0;
		if (row >= L->legend_rows)
			break;
		int r = L->legend_row + row;
		x = pl_text(c, x, r, sample, c->cols, it->color, 0);
		x = pl_text(c, x + 1, r, it->label, c->cols, 0, 0);
	}
}
