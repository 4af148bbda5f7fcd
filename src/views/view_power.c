/* The power view: a metric (the paper's P_avg by default) over
 * frequency, with the direct drive's value of it, and over the
 * selected stiffness at the current frequency (Fig. 6 as curves). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/views.h"
#include "vsx/plot.h"
#include "vsx/power.h"
#include "vsx/slider.h"

#define NPTS 240

typedef struct {
	vsx_params p;
	int n;
	const void *which;
	vsx_metric metric;
	double f[NPTS], pf[NPTS], pdd[NPTS];
	double k[NPTS], pk[NPTS], pdd_now;
} cache;

static void compute(cache *c, const vsx_params *p, vsx_metric k, const vsx_param_info *ki,
		    double klo, double khi, int n)
{
	vsx_traj *tr = malloc(sizeof *tr);
	if (!tr || vsx_traj_init(tr, p, NULL)) {
		free(tr);
		return;
	}
	vsx_power *w = vsx_power_alloc(vsx_power_size(tr));
	double *scratch = w ? malloc(sizeof(double) * (size_t)vsx_metric_scratch_len(w)) : NULL;
	if (!scratch) {
		vsx_power_free(w);
		free(tr);
		return;
	}
	double G = p->gravity ? p->m_o * p->g * p->l : 0;
	vsx_power_model m;
	vsx_drive d;
	vsx_power_model_from_params(p, &m);
	vsx_drive_from_params(p, &d);
	const vsx_param_info *fi = vsx_param_find("freq_hz");
	for (int i = 0; i < n; i++) {
		c->f[i] = vsx_logspace(fi->lo, fi->hi, i, n);
		vsx_power_prepare(w, tr, c->f[i], p->I_o, G);
		c->pf[i] = vsx_metric_eval(k, w, &m, &d, scratch, &c->pdd[i]);
	}
	vsx_power_prepare(w, tr, p->freq_hz, p->I_o, G);
	vsx_metric_eval(k, w, &m, &d, scratch, &c->pdd_now);
	vsx_params q = *p;
	for (int i = 0; i < n; i++) {
		c->k[i] = klo + (khi - klo) * i / (n - 1);
		vsx_param_put_double(&q, ki, c->k[i]);
		vsx_power_model_from_params(&q, &m);
		c->pk[i] = vsx_metric_eval(k, w, &m, &d, scratch, NULL);
	}
	free(scratch);
	vsx_power_free(w);
	free(tr);
}

/* c's sweeps for p, unless it holds them */
static void refresh(cache *c, const vsx_params *p, vsx_metric k, const vsx_slider *sl, int n)
{
	if (!vsx_params_equal(&c->p, p) || c->n != n || c->which != sl->pi || c->metric != k) {
		c->p = *p;
		c->n = n;
		c->which = sl->pi;
		c->metric = k;
		compute(c, p, k, sl->pi, sl->lo, sl->hi, n);
	}
}

void vsx_view_power(const vsx_view *a, vsx_grid *g)
{
	static cache c, pc; /* the sweeps cost a few ms: not again per frame; pc the pin's */
	vsx_slider sl_;
	vsx_slider_init(&sl_, a->stiffness);
	const vsx_slider *sl = &sl_;
	int n = g->cols * (a->braille ? 2 : 1) - 12;
	n = n < 16 ? 16 : n > NPTS ? NPTS : n;
	vsx_metric k = vsx_view_metric_ok(a->metric) ? a->metric : VSX_MET_P_AVG;
	const vsx_metric_info *mi = &vsx_metric_table[k];
	refresh(&c, a->p, k, sl, n);
	if (a->pin_p)
		refresh(&pc, a->pin_p, k, sl, n);
	int mode = a->braille ? VSX_CANVAS_BRAILLE : VSX_CANVAS_ASCII;
	int h1 = g->rows >= 14 ? g->rows / 2 : g->rows;
	char title1[64];
	snprintf(title1, sizeof title1, "%s over frequency", mi->label);
	/* both plots label their decades alike (1e3, not 1000 in one and 1e3 in
	 * the other), and their marker lines take letters of their own */
	vsx_plot_spec s = { title1, "f [Hz]", mi->unit, c.f[0], c.f[n - 1], NAN, NAN,
			    1, 1, mode, a->color, 5, 0, 1, 0 };
	vsx_plot *p1 = vsx_plot_alloc(g->cols, h1, &s);
	if (!p1)
		return;
	vsx_plot_series(p1, n, c.f, c.pf, VSX_COL_CYAN, mi->label);
	if (!isnan(c.pdd_now)) { /* P_peak has no direct drive's value */
		vsx_plot_series(p1, n, c.f, c.pdd, VSX_COL_DEFAULT, "direct drive");
		vsx_plot_style(p1, VSX_LINE_DASHED);
	}
	if (a->pin_p)
		vsx_view_ghost(p1, n, pc.f, pc.pf, VSX_COL_CYAN, mi->label);
	vsx_plot_vline(p1, a->p->freq_hz, VSX_COL_GREEN, "f");
	vsx_view_cursor(a, p1);
	vsx_plot_render(p1, g, 0, 0);
	vsx_plot_free(p1);
	if (h1 == g->rows)
		return;
	char title[64], xl[64];
	snprintf(title, sizeof title, "%s over %s at %.4g Hz", mi->label, sl->pi->name,
		 a->p->freq_hz);
	snprintf(xl, sizeof xl, "%s [%s]", sl->pi->name, sl->pi->unit);
	vsx_plot_spec s2 = { title, xl, mi->unit, sl->lo, sl->hi, NAN, NAN, 0, 1, mode, a->color, 5,
			     0, 1, 1 };
	vsx_plot *p2 = vsx_plot_alloc(g->cols, g->rows - h1, &s2);
	if (!p2)
		return;
	vsx_plot_series(p2, n, c.k, c.pk, VSX_COL_CYAN, mi->label);
	if (!isnan(c.pdd_now)) { /* the same line as above, at the current frequency */
		double kx[2] = { sl->lo, sl->hi }, dy[2] = { c.pdd_now, c.pdd_now };
		vsx_plot_series(p2, 2, kx, dy, VSX_COL_DEFAULT, "direct drive");
		vsx_plot_style(p2, VSX_LINE_DASHED);
	}
	if (a->pin_p) /* over the same key: flat where the pin has no such spring; after the
			 direct drive, so that both plots give each line the same marker */
		vsx_view_ghost(p2, n, pc.k, pc.pk, VSX_COL_CYAN, mi->label);
	vsx_plot_vline(p2, vsx_param_get_double(a->p, sl->pi), VSX_COL_GREEN, sl->pi->name);
	vsx_plot_render(p2, g, 0, h1);
	vsx_plot_free(p2);
}
