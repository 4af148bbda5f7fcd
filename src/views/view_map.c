/* The map view: the power map (Figs. 6-8), or a map of another metric, as
 * a heat map, with the current point, the contour where it equals the
 * direct drive's value and the adjustment laws drawn over it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vsx/views.h"
#include "vsx/laws.h"
#include "vsx/plot.h"

/* x and y keys of the map for the topology */
static void keys(const vsx_params *p, const char **x, const char **y)
{
	switch (p->topology) {
	case VSX_SEA: *x = "freq_hz"; *y = "k_s"; break;
	case VSX_PEA: *x = "freq_hz"; *y = "k_p"; break;
	case VSX_SOPEA: *x = "k_s"; *y = "k_po"; break;
	default: *x = "k_s"; *y = "k_pi"; break; /* sipea; siopea: slice at k_po */
	}
}

static void set(vsx_params *p, const char *key, double v)
{
	vsx_param_put_double(p, vsx_param_find(key), v);
}

/* a law curve: for each value of the key that is varied along the
 * other axis, the stiffness of `key` that meets a characteristic
 * frequency */
static void laws_overlay(const vsx_view *a, vsx_plot *pl, const vsx_axis ax[2], int law_on_y)
{
	enum { N = 160 };
	double xs[2][N], ys[2][N];
	const vsx_axis *free_ax = &ax[law_on_y ? 0 : 1];
	const char *key = ax[law_on_y ? 1 : 0].key->name;
	for (int i = 0; i < N; i++) {
		double t = free_ax->from + (free_ax->to - free_ax->from) * i / (N - 1);
		vsx_params q = *a->p;
		set(&q, free_ax->key->name, t);
		vsx_model m;
		vsx_model_from_params(&q, &m);
		double c[2] = { NAN, NAN };
		vsx_laws_candidates(&m, key, q.freq_hz, c, 2);
		for (int k = 0; k < 2; k++) {
			xs[k][i] = law_on_y ? t : c[k];
			ys[k][i] = law_on_y ? c[k] : t;
		}
	}
	/* k_s and k_po have an antiresonance and a natural law, k_pi and k_p
	 * a natural one (vsx_laws_candidates) */
	int n2 = (!strcmp(key, "k_s") || !strcmp(key, "k_po")) ? 2 : 1;
	const char *names[2] = { n2 == 1 ? "natural law" : "antiresonance law", "natural law" };
	int colors[2] = { VSX_COL_MAGENTA, VSX_COL_RED };
	for (int k = 0; k < n2; k++)
		vsx_plot_series(pl, N, xs[k], ys[k], colors[k], names[k]);
}

/* the optimum of the plane: O at it and at each point as low (ties), a
 * line along a flat direction; its legend entry says which */
static void optimum(vsx_plot *pl, const vsx_optim_result *r, const vsx_axis ax[2],
		    const char *note)
{
	char label[96];
	const char *glyph = "O";
	int col = VSX_COL_YELLOW;
	if (!r) {
		if (note)
			vsx_plot_key(pl, glyph, col, note);
		return;
	}
	for (int k = 0; k < 2; k++) {
		if (!(r->flat & (1u << k)))
			continue;
		double xs[2] = { r->x[0], r->x[0] }, ys[2] = { r->x[1], r->x[1] };
		double *along = k ? ys : xs;
		along[0] = r->flat_lo[k];
		along[1] = r->flat_hi[k];
		snprintf(label, sizeof label, "optimum flat in %s", ax[k].key->name);
		vsx_plot_series(pl, 2, xs, ys, col, label);
	}
	vsx_plot_mark(pl, r->x[0], r->x[1], glyph, col);
	for (int t = 0; t < r->nties && t < VSX_OPTIM_MAX_TIES; t++)
		vsx_plot_mark(pl, r->tie[t][0], r->tie[t][1], glyph, col);
	char at[32] = "";
	for (int k = 0; k < 2; k++)
		if (!strcmp(ax[k].key->name, "freq_hz"))
			snprintf(at, sizeof at, " at %.4g Hz", r->x[k]);
	if (r->nties)
		snprintf(label, sizeof label, "optimum%s, not unique: %d more as low", at, r->nties);
	else
		snprintf(label, sizeof label, "optimum%s", at);
	vsx_plot_key(pl, glyph, col, label);
}

