/* Characteristic frequencies and mode shapes of the undamped linear
 * model (Eq. 7): eigenproblem (M^-1 K_lin - w^2 I) u = 0. */
#ifndef VSX_MODES_H
#define VSX_MODES_H

#include "vsx/model.h"

typedef struct {
	double f_n1, f_n2; /* Hz, f_n1 <= f_n2; a rigid-body mode is 0 */
	double f_a;        /* antiresonance of q_i/tau_i, Hz */
	double u1, u2;     /* u_o of mode 1 and 2 with u = [u_o, 1] */
} vsx_modes;

/* Values the model does not have are NAN (single inertia: f_n2, f_a,
 * u1, u2; position source: all but f_n1). */
void vsx_modes_compute(const vsx_model *m, vsx_modes *out);

/* Squared angular eigenfrequencies lam1 <= lam2 (rad^2/s^2) of the
 * two-inertia model, and a - lam, b - lam for each (a = K11/I_o,
 * b = K22/I_i), all computed without cancellation. */
typedef struct {
	double lam1, lam2;
	double a_minus[2], b_minus[2];
} vsx_eig2;

void vsx_modes_eig2(const vsx_model *m, vsx_eig2 *e);

#endif
