#include <math.h>

#include "vsx/modes.h"

void vsx_modes_eig2(const vsx_model *m, vsx_eig2 *e)
{
	double a = (m->k_s + m->k_po + m->G) / m->I_o;
	double b = (m->k_s + m->k_pi) / m->I_i;
	/* off-diagonal of the symmetrised M^-1/2 K M^-1/2 */
	double c = m->k_s / sqrt(m->I_o * m->I_i);
	double delta = 0.5 * (a - b);
	double h = hypot(delta, c);
	double s = fabs(delta) + h; /* > 0 since k_s > 0 */
	double cc = c * c / s;
	/* det(K_lin)/det(M), expanded so that no k_s^2 cancels */
	double det = (m->k_s * (m->k_pi + m->k_po + m->G) + m->k_pi * (m->k_po + m->G)) /
		     (m->I_o * m->I_i);

	e->lam2 = 0.5 * (a + b) + h;
	e->lam1 = det / e->lam2;
	if (delta >= 0) {
		e->a_minus[0] = s;
		e->b_minus[0] = cc;
		e->a_minus[1] = -cc;
		e->b_minus[1] = -s;
	} else {
		e->a_minus[0] = cc;
		e->b_minus[0] = s;
		e->a_minus[1] = -s;
		e->b_minus[1] = -cc;
	}
	/* far from a and b the plain difference is exact to rounding (and
	 * exactly a, b for a rigid-body mode) */
	if (e->lam1 <= 0.5 * a)
		e->a_minus[0] = a - e->lam1;
	if (e->lam1 <= 0.5 * b)
		e->b_minus[0] = b - e->lam1;
}

void vsx_modes_compute(const vsx_model *m, vsx_modes *out)
{
	const double tau = 2 * M_PI;
	out->f_n2 = out->f_a = out->u1 = out->u2 = NAN;
	if (m->kind == VSX_MODEL_SINGLE) {
		out->f_n1 = sqrt((m->k_po + m->G) / m->I_o) / tau;
		return;
	}
	if (m->kind == VSX_MODEL_POS_SOURCE) {
		out->f_n1 = sqrt((m->k_s + m->k_po + m->G) / m->I_o) / tau;
		return;
	}
	vsx_eig2 e;
	vsx_modes_eig2(m, &e);
	out->f_n1 = sqrt(e.lam1) / tau;
	out->f_n2 = sqrt(e.lam2) / tau;
	out->f_a = sqrt((m->k_s + m->k_po + m->G) / m->I_o) / tau;
	/* row 1 of Eq. (7): (a - lam) u_o - k_s / I_o = 0 */
	out->u1 = m->k_s / (m->I_o * e.a_minus[0]);
	out->u2 = m->k_s / (m->I_o * e.a_minus[1]);
}
