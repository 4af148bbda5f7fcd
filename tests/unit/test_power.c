/* Unit tests of src/core/power.c: average power by inverse dynamics
 * (Section 2.3). References: closed forms without gravity, the rounded
 * values of docs/model.md#reference-values, and a brute-force midpoint
 * integration over 1e6 points with analytic time derivatives of q_o and
 * of sin(q_o), written here from the equations of
 * docs/model.md#inverse-dynamics:
 *   tau_o = I_o q'' + G sin q,  tau_s = tau_o + k_po q,
 *   q_i = q + tau_s/k_s,  tau_i = I_i q_i'' + tau_s + k_pi q_i,  P = tau_i q_i'
 *   PEA: tau_i = (I_i + I_o) q'' + G sin q + k_p q,  P = tau_i q'. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "check.h"

#include "vsx/power.h"
#include "vsx/traj.h"

static const double TAU = 2 * M_PI;
static const double DEG = M_PI / 180;
static const double G0 = 6.81 * 9.81 * 0.35;

static vsx_params params(vsx_topology t)
{
	vsx_params p;
	vsx_params_default(&p);
	p.topology = t;
	return p;
}

static vsx_power_result compute(const vsx_params *p)
{
	vsx_power_result r;
	vsx_err e;
	if (vsx_power_compute(p, &r, &e))
		fail_msg("vsx_power_compute: %s", e.msg);
	return r;
}

/* ---- brute force ---- */
typedef struct {
	double w, G, Io, Ii, Ie, ks, kpi, kpo, kp;
	int pea, nh;
	double A[VSX_HARM_MAX], ph[VSX_HARM_MAX];
} bf_model;

static bf_model bf_of(const vsx_params *p)
{
	bf_model m;
	memset(&m, 0, sizeof m);
	m.w = TAU * p->freq_hz;
	m.G = p->gravity ? p->m_o * p->g * p->l : 0;
	m.Io = p->I_o;
	m.Ii = p->input_inertia ? p->I_i : 0;
	m.Ie = p->input_inertia ? p->I_i + p->I_o : p->I_o; /* PEA inertia */
	if (p->trajectory == VSX_TRAJ_SINE) {
		m.nh = 1;
		m.A[0] = p->amp_deg * DEG;
	} else {
		m.nh = p->n_harm;
		for (int k = 0; k < m.nh; k++) {
			m.A[k] = p->harm_amp[k] * DEG;
			m.ph[k] = p->harm_phase[k] * DEG;
		}
	}
	m.pea = p->topology == VSX_PEA;
	int in = p->topology == VSX_SIPEA || p->topology == VSX_SIOPEA;
	int out = p->topology == VSX_SOPEA || p->topology == VSX_SIOPEA;
	m.kpi = in ? p->k_pi : 0;
	m.kpo = out ? p->k_po : 0;
	m.ks = p->k_s;
	m.kp = p->k_p;
	return m;
}

/* P_i(t) and tau_o q_o'(t) with analytic derivatives */
static double bf_power(const bf_model *m, double t, double *pdd)
{
	double q[5] = { 0, 0, 0, 0, 0 };
	for (int k = 0; k < m->nh; k++) {
		double hw = (k + 1) * m->w, s = sin(hw * t + m->ph[k]), c = cos(hw * t + m->ph[k]);
		/* d^n/dt^n sin(x) = sin(x + n pi/2): s, c, -s, -c, s */
		q[0] += m->A[k] * s;
		q[1] += m->A[k] * hw * c;
		q[2] -= m->A[k] * hw * hw * s;
		q[3] -= m->A[k] * hw * hw * hw * c;
		q[4] += m->A[k] * hw * hw * hw * hw * s;
	}
	double sq = sin(q[0]), cq = cos(q[0]);
	/* (sin q)' = cos q q',  (sin q)'' = -sin q q'^2 + cos q q'' */
	double g1 = cq * q[1], g2 = -sq * q[1] * q[1] + cq * q[2];
	double to0 = m->Io * q[2] + m->G * sq, to1 = m->Io * q[3] + m->G * g1;
	double to2 = m->Io * q[4] + m->G * g2;
	if (pdd)
		*pdd = to0 * q[1];
	if (m->pea)
		return (m->Ie * q[2] + m->G * sq + m->kp * q[0]) * q[1];
	double ts0 = to0 + m->kpo * q[0], ts1 = to1 + m->kpo * q[1], ts2 = to2 + m->kpo * q[2];
	double qi0 = q[0] + ts0 / m->ks, qi1 = q[1] + ts1 / m->ks, qi2 = q[2] + ts2 / m->ks;
	return (m->Ii * qi2 + ts0 + m->kpi * qi0) * qi1;
}

