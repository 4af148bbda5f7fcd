/* Draws a laid-out plot into a grid: the heat map, marker lines and
 * series on a dot canvas, series markers and marks; then the frame and
 * texts of decor.c. A grid that records (vsx_grid_record) also gets the
 * lines and glyphs from the data, in cell units. */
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
	const pl_ctx *c;
	vsx_canvas *cv;
	int w, h;      /* dots */
	double ox, oy; /* the data area's corner in the grid, cells */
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

/* a dot coordinate in the grid's cells (the dot's centre) */
static double cell_x(const pl_area *a, double x)
{
	return a->ox + (x + 0.5) / pl_dots_per_col(a->p);
}

static double cell_y(const pl_area *a, double y)
{
	return a->oy + (y + 0.5) / pl_dots_per_row(a->p);
}

static int inside(double v, int n)
{
	return v > -0.5 && v < n - 0.5;
}

static const char *const shades_ascii[] = { " ", ".", ":", "-", "=", "+", "*", "#", "%", "@" };
static const char *const shades_utf8[] = { " ", "\u2591", "\u2592", "\u2593", "\u2588" };

int vsx_plot_shades(int mode, const char *const **glyphs)
{
	int u = mode == VSX_CANVAS_BRAILLE;
	if (glyphs)
		*glyphs = u ? shades_utf8 : shades_ascii;
	return u ? 5 : 10;
}

/* shades the data area: the glyph of the level, the value under it */
static void draw_heat(const pl_ctx *c, const vsx_plot *p, const pl_layout *L)
{
	const char *const *glyph;
	int nlev = vsx_plot_shades(p->mode, &glyph);
	if (!p->heat || !isfinite(p->hzmin) || !isfinite(p->hzmax))
		return;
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
			t = t > 1 ? 1 : t > 0 ? t : 0;
			int lev = t >= 1 ? nlev - 1 : (int)(t * nlev);
			if (lev > 0)
				pl_put(c, L->in_col + k, L->in_row + r, glyph[lev], 0,
				       c->rec ? VSX_ATTR_VEC : 0);
			pl_shade(c, L->in_col + k, L->in_row + r, 1 + (int)lround(t * 254));
		}
	}
}

typedef struct {
	int col, row, color;
	double x, y; /* exact, in the grid's cells */
	const char *glyph;
} pl_marker;

typedef struct {
	pl_marker m[MAX_MARKERS];
	int n;
} pl_markers;

static void add_marker(pl_markers *ms, const pl_area *a, double x, double y, const char *g,
		       int color)
{
	if (!ms || ms->n >= MAX_MARKERS)
		return;
	pl_marker *m = &ms->m[ms->n++];
	m->col = (int)lround(x) / pl_dots_per_col(a->p);
	m->row = (int)lround(y) / pl_dots_per_row(a->p);
	m->x = cell_x(a, x);
	m->y = cell_y(a, y);
	m->glyph = g;
	m->color = color;
}

/* a series as it is drawn: its glyph every `spacing` cells of arc
 * length from `next`, its dashes, and its recorded path */
typedef struct {
	const char *glyph;
	double spacing, next, arc;
	int placed, have_point;
	double px, py; /* the first visible point */
	int dashed;    /* 0 solid, 1 dashed, 2 dotted */
	double dash;   /* dots into the dash pattern */
	vec_pb *b;     /* NULL: not recorded */
	pl_markers *ms;
} pl_walk;

static void walk_markers(pl_walk *wk, const pl_area *a, double x0, double y0, double x1,
			 double y1, int color)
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
	while (wk->next <= wk->arc + ds && wk->ms && wk->ms->n < MAX_MARKERS) {
		double t = ds > 0 ? (wk->next - wk->arc) / ds : 0;
		add_marker(wk->ms, a, x0 + t * (x1 - x0), y0 + t * (y1 - y0), wk->glyph, color);
		wk->placed++;
		wk->next += wk->spacing;
	}
	wk->arc += ds;
}

static void canvas_line(const pl_area *a, double x0, double y0, double x1, double y1, int ink)
{
	vsx_canvas_line(a->cv, (int)lround(x0), (int)lround(y0), (int)lround(x1), (int)lround(y1),
			ink);
}

