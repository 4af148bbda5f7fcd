/* The drive view: the motor's torque over its speed through one period,
 * with the springs and for the direct drive through the same drive,
 * against the limits that are set: |tau_m| <= tau_m_max, |w_m| <= w_m_max
 * and |U| <= u_max, where U = R_a tau_m / k_t + k_t w_m gives the lines
 * tau_m = k_t (+-u_max - k_t w_m) / R_a. */
#include <math.h>
#include <stdio.h>

#include "vsx/drive.h"
#include "vsx/plot.h"
#include "vsx/views.h"

#define NPTS 256

/* a limit beyond this many times the curves' reach is left off the
 * frame (its legend entry says so) rather than shrink the curves */
#define REACH 4

typedef struct {
	double x[NPTS + 1], y[NPTS + 1];
} curve;

/* the closed curve of one period, and its reach in |w_m| and |tau_m| */
static void to_curve(const vsx_drive_point *pt, curve *c, double *wx, double *ty)
{
	for (int j = 0; j <= NPTS; j++) {
		const vsx_drive_point *q = &pt[j % NPTS];
		c->x[j] = q->w_m;
		c->y[j] = q->tau_m;
		*wx = fmax(*wx, fabs(q->w_m));
		*ty = fmax(*ty, fabs(q->tau_m));
	}
}

/* the half-width of an axis: the curves' reach, widened to a limit that
 * is set unless that is beyond REACH times it; *off: it is */
static double half_width(double reach, double limit, int *off)
{
	double h = reach > 0 ? 1.1 * reach : 1;
	*off = 0;
	if (limit > 0) {
		if (limit <= REACH * h)
			h = fmax(h, 1.1 * limit);
		else
			*off = 1;
	}
	return h;
}

/* |tau_m| <= tau_m_max, |w_m| <= w_m_max: the rectangle, or the two
 * lines of the one limit set, across the frame's X, Y */
static void rectangle(vsx_plot *pl, const vsx_drive *d, double X, double Y, const char *label)
{
	double t = d->tau_m_max, w = d->w_m_max;
	double both[2][5] = { { -w, w, w, -w, -w }, { -t, -t, t, t, -t } };
	double torque[2][5] = { { -X, X, NAN, -X, X }, { -t, -t, NAN, t, t } };
	double speed[2][5] = { { -w, -w, NAN, w, w }, { -Y, Y, NAN, -Y, Y } };
	double (*c)[5] = t > 0 && w > 0 ? both : t > 0 ? torque : w > 0 ? speed : NULL;
	if (c)
		vsx_plot_series(pl, 5, c[0], c[1], VSX_COL_RED, label);
}

/* |U| = u_max: two parallel lines across the frame (vertical with no
 * armature resistance) */
static void voltage(vsx_plot *pl, const vsx_drive *d, double X, double Y, const char *label)
{
	double x[5], y[5];
	for (int s = 0; s < 2; s++) {
		double u = s ? d->u_max : -d->u_max;
		if (d->R > 0) {
			x[3 * s] = -X, x[3 * s + 1] = X;
			y[3 * s] = d->k_t * (u + d->k_t * X) / d->R;
			y[3 * s + 1] = d->k_t * (u - d->k_t * X) / d->R;
		} else {
			x[3 * s] = x[3 * s + 1] = u / d->k_t;
			y[3 * s] = -Y, y[3 * s + 1] = Y;
		}
	}
	x[2] = y[2] = NAN;
	vsx_plot_series(pl, 5, x, y, VSX_COL_YELLOW, label);
}

/* whether the lines cross the frame |w_m| <= X, |tau_m| <= Y */
static int voltage_shown(const vsx_drive *d, double X, double Y)
{
	if (d->R > 0)
		return d->k_t * (d->u_max - d->k_t * X) / d->R <= Y;
	return d->u_max / d->k_t <= X;
}

typedef struct {
	curve spring, direct, pin;
	int has_pin;
	vsx_drive d;
	double X, Y;            /* half-widths of the frame */
	char lim[96], volt[32]; /* legend entries of the limits */
} scene;