typedef struct {
	double p_avg, p_dd, p_peak, bound; /* bound: error bound of p_avg */
	int crossings;
} ref_result;

#define BF_SUB 64

/* Midpoint rule for the mean of |P| over one period, n cells. |P| is
 * smooth (midpoint error spectrally small for a periodic integrand)
 * except at the zero crossings of P; a cell holding a kink errs by up to
 * |P'| h^2/4. So the cells next to a sign change are integrated again
 * with BF_SUB sub-cells each, which leaves |P'| (h/BF_SUB)^2/4 per
 * crossing; |P'| is bounded by twice the largest sample-to-sample slope.
 * (Two crossings inside one cell would need a near-double root of P
 * within 1e-6 of a period; the cases here have well separated ones.)
 * Sums in long double. */
static ref_result brute(const vsx_params *p, int n)
{
	bf_model m = bf_of(p);
	const double T = 1 / p->freq_hz, h = T / n;
	double *P = malloc(sizeof *P * (size_t)n);
	assert_non_null(P);
	long double sumdd = 0;
	double peak = 0, slope = 0;
	for (int j = 0; j < n; j++) {
		double dd;
		P[j] = bf_power(&m, (j + 0.5) * h, &dd);
		sumdd += fabs(dd);
		peak = fmax(peak, fabs(P[j]));
		if (j)
			slope = fmax(slope, fabs(P[j] - P[j - 1]) / h);
	}
	long double sum = 0;
	int cross = 0;
	for (int j = 0; j < n; j++) {
		int prev = j ? j - 1 : n - 1, next = j + 1 < n ? j + 1 : 0;
		int sc_prev = (P[j] < 0) != (P[prev] < 0), sc_next = (P[j] < 0) != (P[next] < 0);
		cross += sc_next;
		if (!sc_prev && !sc_next) {
			sum += fabs(P[j]);
			continue;
		}
		long double sub = 0;
		for (int k = 0; k < BF_SUB; k++)
			sub += fabs(bf_power(&m, j * h + (k + 0.5) * h / BF_SUB, NULL));
		sum += sub / BF_SUB;
	}
	free(P);
	ref_result r;
	r.p_avg = (double)(sum / n);
	r.p_dd = (double)(sumdd / n);
	r.p_peak = peak;
	r.crossings = cross;
	r.bound = cross * 2 * slope * (h / BF_SUB) * (h / BF_SUB) / 4 / T + 1e-15 * r.p_avg;
	return r;
}

/* vsx against the brute force: 1e-9 relative (the accuracy
 * goal is 1e-4; vsx integrates exact antiderivatives between located
 * zero crossings, so it should do far better), and the reference
 * itself must be good to a tenth of that. */
static int check_brute(const vsx_params *p, const char *what)
{
	ref_result ref = brute(p, 1000000);
	vsx_power_result r = compute(p);
	int bad = 0;
	if (!(ref.bound <= 1e-10 * ref.p_avg)) {
		print_error("%s: brute-force bound %g too coarse for %g W\n", what, ref.bound, ref.p_avg);
		bad++;
	}
	if (!(fabs(r.p_avg - ref.p_avg) <= 1e-9 * ref.p_avg)) {
		print_error("%s: p_avg %.15g, brute force %.15g (rel %.3g > 1e-9, %d crossings)\n",
			    what, r.p_avg, ref.p_avg, fabs(r.p_avg - ref.p_avg) / ref.p_avg, ref.crossings);
		bad++;
	}
	if (!(fabs(r.p_dd - ref.p_dd) <= 1e-9 * ref.p_dd)) {
		print_error("%s: p_dd %.15g, brute force %.15g\n", what, r.p_dd, ref.p_dd);
		bad++;
	}
	/* peak: the brute-force maximum over 1e6 samples is low by at most
	 * ~(h w)^2 |P| ~ 1e-11. No accuracy is specified for the peak; it
	 * should meet at least the goal for P_avg, 1e-4 */
	if (!(fabs(r.p_peak - ref.p_peak) <= 1e-4 * ref.p_peak)) {
		print_error("%s: p_peak %.15g, brute force %.15g (rel %.3g > 1e-4)\n", what, r.p_peak,
			    ref.p_peak, fabs(r.p_peak - ref.p_peak) / ref.p_peak);
		bad++;
	}
	if (!(fabs(r.e_cycle - r.p_avg / p->freq_hz) <= 1e-15 * r.e_cycle)) {
		print_error("%s: e_cycle %.17g != p_avg T\n", what, r.e_cycle);
		bad++;
	}
	return bad;
}

