/* Unit tests of src/core/optim*.c: the global optimum of a metric over a
 * box (issue 10). References, derived here (docs/model.md#drive-optimum):
 * - SEA, Joule cost, ideal gear, no friction: tau_a = a + c b with
 *   c = 1/k_s, a = (I_i + I_o) q'' + G sin q, b = I_i tau_o'', tau_o'' =
 *   I_o q'''' + G (cos q q'' - sin q q'^2); mean tau_a^2 = Q(c) = m_aa +
 *   2 c m_ab + c^2 m_bb is least at c* = -m_ab/m_bb, Q* = m_aa -
 *   m_ab^2/m_bb, and Q <= (1 + p) Q* for |c - c*| <= sqrt(p Q* / m_bb).
 * - PEA: tau_a = a + k_p q + tau_f(q'), least squares k_p* = -mean(a q)/
 *   mean(q^2) (friction adds nothing for a sine), = (I_i + I_o) w^2 -
 *   G 2 J_1(A)/A.
 * - gravity off: the power vanishes at the adjustment laws.
 * The means are trapezoidal sums over one period, exact to rounding for
 * these band-limited periodic integrands. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "check.h"

#include "vsx/optim.h"

static const double TAU = 2 * M_PI;
#define NSUM 4096

static vsx_optim_axis axis(const char *key, double lo, double hi)
{
	vsx_optim_axis a = { vsx_param_find(key), lo, hi };
	return a;
}

static vsx_optim_result optimum(const vsx_params *p, const vsx_optim_axis *ax, int n,
				vsx_metric m, double band)
{
	vsx_err e;
	vsx_optim_result r;
	vsx_optim *o = vsx_optim_alloc(p, ax, n, m, 0, &e);
	if (!o)
		fail_msg("vsx_optim_alloc: %s", e.msg);
	if (vsx_optim_run(o, p, &r, &e) || (band > 0 && vsx_optim_band(o, p, &r, band, &e)))
		fail_msg("vsx_optim_run: %s", e.msg);
	vsx_optim_free(o);
	return r;
}

static double G_of(const vsx_params *p)
{
	return p->gravity ? p->m_o * p->g * p->l : 0;
}

/* the SEA's means m_aa, m_ab, m_bb for the sine of p */
static void sea_means(const vsx_params *p, double *aa, double *ab, double *bb)
{
	double A = p->amp_deg * M_PI / 180, w = TAU * p->freq_hz, G = G_of(p);
	*aa = *ab = *bb = 0;
	for (int i = 0; i < NSUM; i++) {
		double t = TAU * i / NSUM, s = sin(t), c = cos(t);
		double q = A * s, q1 = A * w * c, q2 = -A * w * w * s, q4 = A * pow(w, 4) * s;
		double a = (p->I_i + p->I_o) * q2 + G * sin(q);
		double b = p->I_i * (p->I_o * q4 + G * (cos(q) * q2 - sin(q) * q1 * q1));
		*aa += a * a / NSUM;
		*ab += a * b / NSUM;
		*bb += b * b / NSUM;
	}
}

static vsx_params joule_sea(void)
{
	vsx_params p;
	vsx_params_default(&p);
	p.eta_gear = 1;
	p.tau_fric = p.d_fric = 0;
	return p;
}

