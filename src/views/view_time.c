/* The time view: the motion over one period at the current point,
 * stacked plots on one time axis: the angles, the torques, the power
 * with its negative part hatched (where the springs or the drive give
 * energy back), the motor's current and voltage, each beside the
 * direct drive's; the pinned state's curves as ghosts. */
#include <math.h>
#include <stdio.h>

#include "vsx/drive.h"
#include "vsx/motion.h"
#include "vsx/views.h"

#define NPTS 256
#define ROWS_PER_PLOT 9

enum { ANGLES, TORQUE, POWER, CURRENT, VOLTAGE, NKIND };

/* the plots in the order a short pane keeps them */
static const int priority[NKIND] = { POWER, TORQUE, ANGLES, CURRENT, VOLTAGE };

static const struct {
	const char *title, *unit;
} kinds[NKIND] = {
	{ "angles", "deg" },
	{ "torques", "Nm" },
	{ "power (hatched: P < 0, given back)", "W" },
	{ "motor current", "A" },
	{ "motor voltage", "V" },
};

/* one period, closed: NPTS instants and the period's end */
typedef struct {
	double t[NPTS + 1];
	double y[10][NPTS + 1];
} samples;

enum { Q_O, Q_I, TAU_I, P, TAU_O, P_DD, I_S, U_S, I_DD, U_DD };

typedef struct {
	int which; /* Y index */
	const char *label;
	int color;
	int dd;    /* the direct drive's: no ghost of it */
} line;

static int lines_of(int kind, line out[2])
{
	static const line all[NKIND][2] = {
		{ { Q_O, "q_o", VSX_COL_CYAN, 0 }, { Q_I, "q_i", VSX_COL_YELLOW, 0 } },
		{ { TAU_I, "tau_i", VSX_COL_CYAN, 0 }, { TAU_O, "direct drive", VSX_COL_DEFAULT, 1 } },
		{ { P, "P", VSX_COL_CYAN, 0 }, { P_DD, "direct drive", VSX_COL_DEFAULT, 1 } },
		{ { I_S, "I", VSX_COL_CYAN, 0 }, { I_DD, "direct drive", VSX_COL_DEFAULT, 1 } },
		{ { U_S, "U", VSX_COL_CYAN, 0 }, { U_DD, "direct drive", VSX_COL_DEFAULT, 1 } },
	};
	out[0] = all[kind][0];
	out[1] = all[kind][1];
	return 2;
}

static int sample(const vsx_params *p, samples *s, vsx_err *e)
{
	static vsx_motion_point m[NPTS];
	static vsx_drive_point sp[NPTS], dp[NPTS];
	int st = vsx_motion(p, NPTS, m, e);
	if (!st)
		st = vsx_drive_trajectory(p, NPTS, sp, dp, e);
	if (st)
		return st;
	const double deg = 180 / M_PI;
	for (int j = 0; j <= NPTS; j++) {
		int k = j % NPTS;
		s->t[j] = j < NPTS ? m[k].t : 1 / p->freq_hz;
		double v[10] = { m[k].q_o * deg, m[k].q_i * deg, m[k].tau_i, m[k].p, m[k].tau_o,
				 m[k].p_dd, sp[k].i, sp[k].u, dp[k].i, dp[k].u };
		for (int y = 0; y < 10; y++)
			s->y[y][j] = v[y];
	}
	return VSX_OK;
}

/* the area between P and zero where P < 0, hatched with vertical
 * strokes under the curves (a series of its own, before them) */
static void hatch_negative(vsx_plot *pl, const samples *s)
{
	static double x[3 * NPTS], y[3 * NPTS];
	int n = 0;
	for (int i = 0; i < NPTS; i++) {
		if (!(s->y[P][i] < 0))
			continue;
		x[n] = x[n + 1] = s->t[i];
		x[n + 2] = y[n + 2] = NAN;
		y[n] = 0;
		y[n + 1] = s->y[P][i];
		n += 3;
	}
	vsx_plot_series(pl, n, x, y, VSX_COL_RED, NULL);
}

/* the same curve in both (q_o of the same trajectory) */
static int same(const samples *s, const samples *pin, int y)
{
	for (int j = 0; j <= NPTS; j++)
		if (s->t[j] != pin->t[j] || fabs(s->y[y][j] - pin->y[y][j]) > 1e-12 * fabs(s->y[y][j]))
			return 0;
	return 1;
}

static void one_plot(const vsx_view *a, vsx_grid *g, int kind, int row, int rows, int top,
		     int bottom, const samples *s, const samples *pin)
{
	char title[128];
	if (top)
		snprintf(title, sizeof title, "%s over t [s], period T = %.4g s", kinds[kind].title,
			 s->t[NPTS]);
	else
		snprintf(title, sizeof title, "%s", kinds[kind].title);
	vsx_plot_spec sp = { title, bottom ? "t [s]" : NULL, kinds[kind].unit, 0, s->t[NPTS], NAN,
			     NAN, 0, 0, a->braille ? VSX_CANVAS_BRAILLE : VSX_CANVAS_ASCII, a->color,
			     6, 0, 0, 0 };
	vsx_plot *pl = vsx_plot_alloc(g->cols, rows, &sp);
	if (!pl)
		return;
	line ln[2];
	int n = lines_of(kind, ln);
	if (kind == POWER)
		hatch_negative(pl, s);
	for (int k = 0; k < n; k++) {
		vsx_plot_series(pl, NPTS + 1, s->t, s->y[ln[k].which], ln[k].color, ln[k].label);
		if (ln[k].dd) /* a reference line, dashed as on the Power pane */
			vsx_plot_style(pl, VSX_LINE_DASHED);
	}
	for (int k = 0; pin && k < n; k++)
		if (!ln[k].dd && !same(s, pin, ln[k].which)) /* none under the very line */
			vsx_view_ghost(pl, NPTS + 1, pin->t, pin->y[ln[k].which], ln[k].color,
				       ln[k].label);
	vsx_view_cursor(a, pl);
	vsx_plot_render(pl, g, 0, row);
	vsx_plot_free(pl);
}

void vsx_view_time(const vsx_view *a, vsx_grid *g)
{
	static samples s, ps;
	vsx_err e;
	if (sample(a->p, &s, &e)) {
		vsx_grid_text(g, 1, 1, e.msg, VSX_COL_RED, 0);
		return;
	}
	int has_pin = a->pin_p && !sample(a->pin_p, &ps, &e);
	int n = g->rows / ROWS_PER_PLOT;
	n = n < 1 ? 1 : n > NKIND ? NKIND : n;
	int shown[NKIND] = { 0 };
	for (int k = 0; k < n; k++)
		shown[priority[k]] = 1;
	int h = g->rows / n, row = 0, done = 0;
	for (int kind = 0; kind < NKIND; kind++) {
		if (!shown[kind])
			continue;
		done++;
		int rows = done == n ? g->rows - row : h;
		one_plot(a, g, kind, row, rows, done == 1, done == n, &s, has_pin ? &ps : NULL);
		row += rows;
	}
}
