/* Unit tests of src/core/drive.c: the drive behind the input torque
 * (docs/model.md#drive). References: closed forms of a conservative
 * periodic motion (mean P = 0, so mean max(P, 0) = mean |P| / 2), the
 * Joule loss of an ideal gear, Coulomb and viscous friction on a sine
 * (mean |q'| = 2 A w / pi, mean q'^2 = A^2 w^2 / 2), the limits just
 * above and below the peaks, and a midpoint sum over 2^18 points of the
 * contract's formulas written here, at the cell midpoints of a grid on
 * which the sine's q_o' = 0 falls on cell boundaries. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "check.h"

#include "vsx/drive.h"
#include "vsx/power.h"
#include "vsx/traj.h"

static const double TAU = 2 * M_PI;
static const double DEG = M_PI / 180;

static void compute(const vsx_params *p, vsx_power_result *pr, vsx_drive_result *r)
{
	vsx_err e;
	if (vsx_drive_compute(p, pr, r, &e))
		fail_msg("vsx_drive_compute: %s", e.msg);
}

static vsx_params ideal(vsx_topology t)
{
	vsx_params p;
	vsx_params_default(&p);
	p.topology = t;
	p.R_a = 0;
	p.eta_gear = 1;
	p.tau_fric = p.d_fric = 0;
	return p;
}

/* With R_a = 0, eta = 1 and no friction the drive is the mechanical
 * power: regen = 1 recovers all, so a periodic motion of a conservative
 * system costs nothing; regen = 0 pays mean max(P, 0) = p_avg / 2. The
 * direct drive through it moves I_i + I_o: the PEA with k_p = 0. */
static void test_ideal_drive(void **state)
{
	(void)state;
	const vsx_topology tops[] = { VSX_SEA, VSX_PEA, VSX_SOPEA, VSX_SIPEA, VSX_SIOPEA };
	for (int k = 0; k < 5; k++) {
		vsx_params p = ideal(tops[k]);
		vsx_power_result pr;
		vsx_drive_result r;
		p.regen = 1;
		compute(&p, &pr, &r);
		close_abs(r.p_elec, 0, 1e-12 * pr.p_avg, "regen 1: mean P_e");
		close_abs(r.p_dd_elec, 0, 1e-12 * pr.p_dd, "regen 1: the direct drive");
		p.regen = 0;
		compute(&p, &pr, &r);
		close_rel(r.p_pos, pr.p_avg / 2, 1e-10, "p_pos = p_avg / 2");
		close_rel(r.p_elec, pr.p_avg / 2, 1e-10, "regen 0: p_elec = p_avg / 2");
		vsx_params dd = ideal(VSX_PEA);
		dd.k_p = 0;
		vsx_power_result pd;
		vsx_err e;
		assert_int_equal(vsx_power_compute(&dd, &pd, &e), 0);
		close_rel(r.p_dd_elec, pd.p_avg / 2, 1e-10, "regen 0: the direct drive, half its mean |P|");
		assert_true(r.p_joule == 0);
	}
}

/* an ideal drive (p) with regen = 0 pays half of the mean |P| that the
 * power module integrates on its own, and with regen = 1 nothing: to
 * 1e-10 */
static void half_of_mean_power(vsx_params p, const char *what)
{
	vsx_power_result pr;
	vsx_drive_result r;
	p.regen = 0;
	compute(&p, &pr, &r);
	if (fabs(r.p_pos / (pr.p_avg / 2) - 1) > 1e-10 || fabs(r.p_elec / (pr.p_avg / 2) - 1) > 1e-10)
		fail_msg("%s: p_pos %.17g, p_elec %.17g, p_avg / 2 %.17g", what, r.p_pos, r.p_elec,
			 pr.p_avg / 2);
	p.regen = 1;
	compute(&p, &pr, &r);
	close_abs(r.p_elec, 0, 1e-10 * pr.p_avg, what);
}

/* The SioPEA's valley at 2.5 Hz (k_s 40, k_pi 700, k_po 170), where
 * tau_i and q_i' nearly cancel and P_avg falls to 0.03 W */
static void test_valley(void **state)
{
	(void)state;
	vsx_params p = ideal(VSX_SIOPEA);
	p.k_s = 40;
	p.k_pi = 700;
	p.k_po = 170;
	half_of_mean_power(p, "the valley");
}

/* A trajectory of 16 harmonics (2048 samples, about a hundred
 * breakpoints a period, the series' products by the transform of the
 * samples') */