/* p_joule_w = R_a/(k_t n)^2 mean tau_a^2 (eta = 1); tau_rms_nm its root */
static void test_sea_joule(void **state)
{
	(void)state;
	double fs[] = { 1.5, 2.5, 3.3 };
	for (int i = 0; i < 3; i++) {
		vsx_params p = joule_sea();
		p.freq_hz = fs[i];
		double aa, ab, bb;
		sea_means(&p, &aa, &ab, &bb);
		double c = -ab / bb, Q = aa - ab * ab / bb, scale = p.R_a / pow(p.k_t * p.gear_ratio, 2);
		vsx_optim_axis ax = axis("k_s", 10, 750);
		vsx_optim_result r = optimum(&p, &ax, 1, VSX_MET_P_JOULE, 0.05);
		close_rel(r.x[0], 1 / c, 1e-8, "SEA Joule optimum k_s = 1/c*");
		close_rel(r.value, scale * Q, 1e-7, "SEA Joule optimum p_joule_w");
		assert_true(!r.flat && !r.nties && !r.at_bound);
		/* the band of 5 %: |c - c*| <= sqrt(0.05 Q* / m_bb) */
		double d = sqrt(0.05 * Q / bb);
		close_rel(r.band_lo[0], 1 / (c + d), 1e-8, "5 % band, low end");
		close_rel(r.band_hi[0], 1 / (c - d), 1e-8, "5 % band, high end");
		r = optimum(&p, &ax, 1, VSX_MET_TAU_RMS, 0);
		close_rel(r.x[0], 1 / c, 1e-8, "SEA tau_rms optimum");
		close_rel(r.value, sqrt(Q), 1e-7, "SEA tau_rms at the optimum");
	}
}

/* J_1 by its series */
static double bessel_j1(double x)
{
	double term = x / 2, sum = 0;
	for (int k = 0; k < 40; k++) {
		sum += term;
		term *= -(x * x / 4) / ((k + 1.0) * (k + 2.0));
	}
	return sum;
}

/* PEA: the least-squares k_p, with friction (which does not move it),
 * over an amplitude sweep */
static void test_pea_least_squares(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_PEA;
	p.tau_fric = 1.5;
	p.d_fric = 0.3;
	vsx_optim_axis ax = axis("k_p", 10, 1000);
	vsx_axis over = { vsx_param_find("amp_deg"), 5, 45, 3 };
	vsx_optim_result r[3];
	vsx_err e;
	if (vsx_optim_sweep(&p, &ax, 1, VSX_MET_TAU_RMS, &over, 0, 2, r, &e))
		fail_msg("vsx_optim_sweep: %s", e.msg);
	for (int i = 0; i < 3; i++) {
		double A = vsx_axis_value(&over, i) * M_PI / 180, w = TAU * p.freq_hz;
		double want = (p.I_i + p.I_o) * w * w - G_of(&p) * 2 * bessel_j1(A) / A;
		close_rel(r[i].x[0], want, 1e-8, "PEA least-squares k_p (7.12)");
	}
}

/* gravity off, 10 deg: mean |P| is zero at the laws, the antiresonance
 * I_o w^2 and the natural frequency I_i I_o w^2/(I_i + I_o); over a box
 * holding both, a tie */
static void test_laws_gravity_off(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.gravity = 0;
	double w2 = pow(TAU * p.freq_hz, 2), ka = p.I_o * w2, kn = p.I_i * p.I_o * w2 / (p.I_i + p.I_o);
	vsx_optim_axis ax = axis("k_s", 150, 260);
	vsx_optim_result r = optimum(&p, &ax, 1, VSX_MET_P_AVG, 0);
	close_rel(r.x[0], ka, 1e-9, "antiresonance law");
	assert_true(r.value < 1e-9 * r.p_dd && !r.nties);
	ax = axis("k_s", 60, 180);
	r = optimum(&p, &ax, 1, VSX_MET_P_AVG, 0);
	close_rel(r.x[0], kn, 1e-9, "natural-frequency law");
	ax = axis("k_s", 10, 750);
	r = optimum(&p, &ax, 1, VSX_MET_P_AVG, 0);
	assert_int_equal(r.nties, 1);
	assert_false(r.tie_joined[0]);
	double got[2] = { fmin(r.x[0], r.tie[0][0]), fmax(r.x[0], r.tie[0][0]) };
	close_rel(got[0], kn, 1e-9, "the tie: natural law");
	close_rel(got[1], ka, 1e-9, "the tie: antiresonance law");
	p.topology = VSX_PEA;
	ax = axis("k_p", 100, 900);
	r = optimum(&p, &ax, 1, VSX_MET_P_AVG, 0);
	close_rel(r.x[0], (p.I_i + p.I_o) * w2, 1e-9, "PEA law");
}

