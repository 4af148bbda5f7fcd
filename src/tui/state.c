/* The explorer's state and the one path of every change to it
 * (app_commit), the undo stack, and what follows from the state:
 * recomputed before anything reads it (app_settle). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui.h"

static void sliders(app *a)
{
	/* the springs in the diagram's order, left to right */
	static const char *const keys[] = { "k_pi", "k_s", "k_po", "k_p", "freq_hz", "amp_deg" };
	const vsx_param_info *was = a->sel >= 0 && a->sel < a->nsliders ? a->sliders[a->sel].pi : NULL;
	a->nsliders = 0;
	for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
		const vsx_param_info *pi = vsx_param_find(keys[i]);
		if (pi && vsx_param_applies(&a->s.p, pi))
			vsx_slider_init(&a->sliders[a->nsliders++], pi);
	}
	/* the same key stays selected where the topology has it */
	for (int i = 0; was && i < a->nsliders; i++)
		if (a->sliders[i].pi == was)
			a->sel = i;
	if (a->sel >= a->nsliders)
		a->sel = a->nsliders - 1;
}

void app_init(app *a, const vsx_params *p)
{
	memset(a, 0, sizeof *a);
	a->s.p = *p;
	a->scr = &screen_main;
	a->mouse = 1;
	a->cursor = 0.5;
	sliders(a);
	for (int i = 0; i < a->nsliders; i++) /* k_s first, where there is one */
		if (!strcmp(a->sliders[i].pi->name, "k_s"))
			a->sel = i;
	mapjob_init(&a->job);
	optjob_init(&a->opt_key);
	optjob_init(&a->opt_map);
	optjob_init(&a->opt_laws);
	a->stale = STALE_LIVE | STALE_PIN;
}

static int same_state(const tui_state *x, const tui_state *y)
{
	return vsx_params_equal(&x->p, &y->p) && x->pinned == y->pinned &&
	       (!x->pinned || vsx_params_equal(&x->pin, &y->pin));
}

static void push_undo(app *a)
{
	if (a->nundo == UNDO_MAX) {
		memmove(a->undo, a->undo + 1, sizeof a->undo[0] * (UNDO_MAX - 1));
		a->nundo--;
	}
	a->undo[a->nundo++] = a->s;
}

int app_commit(app *a, const tui_state *next, unsigned how)
{
	if (same_state(&a->s, next))
		return 1;
	if (how & COMMIT_UNDO)
		push_undo(a);
	if (!vsx_params_equal(&a->s.p, &next->p))
		a->stale |= STALE_LIVE;
	if (next->pinned != a->s.pinned || !vsx_params_equal(&a->s.pin, &next->pin))
		a->stale |= STALE_PIN;
	a->s = *next;
	if (!a->s.pinned) /* one state, one way to write it */
		vsx_params_default(&a->s.pin);
	sliders(a);
	return 0;
}

int app_commit_params(app *a, const vsx_params *p, unsigned how)
{
	tui_state next = a->s;
	next.p = *p;
	return app_commit(a, &next, how);
}

int app_undo(app *a)
{
	if (a->nundo == 0)
		return 0;
	tui_state prev = a->undo[--a->nundo];
	app_commit(a, &prev, 0);
	return 1;
}

const vsx_metric app_metrics[] = { VSX_MET_P_AVG, VSX_MET_P_POS, VSX_MET_P_ELEC,
				   VSX_MET_P_JOULE };
const int app_nmetrics = (int)(sizeof app_metrics / sizeof app_metrics[0]);

/* the direct drive's value of the metric: the report's where it has
 * one, else a map of the one point */
static double metric_dd(const vsx_params *p, const vsx_report *r, vsx_metric k)
{
	if (k == VSX_MET_P_AVG)
		return r->power.p_dd;
	if (k == VSX_MET_P_ELEC)
		return r->drive.p_dd_elec;
	vsx_axis ax = { vsx_param_find("freq_hz"), p->freq_hz, p->freq_hz, 1 };
	vsx_map_value v = { k, 1 };
	vsx_map m;
	vsx_err e;
	if (vsx_map_run_values(&m, p, &ax, 1, &v, 1, 1, NULL, NULL, &e))
		return NAN;
	double dd = m.val[0][0];
	vsx_map_free(&m);
	return dd;
}

static void derive(derived *d, const vsx_params *p, vsx_metric k)
{
	vsx_err e;
	d->ok = vsx_report_compute(p, &d->rep, &e) == VSX_OK;
	if (!d->ok)
		snprintf(d->err, sizeof d->err, "%.250s", e.msg);
	d->metric = d->ok ? vsx_metric_get(k, &d->rep.power, &d->rep.drive) : NAN;
	d->metric_dd = d->ok ? metric_dd(p, &d->rep, k) : NAN;
}

void app_settle(app *a)
{
	if (a->stale & STALE_LIVE)
		derive(&a->live, &a->s.p, a->metric);
	if ((a->stale & STALE_PIN) && a->s.pinned)
		derive(&a->pinned, &a->s.pin, a->metric);
	else if (!a->s.pinned)
		a->pinned.ok = 0;
	a->stale = 0;
}

const derived *app_derive(app *a)
{
	app_settle(a);
	return &a->live;
}

void app_set_metric(app *a, vsx_metric k)
{
	if (a->metric != k)
		a->stale = STALE_LIVE | STALE_PIN;
	a->metric = k;
}

void app_next_metric(app *a)
{
	int i = 0;
	while (i < app_nmetrics && app_metrics[i] != a->metric)
		i++;
	app_set_metric(a, app_metrics[i < app_nmetrics ? (i + 1) % app_nmetrics : 0]);
	const vsx_metric_info *mi = &vsx_metric_table[a->metric];
	app_status(a, "metric: %s, %s (%s)", mi->label, mi->what, mi->unit);
}

int app_set(app *a, const vsx_param_info *pi, double v, unsigned how)
{
	vsx_params next = a->s.p;
	vsx_err e;
	if (vsx_param_set_double(&next, pi, v, &e)) {
		app_status(a, "%s", e.msg);
		return -1;
	}
	return app_commit_params(a, &next, how);
}

double app_get(const app *a, int slider)
{
	return vsx_param_get_double(&a->s.p, a->sliders[slider].pi);
}

void app_status(app *a, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(a->status, sizeof a->status, fmt, ap);
	va_end(ap);
}
