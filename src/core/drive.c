#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "absint.h"
#include "drive_sig.h"
#include "power_impl.h"
#include "vsx/drive.h"

/* a run of the period: between two breakpoints, the signs of q_i'
 * (sv), tau_a (sh) and f_e = cR g tau_a + q_i' (se) hold, and with them
 * g = 1/eta where P_a = tau_a q_i' >= 0, eta where it is < 0 */
typedef struct {
	double a, b;
	double sv, sh, se;
	double phi_b[NB]; /* the antiderivatives at b */
} run;

typedef struct {
	double ppos, pa, ta2, g2ta2, pe_pos, pe_neg;
	double tau_peak, qd_peak, itau_peak, u_peak; /* itau: max g |tau_a| */
} sums;

typedef struct {
	const vsx_drive *dr;
	double cR;          /* R_a / (k_t n)^2 */
	double g[2];        /* g where P_a >= 0 and where P_a < 0 */
	dlin var[NVAR];     /* the sign functions (variant) */
} model;

static double sgn(double x)
{
	return (x > 0) - (x < 0);
}

static double run_g(const model *md, double sv, double sh)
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

static void model_init(model *md, const vsx_drive *dr)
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
			md->var[var_e(sv, sh)] = (dlin){ cg, cg * dr->d_fric + 1, cg * dr->tau_fric * sv };
		}
	}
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

/* The runs of the period in one sweep: from one segment over which the
 * samples of a function of the current signs change sign to the next
 * (the sign masks), where its root on the series ends the run, the
 * signs flip (a change of q_i' or tau_a also changes what tau_a and f_e
 * are) and the search goes on from the root. Returns the number of runs
 * written to out (at most max). */
static int sweep(const dsig *s, const model *md, run *out, int max)
{
	int nr = 0, end = s->end, var[3];
	double y[3];
	double sv = s->v[0] < 0 ? -1 : 1;
	double sh = dsig_sample(s, &md->var[var_a(sv)], 0) < 0 ? -1 : 1;
	funcs(sv, sh, var);
	double se = dsig_sample(s, &md->var[var[2]], 0) < 0 ? -1 : 1;
	double start = 0;
	for (int i = dsig_next_change(s, var, 0); i < end; i = dsig_next_change(s, var, i + 1)) {
		double lo = 0; /* where in segment i the sweep stands */
		for (int k = 0; k < 3; k++)
			y[k] = dsig_sample(s, &md->var[var[k]], i);
		for (int guard = 0; guard < 16; guard++) {
			double cut = 2;
			int which = -1;
			for (int k = 0; k < 3; k++) {
				const dlin *f = &md->var[var[k]];
				double yr = dsig_sample(s, f, i + 1);
				if ((y[k] < 0) == (yr < 0))
					continue;
				double u = dsig_root(s, f, i, lo, y[k], yr);
				if (u > lo && u < cut)
					cut = u, which = k;
			}
			if (which < 0)
				break;
			double phi[NB], tv[2];
			dsig_phi(s, i + cut, phi, tv);
			if (nr < max) {
				out[nr] = (run){ start, i + cut, sv, sh, se, { 0 } };
				memcpy(out[nr++].phi_b, phi, sizeof phi);
			}
			start = i + cut;
			if (which == 0)
				sv = -sv;
			else if (which == 1)
				sh = -sh;
			else
				se = -se;
			/* what the new signs make of the functions at the root */
			funcs(sv, sh, var);
			for (int k = 0; k < 3; k++)
				y[k] = lin_of(&md->var[var[k]], tv[0], tv[1]);
			/* the function that crossed: on its new side; those that
			 * did not and are the same functions still (q_i', and
			 * tau_a after f_e): on their side, whatever the rounding
			 * of a zero just behind */
			if (which != 0)
				y[0] = sv * fmax(fabs(y[0]), 1e-300);
			if (which == 2)
				y[1] = sh * fmax(fabs(y[1]), 1e-300);
			y[which] = (which == 0 ? sv : which == 1 ? sh : se) * 1e-300;
			if (which != 1 && (y[1] < 0) != (sh < 0) && y[1] != 0) {
				sh = -sh;
				funcs(sv, sh, var);
				y[2] = lin_of(&md->var[var[2]], tv[0], tv[1]);
			}
			if (which != 2)
				se = y[2] < 0 ? -1 : 1;
			lo = cut;
		}
	}
	if (nr < max) {
		out[nr] = (run){ start, end, sv, sh, se, { 0 } };
		dsig_phi_end(s, out[nr++].phi_b);
	}
	return nr;
}