/* small amplitude, gravity on: the optimum tends to the law, the offset
 * shrinking as A^2 (sin q = q - q^3/6 + ...) */
static void test_small_amplitude(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	double ka = p.I_o * pow(TAU * p.freq_hz, 2) - G_of(&p), off[2];
	double amp[2] = { 1, 0.5 };
	vsx_optim_axis ax = axis("k_s", 150, 260);
	for (int i = 0; i < 2; i++) {
		p.amp_deg = amp[i];
		vsx_optim_result r = optimum(&p, &ax, 1, VSX_MET_P_AVG, 0);
		off[i] = r.x[0] - ka;
		assert_true(fabs(off[i]) < 1e-3 * ka);
	}
	double ratio = off[0] / off[1];
	if (!(ratio > 3.9 && ratio < 4.1))
		fail_msg("offset ratio at 1 and 0.5 deg %g, want about 4", ratio);
}

/* a key without effect (gear_ratio on the mechanical power) and a valley
 * along k_s (SioPEA, gravity off, each inertia on its own parallel
 * spring at w): flat, keeping the base's value */
static void test_flat(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	vsx_optim_axis ax = axis("gear_ratio", 1, 200);
	vsx_optim_result r = optimum(&p, &ax, 1, VSX_MET_P_AVG, 0);
	assert_int_equal(r.flat, 1);
	assert_true(r.flat_lo[0] == 1 && r.flat_hi[0] == 200 && r.x[0] == p.gear_ratio);
	p.topology = VSX_SIOPEA;
	p.gravity = 0;
	double w2 = pow(TAU * p.freq_hz, 2);
	p.k_pi = p.I_i * w2;
	p.k_po = p.I_o * w2;
	ax = axis("k_s", 10, 750);
	r = optimum(&p, &ax, 1, VSX_MET_P_AVG, 0);
	assert_int_equal(r.flat, 1);
	assert_true(r.value < 1e-9 * r.p_dd && r.x[0] == 50);
	assert_true(r.flat_lo[0] == 10 && r.flat_hi[0] == 750);
	/* with the springs varied too: the optimum of each is the law */
	vsx_optim_axis a3[3] = { axis("k_s", 10, 750), axis("k_pi", 200, 400), axis("k_po", 150, 300) };
	r = optimum(&p, a3, 3, VSX_MET_P_AVG, 0);
	assert_true(r.value < 1e-9 * r.p_dd);
}

/* a 2-D multimodal case against a brute-force grid: nothing on a grid of
 * 201 x 201 points is lower, and no point of a fine grid around the
 * optimum either */
static void test_brute_force(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_SIPEA;
	vsx_optim_axis ax[2] = { axis("k_s", 10, 750), axis("k_pi", 10, 750) };
	vsx_optim_result r = optimum(&p, ax, 2, VSX_MET_P_AVG, 0);
	vsx_axis g[2] = { { ax[0].key, 10, 750, 201 }, { ax[1].key, 10, 750, 201 } };
	vsx_map m;
	vsx_err e;
	if (vsx_map_run(&m, &p, g, 2, 0, NULL, NULL, &e))
		fail_msg("vsx_map_run: %s", e.msg);
	for (size_t i = 0; i < m.npoints; i++)
		assert_true(r.value <= m.p_avg[i]);
	vsx_map_free(&m);
	for (int k = 0; k < 2; k++) {
		double h = 1e-3 * (ax[k].hi - ax[k].lo);
		g[k].from = fmax(ax[k].lo, r.x[k] - h);
		g[k].to = fmin(ax[k].hi, r.x[k] + h);
	}
	if (vsx_map_run(&m, &p, g, 2, 0, NULL, NULL, &e))
		fail_msg("vsx_map_run: %s", e.msg);
	for (size_t i = 0; i < m.npoints; i++)
		assert_true(r.value <= m.p_avg[i] * (1 + 1e-9));
	vsx_map_free(&m);
}

