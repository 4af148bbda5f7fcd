/* The output trajectory q_o(t) as a Fourier series over one period:
 * sine, a list of harmonics, or one period read from a CSV file. */
#ifndef VSX_TRAJ_H
#define VSX_TRAJ_H

#include "vsx/params.h"

#define VSX_TRAJ_HMAX 512   /* harmonics kept from a CSV period */
#define VSX_TRAJ_MIN_SAMPLES 8
#define VSX_TRAJ_MAX_SAMPLES 1000000

typedef struct {
	double c0;                   /* mean, rad */
	int nh;
	double a[VSX_TRAJ_HMAX];     /* cos coefficient of harmonic k+1, rad */
	double b[VSX_TRAJ_HMAX];     /* sin coefficient of harmonic k+1, rad */
} vsx_traj;

/* Builds the series from p (reads p->trajectory_file for "file"). */
int vsx_traj_init(vsx_traj *tr, const vsx_params *p, vsx_err *e);

/* Reads one period of q_o in degrees: one value per line, or the last
 * field of "time,value" lines; '#' comments, blank lines and a header
 * line are skipped. Samples are uniform, the period's end not repeated.
 * The samples are taken as their Fourier series; terms below 1e-12 of
 * the largest are dropped as rounding noise (noise above that is
 * differentiated four times by the power: supply smooth data). */
int vsx_traj_read_csv(vsx_traj *tr, const char *path, vsx_err *e);

/* Peak |q_o| in rad, sampled finely. */
double vsx_traj_peak(const vsx_traj *tr);

#endif