static void test_many_harmonics(void **state)
{
	(void)state;
	static const char *const set[] = {
		"trajectory=harmonics",
		"harmonics=20/0,14.1421/37,11.547/74,10/111,8.94427/148,8.16497/185,7.55929/222,"
		"7.07107/259,6.66667/296,6.32456/333,6.03023/10,5.7735/47,5.547/84,5.34522/121,"
		"5.16398/158,5/195",
	};
	const vsx_topology tops[] = { VSX_SEA, VSX_SIOPEA };
	for (int k = 0; k < 2; k++) {
		vsx_params p = ideal(tops[k]);
		vsx_err e;
		for (int j = 0; j < 2; j++)
			assert_int_equal(vsx_param_assign(&p, set[j], &e), 0);
		half_of_mean_power(p, "many harmonics");
	}
}

/* eta = 1: I = tau_a / (k_t n), so mean R I^2 = R / (k_t n)^2 tau_rms^2,
 * and the current's peak and RMS are the torque's over k_t n */
static void test_joule_ideal_gear(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.eta_gear = 1;
	p.k_s = 120;
	vsx_drive_result r;
	compute(&p, NULL, &r);
	double kn = p.k_t * p.gear_ratio;
	close_rel(r.p_joule, p.R_a / (kn * kn) * r.tau_rms * r.tau_rms, 1e-12, "p_joule");
	close_rel(r.i_rms, r.tau_rms / kn, 1e-12, "i_rms");
	close_rel(r.i_peak, r.tau_peak / kn, 1e-12, "i_peak");
	close_rel(r.tau_m_peak, r.tau_peak / p.gear_ratio, 1e-12, "tau_m_peak");
	close_rel(r.w_m_peak, r.qd_peak * p.gear_ratio, 1e-12, "w_m_peak");
}

/* The PEA moves q_i = q_o = A sin(w t): friction alone adds
 * tau_fric mean |q'| = tau_fric 2 A w / pi and d_fric mean q'^2 =
 * d_fric A^2 w^2 / 2 to the mean mechanical power, which an ideal
 * motor with regen = 1 draws exactly; the peak speed is A w. */
static void test_friction_on_a_sine(void **state)
{
	(void)state;
	vsx_params p = ideal(VSX_PEA);
	p.regen = 1;
	double A = p.amp_deg * DEG, w = TAU * p.freq_hz;
	const double tf[3] = { 1.5, 0, 2 }, df[3] = { 0, 0.7, 0.4 };
	for (int k = 0; k < 3; k++) {
		p.tau_fric = tf[k];
		p.d_fric = df[k];
		vsx_drive_result r;
		compute(&p, NULL, &r);
		double want = tf[k] * 2 * A * w / M_PI + df[k] * A * A * w * w / 2;
		close_rel(r.p_elec, want, 1e-10, "friction's mean power");
		close_rel(r.p_dd_elec, want, 1e-10, "the direct drive moves the same sine");
		close_rel(r.qd_peak, A * w, 1e-12, "peak speed A w");
	}
}

/* drive_ok: nan with no limit; a limit just above each peak keeps it
 * 1, just below makes it 0 */
static void test_limits(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.tau_m_max = p.w_m_max = p.u_max = 0;
	vsx_drive_result r;
	compute(&p, NULL, &r);
	assert_true(isnan(r.ok));
	double peaks[3] = { r.tau_m_peak, r.w_m_peak, r.u_peak };
	double *lims[3] = { &p.tau_m_max, &p.w_m_max, &p.u_max };
	for (int k = 0; k < 3; k++) {
		*lims[k] = peaks[k] * (1 + 1e-9);
		compute(&p, NULL, &r);
		assert_true(r.ok == 1);
		*lims[k] = peaks[k] * (1 - 1e-9);
		compute(&p, NULL, &r);
		assert_true(r.ok == 0);
		*lims[k] = 0;
	}
}

/* vsx_drive_eval_means_many at every vector level gives
 * vsx_drive_eval_means's bits (one point at a time through the scalar
 * sweep), field by field: over a grid of the SioPEA cube and points of
 * its rarer sweeps (two to three roots of one step, tau_i's zeros
 * inside the half period, the valley), with and without Coulomb and
 * viscous friction (more sign functions, the antiderivatives of X and
 * q_i'), over a half-wave symmetric trajectory and one with an even
 * harmonic (the whole period), for counts that leave lanes unused; and
 * a trajectory of many harmonics, which the lanes leave to the scalar
 * sweep. */
