/* Internal to the core: the prepared trajectory of the power module,
 * shared with the drive (drive.c). */
#ifndef VSX_POWER_IMPL_H
#define VSX_POWER_IMPL_H

#include <stdint.h>

#include "vsx/fft.h"
#include "vsx/power.h"

/* sampled basis: q_o and tau_o = I_o q_o'' + G sin q_o with derivatives */
enum { Q0, Q1, Q2, T0, T1, T2, NBASIS };
/* tau_i = c0 q'' + c1 tau'' + c2 tau + c3 q (TI basis Q2 T2 T0 Q0);
 * q_i' = d0 q' + d1 tau' (QI basis Q1 T1); vsx_power_coefficients */

struct vsx_power {
	int n;
	double T, omega;
	vsx_fft *fft;
	double *x[NBASIS];  /* n samples each */
	double *phi[4][2];  /* antiderivative of TI_BASIS[j] * QI_BASIS[k], n+1 */
	double phimax[4][2]; /* max |phi[j][k]| */
	double *phi_dd;     /* antiderivative of tau_o q_o' */
	double *dd_buf;     /* tau_o, q_o', their product: padded, and flags */
	double *ddA, *ddB, *ddP;
	long long *dd_flags;
	double *dd_work;
	double p_dd;
	int sym;            /* SYM_* of the prepared trajectory */
	/* Fourier series of each basis signal: nser cosine then nser sine
	 * coefficients (absint's exact roots and integrals) */
	double *ser[NBASIS];
	int nser, nband;
	double *cos_i, *sin_i; /* cos and sin of 2 pi i / n, i = 0 .. n */
};

void vsx_power_coefficients(const vsx_power_model *m, double c[4], double d[2]);

/* power_lanes.c: the mean |P| at n <= POWER_LANES points (cd: rows of
 * POWER_LANES, c[0..3] then d[0..1] of vsx_power_coefficients, the
 * lanes past n copies of a point) of a quarter-wave trajectory, where
 * the samples show that absint would place no root; returns the mask of
 * the lanes set in out */
#define POWER_LANES 64
#define POWER_WIDEST 8 /* doubles in the widest vector */
uint64_t power_lanes(const vsx_power *w, const double *cd, int n, double *out);
/* the level of vsx_power_simd in force (VSX_SIMD_BEST resolved) */
int power_simd_level(void);

#endif
