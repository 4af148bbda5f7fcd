/* Internal to the drive: the model of one drive, the sweep over the
 * runs of the period as steps (drive_runs.c), so that one stiffness
 * point (drive.c) or several in vector lanes (drive_lanes.c) take the
 * same steps; the caller finds the roots and antiderivatives the steps
 * ask for (docs/model.md#drive-numerics). */
#ifndef VSX_DRIVE_IMPL_H
#define VSX_DRIVE_IMPL_H

#include "drive_sig.h"
#include "vsx/drive.h"

typedef struct {
	const vsx_drive *dr;
	double cR;         /* R_a / (k_t n)^2 */
	double g[2];       /* g where P_a >= 0 and where P_a < 0 */
	dlin var[NVAR];    /* the sign functions (variant) */
	unsigned motoring; /* the variants never searched between samples */
} dmodel;

void dmodel_init(dmodel *md, const vsx_drive *dr);

/* the integrals over the period (and with peaks the peaks) */
typedef struct {
	double ppos, pa, ta2, g2ta2, pe_pos, pe_neg;
	double tau_peak, qd_peak, itau_peak, u_peak; /* itau: max g |tau_a| */
} dsums;

/* The sweep over the runs of one signal (see drive_runs.c): between
 * steps it stands in segment i at lo (sample units from i), where the
 * functions var[] of the current signs sv, sh, se are y[]; the nc
 * candidates ck[] are those that change sign over the rest of the
 * segment (their values yr[] at i + 1) */
typedef struct {
	int i, guard, nr, max, inseg, done, peaks, half;
	int var[3], nc, ck[3], which; /* which: of var[], the function that crossed */
	double lo, start, sv, sh, se, cut, y[3], yr[3];
	double prev[NB]; /* the antiderivatives where the last run ended */
	dsums r;
} dsweep;

/* a sweep from t = 0; peaks: with the peaks of each run (the series of s
 * are needed then); half: s covers half the period, the sums doubled */
void dsweep_begin(dsweep *st, const dsig *s, const dmodel *md, int peaks, int half);
/* on to the next candidates: their number, or 0 when the sweep is over
 * (its last run summed) */
int dsweep_seek(dsweep *st, const dsig *s, const dmodel *md);
/* candidate c's function (the root is sought in segment st->i from
 * st->lo, where it is st->y[st->ck[c]], to st->yr[c] at 1) */
static inline const dlin *dsweep_func(const dsweep *st, const dmodel *md, int c)
{
	return &md->var[st->var[st->ck[c]]];
}
/* of the candidates' roots u[0 .. nc - 1], the first after lo: 1 and
 * st->cut set, or 0 (the sweep goes on to the next segment) */
int dsweep_choose(dsweep *st, const double *u);
/* the run that ends at st->i + st->cut, where the antiderivatives are
 * phi and tau, v are tv */
void dsweep_cut(dsweep *st, const dsig *s, const dmodel *md, const double phi[NB],
		const double tv[2]);

/* the scalar sweep: the roots by dsig_root, the antiderivatives by
 * dsig_phi */
void dsweep_run(dsweep *st, const dsig *s, const dmodel *md);
/* the sums of the period of tau = c . TI, v = d . QI (half: over the
 * first half, the sums doubled) in scratch of dsig_scratch_len */
void dsweep_point(const vsx_power *w, const dmodel *md, const double c[4], const double d[2],
		  int peaks, int half, double *scratch, dsums *r);
/* the sweep's largest number of runs */
#define DSWEEP_MAXRUNS(n) (3 * (n) + 8)
/* its most breakpoints in one segment */
#define DSWEEP_GUARD 16

/* drive.c: the results of the sums t over the period T */
void drive_results(const vsx_drive *dr, const dsums *t, double T, int peaks, vsx_drive_result *r);

/* drive_lanes.c: the means (drive_results without peaks) of n <=
 * DRIVE_LANES points of one model, the coefficients cd rows of
 * DRIVE_LANES: c[0 .. 3] then d[0 .. 1] of vsx_power_coefficients, as
 * many a time as a vector holds (the level of vsx_power_simd), the same
 * bits as dsweep_point's; 0 when it did, -1 when the lanes do not take
 * this trajectory (none set, or too many harmonics) */
#define DRIVE_LANES 16
int drive_lanes(const vsx_power *w, const dmodel *md, const double *cd, int n, int half,
		double *scratch, vsx_drive_result *out);
int drive_lanes_scratch_len(const vsx_power *w);

#endif