static void lanes_agree(const vsx_params *base, int np, const char *what)
{
	static const double extra[][3] = { { 40, 700, 170 }, { 10, 230, 190 }, { 20, 210, 180 },
					   { 60, 480, 160 }, { 340, 460, 90 }, { 180, 10, 30 } };
	enum { NX = sizeof extra / sizeof extra[0], MAXP = 64 };
	vsx_params p = *base;
	vsx_traj *tr;
	vsx_err e;
	assert_int_equal(vsx_traj_alloc(&p, &tr, &e), 0);
	vsx_power *w = vsx_power_alloc(vsx_power_size(tr));
	double *scratch = w ? malloc(sizeof(double) * (size_t)vsx_drive_scratch_len(w)) : NULL;
	assert_non_null(scratch);
	vsx_power_prepare(w, tr, p.freq_hz, p.I_o, p.gravity ? p.m_o * p.g * p.l : 0);
	vsx_power_model m[MAXP];
	vsx_drive_result want[MAXP], got[MAXP];
	vsx_drive dr;
	vsx_drive_from_params(&p, &dr);
	assert_true(np <= MAXP);
	for (int i = 0; i < np; i++) {
		if (i < NX) {
			p.k_s = extra[i][0], p.k_pi = extra[i][1], p.k_po = extra[i][2];
		} else {
			int g = i - NX;
			p.k_s = 10 + 740.0 * (g % 5) / 4;
			p.k_pi = 10 + 740.0 * (g / 5 % 4) / 3;
			p.k_po = 10 + 740.0 * (g / 20 % 4) / 3;
		}
		vsx_power_model_from_params(&p, &m[i]);
		vsx_drive_eval_means(w, &m[i], &dr, scratch, &want[i]);
	}
	int top = vsx_power_simd(VSX_SIMD_BEST);
	for (int level = VSX_SIMD_NONE; level <= top; level++) {
		assert_int_equal(vsx_power_simd(level), level);
		/* all at once, and a count that ends inside a group of lanes */
		for (int cut = np; cut >= np - 3 && cut > 0; cut -= 3) {
			vsx_drive_eval_means_many(w, m, cut, &dr, scratch, got);
			for (int i = 0; i < cut; i++) {
				const double *a = (const double *)&got[i],
					     *b = (const double *)&want[i];
				for (size_t k = 0; k < sizeof got[i] / sizeof *a; k++)
					if (memcmp(&a[k], &b[k], sizeof *a))
						fail_msg("%s, level %d, %d points, point %d, field "
							 "%zu: %.17g, "
							 "one at a time %.17g",
							 what, level, cut, i, k, a[k], b[k]);
			}
		}
	}
	vsx_power_simd(VSX_SIMD_BEST);
	free(scratch);
	vsx_power_free(w);
	vsx_traj_free(tr);
}

static void test_lanes_agree(void **state)
{
	(void)state;
	vsx_params p;
	vsx_err e;
	vsx_params_default(&p);
	p.topology = VSX_SIOPEA;
	lanes_agree(&p, 47, "sine");
	p.tau_fric = 0.4, p.d_fric = 0.05, p.regen = 0.5;
	lanes_agree(&p, 38, "sine with friction");
	assert_int_equal(vsx_param_assign(&p, "trajectory=harmonics", &e), 0);
	assert_int_equal(vsx_param_assign(&p, "harmonics=10/0,2/30,1/70", &e), 0);
	lanes_agree(&p, 29, "an even harmonic, friction");
	p.tau_fric = p.d_fric = 0;
	lanes_agree(&p, 22, "an even harmonic");
	assert_int_equal(vsx_param_assign(&p, "harmonics=20/0,10/111,6.6/296,5/195", &e), 0);
	lanes_agree(&p, 21, "nine harmonics of 512 samples");
	/* test_many_harmonics's: 142 harmonics kept, too many for the lanes */
	assert_int_equal(vsx_param_assign(&p,
					  "harmonics=20/0,14.1421/37,11.547/74,10/111,"
					  "8.94427/148,8.16497/185,7.55929/222,7.07107/259,"
					  "6.66667/296,6.32456/333,6.03023/10,5.7735/47,"
					  "5.547/84,5.34522/121,5.16398/158,5/195",
					  &e),
			 0);
	lanes_agree(&p, 2, "many harmonics: the scalar sweep");
}

/* ---- midpoint sums of the contract ---- */
typedef struct {
	double pos, elec, joule, tau2, tpk, qpk, i2, ipk, upk, dd;
} bf_sums;

