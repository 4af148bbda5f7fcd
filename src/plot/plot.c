/* The plot's content: series, marker lines, marks and a heat map (all
 * copied), and the data ranges after autoscaling. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/plot.h"
#include "internal.h"

#define MAX_POINTS 10000000

static char *dup_str(const char *s)
{
	if (!s)
		return NULL;
	size_t n = strlen(s) + 1;
	char *d = malloc(n);
	if (d)
		memcpy(d, s, n);
	return d;
}

/* a fixed end of a range: finite and, on a log axis, positive */
static double spec_end(double v, int log)
{
	return isfinite(v) && (!log || v > 0) ? v : NAN;
}

static void spec_range(double *lo, double *hi, int log)
{
	*lo = spec_end(*lo, log);
	*hi = spec_end(*hi, log);
	if (*lo > *hi) {
		double t = *lo;
		*lo = *hi;
		*hi = t;
	}
	if (*lo == *hi)
		*lo = *hi = NAN; /* empty: from the data */
}

vsx_plot *vsx_plot_alloc(int cols, int rows, const vsx_plot_spec *spec)
{
	if (cols < 1 || rows < 1 || cols > 65536 || rows > 65536)
		return NULL;
	vsx_plot *p = calloc(1, sizeof *p);
	if (!p)
		return NULL;
	p->cols = cols;
	p->rows = rows;
	p->xmin = p->xmax = p->ymin = p->ymax = NAN;
	p->mode = VSX_CANVAS_BRAILLE;
	if (spec) {
		p->title = dup_str(spec->title);
		p->xlabel = dup_str(spec->xlabel);
		p->ylabel = dup_str(spec->ylabel);
		if ((spec->title && !p->title) || (spec->xlabel && !p->xlabel) ||
		    (spec->ylabel && !p->ylabel)) {
			vsx_plot_free(p);
			return NULL;
		}
		p->xlog = spec->xlog != 0;
		p->ylabel_cols = spec->ylabel_cols > 0 ? spec->ylabel_cols : 0;
		p->no_legend = spec->no_legend != 0;
		p->log_sci = spec->log_sci != 0;
		p->tag0 = spec->tag0 > 0 ? spec->tag0 : 0;
		p->ylog = spec->ylog != 0;
		p->xmin = spec->xmin;
		p->xmax = spec->xmax;
		p->ymin = spec->ymin;
		p->ymax = spec->ymax;
		p->mode = spec->mode == VSX_CANVAS_BRAILLE ? VSX_CANVAS_BRAILLE : VSX_CANVAS_ASCII;
		p->color = spec->color != 0;
	}
	spec_range(&p->xmin, &p->xmax, p->xlog);
	spec_range(&p->ymin, &p->ymax, p->ylog);
	p->hzmin = p->hzmax = NAN;
	return p;
}

void vsx_plot_free(vsx_plot *p)
{
	if (!p)
		return;
	for (int i = 0; i < p->nitems; i++) {
		free(p->items[i].x);
		free(p->items[i].y);
		free(p->items[i].label);
	}
	free(p->items);
	free(p->marks);
	free(p->heat);
	free(p->title);
	free(p->xlabel);
	free(p->ylabel);
	free(p);
}

void *pl_grow(void *arr, int *cap, int n, size_t size, int first)
{
	if (n < *cap)
		return arr;
	int c = *cap ? 2 * *cap : first;
	void *a = realloc(arr, (size_t)c * size);
	if (a)
		*cap = c;
	return a;
}

static pl_item *new_item(vsx_plot *p, int kind, int color, const char *label)
{
	pl_item *items = pl_grow(p->items, &p->capitems, p->nitems, sizeof *items, 8);
	if (!items)
		return NULL;
	p->items = items;
	pl_item *it = &p->items[p->nitems];
	memset(it, 0, sizeof *it);
	it->kind = kind;
	it->color = color > 0 && color < VSX_NCOLORS ? color : 0;
	if (label && *label) {
		it->label = dup_str(label);
		if (!it->label)
			return NULL;
	}
	p->nitems++;
	return it;
}

void vsx_plot_series(vsx_plot *p, int n, const double *x, const double *y, int color,
		     const char *label)
{
	if (!p || n < 0 || n > MAX_POINTS || (n > 0 && (!x || !y)))
		return;
	double *cx = NULL, *cy = NULL;
	if (n > 0) {
		cx = malloc((size_t)n * sizeof *cx);
		cy = malloc((size_t)n * sizeof *cy);
		if (!cx || !cy) {
			free(cx);
			free(cy);
			return;
		}
		memcpy(cx, x, (size_t)n * sizeof *cx);
		memcpy(cy, y, (size_t)n * sizeof *cy);
	}
	pl_item *it = new_item(p, PL_SERIES, color, label);
	if (!it) {
		free(cx);
		free(cy);
		return;
	}
	it->n = n;
	it->x = cx;
	it->y = cy;
}

