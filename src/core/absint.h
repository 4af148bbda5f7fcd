/* Internal to the power module: the integral of |P| over a period for
 * P = A B sampled uniformly, with the exact antiderivative of P known
 * at the samples. */
#ifndef VSX_ABSINT_H
#define VSX_ABSINT_H

#include "vsx/fft.h"

#define ABS_NLOC 8  /* samples in a local polynomial */
#define ABS_LOC0 3  /* of them before the segment start */
#define ABS_PAD_AFTER (ABS_NLOC - ABS_LOC0 + 1)
#define ABS_FLAGS(m) (5 * (((m) + 2 + 63) / 64))

/* Symmetry of P over the period: SYM_HALF when A and B change sign
 * under t -> t + T/2 (P has period T/2); SYM_QUARTER when moreover A is
 * odd and B even about t = 0 (so P is odd about 0 and T/4). Then
 * m = n / sym segments carry the whole integral. */
enum { SYM_FULL = 1, SYM_HALF = 2, SYM_QUARTER = 4 };

/* The factors as Fourier series over the period (t = 0 at sample 0):
 * A = sum_j wa[j] a[j], B = sum_j wb[j] b[j], each series nh cosine
 * coefficients, then nh sine ones stride entries later. Where the
 * local polynomials are not accurate enough, absint places the roots
 * and integrates P between them on these. */
typedef struct {
	const double *a[4], *b[2];
	double wa[4], wb[2];
	int na, nb, nh, stride;
	double omega;
	vsx_fft *fft; /* of the period's n samples: P's own series */
} absint_series;

/* where the sum's estimated error exceeds this share of it, absint
 * integrates on the series */
#define ABS_EXACT_TOL 1e-11

/* work absint needs with series: doubles, for n samples a period */
#define ABS_WORK(n) (8 * (n) + 64)

/* Exact antiderivative of P at the samples: sum of wt[k] phi[k][i];
 * scale, the sum of |wt[k]| max |phi[k]| (the size of its rounding
 * errors, over DBL_EPSILON) */
typedef struct {
	const double *phi[8];
	double wt[8];
	int nphi;
	double scale;
} absint_F;

void absint_init(void); /* once, before any thread uses it */

/* Fills X[-LOC0 .. -1] and X[m + 1 ..] (and X[m] for full and half)
 * from X[0 .. m] by the symmetry: kind 'A', 'B' or 'P'. */
void absint_pad(double *X, int m, int sym, char kind);

/* A, B, P padded; m segments of width h; flags: scratch of
 * ABS_FLAGS(m) entries; S (NULL: the polynomials alone) and work of
 * ABS_WORK(n) doubles, n = m * sym. Returns the integral of |P| over
 * the whole period. */
double absint(const double *A, const double *B, const double *P, int m, int sym, double h,
	      const absint_F *F, const absint_series *S, long long *flags, double *work);

/* max |P| over the samples, refined on the parabola through the
 * neighbours of the largest */
double absint_peak(const double *P, int m);

#endif