/* the dashes of a segment: on for `on` dots of length, off for `off`
 * (wk->dashed 1: dashes, 2: dots) */
static void dash_segment(const pl_area *a, pl_walk *wk, double x0, double y0, double x1,
			 double y1, int ink)
{
	int u = a->p->mode == VSX_CANVAS_BRAILLE;
	double on = wk->dashed == 2 ? 1 : u ? 4 : 3, off = wk->dashed == 2 && u ? 2 : wk->dashed == 2 ? 1 : 2;
	double period = on + off;
	double len = hypot(x1 - x0, y1 - y0), s = 0;
	if (len == 0) {
		if (fmod(wk->dash, period) < on)
			canvas_line(a, x0, y0, x0, y0, ink);
		return;
	}
	while (s < len) {
		double ph = fmod(wk->dash + s, period);
		double step = ph < on ? on - ph : period - ph;
		double e = fmin(len, s + step);
		double d = fmax(s, e - 1); /* the dash's last dot, not the gap's first */
		if (ph < on)
			canvas_line(a, x0 + (x1 - x0) * s / len, y0 + (y1 - y0) * s / len,
				    x0 + (x1 - x0) * d / len, y0 + (y1 - y0) * d / len, ink);
		s = e + 1e-9;
	}
	wk->dash += len;
}

static void draw_segment(const pl_area *a, pl_walk *wk, double x0, double y0, double x1,
			 double y1, int color)
{
	double sx = x0, sy = y0;
	if (!vsx_clip_segment(&x0, &y0, &x1, &y1, a->w - 1, a->h - 1))
		return;
	if (wk->b && (x0 != sx || y0 != sy))
		wk->b->pen = 0; /* it enters the area here: a new piece */
	if (wk->dashed)
		dash_segment(a, wk, x0, y0, x1, y1, color);
	else
		canvas_line(a, x0, y0, x1, y1, color);
	if (wk->b) {
		vec_line(wk->b, cell_x(a, x0), cell_y(a, y0));
		vec_line(wk->b, cell_x(a, x1), cell_y(a, y1));
	}
	walk_markers(wk, a, x0, y0, x1, y1, color);
}

/* stems from the bottom of the area to each point, the glyph on top */
static void draw_stems(const pl_area *a, const pl_item *it, int ink, pl_walk *wk)
{
	for (int k = 0; k < it->n; k++) {
		double x = dot_x(a, it->x[k]), y = dot_y(a, it->y[k]);
		if (isnan(x) || isnan(y) || !inside(x, a->w))
			continue;
		y = y < 0 ? 0 : y > a->h - 1 ? a->h - 1 : y;
		canvas_line(a, x, a->h - 1, x, y, ink);
		if (wk->b) {
			vec_move(wk->b, cell_x(a, x), cell_y(a, a->h - 1));
			vec_line(wk->b, cell_x(a, x), cell_y(a, y));
		}
		if (wk->glyph)
			add_marker(wk->ms, a, x, y, wk->glyph, it->color);
	}
	wk->glyph = NULL; /* placed */
}

static void draw_series(const pl_area *a, const pl_item *it, int ink, pl_walk *wk)
{
	if (it->style == VSX_LINE_STEMS) {
		draw_stems(a, it, ink, wk);
		return;
	}
	wk->dashed = it->style == VSX_LINE_DASHED ? 1 : it->style == VSX_LINE_DOTTED ? 2 : 0;
	double px = 0, py = 0;
	int run = 0;
	for (int k = 0; k <= it->n; k++) {
		double x = k < it->n ? dot_x(a, it->x[k]) : NAN;
		double y = k < it->n ? dot_y(a, it->y[k]) : NAN;
		if (isnan(x) || isnan(y)) {
			/* a point on its own is a dot */
			if (run == 1 && inside(px, a->w) && inside(py, a->h))
				draw_segment(a, wk, px, py, px, py, ink);
			run = 0;
			if (wk->b)
				wk->b->pen = 0;
			continue;
		}
		if (run)
			draw_segment(a, wk, px, py, x, y, ink);
		px = x;
		py = y;
		run++;
	}
}

