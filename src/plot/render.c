/* Draws a laid-out plot into a grid: the heat map, marker lines and
 * series on a dot canvas, series markers and marks; then the frame and
 * texts of decor.c. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/plot.h"
#include "internal.h"

#define MAX_MARKERS 1024
#define FAR 1e6 /* dot coordinates are clamped to +-FAR before clipping */


typedef struct {
	const vsx_plot *p;
	const pl_layout *L;
	vsx_canvas *cv;
	int w, h; /* dots */
} pl_area;

static double clampf(double v)
{
	return v < -FAR ? -FAR : v > FAR ? FAR : v;
}

/* dot coordinates; NAN for a point that is not drawn */
static double dot_x(const pl_area *a, double x)
{
	double f = pl_frac(x, a->L->x0, a->L->x1, a->p->xlog);
	if (isnan(f))
		return NAN;
	if (isinf(f))
		return f < 0 ? 0 : a->w - 1;
	return clampf(f * (a->w - 1));
}

static double dot_y(const pl_area *a, double y)
{
	double f = pl_frac(y, a->L->y0, a->L->y1, a->p->ylog);
	if (isnan(f))
		return NAN;
	if (isinf(f))
		return f > 0 ? 0 : a->h - 1;
	return clampf((1 - f) * (a->h - 1));
}

static int inside(double v, int n)
{
	return v > -0.5 && v < n - 0.5;
}

/* shades the data area; shaded[] (in_rows x in_cols, may be NULL)
 * marks the cells that got a shade */
static void draw_heat(const pl_ctx *c, const vsx_plot *p, const pl_layout *L,
		      unsigned char *shaded)
{
	static const char *const ascii[] = { " ", ".", ":", "-", "=", "+", "*", "#", "%", "@" };
	static const char *const utf8[] = { " ", "\u2591", "\u2592", "\u2593", "\u2588" };
	if (!p->heat || !isfinite(p->hzmin) || !isfinite(p->hzmax))
		return;
	int u = p->mode == VSX_CANVAS_BRAILLE;
	int nlev = u ? 5 : 10;
	double lo = p->hzmin, hi = p->hzmax;
	if (p->hzlog) {
		if (!(lo > 0) || !(hi > 0))
			return;
		lo = log10(lo);
		hi = log10(hi);
	}
	for (int r = 0; r < L->in_rows; r++) {
		int iy = (int)((L->in_rows - r - 0.5) / L->in_rows * p->hny);
		iy = iy < 0 ? 0 : iy >= p->hny ? p->hny - 1 : iy;
		for (int k = 0; k < L->in_cols; k++) {
			int ix = (int)((k + 0.5) / L->in_cols * p->hnx);
			ix = ix < 0 ? 0 : ix >= p->hnx ? p->hnx - 1 : ix;
			double z = p->heat[(size_t)iy * (size_t)p->hnx + (size_t)ix];
			if (isnan(z))
				continue;
			if (p->hzlog)
				z = z > 0 ? log10(z) : -INFINITY;
			double t = hi > lo ? (z - lo) / (hi - lo) : z > lo ? 1 : 0;
			int lev = t >= 1 ? nlev - 1 : t > 0 ? (int)(t * nlev) : 0;
			if (lev > 0) {
				pl_put(c, L->in_col + k, L->in_row + r, u ? utf8[lev] : ascii[lev], 0, 0);
				pl_shade(c, L->in_col + k, L->in_row + r, lev * 255 / (nlev - 1));
				if (shaded)
					shaded[(size_t)r * (size_t)L->in_cols + (size_t)k] = 1;
			}
		}
	}
}

typedef struct {
	int col, row, color;
	const char *glyph;
} pl_marker;

typedef struct {
	pl_marker m[MAX_MARKERS];
	int n;
} pl_markers;

static void add_marker(pl_markers *ms, const pl_area *a, double x, double y, const char *g,
		       int color)
{
	if (ms->n >= MAX_MARKERS)
		return;
	pl_marker *m = &ms->m[ms->n++];
	m->col = (int)lround(x) / pl_dots_per_col(a->p);
	m->row = (int)lround(y) / pl_dots_per_row(a->p);
	m->glyph = g;
	m->color = color;
}

/* the series' glyph every `spacing` cells of arc length, from `first` */
typedef struct {
	const char *glyph;
	double spacing, next, arc;
	int placed, have_point;
	double px, py; /* the first visible point */
} pl_walk;

