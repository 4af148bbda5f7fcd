/* Unit tests of src/core/report.c: the report gathers the modules'
 * results for one parameter set (each module is tested on its own);
 * here: that it gathers the right ones, the nan of absent values, and
 * the log-spaced frequency grid of bode/laws. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "vsx/report.h"

static void test_logspace(void **state)
{
	(void)state;
	/* from * (to/from)^(i/(n-1)), both ends exact */
	assert_true(vsx_logspace(0.1, 10, 0, 400) == 0.1);
	assert_true(vsx_logspace(0.1, 10, 399, 400) == 10);
	assert_true(vsx_logspace(0.1, 10, 0, 1) == 0.1);
	/* 0.1 .. 10 in 3 points: the middle is 1 (to rounding of pow) */
	assert_true(fabs(vsx_logspace(0.1, 10, 1, 3) - 1) <= 4e-16);
	double prev = 0;
	for (int i = 0; i < 400; i++) {
		double f = vsx_logspace(0.1, 10, i, 400), want = 0.1 * pow(100, i / 399.0);
		assert_true(fabs(f - want) <= 4e-16 * want);
		assert_true(f > prev);
		prev = f;
	}
}

static void test_report_gathers(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_SIOPEA;
	p.d_s = 0.3;
	vsx_report r;
	vsx_err e;
	assert_int_equal(vsx_report_compute(&p, &r, &e), 0);
	vsx_model m;
	vsx_model_from_params(&p, &m);
	vsx_modes md;
	vsx_modes_compute(&m, &md);
	assert_memory_equal(&r.modes, &md, sizeof md);
	vsx_tf qo, qi;
	vsx_tf_init(&qo, &m, VSX_TF_QO);
	vsx_tf_init(&qi, &m, VSX_TF_QI);
	double mag, ph;
	vsx_tf_response(&qo, 2.5, &mag, &ph);
	assert_true(r.mag_qo_db == mag && r.phase_qo_deg == ph);
	vsx_tf_response(&qi, 2.5, &mag, &ph);
	assert_true(r.mag_qi_db == mag && r.phase_qi_deg == ph);
	vsx_power_result pw;
	assert_int_equal(vsx_power_compute(&p, &pw, &e), 0);
	assert_true(r.power.p_avg == pw.p_avg && r.power.p_dd == pw.p_dd);
	vsx_laws l;
	vsx_laws_at(&m, 2.5, &l);
	assert_memory_equal(&r.laws, &l, sizeof l);
	/* the PEA has no q_i/tau_i: nan, and a bode row says so too */
	p.topology = VSX_PEA;
	assert_int_equal(vsx_report_compute(&p, &r, &e), 0);
	assert_true(isnan(r.mag_qi_db) && isnan(r.phase_qi_deg));
	assert_true(isnan(r.modes.f_n2) && isnan(r.laws.k_s_natural));
	vsx_model_from_params(&p, &m);
	vsx_bode b;
	vsx_bode_init(&b, &m);
	assert_int_equal(b.has_qi, 0);
	double row[4];
	vsx_bode_at(&b, 1, row);
	assert_true(isfinite(row[0]) && isnan(row[2]) && isnan(row[3]));
	/* a parameter set that cannot be computed is an error */
	p.trajectory = VSX_TRAJ_FILE;
	p.trajectory_file[0] = '\0';
	assert_int_not_equal(vsx_report_compute(&p, &r, &e), 0);
	assert_non_null(strstr(e.msg, "trajectory_file"));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_logspace),
		cmocka_unit_test(test_report_gathers),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