/* Gravity off, q = A sin(wt), s = sin, c = cos (derivation):
 *   tau_s = (k_po - I_o w^2) A s,  q_i = A beta s,  beta = 1 + (k_po - I_o w^2)/k_s
 *   tau_i = A gamma s,  gamma = beta (k_pi - I_i w^2) + k_po - I_o w^2
 *   P = A^2 w beta gamma s c;  mean |s c| = mean |sin 2wt| / 2 = 1/pi
 *   => P_avg = A^2 w |beta gamma| / pi, peak A^2 w |beta gamma| / 2,
 *   P_dd = I_o A^2 w^3 / pi; PEA: beta = 1, gamma = k_p - (I_i + I_o) w^2.
 * Tolerance 1e-10: the integrand is exactly a trigonometric polynomial. */
static void test_closed_form_no_gravity(void **state)
{
	(void)state;
	struct { vsx_topology t; double ks, kpi, kpo, kp, f, amp; int ii; } c[] = {
		{ VSX_SEA, 50, 0, 0, 0, 2.5, 10, 1 },     { VSX_SEA, 10, 0, 0, 0, 0.7, 10, 1 },
		{ VSX_SEA, 750, 0, 0, 0, 3.5, 30, 1 },    { VSX_SOPEA, 80, 0, 35, 0, 2.5, 10, 1 },
		{ VSX_SIPEA, 120, 60, 0, 0, 1.5, 20, 1 }, { VSX_SIOPEA, 300, 20, 45, 0, 2.5, 10, 1 },
		{ VSX_PEA, 0, 0, 0, 50, 2.5, 10, 1 },     { VSX_PEA, 0, 0, 0, 750, 0.4, 45, 1 },
		{ VSX_SEA, 50, 0, 0, 0, 2.5, 10, 0 },     { VSX_PEA, 0, 0, 0, 50, 2.5, 10, 0 },
		{ VSX_SIOPEA, 40, 70, 10, 0, 0.2, 80, 1 },
	};
	for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
		vsx_params p = params(c[i].t);
		p.gravity = 0;
		p.k_s = c[i].ks ? c[i].ks : 50;
		p.k_pi = c[i].kpi;
		p.k_po = c[i].kpo;
		p.k_p = c[i].kp;
		p.freq_hz = c[i].f;
		p.amp_deg = c[i].amp;
		p.input_inertia = c[i].ii;
		double w = TAU * c[i].f, A = c[i].amp * DEG, w2 = w * w;
		double Ii = c[i].ii ? 1.15 : 0, Io = 0.93, beta, gamma;
		if (c[i].t == VSX_PEA) {
			beta = 1;
			gamma = c[i].kp - (Ii + Io) * w2;
		} else {
			beta = 1 + (c[i].kpo - Io * w2) / c[i].ks;
			gamma = beta * (c[i].kpi - Ii * w2) + c[i].kpo - Io * w2;
		}
		vsx_power_result r = compute(&p);
		close_rel(r.p_avg, A * A * w * fabs(beta * gamma) / M_PI, 1e-10, "P_avg closed form");
		close_rel(r.p_dd, Io * A * A * w2 * w / M_PI, 1e-10, "P_dd closed form");
		close_rel(r.p_peak, A * A * w * fabs(beta * gamma) / 2, 1e-8, "peak closed form");
		close_rel(r.e_cycle, r.p_avg / c[i].f, 1e-15, "e_cycle");
	}
}

/* The reference values (docs/model.md#reference-values: Table 2, 2.5 Hz,
 * 10 deg), rounded there to the printed digits: compare at that precision
 * (half a unit of the last printed digit). */
static void test_reference_values(void **state)
{
	(void)state;
	vsx_params p = params(VSX_SEA);
	vsx_power_result r = compute(&p);
	close_abs(r.p_dd, 31.398, 0.0005, "direct drive p_dd = 31.398 W");
	close_abs(r.p_avg, 323.04, 0.005, "SEA k_s = 50 p_avg = 323.04 W");
	p.k_s = 750;
	r = compute(&p);
	close_abs(r.p_avg, 45.49, 0.005, "SEA k_s = 750 p_avg = 45.49 W");
	close_abs(r.p_dd, 31.398, 0.0005, "direct drive independent of k_s");
	p = params(VSX_PEA);
	r = compute(&p);
	close_abs(r.p_avg, 67.00, 0.005, "PEA k_p = 50 p_avg = 67.00 W");
	close_abs(r.p_dd, 31.398, 0.0005, "direct drive for the PEA");
}

/* The brute-force reference itself against the same reference values: the
 * test's own formulas are what they should be. */
static void test_bruteforce_reference_values(void **state)
{
	(void)state;
	vsx_params p = params(VSX_SEA);
	ref_result r = brute(&p, 200000);
	close_abs(r.p_dd, 31.398, 0.0005, "brute force direct drive");
	close_abs(r.p_avg, 323.04, 0.005, "brute force SEA k_s = 50");
	p = params(VSX_PEA);
	r = brute(&p, 200000);
	close_abs(r.p_avg, 67.00, 0.005, "brute force PEA");
}

