/* The motion over one period, instant by instant: what the inverse
 * dynamics of power.h averages. From the trajectory's Fourier series
 * and its derivatives in closed form (no sampling grid):
 *
 *   tau_o = I_o q_o'' + G sin q_o,   P_dd = tau_o q_o'   (direct drive)
 *   q_i   = q_o + (tau_o + k_po q_o) / k_s
 *   tau_i = I_i q_i'' + tau_o + k_po q_o + k_pi q_i,   P = tau_i q_i'
 */
#ifndef VSX_MOTION_H
#define VSX_MOTION_H

#include "vsx/params.h"

typedef struct {
	double t;          /* s, from the start of the period */
	double q_o, q_i;   /* rad */
	double qd_i;       /* q_i', rad/s */
	double tau_i;      /* Nm */
	double p;          /* tau_i q_i', W: negative where energy flows back */
	double tau_o;      /* the direct drive's torque, Nm */
	double p_dd;       /* the direct drive's power tau_o q_o', W */
} vsx_motion_point;

/* npts instants t_j = j T / npts of the period T = 1 / freq_hz (the
 * instants of vsx_drive_trajectory). */
int vsx_motion(const vsx_params *p, int npts, vsx_motion_point *out, vsx_err *e);

#endif
