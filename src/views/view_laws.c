/* The laws view: characteristic frequencies over a stiffness and where
 * they meet the trajectory frequency: the adjustment laws (Fig. 9). */
#include <math.h>
#include <stdio.h>

#include "vsx/views.h"
#include "vsx/laws.h"
#include "vsx/modes.h"
#include "vsx/plot.h"
#include "vsx/slider.h"

#define NPTS 240

/* f_n1, f_n2, f_a of p over the slider's range */
static void sweep(const vsx_params *p, const vsx_slider *sl, int n, double *k, double *f1,
		  double *f2, double *fa)
{
	vsx_params q = *p;
	for (int i = 0; i < n; i++) {
		k[i] = sl->lo + (sl->hi - sl->lo) * i / (n - 1);
		vsx_param_put_double(&q, sl->pi, k[i]);
		vsx_model m;
		vsx_modes md;
		vsx_model_from_params(&q, &m);
		vsx_modes_compute(&m, &md);
		f1[i] = md.f_n1;
		f2[i] = md.f_n2;
		fa[i] = md.f_a;
	}
}

/* the optimal stiffness over frequency: a line through the unique
 * optima, broken where it jumps to another valley (by more than JUMP of
 * the range from one frequency to the next); dots where the optimum is
 * not unique (ties, flat) */
#define JUMP 0.1
static void optimal_curve(const vsx_view *a, vsx_plot *p, const vsx_slider *sl,
			  const vsx_axis *over, const vsx_optim_result *opt, const char *note)
{
	enum { MAXN = 512 };
	static double k[2 * MAXN], f[2 * MAXN], kn[MAXN], fn[MAXN];
	char label[96], label2[96];
	const char *key = sl->pi->name;
	snprintf(label, sizeof label, "optimal %s (%s)", key, vsx_metric_table[a->metric].label);
	if (!opt) {
		if (note)
			vsx_plot_key(p, "-", VSX_COL_BLUE, note);
		return;
	}
	int n = over->n < MAXN ? over->n : MAXN, m = 0, nn = 0;
	double last = NAN;
	for (int i = 0; i < n; i++) {
		double fi = vsx_axis_value(over, i), x = opt[i].x[0];
		if (opt[i].flat || opt[i].nties) {
			kn[nn] = x;
			fn[nn++] = fi;
			x = NAN;
		} else if (fabs(x - last) > JUMP * (sl->hi - sl->lo)) {
			k[m] = f[m] = NAN; /* a break */
			m++;
		}
		k[m] = x;
		f[m++] = fi;
		last = x;
	}
	vsx_plot_series(p, m, k, f, VSX_COL_BLUE, label);
	if (nn) {
		snprintf(label2, sizeof label2, "%s not unique", key);
		vsx_plot_series(p, nn, kn, fn, VSX_COL_BLUE, label2);
	}
}

void vsx_view_laws(const vsx_view *a, const vsx_axis *over, const vsx_optim_result *opt,
		   const char *note, vsx_grid *g)
{
	static double k[NPTS], f1[NPTS], f2[NPTS], fa[NPTS], g1[NPTS], g2[NPTS], ga[NPTS];
	vsx_slider sl_;
	vsx_slider_init(&sl_, a->stiffness);
	const vsx_slider *sl = &sl_;
	int n = g->cols * (a->braille ? 2 : 1) - 12;
	n = n < 16 ? 16 : n > NPTS ? NPTS : n;
	sweep(a->p, sl, n, k, f1, f2, fa);
	if (a->pin_p)
		sweep(a->pin_p, sl, n, k, g1, g2, ga);
	char xl[64];
	snprintf(xl, sizeof xl, "%s [%s]", sl->pi->name, sl->pi->unit);
	vsx_plot_spec s = { "characteristic frequencies", xl, "Hz", sl->lo, sl->hi, 0, NAN, 0, 0,
			    a->braille ? VSX_CANVAS_BRAILLE : VSX_CANVAS_ASCII, a->color, 0, 0, 0, 0 };
	vsx_plot *p = vsx_plot_alloc(g->cols, g->rows, &s);
	if (!p)
		return;
	/* the pea has no f_n2 and no f_a: its one natural frequency is f_n, as
	 * in the Bode pane */
	vsx_plot_series(p, n, k, f1, VSX_COL_CYAN, isnan(f2[0]) ? "f_n" : "f_n1");
	if (!isnan(f2[0]))
		vsx_plot_series(p, n, k, f2, VSX_COL_YELLOW, "f_n2");
	if (!isnan(fa[0]))
		vsx_plot_series(p, n, k, fa, VSX_COL_MAGENTA, "f_a");
	if (a->pin_p) { /* over the same key: flat where the pin has no such spring */
		vsx_view_ghost(p, n, k, g1, VSX_COL_CYAN, "f_n1");
		if (!isnan(g2[0]))
			vsx_view_ghost(p, n, k, g2, VSX_COL_YELLOW, "f_n2");
		if (!isnan(ga[0]))
			vsx_view_ghost(p, n, k, ga, VSX_COL_MAGENTA, "f_a");
	}
	optimal_curve(a, p, sl, over, opt, note);
	vsx_plot_hline(p, a->p->freq_hz, VSX_COL_GREEN, "f");
	vsx_plot_vline(p, vsx_param_get_double(a->p, sl->pi), VSX_COL_DEFAULT, sl->pi->name);
	double c[3];
	int nc = vsx_laws_candidates(&a->r->model, sl->pi->name, a->p->freq_hz, c, 3);
	for (int i = 0; i < nc; i++)
		if (isfinite(c[i]))
			vsx_plot_mark(p, c[i], a->p->freq_hz, "*", VSX_COL_RED);
	vsx_view_cursor(a, p);
	vsx_plot_render(p, g, 0, 0);
	vsx_plot_free(p);
}
