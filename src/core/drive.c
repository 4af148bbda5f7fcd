#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "absint.h"
#include "locpoly.h"
#include "power_impl.h"
#include "vsx/drive.h"

#define PAD_N(n) (LOC0 + (n) + ABS_PAD_AFTER + 1)

/* 8-point Gauss-Legendre on [-1, 1]: exact for the degree-14 products of
 * two local polynomials */
static const double GX[8] = { -0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
			      -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
			      0.7966664774136267,  0.9602898564975363 };
static const double GW[8] = { 0.1012285362903763, 0.2223810344533745, 0.3137066678875663,
			      0.3626837833783620, 0.3626837833783620, 0.3137066678875663,
			      0.2223810344533745, 0.1012285362903763 };

/* the integrals of tau^2, tau v, v^2, tau, v and 1 */
enum { BTT, BTV, BVV, BT, BV, B1, NB };

/* a run of the period: between two breakpoints, the signs of q_i'
 * (sv), tau_a (sh) and f_e = cR g tau_a + q_i' (se) hold, and with them
 * g = 1/eta where P_a = tau_a q_i' >= 0, eta where it is < 0 */
typedef struct {
	double a, b;
	double sv, sh, se;
	double phi_b[NB]; /* the antiderivatives at b */
} run;


typedef struct {
	const vsx_power *w;
	int n;
	double h;
	double c[4], d[2];     /* tau = c . TI, v = d . QI */
	double *tau, *v;       /* padded samples */
	run *runs;             /* the runs of the period */
	int maxruns;
	double total[NB];      /* over the whole period */
	/* the antiderivatives' weights: TI_j TI_l, QI_j QI_l, TI_j, QI_j, TI_j QI_l */
	double wsq[NSQ_TT + NSQ_QQ + 6], wtv[4][2];
	/* local polynomials of tau and v, the segments a breakpoint needs
	 * again and again: a direct-mapped cache */
	int cseg[8];
	double cct[8][NLOC], ccv[8][NLOC];
} sig;

/* a linear combination a tau + b v + g of the smooth signals */
typedef struct {
	double a, b, g;
} lin;

/* sample i of f; i in [0, 2n) (runs end at most one period on) */
static double lin_at_sample(const sig *s, const lin *f, int i)
{
	if (i >= s->n)
		i -= s->n;
	return f->a * s->tau[i] + f->b * s->v[i] + f->g;
}

static int wrapped(const sig *s, int i)
{
	return i >= s->n ? i - s->n : i < 0 ? i + s->n : i;
}

/* local polynomials of tau and v on segment i (0 <= i < n) */
static void polys(const sig *cs, int i, double ct[NLOC], double cv[NLOC])
{
	sig *s = (sig *)cs; /* the cache only */
	int k = i & 7;
	if (s->cseg[k] != i) {
		local_poly(s->tau, i, s->cct[k]);
		local_poly(s->v, i, s->ccv[k]);
		s->cseg[k] = i;
	}
	memcpy(ct, s->cct[k], sizeof s->cct[k]);
	memcpy(cv, s->ccv[k], sizeof s->ccv[k]);
}

static double lin_at(const sig *s, const lin *f, double t)
{
	double ct[NLOC], cv[NLOC];
	t -= floor(t / s->n) * s->n;
	int i = (int)floor(t);
	if (i >= s->n)
		i = s->n - 1;
	polys(s, i, ct, cv);
	double u = t - i;
	return f->a * poly_val(ct, u) + f->b * poly_val(cv, u) + f->g;
}

static void weights(sig *s)
{
	const double *c = s->c, *d = s->d;
	int k = 0;
	for (int j = 0; j < 4; j++)
		for (int l = j; l < 4; l++)
			s->wsq[k++] = (j == l ? 1 : 2) * c[j] * c[l];
	for (int j = 0; j < 2; j++)
		for (int l = j; l < 2; l++)
			s->wsq[k++] = (j == l ? 1 : 2) * d[j] * d[l];
	for (int j = 0; j < 4; j++)
		s->wsq[k++] = c[j];
	for (int j = 0; j < 2; j++)
		s->wsq[k++] = d[j];
	for (int j = 0; j < 4; j++)
		for (int l = 0; l < 2; l++)
			s->wtv[j][l] = c[j] * d[l];
}