static void test_bruteforce_topologies(void **state)
{
	(void)state;
	struct { vsx_topology t; double ks, kpi, kpo, kp; } c[] = {
		{ VSX_SEA, 10, 0, 0, 0 },      { VSX_SEA, 50, 0, 0, 0 },
		{ VSX_SEA, 300, 0, 0, 0 },     { VSX_SEA, 750, 0, 0, 0 },
		{ VSX_SOPEA, 50, 0, 50, 0 },   { VSX_SOPEA, 200, 0, 30, 0 },
		{ VSX_SIPEA, 50, 50, 0, 0 },   { VSX_SIPEA, 400, 120, 0, 0 },
		{ VSX_SIOPEA, 50, 50, 50, 0 }, { VSX_SIOPEA, 150, 20, 300, 0 },
		{ VSX_PEA, 0, 0, 0, 10 },      { VSX_PEA, 0, 0, 0, 50 },
		{ VSX_PEA, 0, 0, 0, 750 },
	};
	int bad = 0;
	for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
		vsx_params p = params(c[i].t);
		if (c[i].ks)
			p.k_s = c[i].ks;
		p.k_pi = c[i].kpi;
		p.k_po = c[i].kpo;
		p.k_p = c[i].kp;
		char what[160];
		snprintf(what, sizeof what, "%s k_s=%g k_pi=%g k_po=%g k_p=%g",
			 vsx_topology_names[c[i].t], c[i].ks, c[i].kpi, c[i].kpo, c[i].kp);
		bad += check_brute(&p, what);
	}
	assert_int_equal(bad, 0);
}

/* Large amplitude (80 deg: sin q far from q, many harmonics), other
 * frequencies, and the position source (input inertia off). */
static void test_bruteforce_amplitude_frequency(void **state)
{
	(void)state;
	int bad = 0;
	vsx_params p = params(VSX_SEA);
	p.amp_deg = 80;
	bad += check_brute(&p, "SEA 80 deg");
	p = params(VSX_SIOPEA);
	p.amp_deg = 80;
	p.k_s = 120;
	bad += check_brute(&p, "SioPEA 80 deg");
	p = params(VSX_PEA);
	p.amp_deg = 80;
	bad += check_brute(&p, "PEA 80 deg");
	p = params(VSX_SEA);
	p.freq_hz = 0.3;
	p.k_s = 20;
	bad += check_brute(&p, "SEA 0.3 Hz");
	p = params(VSX_SOPEA);
	p.freq_hz = 3.5;
	p.amp_deg = 25;
	bad += check_brute(&p, "SoPEA 3.5 Hz 25 deg");
	p = params(VSX_SEA);
	p.input_inertia = 0;
	bad += check_brute(&p, "SEA without input inertia");
	assert_int_equal(bad, 0);
}

/* Harmonic trajectories with each symmetry class the kernel may use:
 * an even harmonic (none), odd harmonics with phases (half wave), odd
 * sine harmonics only (quarter wave), and a cosine fundamental. */
static void test_bruteforce_harmonics(void **state)
{
	(void)state;
	struct { const char *name; int n; double a[4], ph[4]; } c[] = {
		{ "no symmetry", 3, { 10, 4, 2 }, { 0, 30, -70 } },
		{ "half wave", 3, { 10, 0, 3 }, { 0, 0, 50 } },
		{ "quarter wave", 3, { 12, 0, 4 }, { 0, 0, 0 } },
		{ "cosine", 1, { 10 }, { 90 } },
		{ "large, no symmetry", 4, { 40, 15, 10, 5 }, { 10, 20, 30, 40 } },
	};
	vsx_topology tops[] = { VSX_SEA, VSX_SIOPEA, VSX_PEA };
	int bad = 0;
	for (size_t i = 0; i < sizeof c / sizeof c[0]; i++)
		for (int t = 0; t < 3; t++) {
			vsx_params p = params(tops[t]);
			p.trajectory = VSX_TRAJ_HARMONICS;
			p.n_harm = c[i].n;
			for (int k = 0; k < c[i].n; k++) {
				p.harm_amp[k] = c[i].a[k];
				p.harm_phase[k] = c[i].ph[k];
			}
			char what[160];
			snprintf(what, sizeof what, "%s, %s", c[i].name, vsx_topology_names[tops[t]]);
			bad += check_brute(&p, what);
		}
	assert_int_equal(bad, 0);
}

/* At the law stiffness the linearized system moves on its own: the
 * antiresonance law k_s = I_o w^2 - G makes q_i = 0 (tau_s = -k_s q),
 * the natural law and the PEA law make tau_i = 0; what remains comes
 * from G (sin q - q) ~ G A^3/6: much smaller than the direct drive. */
