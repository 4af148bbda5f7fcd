/* One run of the optimiser: a grid over the box, BOBYQA from the grid's
 * best local minima, then searches to the end (Nelder-Mead, Subplex,
 * BOBYQA) from the best results until the best is confirmed. */
#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

#include "optim_impl.h"

/* grid points per axis, by the number of axes */
static const int GRID_N[VSX_OPTIM_MAX_KEYS + 1] = { 0, 513, 65, 25, 13 };
/* local searches from the best grid minima, ROUGH_EVALS evaluations
 * each; then, in the order of their results, searches to the end until
 * the best has been reached from CONFIRM distinct starts, FINE_MIN of
 * them at least */
#define MAX_STARTS 24
#define ROUGH_EVALS 300
#define FINE_MIN 4
#define CONFIRM 3
/* a search to the end: rounds of the passes of refine() until a round
 * gains less than XTOL_SIMPLEX relative, at most ROUNDS; MAXEVAL
 * evaluations per pass */
#define ROUNDS 8
#define MAXEVAL 4000
/* BOBYQA stops when its trust region has shrunk to this share of its
 * first step; the simplex methods when a step changes x by less than
 * this relative to x */
#define XTOL_ROUGH 1e-4
#define XTOL_BOBYQA 1e-9
#define XTOL_SIMPLEX 1e-12
/* an optimum this close to an end of a range (relative to the range) is
 * moved there, the other keys searched again, when that costs at most
 * SNAP_GAIN relative */
#define SNAP 1e-7
#define SNAP_GAIN 1e-9

size_t optim_grid_size(int nax)
{
	size_t total = 1;
	for (int k = 0; k < nax; k++)
		total *= (size_t)GRID_N[nax];
	return total;
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
	vsx_optim *o = data;
	(void)n;
	(void)grad;
	if (optim_cancelled(o))
		nlopt_force_stop(o->nl);
	return optim_eval(o, x);
}

static double step_of(const vsx_optim *o, int k)
{
	return (o->ax[k].hi - o->ax[k].lo) / (GRID_N[o->nax] - 1);
}

/* a local search from x (in place), the keys of the bits of fixed held:
 * its value, or NAN when NLopt failed */
static double polish_fixed(vsx_optim *o, nlopt_algorithm alg, double *x, double step_share,
			   double xtol, int maxeval, unsigned fixed)
{
	int n = o->nax;
	double lb[VSX_OPTIM_MAX_KEYS], ub[VSX_OPTIM_MAX_KEYS], dx[VSX_OPTIM_MAX_KEYS], f = NAN;
	nlopt_opt opt = nlopt_create(alg, (unsigned)n);
	if (!opt)
		return NAN;
	for (int k = 0; k < n; k++) {
		lb[k] = fixed & (1u << k) ? x[k] : o->ax[k].lo;
		ub[k] = fixed & (1u << k) ? x[k] : o->ax[k].hi;
		dx[k] = step_of(o, k) * step_share;
	}
	if (nlopt_set_lower_bounds(opt, lb) < 0 || nlopt_set_upper_bounds(opt, ub) < 0 ||
	    nlopt_set_min_objective(opt, objective, o) < 0 || nlopt_set_xtol_rel(opt, xtol) < 0 ||
	    nlopt_set_maxeval(opt, maxeval) < 0 || nlopt_set_initial_step(opt, dx) < 0) {
		nlopt_destroy(opt);
		return NAN;
	}
	o->nl = opt;
	nlopt_result rc = nlopt_optimize(opt, x, &f);
	o->nl = NULL;
	nlopt_destroy(opt);
	/* rounding-limited: x is still the best point found */
	if (rc < 0 && rc != NLOPT_ROUNDOFF_LIMITED)
		return NAN;
	/* NLopt's rescaling may round a point at a bound a little outside */
	int out = 0;
	for (int k = 0; k < n; k++)
		if (x[k] < lb[k] || x[k] > ub[k]) {
			x[k] = fmin(fmax(x[k], lb[k]), ub[k]);
			out = 1;
		}
	return out ? optim_eval(o, x) : f;
}