/* antiderivatives from 0 at sample i (0 <= i <= n) */
static void phi_at(const sig *s, int i, double out[NB])
{
	const vsx_power *w = s->w;
	double acc[NSQ_TT + NSQ_QQ + 6], tv = 0;
	for (int k = 0; k < NSQ_TT + NSQ_QQ + 6; k++)
		acc[k] = s->wsq[k] * w->phi_sq[k][i];
	double tt = 0, vv = 0, t1 = 0, v1 = 0;
	for (int k = 0; k < NSQ_TT; k++)
		tt += acc[k];
	for (int k = NSQ_TT; k < NSQ_TT + NSQ_QQ; k++)
		vv += acc[k];
	for (int k = NSQ_TT + NSQ_QQ; k < NSQ_TT + NSQ_QQ + 4; k++)
		t1 += acc[k];
	for (int k = NSQ_TT + NSQ_QQ + 4; k < NSQ_TT + NSQ_QQ + 6; k++)
		v1 += acc[k];
	for (int j = 0; j < 4; j++)
		for (int l = 0; l < 2; l++)
			tv += s->wtv[j][l] * w->phi[j][l][i];
	out[BTT] = tt;
	out[BTV] = tv;
	out[BVV] = vv;
	out[BT] = t1;
	out[BV] = v1;
	out[B1] = i * s->h;
}

/* antiderivatives from 0 at time t (sample units, any real) */
static void phi_t(const sig *s, double t, double out[NB])
{
	double per = floor(t / s->n);
	t -= per * s->n;
	int i = (int)floor(t);
	if (i >= s->n)
		i = s->n - 1;
	double u = t - i;
	phi_at(s, i, out);
	if (u > 0) {
		double ct[NLOC], cv[NLOC], acc[NB] = { 0 };
		polys(s, i, ct, cv);
		for (int k = 0; k < 8; k++) {
			double x = 0.5 * u * (1 + GX[k]), wk = 0.5 * u * GW[k] * s->h;
			double a = poly_val(ct, x), b = poly_val(cv, x);
			acc[BTT] += wk * a * a;
			acc[BTV] += wk * a * b;
			acc[BVV] += wk * b * b;
			acc[BT] += wk * a;
			acc[BV] += wk * b;
		}
		for (int k = 0; k < B1; k++)
			out[k] += acc[k];
		out[B1] += u * s->h;
	}
	for (int k = 0; k < NB; k++)
		out[k] += per * s->total[k];
}

static double sgn(double x)
{
	return (x > 0) - (x < 0);
}

/* a lin on a segment's polynomials */
static void lin_poly(const lin *f, const double ct[NLOC], const double cv[NLOC], double cf[NLOC])
{
	for (int k = 0; k < NLOC; k++)
		cf[k] = f->a * ct[k] + f->b * cv[k];
	cf[0] += f->g;
}

/* the root in (lo, 1] of the polynomial cf (u units of its segment)
 * whose value at lo is ylo and at 1 yhi, of the other sign; safeguarded
 * Newton from the secant's root. Unlike locpoly's root01 a zero at lo
 * comes back just after lo, so that the sweep takes it as a crossing */
static double root_in(const double cf[NLOC], double lo, double ylo, double yhi)
{
	double a = lo, b = 1, u = lo + (1 - lo) * ylo / (ylo - yhi);
	if (!(u > lo && u < 1))
		u = 0.5 * (lo + 1);
	for (int it = 0; it < 100; it++) {
		double y = poly_val(cf, u);
		if (y == 0)
			return u;
		if ((y < 0) == (ylo < 0))
			a = u;
		else
			b = u;
		double dy = poly_der(cf, u);
		double un = dy != 0 ? u - y / dy : 0.5 * (a + b);
		if (!(un > a && un < b))
			un = 0.5 * (a + b);
		if (fabs(un - u) <= 1e-14)
			return un;
		u = un;
	}
	return u;
}

/* max |f| over [a, b]: the ends and the largest sample inside, refined
 * on its local polynomial */
