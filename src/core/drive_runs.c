/* The runs of the period (docs/model.md#drive-numerics, items 3 to 6):
 * the sweep that bounds them, as steps that leave the roots and the
 * antiderivatives to the caller, and each run's integrals and peaks. */
#include <math.h>
#include <string.h>

#include "drive_impl.h"

/* a run of the period: between two breakpoints, the signs of q_i'
 * (sv), tau_a (sh) and f_e = cR g tau_a + q_i' (se) hold, and with them
 * g = 1/eta where P_a = tau_a q_i' >= 0, eta where it is < 0 */
typedef struct {
	double a, b;
	double sv, sh, se;
} run;

static double run_g(const dmodel *md, double sv, double sh)
{
	return md->g[sv * sh < 0];
}

/* the variants: q_i'; tau_a for sv = 1, -1; f_e for each (sv, sh) */
static int var_a(double sv)
{
	return sv > 0 ? 1 : 2;
}

static int var_e(double sv, double sh)
{
	return 3 + 2 * (sv < 0) + (sh < 0);
}

void dmodel_init(dmodel *md, const vsx_drive *dr)
{
	md->dr = dr;
	md->cR = dr->R / (dr->k_t * dr->n * dr->k_t * dr->n);
	md->g[0] = 1 / dr->eta;
	md->g[1] = dr->eta;
	md->var[0] = (dlin){ 0, 1, 0 };
	for (int a = 0; a < 2; a++) {
		double sv = a ? -1 : 1;
		md->var[var_a(sv)] = (dlin){ 1, dr->d_fric, dr->tau_fric * sv };
		for (int b = 0; b < 2; b++) {
			double sh = b ? -1 : 1, cg = md->cR * run_g(md, sv, sh);
			md->var[var_e(sv, sh)] =
				(dlin){ cg, cg * dr->d_fric + 1, cg * dr->tau_fric * sv };
		}
	}
	/* where P_a >= 0, f_e has the sign of tau_a and q_i' (no zero of
	 * its own to look for) */
	md->motoring = 1u << var_e(1, 1) | 1u << var_e(-1, -1);
}

/* the three functions whose signs bound the runs, under the signs sv, sh */
static void funcs(double sv, double sh, int var[3])
{
	var[0] = 0;
	var[1] = var_a(sv);
	var[2] = var_e(sv, sh);
}

static double lin_of(const dlin *f, double tau, double v)
{
	return f->a * tau + f->b * v + f->g;
}

static double lin_at(const dsig *s, const dlin *f, double t)
{
	double tau[3], v[3];
	dsig_at(s, t, 0, tau, v);
	return lin_of(f, tau[0], v[0]);
}

/* max |f| over [a, b]: the ends and the largest sample inside, refined
 * by Newton's method on f' */
static double peak(const dsig *s, const dlin *f, double a, double b)
{
	double best = fmax(fabs(lin_at(s, f, a)), fabs(lin_at(s, f, b)));
	int kbest = -1;
	double ybest = -1;
	for (int k = (int)floor(a) + 1; k < b; k++) {
		double y = fabs(dsig_sample(s, f, k));
		if (y > ybest)
			ybest = y, kbest = k;
	}
	if (kbest < 0)
		return best;
	double lo = fmax(a, kbest - 1.0), hi = fmin(b, kbest + 1.0), t = kbest;
	for (int it = 0; it < 20; it++) {
		double tau[3], v[3];
		dsig_at(s, t, 2, tau, v);
		double g1 = f->a * tau[1] + f->b * v[1], g2 = f->a * tau[2] + f->b * v[2];
		if (g2 == 0)
			break;
		double tn = t - g1 / g2;
		if (!(tn >= lo && tn <= hi) || fabs(tn - t) < 1e-12) {
			if (tn >= lo && tn <= hi)
				t = tn;
			break;
		}
		t = tn;
	}
	return fmax(best, fmax(ybest, fabs(lin_at(s, f, t))));
}

/* the integrals over one run, the antiderivatives pa at its start and
 * pb at its end */