static void test_law_stiffness_power_near_zero(void **state)
{
	(void)state;
	double w2 = pow(TAU * 2.5, 2), Io = 0.93, Ii = 1.15;
	struct { vsx_topology t; double k; const char *what; } c[] = {
		{ VSX_SEA, Io * w2 - G0, "SEA antiresonance law" },
		{ VSX_SEA, Ii * w2 * (Io * w2 - G0) / ((Ii + Io) * w2 - G0), "SEA natural law" },
		{ VSX_PEA, (Ii + Io) * w2 - G0, "PEA law" },
	};
	for (int i = 0; i < 3; i++) {
		vsx_params p = params(c[i].t);
		p.k_s = p.k_p = c[i].k;
		vsx_power_result r = compute(&p);
		ref_result ref = brute(&p, 1000000);
		if (!(r.p_avg < 1e-2 * r.p_dd))
			fail_msg("%s: p_avg %g W not much below p_dd %g W", c[i].what, r.p_avg, r.p_dd);
		/* small, so compare against the brute force on the scale of p_dd */
		close_abs(r.p_avg, ref.p_avg, 1e-9 * ref.p_dd + ref.bound, c[i].what);
		/* the default stiffness is far from it */
		vsx_params d = params(c[i].t);
		assert_true(compute(&d).p_avg > r.p_dd);
	}
	/* without gravity the residual is rounding only */
	vsx_params p = params(VSX_SEA);
	p.gravity = 0;
	p.k_s = Io * w2;
	vsx_power_result r = compute(&p);
	close_abs(r.p_avg, 0, 1e-9 * r.p_dd, "antiresonance law, gravity off");
	p = params(VSX_PEA);
	p.gravity = 0;
	p.k_p = (Ii + Io) * w2;
	r = compute(&p);
	close_abs(r.p_avg, 0, 1e-9 * r.p_dd, "PEA law, gravity off");
}

/* Near the SioPEA natural law (k_s = -AB/(A + B) = 546.7 for k_pi = 130,
 * k_po = 420 at 2.5 Hz) P_i is small and crosses zero 8 times a
 * period; at k_s = 550 one crossing lies at t = 0.9912 T/64 (found by
 * scanning P here), so on a 64-sample grid P(0) = 0 (by symmetry) and
 * P(T/64) > 0 enclose a thin negative lobe between two samples. The
 * issue's accuracy goal, 1e-4 relative to the converged value, holds
 * here too (the brute-force bound is ~4e-12 relative). */
static void test_small_power_lobe_between_samples(void **state)
{
	(void)state;
	vsx_params p = params(VSX_SIOPEA);
	p.k_s = 550;
	p.k_pi = 130;
	p.k_po = 420;
	ref_result ref = brute(&p, 1000000);
	vsx_power_result r = compute(&p);
	assert_int_equal(ref.crossings, 8);
	assert_true(ref.bound <= 1e-10 * ref.p_avg);
	assert_true(ref.p_avg < 2e-3 * ref.p_dd); /* near the law: small */
	close_rel(r.p_avg, ref.p_avg, 1e-4, "SioPEA 550/130/420 p_avg (issue: 1e-4)");
}

/* ---- Gauss-Legendre between the zeros ---- */
static const double GLX[4] = { 0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
			       0.9602898564975363 };
static const double GLW[4] = { 0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
			       0.1012285362903763 };

static long double gl8(const bf_model *m, double a, double b)
{
	long double s = 0;
	double mid = 0.5 * (a + b), half = 0.5 * (b - a);
	for (int g = 0; g < 4; g++)
		s += GLW[g] * ((long double)bf_power(m, mid - half * GLX[g], NULL) +
			       bf_power(m, mid + half * GLX[g], NULL));
	return s * half;
}

/* The mean of |P| over a period: the zeros of P are its sign changes
 * over GL_N samples, each bisected to the last bit; the integral of P
 * between consecutive zeros is 8-point Gauss-Legendre over the pieces
 * of the sample grid (split at the zeros), where P is a smooth
 * function; *nzero the zeros found. (Two zeros between two samples,
 * 1/GL_N of a period apart, would be missed: the cases here have none
 * nearer than 1/50.) */
#define GL_N 20000