static void walk_segment(pl_walk *wk, pl_markers *ms, const pl_area *a, double x0, double y0,
			 double x1, double y1, int color)
{
	if (!wk->have_point) {
		wk->have_point = 1;
		wk->px = x0;
		wk->py = y0;
	}
	if (!wk->glyph)
		return;
	double dc = (x1 - x0) / pl_dots_per_col(a->p), dr = (y1 - y0) / pl_dots_per_row(a->p);
	double ds = hypot(dc, 2 * dr); /* a cell is about twice as tall as wide */
	while (wk->next <= wk->arc + ds && ms->n < MAX_MARKERS) {
		double t = ds > 0 ? (wk->next - wk->arc) / ds : 0;
		add_marker(ms, a, x0 + t * (x1 - x0), y0 + t * (y1 - y0), wk->glyph, color);
		wk->placed++;
		wk->next += wk->spacing;
	}
	wk->arc += ds;
}

static void draw_segment(const pl_area *a, pl_walk *wk, pl_markers *ms, double x0, double y0,
			 double x1, double y1, int color)
{
	if (!vsx_clip_segment(&x0, &y0, &x1, &y1, a->w - 1, a->h - 1))
		return;
	vsx_canvas_line(a->cv, (int)lround(x0), (int)lround(y0), (int)lround(x1),
			(int)lround(y1), color);
	walk_segment(wk, ms, a, x0, y0, x1, y1, color);
}

static void draw_series(const pl_area *a, const pl_item *it, int ink, pl_walk *wk,
			pl_markers *ms)
{
	double px = 0, py = 0;
	int run = 0;
	for (int k = 0; k <= it->n; k++) {
		double x = k < it->n ? dot_x(a, it->x[k]) : NAN;
		double y = k < it->n ? dot_y(a, it->y[k]) : NAN;
		if (isnan(x) || isnan(y)) {
			/* a point on its own is a dot */
			if (run == 1 && inside(px, a->w) && inside(py, a->h))
				draw_segment(a, wk, ms, px, py, px, py, ink);
			run = 0;
			continue;
		}
		if (run)
			draw_segment(a, wk, ms, px, py, x, y, ink);
		px = x;
		py = y;
		run++;
	}
}

/* marker lines, then series, on the canvas; the series' glyphs along
 * them. Marker lines go first, so data take the colour of shared cells. */
static void draw_lines(const pl_area *a, pl_markers *ms)
{
	const vsx_plot *p = a->p;
	for (int i = 0; i < p->nitems; i++) {
		const pl_item *it = &p->items[i];
		int ink = p->color ? it->color : 0; /* the canvas keeps colours */
		if (it->kind == PL_VLINE) {
			double x = dot_x(a, it->v);
			if (!isnan(x) && inside(x, a->w))
				for (int y = 0; y < a->h; y += 2)
					vsx_canvas_dot(a->cv, (int)lround(x), y, ink);
		} else if (it->kind == PL_HLINE) {
			double y = dot_y(a, it->v);
			if (!isnan(y) && inside(y, a->h))
				for (int x = 0; x < a->w; x += 2)
					vsx_canvas_dot(a->cv, x, (int)lround(y), ink);
		}
	}
	int markers = a->L->frame && pl_series_markers(p), nser = 0, j = 0;
	for (int i = 0; i < p->nitems; i++)
		nser += p->items[i].kind == PL_SERIES && p->items[i].label;
	double spacing = a->L->in_cols / 4.0;
	spacing = spacing < 8 ? 8 : spacing > 20 ? 20 : spacing;
	for (int i = 0; i < p->nitems; i++) {
		const pl_item *it = &p->items[i];
		if (it->kind != PL_SERIES)
			continue;
		pl_walk wk = { NULL, spacing, 0, 0, 0, 0, 0, 0 };
		if (markers && it->label) {
			/* staggered, so that two series' glyphs do not pile up */
			wk.glyph = pl_item_glyph(p, i);
			wk.next = spacing * (j + 0.5) / nser;
			j++;
		}
		draw_series(a, it, p->color ? it->color : 0, &wk, ms);
		if (wk.glyph && !wk.placed && wk.have_point)
			add_marker(ms, a, wk.px, wk.py, wk.glyph, it->color);
	}
}