static double polish(vsx_optim *o, nlopt_algorithm alg, double *x, double step_share, double xtol,
		     int maxeval)
{
	return polish_fixed(o, alg, x, step_share, xtol, maxeval, 0);
}

/* the search to the end from x, value *f: the simplex methods (Nelder-
 * Mead, Subplex) from shrinking steps, which follow a valley with kinks
 * (the peak metrics) where BOBYQA's quadratic models stall, and BOBYQA
 * for the last digits of a smooth minimum. Each result kept if not worse. */
static int refine(vsx_optim *o, double *x, double *f, unsigned fixed)
{
	static const struct {
		nlopt_algorithm alg;
		double step, xtol; /* the first step in grid steps */
	} pass[] = {
		{ NLOPT_LN_NELDERMEAD, 1, XTOL_SIMPLEX },
		{ NLOPT_LN_SBPLX, 0.1, XTOL_SIMPLEX },
		{ NLOPT_LN_NELDERMEAD, 0.01, XTOL_SIMPLEX },
		{ NLOPT_LN_BOBYQA, 1e-3, XTOL_BOBYQA },
		{ NLOPT_LN_SBPLX, 1e-5, XTOL_SIMPLEX },
	};
	const int np = (int)(sizeof pass / sizeof pass[0]);
	double last = *f;
	for (int i = 0; i < np * ROUNDS; i++) {
		if (i % np == 0) {
			if (i && !(*f < last - XTOL_SIMPLEX * fabs(last)))
				break;
			last = *f;
		}
		double y[VSX_OPTIM_MAX_KEYS];
		memcpy(y, x, sizeof y);
		double v = polish_fixed(o, pass[i % np].alg, y, pass[i % np].step, pass[i % np].xtol,
				       MAXEVAL, fixed);
		if (isnan(v))
			return -1;
		if (v <= *f) {
			memcpy(x, y, sizeof y);
			*f = v;
		}
	}
	return 0;
}

/* a key a hair's breadth from an end of its range onto it (the others
 * searched again) */
static void snap(vsx_optim *o, double *x, double *f)
{
	unsigned fixed = 0;
	/* a key moved may bring another near its end: passes until none moves;
	 * the keys at an end stay there */
	for (int moved = 1; moved;) {
		moved = 0;
		for (int k = 0; k < o->nax; k++) {
			const vsx_optim_axis *a = &o->ax[k];
			double y[VSX_OPTIM_MAX_KEYS], end = x[k] - a->lo < a->hi - x[k] ? a->lo : a->hi;
			if (fixed & (1u << k) || fabs(x[k] - end) > SNAP * (a->hi - a->lo))
				continue;
			memcpy(y, x, sizeof y);
			y[k] = end;
			double v = optim_eval(o, y);
			if ((fixed | 1u << k) != (1u << o->nax) - 1 && refine(o, y, &v, fixed | 1u << k))
				continue;
			if (v <= *f + SNAP_GAIN * fabs(*f)) {
				memcpy(x, y, sizeof y);
				*f = v;
				fixed |= 1u << k;
				moved = 1;
			}
		}
	}
}

/* value i of n on the grid of a (its ends exact) */
static double grid_value(const vsx_optim_axis *a, int i, int n)
{
	return i == n - 1 ? a->hi : a->lo + (a->hi - a->lo) * i / (n - 1);
}

/* the grid: trajectory keys vary slowest (one preparation per value) */
static void grid_eval(vsx_optim *o, int *perm, size_t *stride)
{
	int n = GRID_N[o->nax], na = o->nax, np = 0, idx[VSX_OPTIM_MAX_KEYS] = { 0 };
	for (int pass = 0; pass < 2; pass++)
		for (int k = 0; k < na; k++) {
			const char *nm = o->ax[k].key->name;
			int traj = !strcmp(nm, "freq_hz") || !strcmp(nm, "amp_deg");
			if (traj == !pass)
				perm[np++] = k;
		}
	for (int j = na - 1; j >= 0; j--)
		stride[j] = j == na - 1 ? 1 : stride[j + 1] * (size_t)n;
	double x[VSX_OPTIM_MAX_KEYS];
	for (size_t g = 0; g < o->ngrid; g++) {
		for (int j = 0; j < na; j++)
			x[perm[j]] = grid_value(&o->ax[perm[j]], idx[j], n);
		o->grid[g] = optim_eval(o, x);
		for (int j = na - 1; j >= 0 && ++idx[j] == n; j--)
			idx[j] = 0;
	}
}