static double gl_reference(const vsx_params *p, int *nzero)
{
	bf_model m = bf_of(p);
	const double T = 1 / p->freq_hz, h = T / GL_N;
	long double total = 0, run = 0, first = 0;
	int zeros = 0;
	double ta = 0, pa = bf_power(&m, 0, NULL);
	for (int j = 0; j < GL_N; j++) {
		double tb = j + 1 < GL_N ? (j + 1) * h : T, pb = bf_power(&m, tb, NULL);
		if ((pa < 0) != (pb < 0)) {
			double lo = ta, hi = tb, flo = pa;
			for (;;) {
				double mid = 0.5 * (lo + hi);
				if (mid <= lo || mid >= hi)
					break;
				double fm = bf_power(&m, mid, NULL);
				if ((fm < 0) == (flo < 0))
					lo = mid, flo = fm;
				else
					hi = mid;
			}
			run += gl8(&m, ta, lo);
			if (zeros++)
				total += fabsl(run);
			else
				first = run;
			run = gl8(&m, lo, tb);
		} else {
			run += gl8(&m, ta, tb);
		}
		ta = tb;
		pa = pb;
	}
	*nzero = zeros;
	/* the run across the period's end joins the first */
	total += zeros ? fabsl(run + first) : fabsl(run);
	return (double)(total / T);
}

/* The valley the issue names: SioPEA k_s 40, k_pi 700, k_po 170 at
 * 2.5 Hz, where tau_i nearly cancels and its zeros (0, 0.044 T,
 * 0.456 T, ... and q_i''s at T/4, 3T/4) lie between the kernel's 64
 * samples: p_avg within 1e-10 of the reference here (it was 5.8e-8
 * off before the roots were placed on the series). */
static void test_valley_point(void **state)
{
	(void)state;
	vsx_params p = params(VSX_SIOPEA);
	p.k_s = 40, p.k_pi = 700, p.k_po = 170;
	int nz;
	double ref = gl_reference(&p, &nz);
	vsx_power_result r = compute(&p);
	assert_int_equal(nz, 8);
	close_rel(r.p_avg, ref, 1e-10, "SioPEA 40/700/170 p_avg");
	/* the brute-force midpoint rule agrees with the reference */
	ref_result bf = brute(&p, 1000000);
	close_rel(bf.p_avg, ref, fmax(1e-11, 2 * bf.bound / ref), "brute force against GL");
	/* harmonics trajectories through the valley: each symmetry class */
	struct { int n; double a[3], ph[3]; } c[] = {
		{ 3, { 10, 0, 2 }, { 0, 0, 0 } },
		{ 3, { 10, 0, 3 }, { 0, 0, 50 } },
		{ 3, { 10, 3, 2 }, { 0, 30, -70 } },
	};
	for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
		p.trajectory = VSX_TRAJ_HARMONICS;
		p.n_harm = c[i].n;
		for (int k = 0; k < c[i].n; k++) {
			p.harm_amp[k] = c[i].a[k];
			p.harm_phase[k] = c[i].ph[k];
		}
		ref = gl_reference(&p, &nz);
		r = compute(&p);
		char what[80];
		snprintf(what, sizeof what, "valley, harmonics case %zu p_avg", i);
		close_rel(r.p_avg, ref, 1e-10, what);
	}
}

/* k_s -> inf: q_i -> q_o and tau_i -> (I_i + I_o) q'' + G sin q +
 * (k_po + k_pi) q, the PEA with k_p = k_po + k_pi. The gap is
 * O((I_i w^2 + k_pi) |tau_s| / (k_s |tau_i|) + |tau_s'| / (k_s |q'|)),
 * ~3e-7 at k_s = 1e9 for these values: below 1e-6, and it must shrink
 * tenfold when k_s grows tenfold. */
static void test_large_ks_tends_to_pea(void **state)
{
	(void)state;
	vsx_params pea = params(VSX_PEA);
	pea.k_p = 50;
	double ref = compute(&pea).p_avg;
	double gap[2];
	for (int i = 0; i < 2; i++) {
		vsx_params p = params(VSX_SIOPEA);
		p.k_s = i ? 1e9 : 1e8;
		p.k_pi = 30;
		p.k_po = 20;
		gap[i] = fabs(compute(&p).p_avg - ref) / ref;
	}
	if (!(gap[1] < 1e-6))
		fail_msg("SioPEA k_s = 1e9 differs from the PEA by %g", gap[1]);
	if (!(gap[0] / gap[1] > 5 && gap[0] / gap[1] < 20))
		fail_msg("gap does not scale as 1/k_s: %g at 1e8, %g at 1e9", gap[0], gap[1]);
	/* SEA -> PEA without a spring */
	vsx_params s = params(VSX_SEA);
	s.k_s = 1e9;
	pea.k_p = 0;
	close_rel(compute(&s).p_avg, compute(&pea).p_avg, 1e-6, "SEA k_s = 1e9 -> PEA k_p = 0");
	/* SoPEA -> PEA with k_p = k_po */
	vsx_params so = params(VSX_SOPEA);
	so.k_s = 1e9;
	so.k_po = 75;
	pea.k_p = 75;
	close_rel(compute(&so).p_avg, compute(&pea).p_avg, 1e-6, "SoPEA k_s = 1e9 -> PEA");
}