/* a marker line across the area: dots on the canvas (braille), a
 * recorded dotted line */
static void marker_line(const pl_area *a, const pl_item *it, int ink)
{
	int v = it->kind == PL_VLINE;
	double at = v ? dot_x(a, it->v) : dot_y(a, it->v);
	if (isnan(at) || !inside(at, v ? a->w : a->h))
		return;
	int braille = a->p->mode == VSX_CANVAS_BRAILLE, q = (int)lround(at);
	for (int d = 0; braille && d < (v ? a->h : a->w); d += 2)
		vsx_canvas_dot(a->cv, v ? q : d, v ? d : q, ink);
	if (a->c->rec) {
		vec_pb b = { 0 };
		vec_move(&b, cell_x(a, v ? at : 0), cell_y(a, v ? 0 : at));
		vec_line(&b, cell_x(a, v ? at : a->w - 1), cell_y(a, v ? a->h - 1 : at));
		vec_path(a->c->g, &b, ink, VEC_DOTTED);
	}
}

/* ASCII marker lines, in the cells no data took: ':' down a vline,
 * '- - -' along an hline */
static void ascii_marker_lines(const pl_area *a)
{
	const vsx_plot *p = a->p;
	const pl_layout *L = a->L;
	for (int i = 0; p->mode == VSX_CANVAS_ASCII && i < p->nitems; i++) {
		const pl_item *it = &p->items[i];
		int v = it->kind == PL_VLINE;
		if (!v && it->kind != PL_HLINE)
			continue;
		double at = v ? dot_x(a, it->v) : dot_y(a, it->v);
		if (isnan(at) || !inside(at, v ? a->w : a->h))
			continue;
		int q = (int)lround(at) / (v ? 1 : 2), n = v ? L->in_rows : L->in_cols;
		for (int k = 0; k < n; k += v ? 1 : 2) {
			int col = v ? q : k, row = v ? k : q;
			if (vsx_canvas_cell(a->cv, col, row, NULL))
				continue;
			pl_put(a->c, L->in_col + col, L->in_row + row, v ? ":" : "-", it->color,
			       a->c->rec ? VSX_ATTR_VEC : 0);
		}
	}
}

/* with glyph lines (ASCII over a heat map): which series' glyph each
 * cell shows, 0 none */
static void glyph_owners(const pl_area *a, int *own)
{
	const vsx_plot *p = a->p;
	pl_area s = *a;
	s.cv = vsx_canvas_alloc(a->L->in_cols, a->L->in_rows, p->mode);
	s.c = &(pl_ctx){ a->c->g, 0, 0, 0, 0, 0, 0 };
	for (int i = 0; s.cv && i < p->nitems; i++) {
		const pl_item *it = &p->items[i];
		if (it->kind != PL_SERIES || !*pl_item_glyph(p, i))
			continue;
		vsx_canvas_clear(s.cv);
		pl_walk wk = { 0 };
		draw_series(&s, it, 1, &wk);
		for (int r = 0; r < a->L->in_rows; r++)
			for (int k = 0; k < a->L->in_cols; k++)
				if (vsx_canvas_cell(s.cv, k, r, NULL))
					own[(size_t)r * (size_t)a->L->in_cols + (size_t)k] = i + 1;
	}
	vsx_canvas_free(s.cv);
}

/* marker lines, then series, on the canvas; the series' glyphs along
 * them. Marker lines go first, so data take the colour of shared cells. */
static void draw_lines(const pl_area *a, pl_markers *ms)
{
	const vsx_plot *p = a->p;
	for (int i = 0; i < p->nitems; i++) {
		const pl_item *it = &p->items[i];
		if (it->kind == PL_VLINE || it->kind == PL_HLINE)
			marker_line(a, it, p->color ? it->color : 0); /* the canvas keeps colours */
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
		vec_pb b = { 0 };
		pl_walk wk = { 0 };
		wk.spacing = spacing;
		wk.ms = ms;
		wk.b = a->c->rec ? &b : NULL;
		if (markers && it->label) {
			/* staggered, so that two series' glyphs do not pile up */
			wk.glyph = pl_item_glyph(p, i);
			wk.next = spacing * (j + 0.5) / nser;
			j++;
		}
		int ink = p->color ? it->color : 0;
		draw_series(a, it, ink, &wk);
		if (wk.glyph && !wk.placed && wk.have_point)
			add_marker(ms, a, wk.px, wk.py, wk.glyph, it->color);
		int style = it->style == VSX_LINE_DASHED ? VEC_DASHED
			    : it->style == VSX_LINE_DOTTED ? VEC_DOTTED
			    : it->style == VSX_LINE_STEMS ? VEC_STEMS : VEC_SOLID;
		if (wk.b)
			vec_path(a->c->g, &b, ink, style | (p->heat ? VEC_CASED : 0));
	}
}