/* the point of grid index g */
static void grid_point(const vsx_optim *o, const int *perm, const size_t *stride, size_t g,
		       double *x)
{
	int n = GRID_N[o->nax];
	for (int j = 0; j < o->nax; j++)
		x[perm[j]] = grid_value(&o->ax[perm[j]], (int)((g / stride[j]) % (size_t)n), n);
}

/* g is below its axis neighbours (equal values: the lower index wins) */
static int local_min(const vsx_optim *o, size_t g, const size_t *stride)
{
	int n = GRID_N[o->nax];
	double v = o->grid[g];
	for (int j = 0; j < o->nax; j++) {
		size_t i = (g / stride[j]) % (size_t)n;
		size_t nb[2] = { g - stride[j], g + stride[j] };
		for (int s = 0; s < 2; s++) {
			if ((s == 0 && i == 0) || (s == 1 && i == (size_t)n - 1))
				continue;
			double u = o->grid[nb[s]];
			if (!(v < u || (v == u && g < nb[s])))
				return 0;
		}
	}
	return 1;
}

/* the grid's local minima, at most MAX_STARTS of the lowest, lowest first */
static int grid_starts(const vsx_optim *o, const size_t *stride, size_t *start)
{
	int ns = 0;
	for (size_t g = 0; g < o->ngrid; g++) {
		if (!local_min(o, g, stride))
			continue;
		if (ns == MAX_STARTS && !(o->grid[g] < o->grid[start[ns - 1]]))
			continue;
		int i = ns < MAX_STARTS ? ns++ : ns - 1;
		for (; i > 0 && o->grid[g] < o->grid[start[i - 1]]; i--)
			start[i] = start[i - 1];
		start[i] = g;
	}
	return ns;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* the metric's typical size, relative to which its rounding is judged:
 * the larger of the direct drive's value at x and the median of the
 * grid's values (from at most 4096 of them) */
static double metric_scale(vsx_optim *o, const double *x)
{
	double s[4096], dd = NAN;
	optim_eval(o, x);
	vsx_power_model pm;
	vsx_drive d;
	vsx_power_model_from_params(&o->p, &pm);
	vsx_drive_from_params(&o->p, &d);
	vsx_metric_eval(o->metric, o->w, &pm, &d, o->scratch, &dd);
	dd = isfinite(dd) ? fabs(dd) : 0;
	size_t m = 0, step = o->ngrid / 4096 + 1;
	for (size_t g = 0; g < o->ngrid; g += step)
		if (o->grid[g] < HUGE_VAL)
			s[m++] = fabs(o->grid[g]);
	if (!m)
		return dd;
	qsort(s, m, sizeof s[0], cmp_double);
	return fmax(dd, s[m / 2]);
}

/* a search that ended early: cancelled, or NLopt failed */
static int nlopt_failed(const vsx_optim *o, vsx_err *e)
{
	if (optim_cancelled(o))
		return vsx_err_set(e, VSX_EINVAL, "cancelled");
	return vsx_err_set(e, VSX_ENOMEM, "NLopt failed (out of memory or a bad argument)");
}

int vsx_optim_run(vsx_optim *o, const vsx_params *base, vsx_optim_result *r, vsx_err *e)
{
	int st = vsx_optim_check(base, o->ax, o->nax, e);
	if (st)
		return st;
	if (o->sine && base->trajectory == VSX_TRAJ_SINE &&
	    optim_amp_needed(base, o->ax, o->nax) > o->amp_cap)
		return vsx_err_set(e, VSX_EINVAL, "the optimiser was prepared for amplitudes up to %g deg",
				   o->amp_cap);
	if (o->sine != (base->trajectory == VSX_TRAJ_SINE))
		return vsx_err_set(e, VSX_EINVAL, "the optimiser was prepared for another trajectory");
	memset(r, 0, sizeof *r);
	r->nkeys = o->nax;
	o->p = o->base = *base;
	o->evals = 0;

	int perm[VSX_OPTIM_MAX_KEYS];
	size_t stride[VSX_OPTIM_MAX_KEYS], start[MAX_STARTS];
	grid_eval(o, perm, stride);
	int ns = grid_starts(o, stride, start);
	/* every start briefly, then the best few distinct ones to the end */
	double cand[MAX_STARTS][VSX_OPTIM_MAX_KEYS], cval[MAX_STARTS];
	int order[MAX_STARTS];
	for (int s = 0; s < ns; s++) {
		grid_point(o, perm, stride, start[s], cand[s]);
		cval[s] = polish(o, NLOPT_LN_BOBYQA, cand[s], 0.5, XTOL_ROUGH, ROUGH_EVALS);
		if (isnan(cval[s]))
			return nlopt_failed(o, e);
		int i = s;
		for (; i > 0 && cval[s] < cval[order[i - 1]]; i--)
			order[i] = order[i - 1];
		order[i] = s;
	}
	/* refined in that order until the best has been reached from
	 * CONFIRM distinct starts (at least FINE_MIN refined) */
	int best = -1, hits = 0;
	for (int i = 0, done = 0; i < ns && !(done >= FINE_MIN && hits >= CONFIRM); i++) {
		int s = order[i], near = 0;
		for (int j = 0; j < i && !near; j++)
			near = optim_distance(o, cand[s], cand[order[j]], 0) <= VSX_OPTIM_FLAT_SHARE;
		if (near)
			continue;
		if (refine(o, cand[s], &cval[s], 0))
			return nlopt_failed(o, e);
		done++;
		if (best >= 0 && fabs(cval[s] - cval[best]) <= VSX_OPTIM_TOL * fabs(cval[best]))
			hits++;
		if (best < 0 || cval[s] < cval[best] - VSX_OPTIM_TOL * fabs(cval[best]))
			hits = 1;
		if (best < 0 || cval[s] < cval[best])
			best = s;
	}
	if (optim_cancelled(o))
		return nlopt_failed(o, e);
	if (best < 0 || !(cval[best] < HUGE_VAL))
		return vsx_err_set(e, VSX_ERANGE, "%s is not finite anywhere on the grid",
				   vsx_metric_table[o->metric].key);
	snap(o, cand[best], &cval[best]);
	memcpy(r->x, cand[best], sizeof r->x);
	r->value = optim_eval(o, r->x);
	r->p_dd = vsx_power_dd(o->w);
	for (int k = 0; k < o->nax; k++)
		if (r->x[k] == o->ax[k].lo || r->x[k] == o->ax[k].hi)
			r->at_bound |= 1u << k;
	/* the others, for ties */
	memmove(cand[best], cand[ns - 1], sizeof cand[0]);
	cval[best] = cval[ns - 1];
	optim_shape(o, r, cand, cval, ns - 1, metric_scale(o, r->x));
	r->evals = o->evals;
	return optim_cancelled(o) ? nlopt_failed(o, e) : VSX_OK;
}

int vsx_optim_interval(vsx_optim *o, const vsx_params *base, const vsx_optim_result *r, int k,
		       double limit, double *lo, double *hi, vsx_err *e)
{
	if (k < 0 || k >= o->nax)
		return vsx_err_set(e, VSX_EINVAL, "no varied key %d", k);
	o->p = *base;
	*lo = optim_edge(o, r->x, k, -1, limit);
	*hi = optim_edge(o, r->x, k, 1, limit);
	return VSX_OK;
}

int vsx_optim_band(vsx_optim *o, const vsx_params *base, vsx_optim_result *r, double rel,
		   vsx_err *e)
{
	if (!(rel > 0) || !isfinite(rel))
		return vsx_err_set(e, VSX_EINVAL, "the band must be a positive share");
	for (int k = 0; k < o->nax; k++) {
		int st = vsx_optim_interval(o, base, r, k, r->value + rel * fabs(r->value),
					    &r->band_lo[k], &r->band_hi[k], e);
		if (st)
			return st;
	}
	return VSX_OK;
}
