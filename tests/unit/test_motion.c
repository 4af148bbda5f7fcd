/* Unit tests of src/core/motion.c: the motion at single instants.
 * References: the closed form of a sine without gravity, written out
 * here (every signal a multiple of sin w t); the power module's means
 * of |P| and |P_dd| (integrated from FFT antiderivatives, another
 * method) against the means over many instants; the drive's q_i' and
 * tau_a (local polynomials of FFT samples) without friction. */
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
#include "vsx/motion.h"
#include "vsx/power.h"

#define N 4096

static vsx_motion_point pts[N];

static void motion(const vsx_params *p, int n)
{
	vsx_err e;
	if (vsx_motion(p, n, pts, &e))
		fail_msg("vsx_motion: %s", e.msg);
}

/* gravity off, sea: q_o = A sin wt, tau_o = -I_o w^2 q_o, q_i = (1 -
 * I_o w^2 / k_s) q_o, tau_i = -w^2 (I_i (1 - I_o w^2 / k_s) + I_o) q_o */
static void test_sine_closed_form(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.gravity = 0;
	p.k_s = 80;
	p.freq_hz = 1.7;
	p.amp_deg = 12;
	motion(&p, 64);
	double w = 2 * M_PI * p.freq_hz, A = p.amp_deg * M_PI / 180;
	double r = 1 - p.I_o * w * w / p.k_s;
	for (int j = 0; j < 64; j++) {
		double t = j / (64 * p.freq_hz), s = sin(w * t), c = cos(w * t);
		close_abs(pts[j].t, t, 1e-15, "t_j = j T / n");
		close_abs(pts[j].q_o, A * s, 1e-14, "q_o");
		close_abs(pts[j].tau_o, -p.I_o * w * w * A * s, 1e-12, "tau_o");
		close_abs(pts[j].q_i, r * A * s, 1e-14, "q_i");
		close_abs(pts[j].qd_i, r * A * w * c, 1e-13, "q_i'");
		double ti = -w * w * (p.I_i * r + p.I_o) * A * s;
		close_abs(pts[j].tau_i, ti, 1e-12, "tau_i");
		close_abs(pts[j].p, ti * r * A * w * c, 1e-12, "P = tau_i q_i'");
		close_abs(pts[j].p_dd, -p.I_o * w * w * A * s * A * w * c, 1e-12, "P_dd");
	}
}

/* mean |P| over N instants against the power module's p_avg, every
 * topology, gravity on (the rectangle rule of a periodic function with
 * kinks: error of order (T / N)^2) */
static void test_means_match_power(void **state)
{
	(void)state;
	for (int t = 0; t < VSX_NTOPOLOGY; t++) {
		vsx_params p;
		vsx_params_default(&p);
		p.topology = (vsx_topology)t;
		p.k_s = 119.4;
		p.amp_deg = 30;
		motion(&p, N);
		double sp = 0, sd = 0;
		for (int j = 0; j < N; j++) {
			sp += fabs(pts[j].p);
			sd += fabs(pts[j].p_dd);
		}
		vsx_power_result r;
		vsx_err e;
		assert_int_equal(vsx_power_compute(&p, &r, &e), 0);
		close_rel(sp / N, r.p_avg, 1e-5, "mean |P| = p_avg");
		close_rel(sd / N, r.p_dd, 1e-5, "mean |P_dd| = p_dd");
	}
}

/* without friction the drive's joint side is the motion's: q_i' and
 * tau_a = tau_i at the same instants, also for harmonics */
static void test_drive_agrees(void **state)
{
	(void)state;
	static vsx_drive_point dp[256];
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_SIOPEA;
	p.tau_fric = p.d_fric = 0;
	p.trajectory = VSX_TRAJ_HARMONICS;
	p.n_harm = 3;
	p.harm_amp[0] = 20, p.harm_amp[1] = 5, p.harm_amp[2] = 2;
	p.harm_phase[1] = 30, p.harm_phase[2] = -70;
	vsx_err e;
	assert_int_equal(vsx_drive_trajectory(&p, 256, dp, NULL, &e), 0);
	motion(&p, 256);
	double tmax = 0, vmax = 0;
	for (int j = 0; j < 256; j++) {
		tmax = fmax(tmax, fabs(pts[j].tau_i));
		vmax = fmax(vmax, fabs(pts[j].qd_i));
	}
	for (int j = 0; j < 256; j++) {
		close_abs(pts[j].t, dp[j].t, 1e-15, "the same instants");
		close_abs(pts[j].tau_i, dp[j].tau_a, 1e-7 * tmax, "tau_i = tau_a");
		close_abs(pts[j].qd_i, dp[j].qd, 1e-7 * vmax, "q_i' = the drive's");
	}
}

/* the pea: q_i = q_o */
static void test_pea_rigid(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_PEA;
	motion(&p, 32);
	for (int j = 0; j < 32; j++)
		assert_true(pts[j].q_i == pts[j].q_o);
}

static void test_errors(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	vsx_err e;
	assert_int_equal(vsx_motion(&p, 0, pts, &e), VSX_EINVAL);
	p.trajectory = VSX_TRAJ_HARMONICS;
	p.n_harm = 0;
	assert_int_not_equal(vsx_motion(&p, 8, pts, &e), VSX_OK);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sine_closed_form),
		cmocka_unit_test(test_means_match_power),
		cmocka_unit_test(test_drive_agrees),
		cmocka_unit_test(test_pea_rigid),
		cmocka_unit_test(test_errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