void vsx_view_map_grid(const vsx_view *a, int cols, int rows, vsx_axis ax[2], vsx_params *base)
{
	const char *xk, *yk;
	keys(a->p, &xk, &yk);
	int nx = cols - 10, ny = rows - 7;
	nx = nx < 4 ? 4 : nx > 120 ? 120 : nx;
	ny = ny < 3 ? 3 : ny > 60 ? 60 : ny;
	const vsx_param_info *xi = vsx_param_find(xk), *yi = vsx_param_find(yk);
	ax[0] = (vsx_axis){ xi, xi->lo, xi->hi, nx };
	ax[1] = (vsx_axis){ yi, yi->lo, yi->hi, ny };
	*base = *a->p;
	set(base, xk, xi->lo);
	set(base, yk, yi->lo);
}

static void title_of(const vsx_view *a, const vsx_metric_info *mi, const char *xk,
		     const char *yk, char *title, size_t len)
{
	if (a->p->topology == VSX_SIOPEA)
		snprintf(title, len, "%s [%s], slice at k_po = %.4g, %.4g Hz", mi->label, mi->unit,
			 a->p->k_po, a->p->freq_hz);
	else if (!strcmp(xk, "freq_hz"))
		snprintf(title, len, "%s [%s] over frequency and %s", mi->label, mi->unit, yk);
	else
		snprintf(title, len, "%s [%s] at %.4g Hz", mi->label, mi->unit, a->p->freq_hz);
}

/* the shade bar: the glyphs in five groups (braille one glyph each,
 * ASCII two), each a fifth of the log range, with the values at their
 * ends: "W 0.0045[ ]0.13[░]3.7[▒]... (log)"; where that is too wide
 * only the ends: "W 0.0045[ ░▒▓█]2e5 (log)". The cells under the glyphs get the
 * value in the middle of their group (an SVG shows the colour). */
#define GROUPS 5
static void shade_bar(vsx_grid *g, int row, int mode, const char *unit, double zmin,
		      double zmax)
{
	const char *const *glyph;
	int n = vsx_plot_shades(mode, &glyph), per = n / GROUPS;
	char v[GROUPS + 1][24], line[400];
	for (int k = 0; k <= GROUPS; k++)
		vsx_plot_fmt(v[k], sizeof v[k], zmin * pow(zmax / zmin, (double)k / GROUPS), 2);
	for (int form = 0; form < 4; form++) {
		int full = form < 2, len = snprintf(line, sizeof line, " %s %s[", unit, v[0]);
		int at[GROUPS][2], col = vsx_utf8_cols(line); /* each group's first column, glyphs */
		for (int k = 0; k < GROUPS; k++) {
			if (full && k)
				len += snprintf(line + len, sizeof line - (size_t)len, "[");
			at[k][0] = full ? vsx_utf8_cols(line) : col + k * per;
			at[k][1] = per;
			for (int j = 0; j < per; j++)
				len += snprintf(line + len, sizeof line - (size_t)len, "%s",
						glyph[k * per + j]);
			if (full)
				len += snprintf(line + len, sizeof line - (size_t)len, "]%s", v[k + 1]);
		}
		if (!full)
			len += snprintf(line + len, sizeof line - (size_t)len, "]%s", v[GROUPS]);
		if (form % 2 == 0)
			snprintf(line + len, sizeof line - (size_t)len, " (log)");
		if (vsx_utf8_cols(line) > g->cols && form < 3)
			continue;
		vsx_grid_text(g, 0, row, line, 0, 0);
		for (int k = 0; k < GROUPS; k++)
			for (int j = 0; j < at[k][1]; j++) {
				int c = at[k][0] + j;
				if (c >= g->cols)
					break;
				vsx_cell *cell = &g->cells[(size_t)row * (size_t)g->cols + (size_t)c];
				cell->shade = (unsigned char)(1 + lround(254 * (k + 0.5) / GROUPS));
				if (g->vec)
					cell->attr |= VSX_ATTR_VEC;
			}
		return;
	}
}

