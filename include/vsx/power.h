/* Average power by inverse dynamics (Section 2.3): undamped model,
 * nonlinear gravity, the system on its periodic orbit.
 *
 *   tau_o = I_o q_o'' + G sin q_o          (direct drive)
 *   tau_s = tau_o + k_po q_o               (serial spring torque)
 *   q_i   = q_o + tau_s / k_s              (Eq. 8, generalised)
 *   tau_i = I_i q_i'' + tau_s + k_pi q_i,  P_i = tau_i q_i'
 *
 * The pea is the limit k_s -> inf with k_po = k_p. Work that depends
 * only on the trajectory (vsx_power_prepare) is separate from the
 * cheap per-stiffness evaluation, which never allocates. */
#ifndef VSX_POWER_H
#define VSX_POWER_H

#include "vsx/params.h"
#include "vsx/traj.h"

typedef struct vsx_power vsx_power;

/* Stiffness-side coefficients of one evaluation. */
typedef struct {
	double I_i;    /* 0 with input_inertia off */
	double inv_ks; /* 1/k_s, 0 for the pea */
	double k_pi, k_po;
} vsx_power_model;

typedef struct {
	double p_avg;   /* mean |P_i| over the period, W */
	double p_dd;    /* mean |tau_o q_o'|, W */
	double p_peak;  /* max |P_i|, W */
	double e_cycle; /* integral of |P_i| over one period, J */
	int harmonics;  /* highest harmonic of q_o (vsx_power_compute only) */
} vsx_power_result;

/* Samples per period that resolve the trajectory and the products
 * formed from it (a power of two, >= 64). */
int vsx_power_size(const vsx_traj *tr);

vsx_power *vsx_power_alloc(int n);
void vsx_power_free(vsx_power *w);
int vsx_power_n(const vsx_power *w);
/* doubles of caller-owned scratch an evaluation needs */
int vsx_power_scratch_len(const vsx_power *w);

/* Trajectory-only work: samples, spectral derivatives, antiderivatives
 * of the power products, direct-drive power. */
void vsx_power_prepare(vsx_power *w, const vsx_traj *tr, double freq_hz, double I_o,
		       double G);
double vsx_power_dd(const vsx_power *w);

void vsx_power_model_from_params(const vsx_params *p, vsx_power_model *m);

/* scratch: caller-owned, vsx_power_scratch_len(w) doubles; w is only read, so
 * threads can share one prepared w with a scratch each. */
double vsx_power_avg(const vsx_power *w, const vsx_power_model *m, double *scratch);
/* vsx_power_avg of m[0 .. count - 1] into out, several at once in vector
 * lanes: the same values */
void vsx_power_avg_many(const vsx_power *w, const vsx_power_model *m, int count,
			double *scratch, double *out);
/* How vsx_power_avg and vsx_power_avg_many run, for the whole process:
 * VSX_SIMD_NONE every point through the general search for the roots of
 * P; the other levels take the points that need no search in vector
 * lanes of SSE2 (baseline x86-64), AVX2 or AVX-512F, at most the widest
 * the processor runs; VSX_SIMD_BEST (the default) that widest. Every
 * level gives the same bits. Returns the level set. */
enum { VSX_SIMD_NONE = -1, VSX_SIMD_SSE2, VSX_SIMD_AVX2, VSX_SIMD_AVX512, VSX_SIMD_BEST };
int vsx_power_simd(int level);
void vsx_power_eval(const vsx_power *w, const vsx_power_model *m, double *scratch,
		    vsx_power_result *r);

/* Harmonic amplitudes of q_o (deg), tau_o and tau_i (Nm) over one
 * period, harmonics 0 (the mean) .. nh - 1; returns how many were
 * filled (the sampling may resolve fewer). */
int vsx_power_spectrum(const vsx_params *p, int nh, double *q_deg, double *tau_o, double *tau_i,
		       vsx_err *e);

/* Everything for one parameter set. */
int vsx_power_compute(const vsx_params *p, vsx_power_result *r, vsx_err *e);

#endif
