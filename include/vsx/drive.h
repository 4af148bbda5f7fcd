/* The real drive behind the input torque: friction at the input, a
 * gear, a DC motor and its supply (docs/model.md#drive).
 *
 *   tau_a = tau_i + tau_fric sign(q_i') + d_fric q_i',  P_a = tau_a q_i'
 *   tau_m = tau_a / (n eta) where P_a >= 0, tau_a eta / n where P_a < 0
 *   I = tau_m / k_t,  U = R_a I + k_t n q_i',  P_e = U I
 *
 * Averages are over one period, split at every sign change of q_i',
 * tau_a, P_a and P_e, each piece integrated exactly on the Fourier
 * series of tau_i and q_i' and of their products. */
#ifndef VSX_DRIVE_H
#define VSX_DRIVE_H

#include "vsx/params.h"
#include "vsx/power.h"

typedef struct {
	double n, eta, k_t, R, regen, tau_fric, d_fric;
	double tau_m_max, w_m_max, u_max; /* 0: no limit */
} vsx_drive;

typedef struct {
	double p_pos;      /* mean max(P_a, 0), W */
	double p_elec;     /* mean max(P_e, 0) + regen min(P_e, 0), W */
	double p_joule;    /* mean R_a I^2, W */
	double tau_rms;    /* of tau_a, Nm */
	double tau_peak;   /* max |tau_a|, Nm */
	double qd_peak;    /* max |q_i'|, rad/s */
	double i_rms, i_peak; /* A */
	double u_peak;     /* max |U|, V */
	double tau_m_peak; /* max |tau_m|, Nm */
	double w_m_peak;   /* max |n q_i'|, rad/s */
	double p_dd_elec;  /* p_elec of the direct drive through the same drive */
	double ok;         /* 1 within every limit set, 0 over one, NAN with none set */
} vsx_drive_result;

void vsx_drive_from_params(const vsx_params *p, vsx_drive *d);

/* doubles of caller-owned scratch vsx_drive_eval needs */
int vsx_drive_scratch_len(const vsx_power *w);

/* For a prepared w (vsx_power_prepare) and a stiffness model; w is only
 * read, so threads can share it with a scratch each. */
void vsx_drive_eval(const vsx_power *w, const vsx_power_model *m, const vsx_drive *d,
		    double *scratch, vsx_drive_result *r);
/* The same for the model alone (p_dd_elec NAN), and the model of the
 * direct drive: the output moved with no spring by the same input
 * inertia. */
void vsx_drive_eval_model(const vsx_power *w, const vsx_power_model *m, const vsx_drive *d,
			  double *scratch, vsx_drive_result *r);
void vsx_drive_direct(const vsx_power_model *m, vsx_power_model *dd);
/* The averages alone (the peaks and ok NAN): for maps of an average */
void vsx_drive_eval_means(const vsx_power *w, const vsx_power_model *m, const vsx_drive *d,
			  double *scratch, vsx_drive_result *r);
/* vsx_drive_eval_means of m[0 .. count - 1] through the one drive d
 * into r, several at once in vector lanes (the level of vsx_power_simd):
 * the same values; scratch as vsx_drive_eval's */
void vsx_drive_eval_means_many(const vsx_power *w, const vsx_power_model *m, int count,
			       const vsx_drive *d, double *scratch, vsx_drive_result *r);

/* The drive at one instant of the period */
typedef struct {
	double t;      /* s, from the start of the period */
	double qd;     /* q_i', rad/s (joint side) */
	double tau_a;  /* Nm, joint side */
	double w_m;    /* motor speed n q_i', rad/s */
	double tau_m;  /* motor torque, Nm */
	double i, u;   /* A, V */
	double p_e;    /* electrical power U I, W */
} vsx_drive_point;

/* npts instants t_j = j T / npts of the drive with the springs (spring)
 * and of the direct drive through the same drive (direct; may be NULL),
 * for plots. */
int vsx_drive_trajectory(const vsx_params *p, int npts, vsx_drive_point *spring,
			 vsx_drive_point *direct, vsx_err *e);

/* Everything for one parameter set; with pr, the power too (as
 * vsx_power_compute gives it) from the same prepared trajectory. */
int vsx_drive_compute(const vsx_params *p, vsx_power_result *pr, vsx_drive_result *r,
		      vsx_err *e);

#endif