static void bf_drive(const vsx_params *p, double tq, double qd, double *Pa, double *I,
		     double *U, double *Pe, double *ta)
{
	double s = (qd > 0) - (qd < 0);
	*ta = tq + p->tau_fric * s + p->d_fric * qd;
	*Pa = *ta * qd;
	double n = p->gear_ratio, eta = p->eta_gear;
	double tm = *Pa >= 0 ? *ta / (n * eta) : *ta * eta / n;
	*I = tm / p->k_t;
	*U = p->R_a * *I + p->k_t * n * qd;
	*Pe = *U * *I;
}

/* the SEA on q_o = A sin(w t): tau_o, tau_s, q_i and tau_i with analytic
 * derivatives of q_o and of sin(q_o) */
static bf_sums bf_sea(const vsx_params *p, int N)
{
	double A = p->amp_deg * DEG, w = TAU * p->freq_hz, G = p->m_o * p->g * p->l;
	double Io = p->I_o, Ii = p->I_i, ks = p->k_s;
	bf_sums b;
	memset(&b, 0, sizeof b);
	for (int j = 0; j < N; j++) {
		double th = w * (j + 0.5) / (N * p->freq_hz);
		double q = A * sin(th), q1 = A * w * cos(th), q2 = -w * w * q, q3 = -w * w * q1;
		double q4 = w * w * w * w * q, sq = sin(q), cq = cos(q);
		double to = Io * q2 + G * sq, to1 = Io * q3 + G * cq * q1;
		double to2 = Io * q4 + G * (cq * q2 - sq * q1 * q1);
		double qi1 = q1 + to1 / ks, qi2 = q2 + to2 / ks;
		double Pa, I, U, Pe, ta;
		bf_drive(p, Ii * qi2 + to, qi1, &Pa, &I, &U, &Pe, &ta);
		b.pos += fmax(Pa, 0) / N;
		b.elec += (Pe > 0 ? Pe : p->regen * Pe) / N;
		b.joule += p->R_a * I * I / N;
		b.tau2 += ta * ta / N;
		b.i2 += I * I / N;
		b.tpk = fmax(b.tpk, fabs(ta));
		b.qpk = fmax(b.qpk, fabs(qi1));
		b.ipk = fmax(b.ipk, fabs(I));
		b.upk = fmax(b.upk, fabs(U));
		bf_drive(p, to + Ii * q2, q1, &Pa, &I, &U, &Pe, &ta);
		b.dd += (Pe > 0 ? Pe : p->regen * Pe) / N;
	}
	return b;
}

/* k_s = 200 and 50: q_i is an odd function of q_o whose slope keeps its
 * sign, so q_i' = 0 only where q_o' = 0, on the cell boundaries; the
 * averages to 1e-8 (the midpoint rule's O(1/N^2) at the kinks), the
 * peaks to 1e-6 (sampled) */
static void test_brute_force(void **state)
{
	(void)state;
	const double ks[2] = { 200, 50 };
	for (int k = 0; k < 2; k++) {
		vsx_params p;
		vsx_params_default(&p);
		p.k_s = ks[k];
		p.tau_fric = 2.5;
		p.d_fric = 0.4;
		p.eta_gear = 0.8;
		p.regen = 0.6;
		vsx_drive_result r;
		compute(&p, NULL, &r);
		bf_sums b = bf_sea(&p, 1 << 18);
		close_rel(r.p_pos, b.pos, 1e-8, "p_pos");
		close_rel(r.p_elec, b.elec, 1e-8, "p_elec");
		close_rel(r.p_joule, b.joule, 1e-8, "p_joule");
		close_rel(r.tau_rms, sqrt(b.tau2), 1e-8, "tau_rms");
		close_rel(r.i_rms, sqrt(b.i2), 1e-8, "i_rms");
		close_rel(r.p_dd_elec, b.dd, 1e-8, "p_dd_elec");
		close_rel(r.tau_peak, b.tpk, 1e-6, "tau_peak");
		close_rel(r.qd_peak, b.qpk, 1e-6, "qd_peak");
		close_rel(r.i_peak, b.ipk, 1e-6, "i_peak");
		close_rel(r.u_peak, b.upk, 1e-6, "u_peak");
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ideal_drive),        cmocka_unit_test(test_valley),
		cmocka_unit_test(test_many_harmonics),     cmocka_unit_test(test_joule_ideal_gear),
		cmocka_unit_test(test_friction_on_a_sine), cmocka_unit_test(test_limits),
		cmocka_unit_test(test_lanes_agree),        cmocka_unit_test(test_brute_force),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
