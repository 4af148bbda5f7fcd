/* O: the stiffness sliders of the topology to the global optimum of the
 * metric m chose, within their bars' ranges (vsx/optim.h), computed on
 * a worker (optjob.c) and applied through app_commit, so u undoes it;
 * the status line says what was optimised, the value, and where the
 * optimum is not one point (ties, a flat direction) or at an end. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui.h"

static void request(const app *a, optreq *q)
{
	memset(q, 0, sizeof *q);
	q->p = a->s.p;
	q->metric = a->metric;
	for (int i = 0; i < a->nsliders && q->nax < VSX_OPTIM_MAX_KEYS; i++) {
		const vsx_slider *s = &a->sliders[i];
		if (s->pi->name[0] == 'k')
			q->ax[q->nax++] = (vsx_optim_axis){ s->pi, s->lo, s->hi };
	}
	/* the same for every value of the keys it varies */
	for (int k = 0; k < q->nax; k++)
		vsx_param_put_double(&q->p, q->ax[k].key, q->ax[k].lo);
}

/* "k_s k_pi 10..750" (the ranges alike) or "k_s 10..750, k_pi 0..100" */
static size_t over(const optreq *q, char *buf, size_t len)
{
	size_t n = 0;
	int alike = 1;
	for (int k = 1; k < q->nax; k++)
		alike &= q->ax[k].lo == q->ax[0].lo && q->ax[k].hi == q->ax[0].hi;
	for (int k = 0; k < q->nax && n < len; k++) {
		n += (size_t)snprintf(buf + n, len - n, "%s%s", k ? (alike ? " " : ", ") : "",
				      q->ax[k].key->name);
		if ((!alike || k == q->nax - 1) && n < len)
			n += (size_t)snprintf(buf + n, len - n, " %.6g..%.6g", q->ax[k].lo,
					      q->ax[k].hi);
	}
	return n < len ? n : len - 1;
}

/* what vsx optimize notes on stderr, short: before the point where it
 * is not the only one (so that a narrow status line still says so),
 * after it the keys at an end of their bars */
static size_t not_unique(const optreq *q, const vsx_optim_result *r, char *buf, size_t len)
{
	size_t n = 0;
	if (r->nties)
		n += (size_t)snprintf(buf, len, " (not unique: %d more point%s as low)", r->nties,
				      r->nties > 1 ? "s" : "");
	for (int k = 0; k < q->nax && n < len; k++)
		if (r->flat & (1u << k))
			n += (size_t)snprintf(buf + n, len - n, " (%s not determined: as low from %.6g to %.6g)",
					      q->ax[k].key->name, r->flat_lo[k], r->flat_hi[k]);
	return n < len ? n : len - 1;
}

static size_t at_ends(const optreq *q, const vsx_optim_result *r, char *buf, size_t len)
{
	size_t n = 0;
	int m = 0;
	for (int k = 0; k < q->nax && n < len; k++)
		if (r->at_bound & (1u << k))
			n += (size_t)snprintf(buf + n, len - n, "%s%s", m++ ? ", " : "; ",
					      q->ax[k].key->name);
	if (m && n < len)
		n += (size_t)snprintf(buf + n, len - n, " at an end of %s", m > 1 ? "their bars" : "its bar");
	return n < len ? n : len - 1;
}

static void apply(app *a, const optreq *q, const vsx_optim_result *r)
{
	vsx_params next = a->s.p;
	vsx_err e;
	char msg[1024];
	/* to the 6 digits the slider and the status show: within the
	 * optimiser's 1e-5 of the point, and the metric flat there */
	double x[VSX_OPTIM_MAX_KEYS];
	for (int k = 0; k < q->nax; k++) {
		char d[32];
		snprintf(d, sizeof d, "%.6g", r->x[k]);
		x[k] = strtod(d, NULL);
	}
	for (int k = 0; k < q->nax; k++)
		if (vsx_param_set_double(&next, q->ax[k].key, x[k], &e)) {
			app_status(a, "optimum not applied: %s", e.msg);
			return;
		}
	int same = app_commit_params(a, &next, COMMIT_UNDO);
	const vsx_metric_info *mi = &vsx_metric_table[q->metric];
	size_t n = (size_t)snprintf(msg, sizeof msg, "%soptimum of %s over ", same ? "at the " : "",
				    mi->label);
	n += over(q, msg + n, sizeof msg - n);
	n += not_unique(q, r, msg + n, sizeof msg - n);
	n += (size_t)snprintf(msg + n, sizeof msg - n, ":");
	for (int k = 0; k < q->nax && n < sizeof msg; k++)
		n += (size_t)snprintf(msg + n, sizeof msg - n, " %s %.6g%s", q->ax[k].key->name,
				      x[k], k + 1 < q->nax ? "," : "");
	if (n < sizeof msg)
		n += (size_t)snprintf(msg + n, sizeof msg - n, " %s, %s %.6g %s", q->ax[0].key->unit,
				      mi->label, r->value, mi->unit);
	if (n < sizeof msg)
		at_ends(q, r, msg + n, sizeof msg - n);
	app_status(a, "%s", msg);
}

int optimum_poll(app *a)
{
	if (!a->opt_pending)
		return 0;
	optreq q = a->opt_req, now;
	char err[256];
	int ready = optjob_want(&a->opt_key, &q); /* starts it once an older run ended */
	const vsx_optim_result *r = ready ? optjob_result(&a->opt_key, &q) : NULL;
	if (!r && !optjob_failed(&a->opt_key, &q, err, sizeof err))
		return 1;
	a->opt_pending = 0;
	request(a, &now); /* what O would ask for now */
	if (!r)
		app_status(a, "no optimum: %s", err);
	else if (!vsx_params_equal(&q.p, &now.p) || q.metric != now.metric)
		app_status(a, "optimum not applied: the state changed while it was computed; O again");
	else
		apply(a, &q, r);
	return 0;
}

int optimum_busy(const app *a)
{
	return a->opt_key.running || a->opt_map.running || a->opt_laws.running;
}

int optimum_key(app *a, int ch)
{
	if (ch != 'O')
		return TUI_IGNORED;
	optreq q;
	request(a, &q);
	char what[160];
	over(&q, what, sizeof what);
	if (!q.nax) {
		app_status(a, "no stiffness slider to optimise");
		return TUI_HANDLED;
	}
	if (!app_derive(a)->ok) {
		app_status(a, "no optimum for these parameters: %s", a->live.err);
		return TUI_HANDLED;
	}
	a->opt_pending = 1;
	a->opt_req = q;
	if (optjob_want(&a->opt_key, &q)) /* computed already */
		optimum_poll(a);
	else
		app_status(a, "optimising %s over %s ...", vsx_metric_table[q.metric].label, what);
	return TUI_HANDLED;
}
