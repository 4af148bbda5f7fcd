/* The cursor: a place on the shown pane's x axis (a fraction of it, so
 * that it stays put across panes and frequencies), moved with , and .
 * and to the previous or next peak or notch with < and >; the line
 * under the readout gives every curve's value there, with its unit. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tui.h"
#include "vsx/drive.h"
#include "vsx/laws.h"
#include "vsx/motion.h"
#include "vsx/views.h"

#define NSNAP 400  /* samples of the axis a snap looks at */
#define NTIME 4096 /* instants of the period */
#define MAXR 12

enum { P_BODE, P_MODES, P_POWER, P_MAP, P_LAWS, P_DRIVE, P_TIME };

typedef struct {
	double lo, hi;
	int log;
	const char *name, *unit;
} axis;

/* the x axis of pane which, as its view draws it; 0: none */
static int axis_of(const app *a, int which, axis *ax)
{
	const vsx_param_info *fi = vsx_param_find("freq_hz"), *k;
	*ax = (axis){ fi->lo, fi->hi, 1, "f", "Hz" };
	switch (which) {
	case P_BODE:
		ax->lo = 0.1, ax->hi = 10; /* view_bode.c */
		return 1;
	case P_POWER:
		return 1;
	case P_MAP:
		k = a->s.p.topology == VSX_SEA || a->s.p.topology == VSX_PEA ? fi
									     : vsx_param_find("k_s");
		*ax = (axis){ k->lo, k->hi, 0, k->name, k->unit };
		return 1;
	case P_LAWS:
		k = pane_stiffness(a);
		*ax = (axis){ k->lo, k->hi, 0, k->name, k->unit };
		return 1;
	case P_TIME:
		*ax = (axis){ 0, 1 / a->s.p.freq_hz, 0, "t", "s" };
		return 1;
	default:
		return 0;
	}
}

static double to_x(const axis *ax, double f)
{
	return ax->log ? ax->lo * pow(ax->hi / ax->lo, f) : ax->lo + f * (ax->hi - ax->lo);
}

int cursor_x(const app *a, int which, double *x)
{
	axis ax;
	if (!axis_of(a, which, &ax))
		return 0;
	*x = to_x(&ax, a->cursor);
	return 1;
}

/* the curves' values at one x */
typedef struct {
	int n;
	const char *name[MAXR], *unit[MAXR];
	int peaks[MAXR]; /* its peaks and notches are places to snap to */
	double v[MAXR];
} reads;

static void put(reads *r, const char *name, double v, const char *unit, int peaks)
{
	if (r->n == MAXR)
		return;
	r->name[r->n] = name;
	r->unit[r->n] = unit;
	r->peaks[r->n] = peaks;
	r->v[r->n++] = v;
}

/* one period at NTIME instants, kept while the parameters stay */
typedef struct {
	vsx_params p;
	int ok;
	vsx_motion_point m[NTIME];
	vsx_drive_point d[NTIME];
} period;

static const period *period_of(const vsx_params *p, int slot)
{
	static period cache[2];
	period *c = &cache[slot];
	if (!c->ok || !vsx_params_equal(&c->p, p)) {
		vsx_err e;
		c->p = *p;
		c->ok = !vsx_motion(p, NTIME, c->m, &e) &&
			!vsx_drive_trajectory(p, NTIME, c->d, NULL, &e);
	}
	return c->ok ? c : NULL;
}

/* the metric and the direct drive's value of it at q */
static void metric_at(const vsx_params *q, vsx_metric k, double *v, double *dd)
{
	vsx_axis ax = { vsx_param_find("freq_hz"), q->freq_hz, q->freq_hz, 1 };
	vsx_map m;
	vsx_err e;
	*v = *dd = NAN;
	if (vsx_map_run_metric(&m, q, &ax, 1, k, 1, NULL, NULL, &e))
		return;
	*v = m.p_avg[0];
	*dd = m.p_dd[0];
	vsx_map_free(&m);
}

static void bode_reads(const vsx_model *m, double f, reads *r, int pin)
{
	vsx_bode b;
	double row[4];
	vsx_bode_init(&b, m);
	vsx_bode_at(&b, f, row);
	int pos = m->kind == VSX_MODEL_POS_SOURCE;
	put(r, pin ? "pin q_o/tau_i" : pos ? "q_o/q_i" : "q_o/tau_i", row[0], "dB", 0);
	if (!pin)
		put(r, "phase", row[1], "deg", 0);
	if (!b.has_qi)
		return;
	put(r, pin ? "pin q_i/tau_i" : "q_i/tau_i", row[2], "dB", 0);
	if (!pin)
		put(r, "phase", row[3], "deg", 0);
}