static double peak(const sig *s, const lin *f, double a, double b)
{
	double best = fmax(fabs(lin_at(s, f, a)), fabs(lin_at(s, f, b)));
	int kbest = -1;
	double ybest = -1;
	for (int k = (int)floor(a) + 1; k < b; k++) {
		double y = fabs(lin_at_sample(s, f, k));
		if (y > ybest)
			ybest = y, kbest = k;
	}
	if (kbest < 0)
		return best;
	/* Newton on f' over [k - 1, k + 1] within [a, b] */
	double lo = fmax(a, kbest - 1.0), hi = fmin(b, kbest + 1.0), t = kbest;
	for (int it = 0; it < 20; it++) {
		int i = (int)floor(t);
		if (i >= kbest + 1)
			i = kbest;
		double ct[NLOC], cv[NLOC], cf[NLOC], d1[NLOC] = { 0 }, d2[NLOC] = { 0 };
		polys(s, wrapped(s, i), ct, cv);
		for (int k = 0; k < NLOC; k++)
			cf[k] = f->a * ct[k] + f->b * cv[k];
		for (int k = 1; k < NLOC; k++)
			d1[k - 1] = k * cf[k];
		for (int k = 1; k < NLOC - 1; k++)
			d2[k - 1] = k * d1[k];
		double u = t - i, g1 = poly_val(d1, u), g2 = poly_val(d2, u);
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

typedef struct {
	double ppos, pa, ta2, g2ta2, pe_pos, pe_neg;
	double tau_peak, qd_peak, itau_peak, u_peak; /* itau: max g |tau_a| */
} sums;

typedef struct {
	const vsx_drive *dr;
	double cR; /* R_a / (k_t n)^2 */
} model;

static double run_g(const model *md, double sv, double sh)
{
	return sv * sh >= 0 ? 1 / md->dr->eta : md->dr->eta;
}

/* the three functions whose signs bound the runs, under the signs sv, sh */
static void funcs(const model *md, double sv, double sh, lin f[3])
{
	const vsx_drive *dr = md->dr;
	double cg = md->cR * run_g(md, sv, sh);
	f[0] = (lin){ 0, 1, 0 };                                     /* q_i' */
	f[1] = (lin){ 1, dr->d_fric, dr->tau_fric * sv };            /* tau_a */
	f[2] = (lin){ cg, cg * dr->d_fric + 1, cg * dr->tau_fric * sv }; /* f_e */
}

/* The runs of the period in one sweep over the segments: at each sample
 * the three functions of the current signs are checked for a sign
 * change; where one changes, its root on the segment's polynomials ends
 * the run, the signs flip (a change of q_i' or tau_a also changes what
 * tau_a and f_e are) and the sweep goes on from the root. Returns the
 * number of runs written to out (at most max). */
static int sweep(sig *s, const model *md, int end, run *out, int max)
{
	int nr = 0;
	lin f[3];
	double y[3];
	double v0 = s->v[0];
	double sv = v0 < 0 ? -1 : 1;
	funcs(md, sv, 1, f);
	double sh = lin_at_sample(s, &f[1], 0) < 0 ? -1 : 1;
	funcs(md, sv, sh, f);
	double se = lin_at_sample(s, &f[2], 0) < 0 ? -1 : 1;
	double start = 0;
	for (int k = 0; k < 3; k++)
		y[k] = lin_at_sample(s, &f[k], 0);
	for (int i = 0; i < end; i++) {
		double lo = 0; /* where in segment i the sweep stands */
		for (int guard = 0; guard < 16; guard++) {
			double yr[3], cut = 2;
			int which = -1;
			for (int k = 0; k < 3; k++)
				yr[k] = lin_at_sample(s, &f[k], i + 1);
			double ct[NLOC], cv[NLOC], cf[NLOC];
			int have = 0;
			for (int k = 0; k < 3; k++) {
				if ((y[k] < 0) == (yr[k] < 0))
					continue;
				if (!have) {
					polys(s, i, ct, cv);
					have = 1;
				}
				lin_poly(&f[k], ct, cv, cf);
				double u = root_in(cf, lo, y[k], yr[k]);
				if (u > lo && u < cut)
					cut = u, which = k;
			}
			if (which < 0)
				break;
			/* the run ends at i + cut (its antiderivatives now, while the
			 * segment's polynomials are at hand) */
			if (nr < max) {
				out[nr] = (run){ start, i + cut, sv, sh, se, { 0 } };
				phi_t(s, i + cut, out[nr++].phi_b);
			}
			start = i + cut;
			if (which == 0)
				sv = -sv;
			else if (which == 1)
				sh = -sh;
			else
				se = -se;
			/* what the new signs make of the functions at the root */
			funcs(md, sv, sh, f);
			for (int k = 0; k < 3; k++) {
				double cfk[NLOC];
				lin_poly(&f[k], ct, cv, cfk);
				y[k] = poly_val(cfk, cut);
			}
			/* the function that crossed: on its new side */
			y[which] = (which == 0 ? sv : which == 1 ? sh : se) * 1e-300;
			if (which != 1 && (y[1] < 0) != (sh < 0) && y[1] != 0)
				sh = -sh, funcs(md, sv, sh, f), y[2] = lin_at(s, &f[2], i + cut);
			if (which != 2)
				se = y[2] < 0 ? -1 : 1;
			lo = cut;
		}
		for (int k = 0; k < 3; k++)
			y[k] = lin_at_sample(s, &f[k], i + 1);
	}
	if (nr < max) {
		out[nr] = (run){ start, end, sv, sh, se, { 0 } };
		phi_at(s, end, out[nr++].phi_b);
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
	double d = dr->d_fric, f0 = dr->tau_fric * ru->sv, g = run_g(md, ru->sv, ru->sh);
	/* an integral of a square, whatever the rounding of the differences */
	double ta2 = fmax(0, B[BTT] + 2 * d * B[BTV] + d * d * B[BVV] + 2 * f0 * B[BT] +
				 2 * f0 * d * B[BV] + f0 * f0 * B[B1]);
	double tav = B[BTV] + d * B[BVV] + f0 * B[BV];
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
static void run_peaks(const sig *s, const model *md, const run *ru, sums *r)
{
	const vsx_drive *dr = md->dr;
	double g = run_g(md, ru->sv, ru->sh), kn = dr->k_t * dr->n, ku = dr->R * g / kn;
	lin fv = { 0, 1, 0 }, fa = { 1, dr->d_fric, dr->tau_fric * ru->sv };
	lin fu = { ku, ku * dr->d_fric + kn, ku * dr->tau_fric * ru->sv };
	r->qd_peak = fmax(r->qd_peak, peak(s, &fv, ru->a, ru->b));
	double ta = peak(s, &fa, ru->a, ru->b);
	r->tau_peak = fmax(r->tau_peak, ta);
	r->itau_peak = fmax(r->itau_peak, g * ta);
	r->u_peak = fmax(r->u_peak, peak(s, &fu, ru->a, ru->b));
}

/* sums over the period for tau = c . TI, v = d . QI */
static void period_sums(sig *s, const vsx_drive *dr, int peaks, sums *r)
{
	model md = { dr, dr->R / (dr->k_t * dr->n * dr->k_t * dr->n) };
	memset(r, 0, sizeof *r);
	/* q_o(t + T/2) = -q_o(t): so are tau_i, q_i' and tau_a, and every
	 * product and peak of the drive repeats over the second half */
	int half = s->w->sym != SYM_FULL, end = half ? s->n / 2 : s->n; /* as fill's */
	int nr = sweep(s, &md, end, s->runs, s->maxruns);
	double zero[NB] = { 0 };
	for (int k = 0; k < nr; k++) {
		if (!(s->runs[k].b > s->runs[k].a))
			continue;
		run_sums(&md, &s->runs[k], k ? s->runs[k - 1].phi_b : zero, r);
		if (peaks)
			run_peaks(s, &md, &s->runs[k], r);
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

/* runs: at most three breakpoints a segment (the sweep's guard allows
 * more, the rest are dropped) */
#define MAXRUNS(n) (3 * (n) + 8)

int vsx_drive_scratch_len(const vsx_power *w)
{
	return 2 * PAD_N(w->n) + (int)(sizeof(run) / sizeof(double)) * MAXRUNS(w->n) + 1;
}

/* half: the samples of the first half period and its neighbours only,
 * those before 0 from q_o(t + T/2) = -q_o(t) (period_sums' half) */
static void fill(sig *s, const vsx_power *w, const double c[4], const double d[2],
		 double *scratch, int half)
{
	static const int ti[4] = { Q2, T2, T0, Q0 }, qi[2] = { Q1, T1 };
	int n = w->n;
	s->w = w;
	s->n = n;
	s->h = w->T / n;
	memcpy(s->c, c, sizeof s->c);
	memcpy(s->d, d, sizeof s->d);
	weights(s);
	for (int k = 0; k < 8; k++)
		s->cseg[k] = -1;
	s->tau = scratch + LOC0;
	s->v = s->tau + PAD_N(n);
	s->runs = (run *)(s->v - LOC0 + PAD_N(n));
	s->maxruns = MAXRUNS(n);
	int upto = half ? n / 2 + ABS_PAD_AFTER + 1 : n;
	for (int i = 0; i < upto; i++) {
		double t = 0, v = 0;
		for (int j = 0; j < 4; j++)
			t += c[j] * w->x[ti[j]][i];
		for (int j = 0; j < 2; j++)
			v += d[j] * w->x[qi[j]][i];
		s->tau[i] = t;
		s->v[i] = v;
	}
	if (half) {
		for (int k = 1; k <= LOC0; k++) {
			s->tau[-k] = -s->tau[n / 2 - k];
			s->v[-k] = -s->v[n / 2 - k];
		}
	} else {
		absint_pad(s->tau, n, SYM_FULL, 'P');
		absint_pad(s->v, n, SYM_FULL, 'P');
	}
	for (int k = 0; k < NB; k++)
		s->total[k] = 0;
	phi_at(s, n, s->total);
}

static double elec(const vsx_drive *dr, const sums *r, double T)
{
	return (r->pe_pos + dr->regen * r->pe_neg) / T;
}

static void eval_model(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr,
		       int peaks, double *scratch, vsx_drive_result *r)
{
	double c[4], d[2];
	sig s;
	sums t;
	vsx_power_coefficients(m, c, d);
	fill(&s, w, c, d, scratch, w->sym != SYM_FULL);
	period_sums(&s, dr, peaks, &t);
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

static void points(const sig *s, const vsx_drive *dr, int npts, vsx_drive_point *out)
{
	lin ft = { 1, 0, 0 }, fv = { 0, 1, 0 };
	for (int j = 0; j < npts; j++) {
		double t = (double)j * s->n / npts, v = lin_at(s, &fv, t);
		double ta = lin_at(s, &ft, t) + dr->tau_fric * sgn(v) + dr->d_fric * v;
		double g = ta * v >= 0 ? 1 / dr->eta : dr->eta;
		vsx_drive_point *o = &out[j];
		o->t = t * s->h;
		o->qd = v;
		o->tau_a = ta;
		o->w_m = dr->n * v;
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
	*tr = malloc(sizeof **tr);
	if (!*tr)
		return vsx_err_set(e, VSX_ENOMEM, "out of memory");
	int st = vsx_traj_init(*tr, p, e);
	if (st) {
		free(*tr);
		return st;
	}
	*w = vsx_power_alloc(vsx_power_size(*tr));
	int len = *w ? vsx_drive_scratch_len(*w) : 0;
	if (*w && vsx_power_scratch_len(*w) > len)
		len = vsx_power_scratch_len(*w);
	*scratch = *w ? malloc(sizeof(double) * (size_t)len) : NULL;
	if (!*scratch) {
		vsx_power_free(*w);
		free(*tr);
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
	sig s;
	vsx_power_model_from_params(p, &m);
	vsx_drive_from_params(p, &dr);
	vsx_power_coefficients(&m, c, d);
	fill(&s, w, c, d, scratch, 0);
	points(&s, &dr, npts, spring);
	if (direct) {
		vsx_power_model dd;
		vsx_drive_direct(&m, &dd);
		vsx_power_coefficients(&dd, c, d);
		fill(&s, w, c, d, scratch, 0);
		points(&s, &dr, npts, direct);
	}
	free(scratch);
	vsx_power_free(w);
	free(tr);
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
	free(tr);
	return VSX_OK;
}
