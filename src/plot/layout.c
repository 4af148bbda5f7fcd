/* Where the parts of a plot go: header, frame, data area, tick labels,
 * axis label and legend, degrading gracefully on small plots; the
 * legend's glyphs and samples. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vsx/plot.h"
#include "internal.h"

/* Series markers: ASCII that is no heat-map shade (" .:-=+*#%@");
 * marker lines are tagged with capitals on the frame. */
static const char *const glyphs[] = { "o", "x", "^", "v", "s", "d", "<", ">", "z", "w" };
static const char *const tags[] = { "A", "B", "C", "D", "E", "F", "G", "H", "J", "K", "L",
				    "M", "N", "P", "R", "S", "T", "U", "V", "W", "X", "Y", "Z" };
#define NGLYPHS (int)(sizeof glyphs / sizeof *glyphs)
#define NTAGS (int)(sizeof tags / sizeof *tags)

#define LEGEND_GAP 3
#define LEGEND_MAX_ROWS 3

int pl_series_markers(const vsx_plot *p)
{
	int n = 0;
	for (int i = 0; i < p->nitems; i++)
		n += p->items[i].kind == PL_SERIES && p->items[i].label;
	return n >= 2 || (n >= 1 && p->heat);
}

int pl_glyph_lines(const vsx_plot *p)
{
	return p->heat && p->mode == VSX_CANVAS_ASCII;
}

static int has_glyph(const vsx_plot *p, int i, int markers)
{
	const pl_item *it = &p->items[i];
	return it->label && it->kind != PL_KEY && (it->kind != PL_SERIES || markers);
}

const char *pl_item_glyph(const vsx_plot *p, int i)
{
	int markers = pl_series_markers(p);
	if (i < 0 || i >= p->nitems)
		return "";
	if (p->items[i].kind == PL_KEY)
		return p->items[i].glyph;
	if (!has_glyph(p, i, markers))
		return "";
	int series = p->items[i].kind == PL_SERIES, k = series ? 0 : p->tag0;
	for (int j = 0; j < i; j++)
		k += has_glyph(p, j, markers) && (p->items[j].kind == PL_SERIES) == series;
	return series ? glyphs[k % NGLYPHS] : tags[k % NTAGS];
}

/* a series' sample: what its line is drawn with around its glyph g */
static void series_sample(const vsx_plot *p, const pl_item *it, const char *g, char *buf,
			  size_t n)
{
	int u = p->mode == VSX_CANVAS_BRAILLE;
	if (it->style == VSX_LINE_STEMS)
		snprintf(buf, n, "%s%s", u ? "\u2847" : ":", g); /* a stem, its glyph on top */
	else if (!u && pl_glyph_lines(p))
		snprintf(buf, n, "%s%s%s", g, g, g);
	else if (it->style == VSX_LINE_DASHED)
		snprintf(buf, n, u ? "\u2504%s\u2504" : "' %s '", *g ? g : (u ? "" : " "));
	else if (it->style == VSX_LINE_DOTTED)
		snprintf(buf, n, u ? "\u2508%s\u2508" : ". %s .", *g ? g : (u ? "" : " "));
	else if (u)
		snprintf(buf, n, "\u2500%s\u2500", g);
	else
		snprintf(buf, n, "'%s.", g);
}

const char *pl_item_sample(const vsx_plot *p, int i, char *buf, size_t n)
{
	const pl_item *it = &p->items[i];
	const char *g = pl_item_glyph(p, i);
	int u = p->mode == VSX_CANVAS_BRAILLE;
	switch (it->kind) {
	case PL_SERIES:
		series_sample(p, it, g, buf, n);
		break;
	case PL_VLINE:
		snprintf(buf, n, "%s%s", g, u ? "\u2506" : ":");
		break;
	case PL_HLINE:
		snprintf(buf, n, "%s%s", u ? "\u2504" : "- -", g);
		break;
	default:
		snprintf(buf, n, "%s", g);
		break;
	}
	return buf;
}

static int entry_width(const vsx_plot *p, int i)
{
	char b[32];
	return vsx_utf8_cols(pl_item_sample(p, i, b, sizeof b)) + 1 +
	       vsx_utf8_cols(p->items[i].label);
}