static void laws_reads(const vsx_params *p, const vsx_param_info *k, double x, reads *r, int pin)
{
	vsx_params q = *p;
	vsx_model m;
	vsx_modes md;
	vsx_param_put_double(&q, k, x);
	vsx_model_from_params(&q, &m);
	vsx_modes_compute(&m, &md);
	put(r, pin ? "pin f_n1" : "f_n1", md.f_n1, "Hz", 0);
	if (!isnan(md.f_n2))
		put(r, pin ? "pin f_n2" : "f_n2", md.f_n2, "Hz", 0);
	if (!isnan(md.f_a))
		put(r, pin ? "pin f_a" : "f_a", md.f_a, "Hz", 0);
}

static void time_reads(const app *a, double f, reads *r)
{
	const period *c = period_of(&a->s.p, 0);
	if (!c)
		return;
	int j = (int)lround(f * NTIME) % NTIME;
	const vsx_motion_point *m = &c->m[j];
	const double deg = 180 / M_PI;
	put(r, "q_o", m->q_o * deg, "deg", 1);
	put(r, "q_i", m->q_i * deg, "deg", 1);
	put(r, "tau_i", m->tau_i, "Nm", 1);
	put(r, "P", m->p, "W", 1);
	put(r, "tau_o", m->tau_o, "Nm", 0);
	put(r, "P_dd", m->p_dd, "W", 0);
	put(r, "I", c->d[j].i, "A", 0);
	put(r, "U", c->d[j].u, "V", 0);
	const period *pc = a->s.pinned ? period_of(&a->s.pin, 1) : NULL;
	if (pc) /* the pin's instant at the same time, on its own period */
		put(r, "pin P", pc->m[(int)lround(m->t * a->s.pin.freq_hz * NTIME) % NTIME].p, "W", 0);
}

/* the curves of pane which at the axis fraction f; *x the place */
static void reads_at(const app *a, int which, double f, double *x, reads *r)
{
	axis ax;
	r->n = 0;
	if (!axis_of(a, which, &ax) || !a->live.ok)
		return;
	*x = to_x(&ax, f);
	const vsx_params *p = &a->s.p;
	int pin = a->s.pinned && a->pinned.ok;
	vsx_params q;
	double v, dd;
	switch (which) {
	case P_BODE:
		bode_reads(&a->live.rep.model, *x, r, 0);
		if (pin)
			bode_reads(&a->pinned.rep.model, *x, r, 1);
		break;
	case P_POWER:
	case P_MAP:
		q = *p;
		vsx_param_put_double(&q, which == P_POWER ? vsx_param_find("freq_hz")
							  : vsx_param_find(ax.name), *x);
		metric_at(&q, a->metric, &v, &dd);
		put(r, vsx_metric_table[a->metric].label, v, "W", 1);
		put(r, "dd", dd, "W", 0);
		if (pin && which == P_POWER) {
			q = a->s.pin;
			q.freq_hz = *x;
			metric_at(&q, a->metric, &v, &dd);
			put(r, "pin", v, "W", 0);
		}
		break;
	case P_LAWS:
		laws_reads(p, pane_stiffness(a), *x, r, 0);
		if (pin)
			laws_reads(&a->s.pin, pane_stiffness(a), *x, r, 1);
		break;
	default:
		time_reads(a, f, r);
		if (r->n)
			*x = period_of(p, 0)->m[(int)lround(f * NTIME) % NTIME].t;
		break;
	}
}

void cursor_line(const app *a, char *out, size_t len)
{
	axis ax;
	reads r;
	double x = NAN;
	char it[MAXR + 1][64];
	out[0] = '\0';
	if (!axis_of(a, a->pane, &ax))
		return;
	reads_at(a, a->pane, a->cursor, &x, &r);
	char num[32];
	readout_num(num, sizeof num, x);
	snprintf(it[0], sizeof it[0], "cursor %s %s %s:", ax.name, num, ax.unit);
	for (int i = 0; i < r.n; i++) { /* rounding's 1e-15 shown as the 0 it is */
		readout_num(num, sizeof num, fabs(r.v[i]) < 1e-9 ? 0.0 : r.v[i]);
		snprintf(it[i + 1], sizeof it[0], "%s %s %s", r.name[i], num, r.unit[i]);
	}
	readout_fit(out, len, a->cols, it, r.n + 1);
}

