/* Unit tests of src/core/fft.c: spectral derivatives, antiderivative,
 * harmonics and synthesis on one period of n samples. References are
 * the derivatives and integrals of trigonometric polynomials by hand:
 * with theta = w t = 2 pi i / n,
 *   d^o/dt^o sin(k theta) = (k w)^o sin(k theta + o pi/2),
 *   integral_0^t cos(k w t) = sin(k theta)/(k w),
 *   integral_0^t sin(k w t) = (1 - cos(k theta))/(k w),  integral c = c t. */
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <fftw3.h>

#include "vsx/fft.h"

static const double TAU = 2 * M_PI;

static void close_abs(double got, double want, double atol, const char *what, int i)
{
	if (!(fabs(got - want) <= atol))
		fail_msg("%s, sample %d: got %.17g, want %.17g (err %.3g > %.3g)", what, i, got,
			 want, fabs(got - want), atol);
}

static void test_init_sizes(void **state)
{
	(void)state;
	int bad[] = { -4, 0, 1, 2, 3, 5, 63 };
	for (int i = 0; i < 7; i++)
		assert_null(vsx_fft_init(bad[i]));
	int good[] = { 4, 6, 64, 100, 4096 };
	for (int i = 0; i < 5; i++) {
		vsx_fft *f = vsx_fft_init(good[i]);
		assert_non_null(f);
		assert_int_equal(vsx_fft_size(f), good[i]);
		assert_non_null(vsx_fft_input(f));
		vsx_fft_destroy(f);
	}
	vsx_fft_destroy(NULL);
}

/* Rounding: the transform's error (~eps log n relative to the signal)
 * lands in every bin and is multiplied by up to (w n/2)^o, so the
 * tolerance is 8 n eps (1 + (w n/2)^o). */
static double tol(int n, double w, int o)
{
	return 8 * n * DBL_EPSILON * (1 + pow(w * n / 2, o));
}

static void test_derivative_sin_cos(void **state)
{
	(void)state;
	int ns[] = { 16, 64, 250 };
	double ws[] = { 1.0, 2 * M_PI * 2.5, 0.3 };
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++) {
			int n = ns[a];
			double w = ws[b];
			vsx_fft *f = vsx_fft_init(n);
			assert_non_null(f);
			double *in = vsx_fft_input(f), *out = malloc(sizeof *out * (size_t)n);
			int ks[] = { 1, 3, n / 2 - 1 };
			for (int kk = 0; kk < 3; kk++)
				for (int cosine = 0; cosine < 2; cosine++) {
					int k = ks[kk];
					double sh = cosine ? M_PI / 2 : 0;
					for (int i = 0; i < n; i++)
						in[i] = sin(k * TAU * i / n + sh);
					vsx_fft_execute(f);
					for (int o = 0; o <= 4; o++) {
						vsx_fft_derivative(f, o, w, out);
						for (int i = 0; i < n; i++)
							close_abs(out[i],
								  pow(k * w, o) * sin(k * TAU * i / n + sh + o * M_PI / 2),
								  tol(n, w, o), "derivative of a sinusoid", i);
					}
				}
			free(out);
			vsx_fft_destroy(f);
		}
}

/* The Nyquist term cos(pi i) = (-1)^i: its odd derivatives are dropped
 * (sin(n/2 theta) vanishes on the samples), even ones kept. */
static void test_derivative_nyquist(void **state)
{
	(void)state;
	int n = 32;
	double w = 2.0, kn = w * n / 2;
	vsx_fft *f = vsx_fft_init(n);
	double *in = vsx_fft_input(f), out[32];
	for (int i = 0; i < n; i++)
		in[i] = 1.5 + (i % 2 ? -1 : 1);
	vsx_fft_execute(f);
	vsx_fft_derivative(f, 1, w, out);
	for (int i = 0; i < n; i++)
		close_abs(out[i], 0, tol(n, w, 1), "odd derivative of Nyquist", i);
	vsx_fft_derivative(f, 2, w, out);
	for (int i = 0; i < n; i++)
		close_abs(out[i], -kn * kn * (i % 2 ? -1 : 1), tol(n, w, 2), "second derivative of Nyquist", i);
	vsx_fft_derivative(f, 0, w, out);
	for (int i = 0; i < n; i++)
		close_abs(out[i], 1.5 + (i % 2 ? -1 : 1), tol(n, w, 0), "order 0 is the signal", i);
	vsx_fft_destroy(f);
}