int pl_in_legend(const vsx_plot *p, int i)
{
	const pl_item *it = &p->items[i];
	return it->label && !((it->kind == PL_VLINE || it->kind == PL_HLINE) && isnan(it->v));
}

int pl_legend_rows(const vsx_plot *p, int start, int cols)
{
	int rows = 0, x = start;
	for (int i = 0; i < p->nitems; i++) {
		if (!pl_in_legend(p, i))
			continue;
		int w = entry_width(p, i);
		if (rows && x + LEGEND_GAP + w <= cols) {
			x += LEGEND_GAP + w;
		} else {
			rows++;
			x = start + w;
		}
	}
	return rows;
}

int pl_dots_per_col(const vsx_plot *p)
{
	return p->mode == VSX_CANVAS_BRAILLE ? 2 : 1;
}

int pl_dots_per_row(const vsx_plot *p)
{
	return p->mode == VSX_CANVAS_BRAILLE ? 4 : 2;
}

static double clamp01(double f)
{
	return f < 0 ? 0 : f > 1 ? 1 : f;
}

int pl_x_cell(const vsx_plot *p, const pl_layout *L, double v)
{
	double f = clamp01(pl_frac(v, L->x0, L->x1, p->xlog));
	int w = L->in_cols * pl_dots_per_col(p);
	return (int)lround(f * (w - 1)) / pl_dots_per_col(p);
}

int pl_y_cell(const vsx_plot *p, const pl_layout *L, double v)
{
	double f = clamp01(pl_frac(v, L->y0, L->y1, p->ylog));
	int h = L->in_rows * pl_dots_per_row(p);
	return (int)lround((1 - f) * (h - 1)) / pl_dots_per_row(p);
}

double pl_x_at(const vsx_plot *p, const pl_layout *L, double v)
{
	double f = clamp01(pl_frac(v, L->x0, L->x1, p->xlog));
	int d = pl_dots_per_col(p), w = L->in_cols * d;
	return (f * (w - 1) + 0.5) / d;
}

double pl_y_at(const vsx_plot *p, const pl_layout *L, double v)
{
	double f = clamp01(pl_frac(v, L->y0, L->y1, p->ylog));
	int d = pl_dots_per_row(p), h = L->in_rows * d;
	return ((1 - f) * (h - 1) + 0.5) / d;
}

/* whether the labelled x ticks fit on one row without touching */
static int xlabels_fit(const vsx_plot *p, const pl_layout *L)
{
	int end = -2;
	for (int i = 0; i < L->nxt; i++) {
		const char *s = L->xt[i].label;
		if (!*s)
			continue;
		int len = vsx_utf8_cols(s);
		int start = L->in_col + pl_x_cell(p, L, L->xt[i].v) - (len - 1) / 2;
		if (start > p->cols - len)
			start = p->cols - len;
		if (start < 0)
			start = 0;
		if (len > p->cols || start < end + 2)
			return 0;
		end = start + len;
	}
	return 1;
}

static int gen_ticks(double lo, double hi, int maxn, int log, int sci, vsx_tick *t)
{
	return log ? vsx_ticks_log_as(lo, hi, maxn, sci, t, PL_MAXTICKS)
		   : vsx_ticks_linear(lo, hi, maxn, t, PL_MAXTICKS);
}

#define MAXN 64 /* labelled ticks per axis, whatever the size */

/* about one y label every third row */
static int y_maxn(int rows)
{
	int n = 1 + rows / 3;
	int min = rows >= 5 ? 3 : 2;
	return n < min ? min : n > MAXN ? MAXN : n;
}