/* the canvas and the glyphs on it into the grid */
static void draw_data(const pl_ctx *c, const vsx_plot *p, const pl_layout *L,
		      const unsigned char *shaded)
{
	pl_area a = { p, L, vsx_canvas_alloc(L->in_cols, L->in_rows, p->mode), 0, 0 };
	pl_markers *ms = malloc(sizeof *ms);
	if (!a.cv || !ms) {
		vsx_canvas_free(a.cv);
		free(ms);
		return;
	}
	ms->n = 0;
	a.w = vsx_canvas_dots_x(a.cv);
	a.h = vsx_canvas_dots_y(a.cv);
	draw_lines(&a, ms);
	long long cc = c->col0 + L->in_col, cr = c->row0 + L->in_row;
	if (cc >= INT_MIN && cc <= INT_MAX && cr >= INT_MIN && cr <= INT_MAX)
		vsx_canvas_render(a.cv, c->g, (int)cc, (int)cr);
	/* ASCII lines over shades take "'" "," ";", which no shade is */
	for (int r = 0; shaded && r < L->in_rows; r++)
		for (int k = 0; k < L->in_cols; k++) {
			static const char *const over[4] = { "", "'", ",", ";" };
			int fg, bits = vsx_canvas_cell(a.cv, k, r, &fg);
			if (bits && shaded[(size_t)r * (size_t)L->in_cols + (size_t)k])
				pl_put(c, L->in_col + k, L->in_row + r, over[bits & 3], fg, 0);
		}
	for (int i = 0; i < ms->n; i++)
		pl_put(c, L->in_col + ms->m[i].col, L->in_row + ms->m[i].row, ms->m[i].glyph,
		       ms->m[i].color, 0);
	vsx_canvas_free(a.cv);
	free(ms);
}

static void draw_marks(const pl_ctx *c, const vsx_plot *p, const pl_layout *L)
{
	pl_area a = { p, L, NULL, L->in_cols * pl_dots_per_col(p), L->in_rows * pl_dots_per_row(p) };
	for (int i = 0; i < p->nmarks; i++) {
		const pl_mark *m = &p->marks[i];
		double x = dot_x(&a, m->x), y = dot_y(&a, m->y);
		if (isnan(x) || isnan(y) || !inside(x, a.w) || !inside(y, a.h))
			continue;
		pl_put(c, L->in_col + (int)lround(x) / pl_dots_per_col(p),
		       L->in_row + (int)lround(y) / pl_dots_per_row(p), m->glyph, m->color, 0);
	}
}

/* an axis fraction inside the axis; +-inf stand at its ends */
static int on_axis(double f)
{
	return isinf(f) || (f >= -1e-9 && f <= 1 + 1e-9);
}

/* the tags of labelled marker lines: on the top frame above a vline,
 * on the right frame beside an hline */
static void draw_tags(const pl_ctx *c, const vsx_plot *p, const pl_layout *L)
{
	for (int i = 0; i < p->nitems; i++) {
		const pl_item *it = &p->items[i];
		const char *tag = pl_item_glyph(p, i);
		if (!*tag || it->kind == PL_SERIES)
			continue;
		if (it->kind == PL_VLINE && on_axis(pl_frac(it->v, L->x0, L->x1, p->xlog)))
			pl_put(c, L->in_col + pl_x_cell(p, L, it->v), L->in_row - 1, tag, it->color, 0);
		if (it->kind == PL_HLINE && on_axis(pl_frac(it->v, L->y0, L->y1, p->ylog)))
			pl_put(c, L->in_col + L->in_cols, L->in_row + pl_y_cell(p, L, it->v), tag,
			       it->color, 0);
	}
}

void vsx_plot_render(vsx_plot *p, vsx_grid *g, int col0, int row0)
{
	if (!p || !g || !g->cells)
		return;
	pl_layout L;
	pl_layout_compute(p, &L);
	pl_ctx c = { g, col0, row0, p->cols, p->rows, p->color };
	for (int r = 0; r < p->rows; r++)
		for (int k = 0; k < p->cols; k++) {
			pl_put(&c, k, r, "", 0, 0);
			pl_shade(&c, k, r, 0);
		}
	if (L.in_cols < 1 || L.in_rows < 1)
		return;
	unsigned char *shaded = p->heat && p->mode == VSX_CANVAS_ASCII
					? calloc((size_t)L.in_cols * (size_t)L.in_rows, 1)
					: NULL;
	draw_heat(&c, p, &L, shaded);
	draw_data(&c, p, &L, shaded);
	free(shaded);
	draw_marks(&c, p, &L);
	if (!L.frame)
		return;
	pl_draw_frame(&c, p, &L);
	draw_tags(&c, p, &L);
	pl_draw_texts(&c, p, &L);
	pl_draw_legend(&c, p, &L);
}