/* A random trigonometric polynomial below Nyquist: every derivative
 * exact; the plan is reused for a second, different input. */
static void test_derivative_random_poly(void **state)
{
	(void)state;
	int n = 128, nh = 40;
	double w = 3.7, a[40], b[40], c0 = 0.25;
	unsigned long long r = 7;
	for (int k = 0; k < nh; k++) {
		r = r * 6364136223846793005ULL + 1442695040888963407ULL;
		a[k] = (double)(r >> 11) * 0x1p-53 - 0.5;
		r = r * 6364136223846793005ULL + 1442695040888963407ULL;
		b[k] = (double)(r >> 11) * 0x1p-53 - 0.5;
	}
	vsx_fft *f = vsx_fft_init(n);
	double *in = vsx_fft_input(f), out[128];
	for (int pass = 0; pass < 2; pass++) {
		double s = pass ? -2 : 1; /* second pass: scaled, same plan */
		for (int i = 0; i < n; i++) {
			double x = c0;
			for (int k = 1; k <= nh; k++)
				x += a[k - 1] * cos(k * TAU * i / n) + b[k - 1] * sin(k * TAU * i / n);
			in[i] = s * x;
		}
		vsx_fft_execute(f);
		for (int o = 1; o <= 3; o++) {
			vsx_fft_derivative(f, o, w, out);
			for (int i = 0; i < n; i++) {
				double want = 0;
				for (int k = 1; k <= nh; k++) {
					double th = k * TAU * i / n + o * M_PI / 2;
					want += pow(k * w, o) * (a[k - 1] * cos(th) + b[k - 1] * sin(th));
				}
				close_abs(out[i], s * want, nh * tol(n, w, o), "random polynomial derivative", i);
			}
		}
	}
	vsx_fft_destroy(f);
}

static void test_antiderivative(void **state)
{
	(void)state;
	int n = 64;
	double w = 2 * M_PI * 2.5, T = TAU / w;
	vsx_fft *f = vsx_fft_init(n);
	double *in = vsx_fft_input(f), out[65];
	/* x = 2 + 3 cos(2 theta) + sin(5 theta) - 0.5 cos(31 theta):
	 * F(t) = 2 t + 3 sin(2 theta)/(2 w) + (1 - cos(5 theta))/(5 w)
	 *        - 0.5 sin(31 theta)/(31 w),  F(T) = 2 T */
	for (int i = 0; i < n; i++) {
		double th = TAU * i / n;
		in[i] = 2 + 3 * cos(2 * th) + sin(5 * th) - 0.5 * cos(31 * th);
	}
	vsx_fft_execute(f);
	vsx_fft_antiderivative(f, w, out);
	/* scale: |F| <~ T; rounding ~ n eps of the signal times T */
	double at = 8 * n * DBL_EPSILON * 6 * T;
	for (int i = 0; i <= n; i++) {
		double th = TAU * i / n, t = T * i / n;
		double want = 2 * t + 3 * sin(2 * th) / (2 * w) + (1 - cos(5 * th)) / (5 * w) -
			      0.5 * sin(31 * th) / (31 * w);
		close_abs(out[i], want, at, "antiderivative", i);
	}
	assert_true(out[0] == 0);
	close_abs(out[n], 2 * T, at, "integral over the period", n);
	/* a pure constant: c t */
	for (int i = 0; i < n; i++)
		in[i] = -7;
	vsx_fft_execute(f);
	vsx_fft_antiderivative(f, w, out);
	for (int i = 0; i <= n; i++)
		close_abs(out[i], -7 * T * i / n, 8 * n * DBL_EPSILON * 7 * T, "antiderivative of a constant", i);
	vsx_fft_destroy(f);
}

