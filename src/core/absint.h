/* Internal to the power module: the integral of |P| over a period for
 * P = A B sampled uniformly, with the exact antiderivative of P known
 * at the samples. */
#ifndef VSX_ABSINT_H
#define VSX_ABSINT_H

#define ABS_NLOC 8  /* samples in a local polynomial */
#define ABS_LOC0 3  /* of them before the segment start */
#define ABS_PAD_AFTER (ABS_NLOC - ABS_LOC0 + 1)
#define ABS_FLAGS(m) (5 * (((m) + 2 + 63) / 64))

/* Symmetry of P over the period: SYM_HALF when A and B change sign
 * under t -> t + T/2 (P has period T/2); SYM_QUARTER when moreover A is
 * odd and B even about t = 0 (so P is odd about 0 and T/4). Then
 * m = n / sym segments carry the whole integral. */
enum { SYM_FULL = 1, SYM_HALF = 2, SYM_QUARTER = 4 };

/* Exact antiderivative of P at the samples: sum of wt[k] phi[k][i] */
typedef struct {
	const double *phi[8];
	double wt[8];
	int nphi;
} absint_F;

void absint_init(void); /* once, before any thread uses it */

/* Fills X[-LOC0 .. -1] and X[m + 1 ..] (and X[m] for full and half)
 * from X[0 .. m] by the symmetry: kind 'A', 'B' or 'P'. */
void absint_pad(double *X, int m, int sym, char kind);

/* A, B, P padded; m segments of width h; flags: scratch of
 * ABS_FLAGS(m) entries. Returns the integral of |P| over the whole period. */
double absint(const double *A, const double *B, const double *P, int m, int sym, double h,
	      const absint_F *F, long long *flags);

/* max |P| over the samples, refined on the parabola through the
 * neighbours of the largest */
double absint_peak(const double *P, int m);

#endif
