/* Linearized transfer functions of Eq. (1) about q_o = 0 and their
 * frequency response. */
#ifndef VSX_TF_H
#define VSX_TF_H

#include <complex.h>

#include "vsx/model.h"

typedef enum { VSX_TF_QO, VSX_TF_QI } vsx_tf_which;

typedef struct {
	/* coefficients in ascending powers of s (rad/s) */
	int deg_num, deg_den;
	double num[3], den[5];
	/* the same as roots in Hz (s = j 2 pi f) and the gain num/den of
	 * the leading coefficients */
	int n_zeros, n_poles;
	double complex zeros[2], poles[4];
	double gain;
} vsx_tf;

/* q_o/tau_i (position source model: q_o/q_i) or q_i/tau_i. Returns
 * VSX_EINVAL for q_i/tau_i where the model has none (pea, position
 * source). */
int vsx_tf_init(vsx_tf *tf, const vsx_model *m, vsx_tf_which which);

/* Magnitude in dB re 1 rad/Nm (rad/rad for q_o/q_i) and phase in deg,
 * continuous from 0 deg at f -> 0 (a rigid-body mode starts at -180).
 * Exactly at an undamped pole the magnitude is +inf and at a zero
 * -inf; the phase there is the midpoint of its 180 deg step. */
void vsx_tf_response(const vsx_tf *tf, double f_hz, double *mag_db, double *phase_deg);

/* Roots of a real polynomial of degree <= 4, coefficients ascending. */
int vsx_poly_roots(int deg, const double *c, double complex *roots);

#endif