/* |S_k|/n: the mean for k = 0, half the amplitude of a sinusoid. */
static void test_harmonic(void **state)
{
	(void)state;
	int n = 64;
	vsx_fft *f = vsx_fft_init(n);
	double *in = vsx_fft_input(f);
	for (int i = 0; i < n; i++) {
		double th = TAU * i / n;
		in[i] = 3 + 2 * cos(5 * th) + 0.6 * sin(7 * th + 1) + 0.25 * (i % 2 ? -1 : 1);
	}
	vsx_fft_execute(f);
	double at = 8 * n * DBL_EPSILON * 6;
	close_abs(vsx_fft_harmonic(f, 0), 3, at, "mean", 0);
	close_abs(vsx_fft_harmonic(f, 5), 1, at, "cos amplitude / 2", 5);
	close_abs(vsx_fft_harmonic(f, 7), 0.3, at, "sin amplitude / 2", 7);
	close_abs(vsx_fft_harmonic(f, 32), 0.25, at, "Nyquist: full amplitude", 32);
	close_abs(vsx_fft_harmonic(f, 6), 0, at, "absent harmonic", 6);
	vsx_fft_destroy(f);
}

/* Synthesis from real Fourier coefficients, the Nyquist cosine
 * included, and the kept spectrum it leaves behind. */
static void test_synthesize(void **state)
{
	(void)state;
	int n = 16;
	double w = 1.3;
	vsx_fft *f = vsx_fft_init(n);
	double out[16], d[16];
	/* harmonics 1..8 (8 = Nyquist for n = 16: only its cosine exists) */
	double a[8] = { 0.5, 0, -1, 0.25, 0, 0, 0.1, 0.75 };
	double b[8] = { 2, 1, 0, -0.5, 0.3, 0, 0, 0 };
	vsx_fft_synthesize(f, -0.4, 8, a, b, out);
	for (int i = 0; i < n; i++) {
		double x = -0.4, dx = 0;
		for (int k = 1; k <= 8; k++) {
			double th = k * TAU * i / n;
			x += a[k - 1] * cos(th) + b[k - 1] * sin(th);
			if (k < 8) /* odd derivatives drop the Nyquist term */
				dx += k * w * (-a[k - 1] * sin(th) + b[k - 1] * cos(th));
		}
		close_abs(out[i], x, 8 * n * DBL_EPSILON * 5, "synthesized sample", i);
		vsx_fft_derivative(f, 1, w, d);
		close_abs(d[i], dx, 8 * n * DBL_EPSILON * 5 * w * n, "derivative of the synthesized", i);
	}
	/* fewer harmonics than room: the rest is zero */
	double a1[1] = { 0 }, b1[1] = { 1 };
	vsx_fft_synthesize(f, 0, 1, a1, b1, out);
	for (int i = 0; i < n; i++)
		close_abs(out[i], sin(TAU * i / n), 8 * n * DBL_EPSILON, "sine", i);
	close_abs(vsx_fft_harmonic(f, 1), 0.5, 8 * n * DBL_EPSILON, "kept spectrum", 1);
	vsx_fft_destroy(f);
}

/* FFTW's planner is not thread-safe: the explorer's map worker plans
 * while the main thread does. Two threads planning, using and
 * destroying transforms of many sizes at once must each get exact
 * derivatives (and, under ASan, no double free in the planner). */
struct planner_job {
	int seed, bad;
};

