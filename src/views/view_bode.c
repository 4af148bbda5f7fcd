/* The Bode view: magnitude and phase of q_o/tau_i and q_i/tau_i. The
 * grid includes the pole and zero frequencies, so undamped peaks and
 * notches reach the frame. */
#include <math.h>
#include <stdlib.h>

#include "vsx/views.h"
#include "vsx/plot.h"
#include "vsx/report.h"

#define FMIN 0.1
#define FMAX 10.0
#define NMAX 1200

static int cmpd(const void *x, const void *y)
{
	double a = *(const double *)x, b = *(const double *)y;
	return a < b ? -1 : a > b;
}

/* magnitude and phase of q_o and q_i of model m at the n frequencies
 * f; 1 when q_i/tau_i exists */
static int fill(const vsx_model *m, const double *f, int n, double *mo, double *po, double *mi,
		double *pi)
{
	vsx_bode b;
	vsx_bode_init(&b, m);
	for (int i = 0; i < n; i++) {
		double row[4];
		vsx_bode_at(&b, f[i], row);
		mo[i] = row[0];
		po[i] = row[1];
		mi[i] = row[2];
		pi[i] = row[3];
	}
	return b.has_qi;
}

/* the finite range of v into [*lo, *hi] */
static void widen(const double *v, int n, double *lo, double *hi)
{
	for (int i = 0; i < n; i++)
		if (isfinite(v[i]))
			*lo = fmin(*lo, v[i]), *hi = fmax(*hi, v[i]);
}

void vsx_view_bode(const vsx_view *a, vsx_grid *g)
{
	static double f[NMAX], mo[NMAX], po[NMAX], mi[NMAX], pi[NMAX];
	static double gmo[NMAX], gpo[NMAX], gmi[NMAX], gpi[NMAX]; /* the pin's */
	int n = g->cols * (a->braille ? 2 : 1) - 12;
	if (n < 8)
		n = 8;
	if (n > NMAX - 4)
		n = NMAX - 4;
	for (int i = 0; i < n; i++)
		f[i] = vsx_logspace(FMIN, FMAX, i, n);
	const vsx_modes *md = &a->r->modes;
	double extra[3] = { md->f_n1, md->f_n2, md->f_a };
	for (int k = 0; k < 3; k++)
		if (isfinite(extra[k]) && extra[k] > FMIN && extra[k] < FMAX)
			f[n++] = extra[k];
	qsort(f, (size_t)n, sizeof f[0], cmpd);
	int has_qi = fill(&a->r->model, f, n, mo, po, mi, pi);
	int pin = a->pin_p != NULL, pin_qi = pin && fill(&a->pin_r->model, f, n, gmo, gpo, gmi, gpi);
	int possrc = a->r->model.kind == VSX_MODEL_POS_SOURCE;
	const char *lo = possrc ? "q_o/q_i" : "q_o/tau_i";
	int hmag = g->rows >= 16 ? g->rows * 3 / 5 : g->rows;
	/* both plots take a label column of 4 ("-100", "-400"), so that their
	 * frequency axes line up */
	vsx_plot_spec s = { "magnitude", "f [Hz]", possrc ? "dB re rad/rad" : "dB re rad/Nm",
			    FMIN, FMAX, NAN, NAN, 1, 0,
			    a->braille ? VSX_CANVAS_BRAILLE : VSX_CANVAS_ASCII, a->color, 4, 0, 0, 0 };
	/* the finite range, so that +-inf at the poles goes to the frame */
	double ymin = INFINITY, ymax = -INFINITY;
	widen(mo, n, &ymin, &ymax);
	if (has_qi)
		widen(mi, n, &ymin, &ymax);
	if (pin)
		widen(gmo, n, &ymin, &ymax);
	if (pin_qi)
		widen(gmi, n, &ymin, &ymax);
	if (isfinite(ymin)) {
		s.ymin = 20 * floor(ymin / 20);
		s.ymax = 20 * ceil(fmin(ymax, ymin + 200) / 20);
		if (s.ymax <= s.ymin)
			s.ymax = s.ymin + 20;
	}
	vsx_plot *pm = vsx_plot_alloc(g->cols, hmag, &s);
	if (!pm)
		return;
	vsx_plot_series(pm, n, f, mo, VSX_COL_CYAN, lo);
	if (has_qi)
		vsx_plot_series(pm, n, f, mi, VSX_COL_YELLOW, "q_i/tau_i");
	const char *plo = pin && a->pin_r->model.kind == VSX_MODEL_POS_SOURCE ? "q_o/q_i" : "q_o/tau_i";
	if (pin)
		vsx_view_ghost(pm, n, f, gmo, VSX_COL_CYAN, plo);
	if (pin_qi)
		vsx_view_ghost(pm, n, f, gmi, VSX_COL_YELLOW, "q_i/tau_i");
	/* always the four lines, NAN where one does not exist (a rigid-body
	 * mode at 0 Hz, no second mode, no q_i): A to D keep their meaning */
	vsx_plot_vline(pm, a->p->freq_hz, VSX_COL_GREEN, "f");
	vsx_plot_vline(pm, isfinite(md->f_n1) && md->f_n1 > 0 ? md->f_n1 : NAN, VSX_COL_RED,
		       isfinite(md->f_n2) ? "f_n1" : "f_n");
	vsx_plot_vline(pm, isfinite(md->f_n2) ? md->f_n2 : NAN, VSX_COL_RED, "f_n2");
	vsx_plot_vline(pm, isfinite(md->f_a) ? md->f_a : NAN, VSX_COL_MAGENTA, "f_a");
	vsx_view_cursor(a, pm);
	vsx_plot_render(pm, g, 0, 0);
	vsx_plot_free(pm);
	if (hmag == g->rows)
		return;
	s.title = "phase";
	s.ylabel = "deg";
	s.no_legend = 1; /* the same curves and glyphs as above: the row goes to the axis label */
	s.ymin = s.ymax = NAN;
	vsx_plot *pp = vsx_plot_alloc(g->cols, g->rows - hmag, &s);
	if (!pp)
		return;
	vsx_plot_series(pp, n, f, po, VSX_COL_CYAN, lo);
	if (has_qi)
		vsx_plot_series(pp, n, f, pi, VSX_COL_YELLOW, "q_i/tau_i");
	if (pin)
		vsx_view_ghost(pp, n, f, gpo, VSX_COL_CYAN, plo);
	if (pin_qi)
		vsx_view_ghost(pp, n, f, gpi, VSX_COL_YELLOW, "q_i/tau_i");
	vsx_plot_vline(pp, a->p->freq_hz, VSX_COL_GREEN, NULL);
	vsx_view_cursor(a, pp);
	vsx_plot_render(pp, g, 0, hmag);
	vsx_plot_free(pp);
}