void vsx_plot_vline(vsx_plot *p, double x, int color, const char *label)
{
	pl_item *it = p ? new_item(p, PL_VLINE, color, label) : NULL;
	if (it)
		it->v = x;
}

void vsx_plot_hline(vsx_plot *p, double y, int color, const char *label)
{
	pl_item *it = p ? new_item(p, PL_HLINE, color, label) : NULL;
	if (it)
		it->v = y;
}

void vsx_plot_mark(vsx_plot *p, double x, double y, const char *glyph, int color)
{
	if (!p || !glyph || !*glyph)
		return;
	pl_mark *marks = pl_grow(p->marks, &p->capmarks, p->nmarks, sizeof *marks, 8);
	if (!marks)
		return;
	p->marks = marks;
	pl_mark *m = &p->marks[p->nmarks++];
	m->x = x;
	m->y = y;
	m->color = color > 0 && color < VSX_NCOLORS ? color : 0;
	size_t len;
	if (vsx_utf8_next(glyph, &len) < 0 || len >= sizeof m->glyph) {
		m->glyph[0] = '?';
		len = 1;
	} else {
		memcpy(m->glyph, glyph, len);
	}
	m->glyph[len] = '\0';
}

void vsx_plot_key(vsx_plot *p, const char *glyph, int color, const char *label)
{
	size_t len;
	if (!p || !glyph || vsx_utf8_next(glyph, &len) < 0 || len >= 8 || !label || !*label)
		return;
	pl_item *it = new_item(p, PL_KEY, color, label);
	if (it) {
		memcpy(it->glyph, glyph, len);
		it->glyph[len] = '\0';
	}
}

void vsx_plot_style(vsx_plot *p, int style)
{
	if (p && p->nitems > 0 && p->items[p->nitems - 1].kind == PL_SERIES &&
	    style >= VSX_LINE_SOLID && style <= VSX_LINE_DOTTED)
		p->items[p->nitems - 1].style = style;
}

void vsx_plot_heat(vsx_plot *p, int nx, int ny, const double *z, double zmin, double zmax,
		   int zlog)
{
	if (!p)
		return;
	free(p->heat);
	p->heat = NULL;
	p->hnx = p->hny = 0;
	if (nx < 1 || ny < 1 || !z || (size_t)nx * (size_t)ny > MAX_POINTS)
		return;
	size_t n = (size_t)nx * (size_t)ny;
	p->heat = malloc(n * sizeof *p->heat);
	if (!p->heat)
		return;
	memcpy(p->heat, z, n * sizeof *p->heat);
	p->hnx = nx;
	p->hny = ny;
	p->hzlog = zlog != 0;
	zmin = spec_end(zmin, p->hzlog);
	zmax = spec_end(zmax, p->hzlog);
	double lo = INFINITY, hi = -INFINITY;
	for (size_t i = 0; i < n; i++) {
		double v = z[i];
		if (!isfinite(v) || (p->hzlog && !(v > 0)))
			continue;
		lo = fmin(lo, v);
		hi = fmax(hi, v);
	}
	p->hzmin = isnan(zmin) ? lo : zmin;
	p->hzmax = isnan(zmax) ? hi : zmax;
}

double pl_frac(double v, double lo, double hi, int log)
{
	if (isnan(v))
		return NAN;
	if (log) {
		if (v < 0)
			return NAN;
		if (v == 0)
			return -INFINITY;
		v = log10(v);
		lo = log10(lo);
		hi = log10(hi);
	}
	if (isinf(v))
		return v;
	double d = hi - lo;
	if (isfinite(d))
		return (v - lo) / d;
	return (v / 2 - lo / 2) / (hi / 2 - lo / 2);
}

/* Fills the ends left NAN from the data extent [dlo, dhi] (dlo > dhi
 * when there is none); every end finite afterwards, lo < hi unless the
 * data are one value (*degenerate, for vsx_ticks_round_out to widen). */