/* the canvas and the glyphs on it into the grid */
static void draw_data(const pl_ctx *c, const vsx_plot *p, const pl_layout *L)
{
	pl_area a = { p, L, c, vsx_canvas_alloc(L->in_cols, L->in_rows, p->mode), 0, 0,
		      (double)(c->col0 + L->in_col), (double)(c->row0 + L->in_row) };
	pl_markers *ms = malloc(sizeof *ms);
	size_t ncell = (size_t)L->in_cols * (size_t)L->in_rows;
	int *own = pl_glyph_lines(p) ? calloc(ncell, sizeof *own) : NULL;
	if (!a.cv || !ms || (pl_glyph_lines(p) && !own)) {
		vsx_canvas_free(a.cv);
		free(ms);
		free(own);
		return;
	}
	ms->n = 0;
	a.w = vsx_canvas_dots_x(a.cv);
	a.h = vsx_canvas_dots_y(a.cv);
	draw_lines(&a, ms);
	if (own)
		glyph_owners(&a, own);
	long long cc = c->col0 + L->in_col, cr = c->row0 + L->in_row;
	if (cc >= INT_MIN && cc <= INT_MAX && cr >= INT_MIN && cr <= INT_MAX)
		vsx_canvas_render(a.cv, c->g, (int)cc, (int)cr);
	for (int r = 0; r < L->in_rows; r++)
		for (int k = 0; k < L->in_cols; k++) {
			if (!vsx_canvas_cell(a.cv, k, r, NULL))
				continue;
			int o = own ? own[(size_t)r * (size_t)L->in_cols + (size_t)k] : 0;
			if (o)
				pl_put(c, L->in_col + k, L->in_row + r, pl_item_glyph(p, o - 1),
				       p->items[o - 1].color, 0);
			pl_flag(c, L->in_col + k, L->in_row + r);
		}
	ascii_marker_lines(&a);
	for (int i = 0; i < ms->n; i++) {
		const pl_marker *m = &ms->m[i];
		pl_put(c, L->in_col + m->col, L->in_row + m->row, m->glyph, m->color,
		       c->rec ? VSX_ATTR_VEC : 0);
		if (c->rec)
			vec_text(c->g, m->x, m->y, 0, m->glyph, c->color ? m->color : 0, 0,
				 p->heat ? VEC_CASED : 0);
	}
	vsx_canvas_free(a.cv);
	free(ms);
	free(own);
}

static void draw_marks(const pl_ctx *c, const vsx_plot *p, const pl_layout *L)
{
	pl_area a = { p, L, c, NULL, L->in_cols * pl_dots_per_col(p),
		      L->in_rows * pl_dots_per_row(p), (double)(c->col0 + L->in_col),
		      (double)(c->row0 + L->in_row) };
	for (int i = 0; i < p->nmarks; i++) {
		const pl_mark *m = &p->marks[i];
		double x = dot_x(&a, m->x), y = dot_y(&a, m->y);
		if (isnan(x) || isnan(y) || !inside(x, a.w) || !inside(y, a.h))
			continue;
		pl_put(c, L->in_col + (int)lround(x) / pl_dots_per_col(p),
		       L->in_row + (int)lround(y) / pl_dots_per_row(p), m->glyph, m->color,
		       c->rec ? VSX_ATTR_VEC : 0);
		if (c->rec)
			vec_text(c->g, cell_x(&a, x), cell_y(&a, y), 0, m->glyph,
				 c->color ? m->color : 0, VSX_ATTR_BOLD, p->heat ? VEC_CASED : 0);
	}
}