static void run_sums(const dmodel *md, const run *ru, const double pa[NB], const double pb[NB],
		     dsums *r)
{
	const vsx_drive *dr = md->dr;
	double B[NB];
	for (int k = 0; k < NB; k++)
		B[k] = pb[k] - pa[k];
	double f0 = dr->tau_fric * ru->sv, g = run_g(md, ru->sv, ru->sh);
	/* tau_a = X + f0; an integral of a square, whatever the rounding */
	double ta2 = B[BXX] + 2 * f0 * B[BX] + f0 * f0 * B[B1];
	ta2 = ta2 > 0 ? ta2 : 0;
	double tav = B[BXV] + f0 * B[BV];
	/* P_e = g tau_a (cR g tau_a + q_i') */
	double pe = md->cR * g * g * ta2 + g * tav, spe = ru->sh * ru->se;
	r->pa += tav;
	r->ta2 += ta2;
	r->g2ta2 += g * g * ta2;
	if (ru->sv * ru->sh > 0)
		r->ppos += tav;
	if (spe > 0)
		r->pe_pos += pe;
	else
		r->pe_neg += pe;
}

/* the peaks over one run: of q_i', tau_a, g tau_a and U */
static void run_peaks(const dsig *s, const dmodel *md, const run *ru, dsums *r)
{
	const vsx_drive *dr = md->dr;
	double g = run_g(md, ru->sv, ru->sh), kn = dr->k_t * dr->n, ku = dr->R * g / kn;
	dlin fv = { 0, 1, 0 }, fa = { 1, dr->d_fric, dr->tau_fric * ru->sv };
	dlin fu = { ku, ku * dr->d_fric + kn, ku * dr->tau_fric * ru->sv };
	r->qd_peak = fmax(r->qd_peak, peak(s, &fv, ru->a, ru->b));
	double ta = peak(s, &fa, ru->a, ru->b);
	r->tau_peak = fmax(r->tau_peak, ta);
	r->itau_peak = fmax(r->itau_peak, g * ta);
	r->u_peak = fmax(r->u_peak, peak(s, &fu, ru->a, ru->b));
}

/* the run from st->start to b, where the antiderivatives are phi: its
 * sums (runs past the max are dropped, empty ones count nothing) */
static void close_run(dsweep *st, const dsig *s, const dmodel *md, double b, const double phi[NB])
{
	if (st->nr >= st->max)
		return;
	run ru = { st->start, b, st->sv, st->sh, st->se };
	if (b > st->start) {
		run_sums(md, &ru, st->prev, phi, &st->r);
		if (st->peaks)
			run_peaks(s, md, &ru, &st->r);
	}
	memcpy(st->prev, phi, sizeof st->prev);
	st->nr++;
}

void dsweep_begin(dsweep *st, const dsig *s, const dmodel *md, int peaks, int half)
{
	memset(st, 0, sizeof *st);
	st->i = -1;
	/* runs: at most three breakpoints a segment (the sweep's guard
	 * allows more, the rest are dropped) */
	st->max = DSWEEP_MAXRUNS(s->n);
	st->peaks = peaks;
	st->half = half;
	st->sv = s->v[0] < 0 ? -1 : 1;
	st->sh = dsig_sample(s, &md->var[var_a(st->sv)], 0) < 0 ? -1 : 1;
	funcs(st->sv, st->sh, st->var);
	st->se = dsig_sample(s, &md->var[st->var[2]], 0) < 0 ? -1 : 1;
}

/* The runs of the period in one sweep: from one segment over which the
 * samples of a function of the current signs change sign to the next
 * (the sign masks), where its root on the series ends the run, the
 * signs flip (a change of q_i' or tau_a also changes what tau_a and f_e
 * are) and the search goes on from the root. A segment is left when no
 * function of the signs changes sign over the rest of it, or after
 * DSWEEP_GUARD breakpoints. */