static void fill_range(double *lo, double *hi, double dlo, double dhi, int log, int *degenerate)
{
	int have = dlo <= dhi;
	*degenerate = 0;
	if (isnan(*lo) && isnan(*hi)) {
		if (!have) {
			*lo = log ? 1 : 0;
			*hi = log ? 10 : 1;
			return;
		}
		*lo = dlo;
		*hi = dhi;
		*degenerate = *lo == *hi;
		return;
	}
	if (isnan(*lo)) {
		if (have && dlo < *hi)
			*lo = dlo;
		else
			*lo = log ? *hi / 10 : *hi - (*hi == 0 ? 1 : fabs(*hi));
	} else if (isnan(*hi)) {
		if (have && dhi > *lo)
			*hi = dhi;
		else
			*hi = log ? *lo * 10 : *lo + (*lo == 0 ? 1 : fabs(*lo));
	}
}

static int usable(double v, int log)
{
	return isfinite(v) && (!log || v > 0);
}

void pl_resolve_x(const vsx_plot *p, double *x0, double *x1)
{
	double lo = p->xmin, hi = p->xmax;
	double dlo = INFINITY, dhi = -INFINITY;
	if (isnan(lo) || isnan(hi)) {
		for (int i = 0; i < p->nitems; i++) {
			const pl_item *it = &p->items[i];
			if (it->kind == PL_VLINE && usable(it->v, p->xlog)) {
				dlo = fmin(dlo, it->v);
				dhi = fmax(dhi, it->v);
			}
			if (it->kind != PL_SERIES)
				continue;
			for (int k = 0; k < it->n; k++)
				if (usable(it->x[k], p->xlog) && !isnan(it->y[k])) {
					dlo = fmin(dlo, it->x[k]);
					dhi = fmax(dhi, it->x[k]);
				}
		}
		for (int i = 0; i < p->nmarks; i++)
			if (usable(p->marks[i].x, p->xlog) && !isnan(p->marks[i].y)) {
				dlo = fmin(dlo, p->marks[i].x);
				dhi = fmax(dhi, p->marks[i].x);
			}
	}
	int degenerate;
	fill_range(&lo, &hi, dlo, dhi, p->xlog, &degenerate);
	if (degenerate)
		vsx_ticks_round_out(&lo, &hi, 5, p->xlog);
	if (!(lo < hi) || !isfinite(lo) || !isfinite(hi)) {
		lo = p->xlog ? 1 : 0;
		hi = p->xlog ? 10 : 1;
	}
	*x0 = lo;
	*x1 = hi;
}

static int x_inside(double x, double x0, double x1, int log)
{
	double f = pl_frac(x, x0, x1, log);
	return f >= -1e-9 && f <= 1 + 1e-9;
}

void pl_resolve_y(const vsx_plot *p, double x0, double x1, int maxn, double *y0, double *y1,
		  double *step)
{
	*step = 0;
	double lo = p->ymin, hi = p->ymax;
	int auto_lo = isnan(lo), auto_hi = isnan(hi);
	double dlo = INFINITY, dhi = -INFINITY;
	if (auto_lo || auto_hi) {
		for (int i = 0; i < p->nitems; i++) {
			const pl_item *it = &p->items[i];
			if (it->kind == PL_HLINE && usable(it->v, p->ylog)) {
				dlo = fmin(dlo, it->v);
				dhi = fmax(dhi, it->v);
			}
			if (it->kind != PL_SERIES)
				continue;
			for (int k = 0; k < it->n; k++)
				if (usable(it->y[k], p->ylog) && x_inside(it->x[k], x0, x1, p->xlog)) {
					dlo = fmin(dlo, it->y[k]);
					dhi = fmax(dhi, it->y[k]);
				}
		}
		for (int i = 0; i < p->nmarks; i++)
			if (usable(p->marks[i].y, p->ylog) &&
			    x_inside(p->marks[i].x, x0, x1, p->xlog)) {
				dlo = fmin(dlo, p->marks[i].y);
				dhi = fmax(dhi, p->marks[i].y);
			}
	}
	int degenerate;
	fill_range(&lo, &hi, dlo, dhi, p->ylog, &degenerate);
	if (auto_lo || auto_hi) {
		double rlo = lo, rhi = hi;
		*step = vsx_ticks_round_out_step(&rlo, &rhi, maxn, p->ylog);
		if (auto_lo && rlo < hi)
			lo = rlo;
		if (auto_hi && rhi > lo)
			hi = rhi;
	}
	if (!(lo < hi) || !isfinite(lo) || !isfinite(hi)) {
		lo = p->ylog ? 1 : 0;
		hi = p->ylog ? 10 : 1;
		*step = 0;
	}
	*y0 = lo;
	*y1 = hi;
}