/* an axis fraction inside the axis; +-inf stand at its ends */
static int on_axis(double f)
{
	return isinf(f) || (f >= -1e-9 && f <= 1 + 1e-9);
}

typedef struct {
	double f;   /* the line's place on its axis */
	int i;      /* the item */
	int cell;   /* the cell its tag takes */
} pl_tag;

static int cmp_tag(const void *x, const void *y)
{
	const pl_tag *a = x, *b = y;
	return a->f < b->f ? -1 : a->f > b->f ? 1 : a->i - b->i;
}

/* Places the tags of one kind of marker line along the frame, in the
 * order of their lines: one that would take a cell already taken moves
 * on to the next free one (towards the end of the axis, back from it
 * at the end), so that two lines a cell apart show both letters. */
static void place_tags(const pl_ctx *c, const vsx_plot *p, const pl_layout *L, int kind)
{
	pl_tag t[64];
	int n = 0, v = kind == PL_VLINE, len = v ? L->in_cols : L->in_rows;
	for (int i = 0; i < p->nitems && n < 64; i++) {
		const pl_item *it = &p->items[i];
		if (it->kind != kind || !*pl_item_glyph(p, i))
			continue;
		double f = v ? pl_frac(it->v, L->x0, L->x1, p->xlog)
			     : pl_frac(it->v, L->y0, L->y1, p->ylog);
		if (!on_axis(f))
			continue;
		f = isinf(f) ? (f > 0 ? 1 : 0) : f;
		t[n++] = (pl_tag){ v ? f : 1 - f, i, v ? pl_x_cell(p, L, it->v) : pl_y_cell(p, L, it->v) };
	}
	qsort(t, (size_t)n, sizeof *t, cmp_tag);
	for (int k = 1; k < n; k++)
		if (t[k].cell <= t[k - 1].cell)
			t[k].cell = t[k - 1].cell + 1;
	for (int k = n - 1; k >= 0; k--) /* back from the end */
		if (t[k].cell > len - 1 - (n - 1 - k))
			t[k].cell = len - 1 - (n - 1 - k);
	for (int k = 0; k < n; k++) {
		const pl_item *it = &p->items[t[k].i];
		const char *tag = pl_item_glyph(p, t[k].i);
		int moved = t[k].cell != (v ? pl_x_cell(p, L, it->v) : pl_y_cell(p, L, it->v));
		int col = v ? L->in_col + t[k].cell : L->in_col + L->in_cols;
		int row = v ? L->in_row - 1 : L->in_row + t[k].cell;
		pl_put(c, col, row, tag, it->color, c->rec ? VSX_ATTR_VEC : 0);
		if (!c->rec)
			continue;
		/* at the line, unless it moved aside */
		double x = c->col0 + col + 0.5, y = c->row0 + row + 0.5;
		if (!moved && v)
			x = c->col0 + L->in_col + pl_x_at(p, L, it->v);
		else if (!moved)
			y = c->row0 + L->in_row + pl_y_at(p, L, it->v);
		vec_text(c->g, x, y, 0, tag, c->color ? it->color : 0, VSX_ATTR_BOLD, 0);
	}
}

void vsx_plot_render(vsx_plot *p, vsx_grid *g, int col0, int row0)
{
	if (!p || !g || !g->cells)
		return;
	pl_layout L;
	pl_layout_compute(p, &L);
	pl_ctx c = { g, col0, row0, p->cols, p->rows, p->color, g->vec != NULL };
	for (int r = 0; r < p->rows; r++)
		for (int k = 0; k < p->cols; k++) {
			pl_put(&c, k, r, "", 0, 0);
			pl_shade(&c, k, r, 0);
		}
	if (L.in_cols < 1 || L.in_rows < 1)
		return;
	draw_heat(&c, p, &L);
	draw_data(&c, p, &L);
	draw_marks(&c, p, &L);
	if (!L.frame)
		return;
	pl_draw_frame(&c, p, &L);
	place_tags(&c, p, &L, PL_VLINE);
	place_tags(&c, p, &L, PL_HLINE);
	pl_draw_texts(&c, p, &L);
	pl_draw_legend(&c, p, &L);
}
