#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <string.h>

#include "fftplan.h"
#include "vsx/fft.h"

struct vsx_fft {
	int n, nc;
	double *in, *out;
	fftw_complex *spec, *work;
	fftw_plan fwd, inv;
};

static pthread_mutex_t planner = PTHREAD_MUTEX_INITIALIZER;
static int wisdom_tried, wisdom_taken;

/* With planner held: the build's wisdom, the first time. Its plans are
 * the ones the planner's search picks (src/gen/fftw_wisdom.c made them
 * so, and FFTW_ESTIMATE's picks do not depend on what was planned
 * before: tests/unit/test_fft.c); FFTW refuses it unless its version
 * and the SIMD it found on this processor are the build's. */
static void take_wisdom(void)
{
	if (!wisdom_tried) {
		wisdom_tried = 1;
		wisdom_taken = fftw_import_wisdom_from_string(vsx_fft_wisdom);
	}
}

int vsx_fft_wisdom_taken(void)
{
	pthread_mutex_lock(&planner);
	take_wisdom();
	int taken = wisdom_taken;
	pthread_mutex_unlock(&planner);
	return taken;
}

fftw_plan vsx_fft_plan_r2c(int n, double *in, fftw_complex *out)
{
	pthread_mutex_lock(&planner);
	take_wisdom();
	fftw_plan p = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE);
	pthread_mutex_unlock(&planner);
	return p;
}

fftw_plan vsx_fft_plan_c2r(int n, fftw_complex *in, double *out)
{
	pthread_mutex_lock(&planner);
	take_wisdom();
	fftw_plan p = fftw_plan_dft_c2r_1d(n, in, out, FFTW_ESTIMATE);
	pthread_mutex_unlock(&planner);
	return p;
}

void vsx_fft_plan_destroy(fftw_plan p)
{
	if (!p)
		return;
	pthread_mutex_lock(&planner);
	fftw_destroy_plan(p);
	pthread_mutex_unlock(&planner);
}

vsx_fft *vsx_fft_init(int n)
{
	if (n < 4 || n % 2)
		return NULL;
	vsx_fft *f = fftw_malloc(sizeof *f);
	if (!f)
		return NULL;
	memset(f, 0, sizeof *f);
	f->n = n;
	f->nc = n / 2 + 1;
	f->in = fftw_alloc_real((size_t)n);
	f->out = fftw_alloc_real((size_t)n);
	f->spec = fftw_alloc_complex((size_t)f->nc);
	f->work = fftw_alloc_complex((size_t)f->nc);
	if (f->in && f->out && f->spec && f->work) {
		f->fwd = vsx_fft_plan_r2c(n, f->in, f->spec);
		f->inv = vsx_fft_plan_c2r(n, f->work, f->out);
	}
	if (!f->fwd || !f->inv) {
		vsx_fft_destroy(f);
		return NULL;
	}
	memset(f->in, 0, sizeof f->in[0] * (size_t)n);
	memset(f->spec, 0, sizeof f->spec[0] * (size_t)f->nc);
	return f;
}

void vsx_fft_destroy(vsx_fft *f)
{
	if (!f)
		return;
	vsx_fft_plan_destroy(f->fwd);
	vsx_fft_plan_destroy(f->inv);
	fftw_free(f->in);
	fftw_free(f->out);
	fftw_free(f->spec);
	fftw_free(f->work);
	fftw_free(f);
}

int vsx_fft_size(const vsx_fft *f)
{
	return f->n;
}

double *vsx_fft_input(vsx_fft *f)
{
	return f->in;
}

void vsx_fft_execute(vsx_fft *f)
{
	fftw_execute(f->fwd);
}

static void inverse(vsx_fft *f, double *out)
{
	fftw_execute(f->inv);
	double s = 1.0 / f->n;
	for (int i = 0; i < f->n; i++)
		out[i] = f->out[i] * s;
}

void vsx_fft_derivative(vsx_fft *f, int order, double omega, double *out)
{
	const double complex *S = (const double complex *)f->spec;
	double complex *W = (double complex *)f->work;
	for (int k = 0; k < f->nc; k++) {
		double complex m = 1;
		for (int o = 0; o < order; o++)
			m *= I * (k * omega);
		W[k] = S[k] * m;
	}
	if (order % 2)
		W[f->nc - 1] = 0;
	inverse(f, out);
}

void vsx_fft_antiderivative(vsx_fft *f, double omega, double *out)
{
	const double complex *S = (const double complex *)f->spec;
	double complex *W = (double complex *)f->work;
	double mean = creal(S[0]) / f->n, T = 2 * M_PI / omega;
	W[0] = 0;
	for (int k = 1; k < f->nc; k++)
		W[k] = S[k] / (I * (k * omega));
	W[f->nc - 1] = 0;
	inverse(f, out);
	double F0 = out[0];
	for (int i = 0; i < f->n; i++)
		out[i] = out[i] - F0 + mean * T * i / f->n;
	out[f->n] = mean * T;
}

void vsx_fft_series(const vsx_fft *f, int nh, double *a, double *b)
{
	const double complex *S = (const double complex *)f->spec;
	for (int k = 0; k < nh && k < f->nc - 1; k++) {
		a[k] = (k ? 2 : 1) * creal(S[k]) / f->n;
		b[k] = k ? -2 * cimag(S[k]) / f->n : 0;
	}
}

double vsx_fft_harmonic(const vsx_fft *f, int k)
{
	const double complex *S = (const double complex *)f->spec;
	return cabs(S[k]) / f->n;
}

void vsx_fft_synthesize(vsx_fft *f, double c0, int nh, const double *a, const double *b,
			double *out)
{
	double complex *S = (double complex *)f->spec;
	memset(S, 0, sizeof S[0] * (size_t)f->nc);
	S[0] = c0 * f->n;
	for (int k = 1; k <= nh && k < f->nc; k++)
		S[k] = 0.5 * f->n * (a[k - 1] - I * b[k - 1]);
	if (nh >= f->nc - 1)
		S[f->nc - 1] = f->n * a[f->nc - 2]; /* Nyquist: cos only */
	memcpy(f->work, f->spec, sizeof S[0] * (size_t)f->nc);
	inverse(f, out);
}
