/* Internal to the drive (drive.c): tau_i and q_i' of one stiffness
 * model, as samples with the sign masks of the functions that bound the
 * drive's runs, and as Fourier series for their values, roots and
 * antiderivatives anywhere in the period (docs/model.md#drive-numerics). */
#ifndef VSX_DRIVE_SIG_H
#define VSX_DRIVE_SIG_H

#include <stdint.h>

#include "power_impl.h"

/* a linear combination a tau + b v + g of tau = tau_i and v = q_i' */
typedef struct {
	double a, b, g;
} dlin;

/* the functions whose signs bound the runs, in every variant */
enum { NVAR = 7 };

/* antiderivatives from 0: of X^2, X v, X, v and 1, X = tau + d_fric v */
enum { BXX, BXV, BX, BV, B1, NB };

typedef struct {
	int n, end;        /* samples a period; the last sample a sweep reaches */
	int lin;           /* the antiderivatives of X and v too (else 0) */
	double h;          /* seconds a sample */
	const double *cos_i, *sin_i; /* of 2 pi i / n */
	double *tau, *v;   /* samples 0 .. end */
	uint64_t *chg[NVAR]; /* bit i: variant k changes sign over segment i */
	/* the series' harmonics k0, k0 + step, ... (nh of them): the odd
	 * ones over a half-wave symmetric trajectory, else all from 0 */
	int k0, step, nh;
	double *ta, *tb, *va, *vb; /* cosine and sine coefficients */
	double *work;      /* 2 nh: a lin's own series */
	double *ft;        /* n + 2: the products' transform */
	/* the antiderivatives' series (over k Omega, their harmonics
	 * s, 2 s, ... for X^2 and X v, those of the signals for X and v),
	 * means, and constants so that each is 0 at t = 0 */
	int np;
	double *pa[2], *pb[2], *xa, *xb, *ua, *ub;
	double mean[NB], c0[NB];
} dsig;

/* doubles of scratch dsig_init needs; dsig_init_samples the first
 * dsig_samples_len of them */
int dsig_scratch_len(const vsx_power *w);
int dsig_samples_len(const vsx_power *w);

/* tau = c . TI and v = d . QI over [0, T/2] (half: from the half-wave
 * symmetry) or the whole period; var: the sign functions, those in the
 * bit set nomask never searched between samples; d_fric: of X; lin:
 * the antiderivatives of X and v are needed (Coulomb friction) */
void dsig_init(dsig *s, const vsx_power *w, const double c[4], const double d[2],
	       const dlin var[NVAR], unsigned nomask, double d_fric, int lin, int half,
	       double *scratch);

/* dsig_init's samples, masks and sizes alone (what a sweep reads; the
 * series are the caller's): tau = c . TI, v = d . QI */
void dsig_init_samples(dsig *s, const vsx_power *w, const double c[4], const double d[2],
		       const dlin var[NVAR], unsigned nomask, int lin, int half, double *scratch);

/* sample i (0 <= i <= end) of f */
static inline double dsig_sample(const dsig *s, const dlin *f, int i)
{
	return f->a * s->tau[i] + f->b * s->v[i] + f->g;
}

/* the first segment i >= from over which one of the variants var[0..2]
 * changes sign between its samples; end if none */
int dsig_next_change(const dsig *s, const int var[3], int from);

/* tau and v at t (sample units) and their first nder derivatives (0 to
 * 2) in sample units */
void dsig_at(const dsig *s, double t, int nder, double tau[3], double v[3]);

/* the root in (lo, 1] of f on segment i whose value at lo is ylo and at
 * 1 yhi, of the other sign; a zero at lo comes back just after lo */
double dsig_root(const dsig *s, const dlin *f, int i, double lo, double ylo, double yhi);

/* the antiderivatives from 0 to t (sample units, 0 <= t <= n); with
 * tv, tau and v at t too */
void dsig_phi(const dsig *s, double t, double out[NB], double tv[2]);
/* the same at end */
void dsig_phi_end(const dsig *s, double out[NB]);

#endif