static void *plan_many(void *arg)
{
	struct planner_job *j = arg;
	for (int r = 0; r < 300; r++) {
		int n = 4 + 2 * ((r * 7 + j->seed * 13) % 90);
		vsx_fft *f = vsx_fft_init(n);
		if (!f) {
			j->bad++;
			continue;
		}
		double *in = vsx_fft_input(f), out[200];
		for (int i = 0; i < n; i++)
			in[i] = cos(TAU * i / n);
		vsx_fft_execute(f);
		vsx_fft_derivative(f, 1, 1.0, out);
		for (int i = 0; i < n; i++)
			if (fabs(out[i] + sin(TAU * i / n)) > 1e-12)
				j->bad++;
		vsx_fft_destroy(f);
	}
	return NULL;
}

static void test_plan_in_threads(void **state)
{
	(void)state;
	pthread_t t[2];
	struct planner_job job[2] = { { 1, 0 }, { 2, 0 } };
	for (int k = 0; k < 2; k++)
		assert_int_equal(pthread_create(&t[k], NULL, plan_many, &job[k]), 0);
	for (int k = 0; k < 2; k++)
		pthread_join(t[k], NULL);
	assert_int_equal(job[0].bad, 0);
	assert_int_equal(job[1].bad, 0);
}

/* the plan FFTW makes for n points, real to complex (inverse 0) or back,
 * as the core makes it, described; NULL when flags allow none */
static char *plan_text(int n, int inverse, unsigned flags)
{
	double *r = fftw_alloc_real((size_t)n);
	fftw_complex *c = fftw_alloc_complex((size_t)n / 2 + 1);
	assert_non_null(r);
	assert_non_null(c);
	fftw_plan p = inverse ? fftw_plan_dft_c2r_1d(n, c, r, flags) : fftw_plan_dft_r2c_1d(n, r, c, flags);
	char *s = p ? fftw_sprint_plan(p) : NULL;
	if (p)
		fftw_destroy_plan(p);
	fftw_free(r);
	fftw_free(c);
	return s;
}

/* The wisdom made at build time is taken, holds a plan for every size
 * the core plans (FFTW_WISDOM_ONLY finds one), and each is the plan
 * the planner's own search picks with no wisdom, whether the sizes are
 * planned from the smallest or from the largest: the plans do not
 * depend on what was planned before, and the wisdom changes no bit.
 * Last: it forgets the wisdom. */
static void test_wisdom_plans(void **state)
{
	(void)state;
	assert_true(vsx_fft_wisdom_taken());
	enum { K = 11 }; /* 64 .. 65536 */
	char *wise[K][2];
	for (int k = 0; k < K; k++)
		for (int inv = 0; inv < 2; inv++)
			if (!(wise[k][inv] = plan_text(64 << k, inv, FFTW_ESTIMATE | FFTW_WISDOM_ONLY)))
				fail_msg("no wisdom for %d points, %s", 64 << k, inv ? "c2r" : "r2c");
	for (int pass = 0; pass < 2; pass++) {
		fftw_forget_wisdom();
		for (int j = 0; j < K; j++) {
			int k = pass ? K - 1 - j : j;
			for (int inv = 0; inv < 2; inv++) {
				char *s = plan_text(64 << k, inv, FFTW_ESTIMATE);
				assert_non_null(s);
				if (strcmp(s, wise[k][inv]))
					fail_msg("%d points, %s: the planner picks\n%s\nthe wisdom\n%s", 64 << k,
						 inv ? "c2r" : "r2c", s, wise[k][inv]);
				free(s);
			}
		}
	}
	for (int k = 0; k < K; k++)
		for (int inv = 0; inv < 2; inv++)
			free(wise[k][inv]);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_init_sizes),
		cmocka_unit_test(test_derivative_sin_cos),
		cmocka_unit_test(test_derivative_nyquist),
		cmocka_unit_test(test_derivative_random_poly),
		cmocka_unit_test(test_antiderivative),
		cmocka_unit_test(test_harmonic),
		cmocka_unit_test(test_synthesize),
		cmocka_unit_test(test_plan_in_threads),
		cmocka_unit_test(test_wisdom_plans),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