int dsweep_seek(dsweep *st, const dsig *s, const dmodel *md)
{
	if (st->done)
		return 0;
	for (;;) {
		if (!st->inseg) {
			int i = dsig_next_change(s, st->var, st->i + 1);
			st->i = i;
			if (i >= s->end)
				break;
			st->inseg = 1;
			st->guard = 0;
			st->lo = 0;
			for (int k = 0; k < 3; k++)
				st->y[k] = dsig_sample(s, &md->var[st->var[k]], i);
		}
		if (st->guard == DSWEEP_GUARD) {
			st->inseg = 0;
			continue;
		}
		st->guard++;
		int nc = 0;
		for (int k = 0; k < 3; k++) {
			double yr = dsig_sample(s, &md->var[st->var[k]], st->i + 1);
			if ((st->y[k] < 0) == (yr < 0))
				continue;
			st->ck[nc] = k;
			st->yr[nc++] = yr;
		}
		if ((st->nc = nc))
			return nc;
		st->inseg = 0;
	}
	/* the last run, to the end */
	double phi[NB];
	dsig_phi_end(s, phi);
	close_run(st, s, md, s->end, phi);
	if (st->half) {
		dsums *r = &st->r;
		r->ppos *= 2, r->pa *= 2, r->ta2 *= 2, r->g2ta2 *= 2;
		r->pe_pos *= 2, r->pe_neg *= 2;
	}
	st->done = 1;
	return 0;
}

int dsweep_choose(dsweep *st, const double *u)
{
	double cut = 2;
	int which = -1;
	for (int c = 0; c < st->nc; c++)
		if (u[c] > st->lo && u[c] < cut)
			cut = u[c], which = st->ck[c];
	if (which < 0) {
		st->inseg = 0;
		return 0;
	}
	st->cut = cut;
	st->which = which;
	return 1;
}

void dsweep_cut(dsweep *st, const dsig *s, const dmodel *md, const double phi[NB],
		const double tv[2])
{
	int which = st->which, *var = st->var;
	double cut = st->cut, *y = st->y;
	close_run(st, s, md, st->i + cut, phi);
	st->start = st->i + cut;
	if (which == 0)
		st->sv = -st->sv;
	else if (which == 1)
		st->sh = -st->sh;
	else
		st->se = -st->se;
	/* what the new signs make of the functions at the root */
	funcs(st->sv, st->sh, var);
	for (int k = 0; k < 3; k++)
		y[k] = lin_of(&md->var[var[k]], tv[0], tv[1]);
	/* the function that crossed: on its new side; those that did not
	 * and are the same functions still (q_i', and tau_a after f_e): on
	 * their side, whatever the rounding of a zero just behind */
	if (which != 0)
		y[0] = st->sv * fmax(fabs(y[0]), 1e-300);
	if (which == 2)
		y[1] = st->sh * fmax(fabs(y[1]), 1e-300);
	y[which] = (which == 0 ? st->sv : which == 1 ? st->sh : st->se) * 1e-300;
	if (which != 1 && (y[1] < 0) != (st->sh < 0) && y[1] != 0) {
		st->sh = -st->sh;
		funcs(st->sv, st->sh, var);
		y[2] = lin_of(&md->var[var[2]], tv[0], tv[1]);
	}
	if (which != 2)
		st->se = y[2] < 0 ? -1 : 1;
	st->lo = cut;
}

void dsweep_run(dsweep *st, const dsig *s, const dmodel *md)
{
	int nc;
	while ((nc = dsweep_seek(st, s, md))) {
		double u[3], phi[NB], tv[2];
		for (int c = 0; c < nc; c++)
			u[c] = dsig_root(s, dsweep_func(st, md, c), st->i, st->lo, st->y[st->ck[c]],
					 st->yr[c]);
		if (!dsweep_choose(st, u))
			continue;
		dsig_phi(s, st->i + st->cut, phi, tv);
		dsweep_cut(st, s, md, phi, tv);
	}
}

void dsweep_point(const vsx_power *w, const dmodel *md, const double c[4], const double d[2],
		  int peaks, int half, double *scratch, dsums *r)
{
	dsig s;
	dsweep st;
	dsig_init(&s, w, c, d, md->var, md->motoring, md->dr->d_fric, md->dr->tau_fric != 0, half,
		  scratch);
	dsweep_begin(&st, &s, md, peaks, half);
	dsweep_run(&st, &s, md);
	*r = st.r;
}