/* Where to snap: the exact peaks and notches of the Bode pane (f_n,
 * f_a), the laws' stiffnesses on the Laws pane, else the samples where
 * a curve turns. */
static int targets(const app *a, int which, double *t, int max)
{
	axis ax;
	int n = 0;
	axis_of(a, which, &ax);
	double c[8];
	int nc = 0;
	if (which == P_BODE) {
		const vsx_modes *m[2] = { &a->live.rep.modes, a->s.pinned ? &a->pinned.rep.modes : NULL };
		for (int k = 0; k < 2 && m[k]; k++)
			c[nc++] = m[k]->f_n1, c[nc++] = m[k]->f_n2, c[nc++] = m[k]->f_a;
	} else if (which == P_LAWS) {
		nc = vsx_laws_candidates(&a->live.rep.model, pane_stiffness(a)->name, a->s.p.freq_hz,
					 c, 3);
	}
	for (int i = 0; i < nc && n < max; i++)
		if (isfinite(c[i]) && c[i] > 0)
			t[n++] = ax.log ? log(c[i] / ax.lo) / log(ax.hi / ax.lo)
					: (c[i] - ax.lo) / (ax.hi - ax.lo);
	if (which == P_BODE || which == P_LAWS)
		return n;
	static reads s[NSNAP];
	double x;
	for (int i = 0; i < NSNAP; i++)
		reads_at(a, which, (double)i / (NSNAP - 1), &x, &s[i]);
	for (int i = 1; i + 1 < NSNAP && n < max; i++)
		for (int k = 0; k < s[i].n; k++) {
			double d0 = s[i].v[k] - s[i - 1].v[k], d1 = s[i + 1].v[k] - s[i].v[k];
			if (s[i].peaks[k] && d0 * d1 < 0) {
				t[n++] = (double)i / (NSNAP - 1);
				break;
			}
		}
	return n;
}

static int snap(app *a, int dir)
{
	static double t[NSNAP + 8];
	int n = targets(a, a->pane, t, NSNAP + 8);
	double best = NAN, eps = 1.5 / NSNAP;
	for (int i = 0; i < n; i++)
		if (t[i] >= 0 && t[i] <= 1 && dir * (t[i] - a->cursor) > eps &&
		    (isnan(best) || fabs(t[i] - a->cursor) < fabs(best - a->cursor)))
			best = t[i];
	if (isnan(best)) {
		app_status(a, "no peak or notch %s the cursor", dir > 0 ? "right of" : "left of");
		return TUI_HANDLED;
	}
	a->cursor = best;
	app_status(a, "cursor at the %s peak or notch", dir > 0 ? "next" : "previous");
	return TUI_HANDLED;
}

static int step(app *a, int dir)
{
	int w = a->lay.npanes ? a->lay.pane[0].w : a->cols;
	double step = 1.0 / (w > 28 ? w - 8 : 20);
	a->cursor += dir * step;
	a->cursor = a->cursor < 0 ? 0 : a->cursor > 1 ? 1 : a->cursor;
	app_status(a, "cursor %s", dir > 0 ? "right" : "left");
	return TUI_HANDLED;
}

int cursor_key(app *a, int ch)
{
	axis ax;
	if (ch != ',' && ch != '.' && ch != '<' && ch != '>' && ch != 'c')
		return TUI_IGNORED;
	int has = axis_of(a, a->pane, &ax);
	if (ch == 'c') {
		a->cursor_on = !a->cursor_on;
		app_status(a, "cursor %s%s", a->cursor_on ? "on" : "off",
			   a->cursor_on && !has ? " (this pane has no x axis for it)" : "");
		return TUI_HANDLED;
	}
	if (!has) {
		app_status(a, "the %s pane has no x axis for the cursor", pane_names[a->pane]);
		return TUI_HANDLED;
	}
	a->cursor_on = 1;
	app_settle(a);
	if (ch == ',' || ch == '.')
		return step(a, ch == '.' ? 1 : -1);
	return snap(a, ch == '>' ? 1 : -1);
}
