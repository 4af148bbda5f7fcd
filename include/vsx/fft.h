/* Spectral calculus on one period of N uniform samples, over FFTW.
 * Three-call life cycle: init (plans once), execute, destroy. Fill the
 * buffer returned by vsx_fft_input() after init; plans are reused. */
#ifndef VSX_FFT_H
#define VSX_FFT_H

typedef struct vsx_fft vsx_fft;

/* 1 when FFTW took the wisdom made at build time for the sizes vsx
 * plans (real to complex and back, powers of two from 64 to 65536):
 * their plans then skip the planner's search (about 1.2 ms of a map's
 * start here), the plans it picks all the same. */
int vsx_fft_wisdom_taken(void);

/* n even, >= 4. NULL when out of memory. */
vsx_fft *vsx_fft_init(int n);
void vsx_fft_destroy(vsx_fft *f);

int vsx_fft_size(const vsx_fft *f);
double *vsx_fft_input(vsx_fft *f);

/* Forward transform of the input buffer; the spectrum is kept. */
void vsx_fft_execute(vsx_fft *f);

/* d^order/dt^order of the kept signal, for a period of angular
 * frequency omega; out has n samples. Nyquist terms of odd order are
 * dropped. */
void vsx_fft_derivative(vsx_fft *f, int order, double omega, double *out);

/* Antiderivative F with F(t_0) = 0, out has n + 1 samples (out[n] is
 * the integral over the whole period). */
void vsx_fft_antiderivative(vsx_fft *f, double omega, double *out);

/* Magnitude of harmonic k (0 <= k <= n/2) of the kept spectrum. */
double vsx_fft_harmonic(const vsx_fft *f, int k);

/* Real Fourier coefficients of the kept spectrum, harmonics 0 .. nh - 1
 * (nh <= n/2, no Nyquist term): x(t) = sum_k a_k cos(k w t) + b_k
 * sin(k w t), a_0 the mean, b_0 = 0. */
void vsx_fft_series(const vsx_fft *f, int nh, double *a, double *b);

/* Set the kept spectrum from real Fourier coefficients,
 * x(t) = c0 + sum_k a_k cos(k w t) + b_k sin(k w t), k = 1..nh, and
 * write the n time samples to out. */
void vsx_fft_synthesize(vsx_fft *f, double c0, int nh, const double *a, const double *b,
			double *out);

#endif
