/* The spectrum view: harmonic amplitudes of the trajectory q_o (deg)
 * above, of the direct drive's torque tau_o and the actuator's torque
 * tau_i (Nm) below, as stems at the harmonics (a sine has odd harmonics
 * only; gravity's sin(q_o) spreads them), up to the last that matters. */
#include <math.h>
#include <stdio.h>

#include "vsx/plot.h"
#include "vsx/power.h"
#include "vsx/views.h"

#define NH VSX_SPECTRUM_NH

/* Below this fraction of a series' largest harmonic an amplitude is
 * left out: six decades on the log axis. */
#define MATTERS 1e-6

/* one panel: the series' stems, each at its harmonics shifted by
 * dx[j] (so that two series of a panel stand side by side) */
static void panel(const vsx_view *a, vsx_grid *g, int row, int rows, const vsx_plot_spec *s,
		  int n, const double *f, double *const *y, const char *const *names,
		  const int *colors, const double *dx, int ns)
{
	/* the frame's bottom a decade or more below the smallest, so that every
	 * stem shows */
	double lo = INFINITY;
	for (int j = 0; j < ns; j++)
		for (int k = 1; k < n; k++)
			lo = y[j][k] > 0 ? fmin(lo, y[j][k]) : lo;
	vsx_plot_spec sp = *s;
	sp.ymin = isfinite(lo) ? pow(10, floor(log10(lo)) - 1) : NAN;
	vsx_plot *p = vsx_plot_alloc(g->cols, rows, &sp);
	if (!p)
		return;
	for (int j = 0; j < ns; j++) {
		double xx[NH], yy[NH];
		int m = 0;
		for (int k = 1; k < n; k++)
			if (!isnan(y[j][k])) {
				xx[m] = f[k] + dx[j];
				yy[m++] = y[j][k];
			}
		vsx_plot_series(p, m, xx, yy, a->color ? colors[j] : 0, names[j]);
		vsx_plot_style(p, VSX_LINE_STEMS);
	}
	vsx_plot_render(p, g, 0, row);
	vsx_plot_free(p);
}

void vsx_view_spectrum(const vsx_view *a, vsx_grid *g)
{
	double f[NH], q[NH], to[NH], ti[NH];
	vsx_err e;
	int n = vsx_power_spectrum(a->p, NH, q, to, ti, &e);
	if (n <= 1) {
		vsx_grid_text(g, 1, 1, n < 0 ? e.msg : "no spectrum", VSX_COL_RED, 0);
		return;
	}
	/* harmonics 1 .. n-1; those below MATTERS of their series' largest
	 * are left out, and the axis ends after the last one left */
	double *s3[3] = { q, to, ti };
	int last = 1;
	for (int k = 1; k < n; k++)
		f[k] = k * a->p->freq_hz;
	for (int j = 0; j < 3; j++) {
		double top = 0;
		for (int k = 1; k < n; k++)
			top = fmax(top, s3[j][k]);
		for (int k = 1; k < n; k++) {
			if (!(s3[j][k] > MATTERS * top))
				s3[j][k] = NAN;
			else if (k > last)
				last = k;
		}
	}
	char title[96];
	snprintf(title, sizeof title, "harmonics at %.4g Hz", a->p->freq_hz);
	int mode = a->braille ? VSX_CANVAS_BRAILLE : VSX_CANVAS_ASCII;
	double x1 = (last + 0.5) * a->p->freq_hz, side = 0.12 * a->p->freq_hz;
	int h1 = g->rows >= 16 ? (g->rows * 2 / 5 > 10 ? g->rows * 2 / 5 : g->rows / 2) : g->rows;
	/* both panels take a label column of 5, so that their axes line up */
	vsx_plot_spec s = { title, "f [Hz]", "deg", 0, x1, NAN, NAN, 0, 1, mode, a->color, 5, 0,
			    1, 0 };
	panel(a, g, 0, h1, &s, n, f, (double *const[]){ q }, (const char *const[]){ "q_o" },
	      (const int[]){ VSX_COL_DEFAULT }, (const double[]){ 0 }, 1);
	if (h1 == g->rows)
		return;
	s.title = "torques";
	s.ylabel = "Nm";
	panel(a, g, h1, g->rows - h1, &s, n, f, (double *const[]){ to, ti },
	      (const char *const[]){ "tau_o (direct drive)", "tau_i" },
	      (const int[]){ VSX_COL_CYAN, VSX_COL_YELLOW }, (const double[]){ -side, side }, 2);
}