void vsx_view_map(const vsx_view *a, const vsx_map *m, const vsx_optim_result *opt,
		  const char *status, vsx_grid *g)
{
	char title[128];
	if (g->cols < 14 || g->rows < 10) {
		vsx_grid_text(g, 0, 0, "map: pane too small", 0, 0);
		return;
	}
	if (!m) {
		vsx_grid_text(g, 2, g->rows / 2, status ? status : "", VSX_COL_YELLOW, 0);
		return;
	}
	const vsx_axis *ax = m->axis;
	const vsx_param_info *xi = ax[0].key, *yi = ax[1].key;
	const char *xk = xi->name, *yk = yi->name;
	int nx = ax[0].n, ny = ax[1].n;
	vsx_metric mk = m->value[0].metric;
	const vsx_metric_info *mi = &vsx_metric_table[mk];
	const char *ddn = vsx_view_dd_name(mk);
	title_of(a, mi, xk, yk, title, sizeof title);
	/* heat rows: y index 0 at ymin; map index is x-major */
	double z[120 * 60], below[120 * 60];
	double zmin = INFINITY, zmax = -INFINITY;
	for (int j = 0; j < ny; j++)
		for (int i = 0; i < nx; i++) {
			size_t gidx = (size_t)i * (size_t)ny + (size_t)j;
			double v = m->p_avg[gidx];
			z[j * nx + i] = v;
			below[j * nx + i] = v < m->p_dd[gidx];
			if (v > 0 && isfinite(v))
				zmin = fmin(zmin, v), zmax = fmax(zmax, v);
		}
	char xl[64], yl[64];
	snprintf(xl, sizeof xl, "%s [%s]", xk, xi->unit);
	snprintf(yl, sizeof yl, "%s [%s]", yk, yi->unit);
	int mode = a->braille ? VSX_CANVAS_BRAILLE : VSX_CANVAS_ASCII;
	vsx_plot_spec s = { title, xl, yl, xi->lo, xi->hi, yi->lo, yi->hi, 0, 0, mode, a->color,
			    0, 0, 0, 0 };
	vsx_plot *pl = vsx_plot_alloc(g->cols, g->rows - 1, &s);
	if (!pl)
		return;
	vsx_plot_heat(pl, nx, ny, z, zmin, zmax, 1);
	/* direct-drive contour: cells where the metric crosses the direct
	 * drive's value of it; a glyph no shade and no line uses */
	const char *dot = a->braille ? "\u2022" : "~", *now = a->braille ? "+" : "&";
	double dx = (xi->hi - xi->lo) / (nx - 1), dy = (yi->hi - yi->lo) / (ny - 1);
	for (int j = 0; j < ny; j++)
		for (int i = 0; i < nx; i++) {
			int b = (int)below[j * nx + i];
			int edge = (i + 1 < nx && (int)below[j * nx + i + 1] != b) ||
				   (j + 1 < ny && (int)below[(j + 1) * nx + i] != b);
			if (edge)
				vsx_plot_mark(pl, xi->lo + (i + 0.5) * dx, yi->lo + (j + 0.5) * dy, dot,
					      VSX_COL_DEFAULT);
		}
	laws_overlay(a, pl, ax, 1);
	double cx = vsx_param_get_double(a->p, xi), cy = vsx_param_get_double(a->p, yi);
	int pinned = a->pin_p && a->pin_p->topology == a->p->topology; /* same axes */
	if (pinned) /* a mark, as now: a one-point line has no cell in ASCII; now is drawn over it */
		vsx_plot_mark(pl, vsx_param_get_double(a->pin_p, xi),
			      vsx_param_get_double(a->pin_p, yi), "^", VSX_COL_MAGENTA);
	optimum(pl, opt, ax, status);
	vsx_plot_mark(pl, cx, cy, now, VSX_COL_GREEN); /* over the optimum */
	vsx_view_cursor(a, pl);
	int off = cx < xi->lo || cx > xi->hi || cy < yi->lo || cy > yi->hi;
	char k0[64];
	if (!isnan(m->p_dd[0])) { /* P_peak has no direct drive's value */
		snprintf(k0, sizeof k0, "%s = %s", mi->label, ddn);
		vsx_plot_key(pl, dot, VSX_COL_DEFAULT, k0);
	}
	/* the O under it: where O put the sliders */
	int at_opt = opt && fabs(cx - opt->x[0]) <= 1e-6 * (xi->hi - xi->lo) &&
		     fabs(cy - opt->x[1]) <= 1e-6 * (yi->hi - yi->lo);
	vsx_plot_key(pl, now, VSX_COL_GREEN,
		     off ? "now: off the map" : at_opt ? "now, at the optimum" : "now");
	if (pinned)
		vsx_plot_key(pl, "^", VSX_COL_MAGENTA, "pin");
	vsx_plot_render(pl, g, 0, 0);
	vsx_plot_free(pl);
	if (zmin <= zmax)
		shade_bar(g, g->rows - 1, mode, mi->unit, zmin, zmax);
}
