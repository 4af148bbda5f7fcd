/* The motion over one period at single instants (vsx/motion.h). */
#include <math.h>
#include <stdlib.h>

#include "power_impl.h"
#include "vsx/motion.h"
#include "vsx/traj.h"

/* q_o and its first four derivatives at t */
static void derivatives(const vsx_traj *tr, double omega, double t, double q[5])
{
	q[0] = tr->c0;
	q[1] = q[2] = q[3] = q[4] = 0;
	for (int k = 1; k <= tr->nh; k++) {
		double w = k * omega, c = cos(w * t), s = sin(w * t);
		double a = tr->a[k - 1], b = tr->b[k - 1];
		double even = a * c + b * s, odd = b * c - a * s;
		q[0] += even;
		q[1] += w * odd;
		q[2] -= w * w * even;
		q[3] -= w * w * w * odd;
		q[4] += w * w * w * w * even;
	}
}

int vsx_motion(const vsx_params *p, int npts, vsx_motion_point *out, vsx_err *e)
{
	if (npts < 1 || !out)
		return vsx_err_set(e, VSX_EINVAL, "at least one instant");
	vsx_traj *tr;
	int st = vsx_traj_alloc(p, &tr, e);
	if (st)
		return st;
	vsx_power_model m;
	double c[4], d[2], q[5];
	vsx_power_model_from_params(p, &m);
	vsx_power_coefficients(&m, c, d);
	double G = p->gravity ? p->m_o * p->g * p->l : 0, I_o = p->I_o;
	double T = 1 / p->freq_hz, omega = 2 * M_PI * p->freq_hz;
	for (int j = 0; j < npts; j++) {
		vsx_motion_point *o = &out[j];
		o->t = j * T / npts;
		derivatives(tr, omega, o->t, q);
		double sq = sin(q[0]), cq = cos(q[0]);
		double tau = I_o * q[2] + G * sq, tau1 = I_o * q[3] + G * cq * q[1];
		double tau2 = I_o * q[4] + G * (cq * q[2] - sq * q[1] * q[1]);
		o->q_o = q[0];
		o->q_i = d[0] * q[0] + d[1] * tau;
		o->qd_i = d[0] * q[1] + d[1] * tau1;
		o->tau_i = c[0] * q[2] + c[1] * tau2 + c[2] * tau + c[3] * q[0];
		o->p = o->tau_i * o->qd_i;
		o->tau_o = tau;
		o->p_dd = tau * q[1];
	}
	vsx_traj_free(tr);
	return VSX_OK;
}
