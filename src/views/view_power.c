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

/* samples of the workspaces a vsx_view_prepared keeps at most: some
 * 12 MB (a workspace is some 50 doubles a sample) */
#define KEEP_SAMPLES (128 * (NPTS + 1))

struct vsx_view_prepared {
	vsx_traj tr;        /* what the workspaces were prepared for */
	double I_o, G;
	int size, nslots;   /* samples of a workspace; NPTS + 1 kept, or 1 */
	vsx_power *w[NPTS + 1];
	double f[NPTS + 1]; /* the frequency each holds, 0: none */
};

vsx_view_prepared *vsx_view_prepared_alloc(void)
{
	return calloc(1, sizeof(vsx_view_prepared));
}

static void prepared_clear(vsx_view_prepared *k)
{
	for (int i = 0; i < NPTS + 1; i++) {
		vsx_power_free(k->w[i]);
		k->w[i] = NULL;
		k->f[i] = 0;
	}
}

void vsx_view_prepared_free(vsx_view_prepared *k)
{
	if (k)
		prepared_clear(k);
	free(k);
}

/* k for this trajectory: what it holds, if it is for the same, else
 * emptied; one workspace (prepared again at each frequency) unless keep
 * and they fit */
static void prepared_for(vsx_view_prepared *k, const vsx_traj *tr, double I_o, double G,
			 int keep)
{
	int size = vsx_power_size(tr);
	int nslots = keep && (long)size * (NPTS + 1) <= KEEP_SAMPLES ? NPTS + 1 : 1;
	if (k->size == size && k->nslots == nslots && k->I_o == I_o && k->G == G &&
	    vsx_traj_same(&k->tr, tr))
		return;
	prepared_clear(k);
	k->tr = *tr;
	k->I_o = I_o;
	k->G = G;
	k->size = size;
	k->nslots = nslots;
}

/* the workspace of slot i prepared at frequency f; NULL: out of memory */
static const vsx_power *prepared_at(vsx_view_prepared *k, int i, double f)
{
	int s = k->nslots == 1 ? 0 : i;
	if (!k->w[s] && !(k->w[s] = vsx_power_alloc(k->size)))
		return NULL;
	if (k->f[s] != f) {
		vsx_power_prepare(k->w[s], &k->tr, f, k->I_o, k->G);
		k->f[s] = f;
	}
	return k->w[s];
}

static void sweeps(cache *c, vsx_view_prepared *k, const vsx_params *p, vsx_metric km,
		   const vsx_param_info *ki, double klo, double khi, int n)
{
	vsx_power_model m;
	vsx_drive d;
	vsx_power_model_from_params(p, &m);
	vsx_drive_from_params(p, &d);
	const vsx_param_info *fi = vsx_param_find("freq_hz");
	c->f[0] = vsx_logspace(fi->lo, fi->hi, 0, n);
	const vsx_power *w = prepared_at(k, 0, c->f[0]);
	double *scratch = w ? malloc(sizeof(double) * (size_t)vsx_metric_scratch_len(w)) : NULL;
	if (!scratch)
		return;
	for (int i = 0; i < n && w; i++) {
		c->f[i] = vsx_logspace(fi->lo, fi->hi, i, n);
		if ((w = prepared_at(k, i, c->f[i])))
			c->pf[i] = vsx_metric_eval(km, w, &m, &d, scratch, &c->pdd[i]);
	}
	if (w && (w = prepared_at(k, NPTS, p->freq_hz)))
		vsx_metric_eval(km, w, &m, &d, scratch, &c->pdd_now);
	vsx_params q = *p;
	for (int i = 0; i < n && w; i++) {
		c->k[i] = klo + (khi - klo) * i / (n - 1);
		vsx_param_put_double(&q, ki, c->k[i]);
		vsx_power_model_from_params(&q, &m);
		c->pk[i] = vsx_metric_eval(km, w, &m, &d, scratch, NULL);
	}
	free(scratch);
}

static void compute(cache *c, const vsx_params *p, vsx_metric km, const vsx_param_info *ki,
		    double klo, double khi, int n, vsx_view_prepared *kept)
{
	vsx_traj *tr = malloc(sizeof *tr);
	vsx_view_prepared *k = kept ? kept : vsx_view_prepared_alloc();
	if (tr && k && !vsx_traj_init(tr, p, NULL)) {
		prepared_for(k, tr, p->I_o, p->gravity ? p->m_o * p->g * p->l : 0, kept != NULL);
		sweeps(c, k, p, km, ki, klo, khi, n);
	}
	if (k != kept)
		vsx_view_prepared_free(k);
	free(tr);
}

/* c's sweeps for p, unless it holds them */
static void refresh(cache *c, const vsx_params *p, vsx_metric k, const vsx_slider *sl, int n,
		    vsx_view_prepared *kept)
{
	if (!vsx_params_equal(&c->p, p) || c->n != n || c->which != sl->pi || c->metric != k) {
		c->p = *p;
		c->n = n;
		c->which = sl->pi;
		c->metric = k;
		compute(c, p, k, sl->pi, sl->lo, sl->hi, n, kept);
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
	refresh(&c, a->p, k, sl, n, a->prepared);
	if (a->pin_p) /* drawn again only when the pin changes */
		refresh(&pc, a->pin_p, k, sl, n, NULL);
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