/* the integrals over one run */
static void run_sums(const model *md, const run *ru, const double pa[NB], sums *r)
{
	const vsx_drive *dr = md->dr;
	double B[NB];
	for (int k = 0; k < NB; k++)
		B[k] = ru->phi_b[k] - pa[k];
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
static void run_peaks(const dsig *s, const model *md, const run *ru, sums *r)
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

/* runs: at most three breakpoints a segment (the sweep's guard allows
 * more, the rest are dropped) */
#define MAXRUNS(n) (3 * (n) + 8)

int vsx_drive_scratch_len(const vsx_power *w)
{
	return dsig_scratch_len(w) + (int)(sizeof(run) / sizeof(double)) * MAXRUNS(w->n) + 1;
}

/* the signals of the model c, d; half: over the first half period
 * (period_sums' symmetry); the runs' room after them */
static run *signals(dsig *s, const vsx_power *w, const model *md, const double c[4],
		    const double d[2], int half, double *scratch)
{
	/* where P_a >= 0, f_e has the sign of tau_a and q_i' (no zero of
	 * its own to look for) */
	unsigned motoring = 1u << var_e(1, 1) | 1u << var_e(-1, -1);
	dsig_init(s, w, c, d, md->var, motoring, md->dr->d_fric, md->dr->tau_fric != 0, half,
		  scratch);
	return (run *)(scratch + dsig_scratch_len(w));
}

/* sums over the period for tau = c . TI, v = d . QI */
static void period_sums(const vsx_power *w, const double c[4], const double d[2],
			const vsx_drive *dr, int peaks, double *scratch, sums *r)
{
	model md;
	dsig s;
	model_init(&md, dr);
	memset(r, 0, sizeof *r);
	/* q_o(t + T/2) = -q_o(t): so are tau_i, q_i' and tau_a, and every
	 * product and peak of the drive repeats over the second half */
	int half = w->sym != SYM_FULL;
	run *runs = signals(&s, w, &md, c, d, half, scratch);
	int nr = sweep(&s, &md, runs, MAXRUNS(w->n));
	double zero[NB] = { 0 };
	for (int k = 0; k < nr; k++) {
		if (!(runs[k].b > runs[k].a))
			continue;
		run_sums(&md, &runs[k], k ? runs[k - 1].phi_b : zero, r);
		if (peaks)
			run_peaks(&s, &md, &runs[k], r);
	}
	if (half) {
		r->ppos *= 2, r->pa *= 2, r->ta2 *= 2, r->g2ta2 *= 2;
		r->pe_pos *= 2, r->pe_neg *= 2;
	}
}

void vsx_drive_from_params(const vsx_params *p, vsx_drive *d)
{
	d->n = p->gear_ratio;
	d->eta = p->eta_gear;
	d->k_t = p->k_t;
	d->R = p->R_a;
	d->regen = p->regen;
	d->tau_fric = p->tau_fric;
	d->d_fric = p->d_fric;
	d->tau_m_max = p->tau_m_max;
	d->w_m_max = p->w_m_max;
	d->u_max = p->u_max;
}

static double elec(const vsx_drive *dr, const sums *r, double T)
{
	return (r->pe_pos + dr->regen * r->pe_neg) / T;
}

static void eval_model(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr,
		       int peaks, double *scratch, vsx_drive_result *r)
{
	double c[4], d[2];
	sums t;
	vsx_power_coefficients(m, c, d);
	period_sums(w, c, d, dr, peaks, scratch, &t);
	double T = w->T, kn = dr->k_t * dr->n;
	r->p_pos = t.ppos / T;
	r->p_elec = elec(dr, &t, T);
	r->p_joule = dr->R * t.g2ta2 / (kn * kn) / T;
	r->tau_rms = sqrt(t.ta2 / T);
	r->tau_peak = t.tau_peak;
	r->qd_peak = t.qd_peak;
	r->i_rms = sqrt(t.g2ta2 / T) / kn;
	r->i_peak = t.itau_peak / kn;
	r->u_peak = t.u_peak;
	r->tau_m_peak = t.itau_peak / dr->n;
	r->w_m_peak = dr->n * t.qd_peak;
	int any = dr->tau_m_max > 0 || dr->w_m_max > 0 || dr->u_max > 0;
	int ok = !(dr->tau_m_max > 0 && r->tau_m_peak > dr->tau_m_max) &&
		 !(dr->w_m_max > 0 && r->w_m_peak > dr->w_m_max) &&
		 !(dr->u_max > 0 && r->u_peak > dr->u_max);
	r->ok = !peaks ? NAN : any ? ok : NAN;
	if (!peaks)
		r->tau_peak = r->qd_peak = r->i_peak = r->u_peak = r->tau_m_peak = r->w_m_peak = NAN;
	r->p_dd_elec = NAN;
}

void vsx_drive_eval_model(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr,
			  double *scratch, vsx_drive_result *r)
{
	eval_model(w, m, dr, 1, scratch, r);
}

void vsx_drive_eval_means(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr,
			  double *scratch, vsx_drive_result *r)
{
	eval_model(w, m, dr, 0, scratch, r);
}

void vsx_drive_direct(const vsx_power_model *m, vsx_power_model *dd)
{
	dd->I_i = m->I_i;
	dd->inv_ks = dd->k_pi = dd->k_po = 0;
}

void vsx_drive_eval(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr,
		    double *scratch, vsx_drive_result *r)
{
	vsx_drive_result rd;
	vsx_power_model dd;
	vsx_drive_eval_model(w, m, dr, scratch, r);
	vsx_drive_direct(m, &dd);
	vsx_drive_eval_model(w, &dd, dr, scratch, &rd);
	r->p_dd_elec = rd.p_elec;
}

static void points(const dsig *s, const vsx_drive *dr, int npts, vsx_drive_point *out)
{
	for (int j = 0; j < npts; j++) {
		double t = (double)j * s->n / npts, tau[3], v[3];
		dsig_at(s, t, 0, tau, v);
		double ta = tau[0] + dr->tau_fric * sgn(v[0]) + dr->d_fric * v[0];
		double g = ta * v[0] >= 0 ? 1 / dr->eta : dr->eta;
		vsx_drive_point *o = &out[j];
		o->t = t * s->h;
		o->qd = v[0];
		o->tau_a = ta;
		o->w_m = dr->n * v[0];
		o->tau_m = g * ta / dr->n;
		o->i = o->tau_m / dr->k_t;
		o->u = dr->R * o->i + dr->k_t * o->w_m;
		o->p_e = o->u * o->i;
	}
}

/* the trajectory's prepared power workspace and a scratch for it */
static int prepared(const vsx_params *p, vsx_traj **tr, vsx_power **w, double **scratch,
		    vsx_err *e)
{
	*w = NULL;
	*scratch = NULL;
	int st = vsx_traj_alloc(p, tr, e);
	if (st)
		return st;
	*w = vsx_power_alloc(vsx_power_size(*tr));
	int len = *w ? vsx_drive_scratch_len(*w) : 0;
	if (*w && vsx_power_scratch_len(*w) > len)
		len = vsx_power_scratch_len(*w);
	*scratch = *w ? malloc(sizeof(double) * (size_t)len) : NULL;
	if (!*scratch) {
		vsx_power_free(*w);
		vsx_traj_free(*tr);
		return vsx_err_set(e, VSX_ENOMEM, "out of memory");
	}
	vsx_power_prepare(*w, *tr, p->freq_hz, p->I_o, p->gravity ? p->m_o * p->g * p->l : 0);
	return VSX_OK;
}

int vsx_drive_trajectory(const vsx_params *p, int npts, vsx_drive_point *spring,
			 vsx_drive_point *direct, vsx_err *e)
{
	vsx_traj *tr;
	vsx_power *w;
	double *scratch, c[4], d[2];
	if (npts < 1)
		return vsx_err_set(e, VSX_EINVAL, "at least one point");
	int st = prepared(p, &tr, &w, &scratch, e);
	if (st)
		return st;
	vsx_power_model m;
	vsx_drive dr;
	model md;
	dsig s;
	vsx_power_model_from_params(p, &m);
	vsx_drive_from_params(p, &dr);
	model_init(&md, &dr);
	vsx_power_coefficients(&m, c, d);
	signals(&s, w, &md, c, d, 0, scratch);
	points(&s, &dr, npts, spring);
	if (direct) {
		vsx_power_model dd;
		vsx_drive_direct(&m, &dd);
		vsx_power_coefficients(&dd, c, d);
		signals(&s, w, &md, c, d, 0, scratch);
		points(&s, &dr, npts, direct);
	}
	free(scratch);
	vsx_power_free(w);
	vsx_traj_free(tr);
	return VSX_OK;
}

int vsx_drive_compute(const vsx_params *p, vsx_power_result *pr, vsx_drive_result *r,
		      vsx_err *e)
{
	vsx_traj *tr;
	vsx_power *w;
	double *scratch;
	int st = prepared(p, &tr, &w, &scratch, e);
	if (st)
		return st;
	vsx_power_model m;
	vsx_drive d;
	vsx_power_model_from_params(p, &m);
	vsx_drive_from_params(p, &d);
	if (pr) {
		vsx_power_eval(w, &m, scratch, pr);
		pr->harmonics = tr->nh;
	}
	vsx_drive_eval(w, &m, &d, scratch, r);
	free(scratch);
	vsx_power_free(w);
	vsx_traj_free(tr);
	return VSX_OK;
}