/* everything into pl; probe: the voltage lines as the frame's height,
 * so that the plot rounds +-Y to its ticks with every legend entry */
static void draw(vsx_plot *pl, const scene *c, int probe)
{
	vsx_plot_series(pl, NPTS + 1, c->spring.x, c->spring.y, VSX_COL_CYAN, "with springs");
	vsx_plot_series(pl, NPTS + 1, c->direct.x, c->direct.y, VSX_COL_DEFAULT, "direct drive");
	rectangle(pl, &c->d, c->X, c->Y, c->lim);
	if (c->d.u_max > 0 && probe) {
		double x[2] = { 0, 0 }, y[2] = { -c->Y, c->Y };
		vsx_plot_series(pl, 2, x, y, VSX_COL_YELLOW, c->volt);
	} else if (c->d.u_max > 0) {
		voltage(pl, &c->d, c->X, c->Y, c->volt);
	}
	if (c->has_pin) /* last: the limits keep their glyphs */
		vsx_view_ghost(pl, NPTS + 1, c->pin.x, c->pin.y, VSX_COL_CYAN, "with springs");
}

void vsx_view_drive(const vsx_view *a, vsx_grid *g)
{
	static vsx_drive_point sp[NPTS], dp[NPTS];
	static scene c;
	vsx_err e;
	if (vsx_drive_trajectory(a->p, NPTS, sp, dp, &e)) {
		vsx_grid_text(g, 1, 1, e.msg, VSX_COL_RED, 0);
		return;
	}
	vsx_drive_from_params(a->p, &c.d);
	double wx = 0, ty = 0, lo = 0, hi = 0;
	to_curve(sp, &c.spring, &wx, &ty);
	to_curve(dp, &c.direct, &wx, &ty);
	/* the pin's motor through its own drive, on the same frame */
	c.has_pin = a->pin_p && !vsx_drive_trajectory(a->pin_p, NPTS, sp, NULL, &e);
	if (c.has_pin)
		to_curve(sp, &c.pin, &wx, &ty);
	int woff, toff;
	c.X = half_width(wx, c.d.w_m_max, &woff);
	c.Y = half_width(ty, c.d.tau_m_max, &toff);
	lo = -c.X, hi = c.X;
	vsx_ticks_round_out(&lo, &hi, 8, 0);
	c.X = fmax(-lo, hi);
	snprintf(c.lim, sizeof c.lim, "%s%s%s%s%s", c.d.tau_m_max > 0 ? "tau_m_max" : "",
		 c.d.tau_m_max > 0 && c.d.w_m_max > 0 ? ", " : "", c.d.w_m_max > 0 ? "w_m_max" : "",
		 toff ? " (tau_m_max off the frame)" : "", woff ? " (w_m_max off the frame)" : "");
	snprintf(c.volt, sizeof c.volt, "u_max%s",
		 voltage_shown(&c.d, c.X, c.Y) ? "" : " (off the frame)");
	double ok = a->r->drive.ok;
	char title[96];
	snprintf(title, sizeof title, "motor torque over speed: %s",
		 isnan(ok) ? "no limits set" : ok > 0 ? "drive ok" : "over limit");
	vsx_plot_spec s = { title, "w_m [rad/s]", "tau_m [Nm]", -c.X, c.X, NAN, NAN, 0, 0,
			    a->braille ? VSX_CANVAS_BRAILLE : VSX_CANVAS_ASCII, a->color, 0, 0, 0, 0 };
	vsx_plot *pl = vsx_plot_alloc(g->cols, g->rows, &s);
	if (!pl)
		return;
	draw(pl, &c, 1);
	vsx_plot_range(pl, NULL, NULL, &s.ymin, &s.ymax);
	vsx_plot_free(pl);
	c.Y = fmax(-s.ymin, s.ymax);
	if (!(pl = vsx_plot_alloc(g->cols, g->rows, &s)))
		return;
	draw(pl, &c, 0);
	vsx_plot_render(pl, g, 0, 0);
	vsx_plot_free(pl);
}