static void test_errors(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	vsx_err e;
	vsx_optim_axis a;
	assert_int_equal(vsx_optim_axis_parse("k_s:750:10", &a, &e), VSX_EINVAL);
	assert_non_null(strstr(e.msg, "FROM must be below TO"));
	assert_int_equal(vsx_optim_axis_parse("k_x:1:2", &a, &e), VSX_EUNKNOWN);
	assert_int_equal(vsx_optim_axis_parse("m_o:1:2", &a, &e), VSX_EINVAL);
	assert_int_equal(vsx_optim_axis_parse("k_s:1:2:3", &a, &e), VSX_EINVAL);
	assert_int_equal(vsx_optim_axis_parse("k_s:1:nan", &a, &e), VSX_EINVAL);
	assert_int_equal(vsx_optim_axis_parse("k_s:10:750", &a, &e), VSX_OK);
	assert_true(a.lo == 10 && a.hi == 750);
	vsx_optim_axis ax[5] = { axis("k_pi", 10, 20) };
	assert_int_equal(vsx_optim_check(&p, ax, 1, &e), VSX_EINVAL);
	assert_non_null(strstr(e.msg, "k_pi has no effect on topology sea"));
	assert_null(vsx_optim_alloc(&p, ax, 1, VSX_MET_P_AVG, 0, &e));
	for (int k = 0; k < 5; k++)
		ax[k] = axis("k_s", 10, 20);
	assert_int_equal(vsx_optim_check(&p, ax, 5, &e), VSX_ELIMIT);
	assert_int_equal(vsx_optim_check(&p, ax, 2, &e), VSX_EINVAL);
	ax[0] = axis("k_s", -1, 20);
	assert_int_equal(vsx_optim_check(&p, ax, 1, &e), VSX_ERANGE);
	ax[0] = axis("k_s", 10, 20);
	vsx_axis over = { vsx_param_find("k_s"), 1, 2, 2 };
	vsx_optim_result r[2];
	assert_int_equal(vsx_optim_sweep(&p, ax, 1, VSX_MET_P_AVG, &over, 0, 1, r, &e), VSX_EINVAL);
	assert_non_null(strstr(e.msg, "both varied and swept"));
}

/* vsx_optim_once is a run on a workspace of its own (the SEA's Joule
 * optimum 1/c* as above); a raised cancel flag stops a run with
 * "cancelled"; no keys, no run */
static void test_once_cancel(void **state)
{
	(void)state;
	vsx_params p = joule_sea();
	double aa, ab, bb;
	sea_means(&p, &aa, &ab, &bb);
	vsx_optim_axis ax[2] = { axis("k_s", 10, 750), axis("freq_hz", 0.5, 3) };
	vsx_optim_result r;
	vsx_err e;
	atomic_int flag = 0;
	assert_int_equal(vsx_optim_once(&p, ax, 1, VSX_MET_P_JOULE, &flag, &r, &e), VSX_OK);
	close_rel(r.x[0], -bb / ab, 1e-8, "vsx_optim_once: SEA Joule optimum k_s = 1/c*");
	flag = 1;
	assert_int_equal(vsx_optim_once(&p, ax, 2, VSX_MET_P_AVG, &flag, &r, &e), VSX_EINVAL);
	assert_string_equal(e.msg, "cancelled");
	assert_int_not_equal(vsx_optim_once(&p, ax, 0, VSX_MET_P_AVG, NULL, &r, &e), VSX_OK);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sea_joule),
		cmocka_unit_test(test_pea_least_squares),
		cmocka_unit_test(test_laws_gravity_off),
		cmocka_unit_test(test_small_amplitude),
		cmocka_unit_test(test_flat),
		cmocka_unit_test(test_brute_force),
		cmocka_unit_test(test_errors),
		cmocka_unit_test(test_once_cancel),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