void pl_layout_compute(const vsx_plot *p, pl_layout *L)
{
	int C = p->cols, R = p->rows;
	memset(L, 0, offsetof(pl_layout, xt));
	L->title_row = L->ylabel_row = L->xtick_row = L->xlabel_row = L->legend_row = -1;
	pl_resolve_x(p, &L->x0, &L->x1);
	L->frame = C >= 3 && R >= 3;
	if (!L->frame) {
		L->in_cols = C;
		L->in_rows = R;
		double step;
		pl_resolve_y(p, L->x0, L->x1, y_maxn(R), &L->y0, &L->y1, &step);
		return;
	}
	/* rows: each part only while the data keep enough of them */
	int avail = R - 2;
	int xt = avail - 1 >= 2;
	avail -= xt;
	int leg = p->no_legend ? 0 : pl_legend_rows(p, 0, C);
	if (leg > LEGEND_MAX_ROWS)
		leg = LEGEND_MAX_ROWS;
	if (leg > avail - 3)
		leg = avail - 3 > 0 ? avail - 3 : 0;
	avail -= leg;
	/* the axis labels before the title, which shares the y label's row
	 * when both fit on it */
	int tw = vsx_utf8_cols(p->title), yw = vsx_utf8_cols(p->ylabel);
	int yl = yw && avail - 1 >= 4;
	avail -= yl;
	int xl = p->xlabel && *p->xlabel && avail - 1 >= 5;
	avail -= xl;
	int ti = 0;
	if (tw && yl && yw + 2 + tw <= C)
		ti = 1; /* on the y label's row */
	else if (tw && avail - 1 >= 6)
		ti = 2;
	avail -= ti == 2;

	int r = 0;
	if (ti == 2)
		L->title_row = r++;
	if (yl)
		L->ylabel_row = r++;
	if (ti == 1)
		L->title_row = L->ylabel_row;
	L->in_row = r + 1;
	L->in_rows = avail;
	r = L->in_row + avail + 1;
	if (xt)
		L->xtick_row = r++;
	if (xl)
		L->xlabel_row = r++;
	if (leg) {
		L->legend_row = r;
		L->legend_rows = leg;
	}

	/* y ticks, whose labels decide the width left for the data */
	int maxn = y_maxn(L->in_rows);
	double step;
	pl_resolve_y(p, L->x0, L->x1, maxn, &L->y0, &L->y1, &step);
	/* an autoscaled range ends on ticks of the step it was rounded to */
	if (step > 0)
		L->nyt = vsx_ticks_step(L->y0, L->y1, step, L->yt, PL_MAXTICKS);
	else
		L->nyt = gen_ticks(L->y0, L->y1, maxn, p->ylog, p->log_sci, L->yt);
	for (int i = 0; i < L->nyt; i++) {
		int w = vsx_utf8_cols(L->yt[i].label);
		if (w > L->ylab_w)
			L->ylab_w = w;
	}
	if (L->ylab_w && L->ylab_w < p->ylabel_cols)
		L->ylab_w = p->ylabel_cols;
	if (L->ylab_w && C - L->ylab_w - 3 >= 4) {
		L->in_col = L->ylab_w + 2;
		L->in_cols = C - L->ylab_w - 3;
	} else {
		L->ylab_w = 0;
		L->in_col = 1;
		L->in_cols = C - 2;
	}

	/* x ticks: as many as fit with their labels apart */
	int n0 = L->in_cols / 6;
	n0 = n0 < 2 ? 2 : n0 > MAXN ? MAXN : n0;
	for (int n = n0; n >= 2; n--) {
		L->nxt = gen_ticks(L->x0, L->x1, n, p->xlog, p->log_sci, L->xt);
		if (!xt || xlabels_fit(p, L))
			break;
	}
}

void vsx_plot_range(const vsx_plot *p, double *xmin, double *xmax, double *ymin, double *ymax)
{
	pl_layout L;
	double nan = NAN;
	if (!p) {
		L.x0 = L.x1 = L.y0 = L.y1 = nan;
	} else {
		pl_layout_compute(p, &L);
	}
	if (xmin)
		*xmin = L.x0;
	if (xmax)
		*xmax = L.x1;
	if (ymin)
		*ymin = L.y0;
	if (ymax)
		*ymax = L.y1;
}

int vsx_plot_area(const vsx_plot *p, int *col, int *row, int *cols, int *rows)
{
	pl_layout L;
	if (!p) {
		memset(&L, 0, offsetof(pl_layout, xt));
	} else {
		pl_layout_compute(p, &L);
	}
	if (col)
		*col = L.in_col;
	if (row)
		*row = L.in_row;
	if (cols)
		*cols = L.in_cols;
	if (rows)
		*rows = L.in_rows;
	return p ? L.frame : 0;
}