/* One prepared trajectory serves many stiffness evaluations (the map
 * does this): the same numbers as a full compute, and the evaluation
 * does not change the prepared state. */
static void test_prepare_once_evaluate_many(void **state)
{
	(void)state;
	vsx_params p = params(VSX_SIOPEA);
	vsx_traj tr;
	vsx_err e;
	assert_int_equal(vsx_traj_init(&tr, &p, &e), 0);
	vsx_power *w = vsx_power_alloc(vsx_power_size(&tr));
	assert_non_null(w);
	assert_true(vsx_power_n(w) >= 64);
	assert_true((vsx_power_n(w) & (vsx_power_n(w) - 1)) == 0); /* power of two */
	double *scratch = malloc(sizeof(double) * (size_t)vsx_power_scratch_len(w));
	assert_non_null(scratch);
	vsx_power_prepare(w, &tr, p.freq_hz, p.I_o, G0);
	double ks[] = { 10, 50, 200, 750, 50 };
	for (int i = 0; i < 5; i++) {
		p.k_s = ks[i];
		p.k_pi = 10 * i + 5;
		vsx_power_model m;
		vsx_power_model_from_params(&p, &m);
		vsx_power_result a, b = compute(&p);
		vsx_power_eval(w, &m, scratch, &a);
		close_rel(a.p_avg, b.p_avg, 1e-14, "prepared p_avg");
		close_rel(a.p_dd, b.p_dd, 1e-14, "prepared p_dd");
		close_rel(a.p_peak, b.p_peak, 1e-14, "prepared p_peak");
		close_rel(vsx_power_avg(w, &m, scratch), b.p_avg, 1e-14, "vsx_power_avg");
		close_rel(vsx_power_dd(w), b.p_dd, 1e-14, "vsx_power_dd");
	}
	free(scratch);
	vsx_power_free(w);
	vsx_power_free(NULL);
}

/* Every vector level (vsx_power_simd: SSE2, AVX2, AVX-512 where the
 * processor has them) gives the bits of the general root search
 * (VSX_SIMD_NONE), for batches of any length and for one point at a
 * time. Gravity off: A and B are pure sines and
 * P_avg = A^2 w |beta gamma| / pi (test_closed_form_no_gravity); the
 * grid has beta < 0 (k_s + k_po < I_o w^2 = 229: q_i' opposite to q_o')
 * and beta > 0. With gravity, points the lanes hand to absint follow:
 * the valley and the small lobe (roots between samples), a root hidden
 * by the slope at T/4 (60/240/380) and P small against its parts, where
 * the antiderivative's rounding needs the series (10/120/200). */
static void test_vector_levels_agree(void **state)
{
	(void)state;
	enum { NG = 5 * 3 * 3, NX = 4, NP = NG + NX };
	static const double ks[5] = { 10, 40, 100, 300, 750 }, kpi[3] = { 10, 130, 700 },
			    kpo[3] = { 10, 170, 420 };
	static const double extra[NX][3] = { { 40, 700, 170 }, { 550, 130, 420 }, { 60, 240, 380 },
					     { 10, 120, 200 } };
	const double w = TAU * 2.5, A = 10 * DEG, Io = 0.93, Ii = 1.15;
	double want[NP], got[NP];
	vsx_power_model m[NP];
	for (int grav = 0; grav < 2; grav++) {
		vsx_params p = params(VSX_SIOPEA);
		p.gravity = grav;
		vsx_traj tr;
		vsx_err e;
		assert_int_equal(vsx_traj_init(&tr, &p, &e), 0);
		vsx_power *pw = vsx_power_alloc(vsx_power_size(&tr));
		double *scratch = pw ? malloc(sizeof(double) * (size_t)vsx_power_scratch_len(pw)) : NULL;
		assert_non_null(scratch);
		vsx_power_prepare(pw, &tr, p.freq_hz, p.I_o, grav ? G0 : 0);
		for (int i = 0; i < NP; i++) {
			p.k_s = i < NG ? ks[i / 9] : extra[i - NG][0];
			p.k_pi = i < NG ? kpi[i / 3 % 3] : extra[i - NG][1];
			p.k_po = i < NG ? kpo[i % 3] : extra[i - NG][2];
			vsx_power_model_from_params(&p, &m[i]);
		}
		int top = vsx_power_simd(VSX_SIMD_BEST);
		for (int level = VSX_SIMD_NONE; level <= top; level++) {
			assert_int_equal(vsx_power_simd(level), level);
			vsx_power_avg_many(pw, m, NP, scratch, got);
			for (int i = 0; i < NP; i++) {
				char what[80];
				snprintf(what, sizeof what, "gravity %d, level %d, point %d", grav, level, i);
				if (level == VSX_SIMD_NONE)
					want[i] = got[i];
				if (memcmp(&got[i], &want[i], sizeof got[i]))
					fail_msg("%s: %.17g, the root search %.17g", what, got[i], want[i]);
				double one = vsx_power_avg(pw, &m[i], scratch);
				if (memcmp(&one, &got[i], sizeof one))
					fail_msg("%s: one at a time %.17g, batch %.17g", what, one, got[i]);
				if (grav || i >= NG)
					continue;
				double beta = 1 + (kpo[i % 3] - Io * w * w) / ks[i / 9];
				double gamma = beta * (kpi[i / 3 % 3] - Ii * w * w) + kpo[i % 3] - Io * w * w;
				close_rel(got[i], A * A * w * fabs(beta * gamma) / M_PI, 1e-12, what);
			}
		}
		vsx_power_simd(VSX_SIMD_BEST);
		free(scratch);
		vsx_power_free(pw);
	}
}

/* The mean over the periodic orbit does not depend on how many
 * periods t_m spans; the direct drive does not depend on the springs. */
static void test_periods_and_independence(void **state)
{
	(void)state;
	vsx_params p = params(VSX_SEA);
	double a = compute(&p).p_avg;
	p.periods = 1;
	close_rel(compute(&p).p_avg, a, 1e-15, "periods = 1");
	p.periods = 17;
	close_rel(compute(&p).p_avg, a, 1e-15, "periods = 17");
	double dd = compute(&p).p_dd;
	vsx_topology tops[] = { VSX_PEA, VSX_SOPEA, VSX_SIPEA, VSX_SIOPEA };
	for (int i = 0; i < 4; i++) {
		vsx_params q = params(tops[i]);
		q.k_s = 333;
		close_rel(compute(&q).p_dd, dd, 1e-13, "p_dd independent of the actuator");
	}
}

/* A CSV period sampled from a trigonometric polynomial of degree 3 at
 * 64 points is exactly its Fourier series: the power equals the
 * harmonics trajectory's to rounding (1e-9: the samples carry 17
 * digits, the CSV's rounding noise is ~1e-16 of the amplitude). */
static void test_file_trajectory(void **state)
{
	(void)state;
	char path[] = "/tmp/vsx-test-power-XXXXXX";
	int fd = mkstemp(path);
	assert_true(fd >= 0);
	FILE *fp = fdopen(fd, "w");
	assert_non_null(fp);
	fprintf(fp, "t,q_o\n");
	for (int i = 0; i < 64; i++) {
		double x = TAU * i / 64;
		double q = 10 * sin(x) + 4 * sin(2 * x + 30 * DEG) + 2 * sin(3 * x - 70 * DEG);
		fprintf(fp, "%.17g,%.17g\n", i / 64.0 / 2.5, q);
	}
	fclose(fp);
	vsx_params h = params(VSX_SIOPEA), f = h;
	h.trajectory = VSX_TRAJ_HARMONICS;
	h.n_harm = 3;
	h.harm_amp[0] = 10, h.harm_amp[1] = 4, h.harm_amp[2] = 2;
	h.harm_phase[0] = 0, h.harm_phase[1] = 30, h.harm_phase[2] = -70;
	f.trajectory = VSX_TRAJ_FILE;
	strcpy(f.trajectory_file, path);
	vsx_power_result a = compute(&h), b = compute(&f);
	unlink(path);
	close_rel(b.p_avg, a.p_avg, 1e-9, "file trajectory p_avg");
	close_rel(b.p_dd, a.p_dd, 1e-9, "file trajectory p_dd");
	/* a missing file is an error, not a crash */
	vsx_power_result r;
	vsx_err e;
	assert_int_not_equal(vsx_power_compute(&f, &r, &e), 0);
	assert_non_null(strstr(e.msg, path));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_closed_form_no_gravity),
		cmocka_unit_test(test_reference_values),
		cmocka_unit_test(test_bruteforce_reference_values),
		cmocka_unit_test(test_bruteforce_topologies),
		cmocka_unit_test(test_bruteforce_amplitude_frequency),
		cmocka_unit_test(test_bruteforce_harmonics),
		cmocka_unit_test(test_law_stiffness_power_near_zero),
		cmocka_unit_test(test_small_power_lobe_between_samples),
		cmocka_unit_test(test_valley_point),
		cmocka_unit_test(test_large_ks_tends_to_pea),
		cmocka_unit_test(test_prepare_once_evaluate_many),
		cmocka_unit_test(test_vector_levels_agree),
		cmocka_unit_test(test_periods_and_independence),
		cmocka_unit_test(test_file_trajectory),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
