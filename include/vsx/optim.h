/* The global minimum of a metric (vsx/metric.h) over a box of one to
 * four mappable keys, for a base parameter set: a grid over the box,
 * NLopt's BOBYQA polishing from the grid's best local minima, then
 * Subplex from the best result; ties and flat directions are found and
 * reported, not hidden behind one point. A workspace serves any number
 * of runs; runs on different workspaces may go on in parallel threads. */
#ifndef VSX_OPTIM_H
#define VSX_OPTIM_H

#include <stdatomic.h>

#include "vsx/map.h"
#include "vsx/metric.h"
#include "vsx/params.h"

#define VSX_OPTIM_MAX_KEYS 4
#define VSX_OPTIM_MAX_TIES 4
/* values within this relative distance of the optimum count as equal to
 * it (ties, flat directions) */
#define VSX_OPTIM_TOL 1e-6
/* a direction is flat when the metric stays that close to the optimum
 * over more than this share of the key's range (the others held) */
#define VSX_OPTIM_FLAT_SHARE 0.01
#define VSX_OPTIM_MAX_OVER 100000

typedef struct {
	const vsx_param_info *key;
	double lo, hi;
} vsx_optim_axis;

/* "KEY:FROM:TO" with FROM < TO */
int vsx_optim_axis_parse(const char *spec, vsx_optim_axis *a, vsx_err *e);

/* Keys mappable, used by base's topology and trajectory, distinct,
 * bounds in range; 1 to VSX_OPTIM_MAX_KEYS of them. */
int vsx_optim_check(const vsx_params *base, const vsx_optim_axis *ax, int nax, vsx_err *e);

typedef struct vsx_optim vsx_optim;

/* A workspace for boxes ax of parameter sets that differ from base only
 * in mappable keys (its trajectory is read once here), with amplitudes
 * up to the largest of base's, the box's and amp_max; checks as
 * vsx_optim_check. NULL with e set on failure. It plans FFTs (FFTW's
 * planner is not thread-safe): not while another thread allocates a
 * power workspace or runs a map's set-up. */
vsx_optim *vsx_optim_alloc(const vsx_params *base, const vsx_optim_axis *ax, int nax,
			   vsx_metric metric, double amp_max, vsx_err *e);
void vsx_optim_free(vsx_optim *o);

typedef struct {
	int nkeys;
	double x[VSX_OPTIM_MAX_KEYS]; /* the optimum, in the keys' order */
	double value;                 /* the metric there */
	double p_dd;                  /* p_dd_w there */
	double tol;                   /* absolute: values within it equal the optimum */
	unsigned flat;                /* bit k: flat along key k */
	double flat_lo[VSX_OPTIM_MAX_KEYS], flat_hi[VSX_OPTIM_MAX_KEYS]; /* within tol */
	unsigned at_bound;            /* bit k: x[k] is an end of its range */
	int nties;                    /* other points within tol (at most MAX_TIES kept) */
	double tie[VSX_OPTIM_MAX_TIES][VSX_OPTIM_MAX_KEYS];
	double tie_value[VSX_OPTIM_MAX_TIES];
	int tie_joined[VSX_OPTIM_MAX_TIES]; /* 1: a valley within tol joins it to x */
	double band_lo[VSX_OPTIM_MAX_KEYS], band_hi[VSX_OPTIM_MAX_KEYS]; /* vsx_optim_band */
	long evals;                   /* metric evaluations */
} vsx_optim_result;

/* The optimum over the workspace's box for base (its values of the
 * varied keys are ignored). */
int vsx_optim_run(vsx_optim *o, const vsx_params *base, vsx_optim_result *r, vsx_err *e);

/* Runs of the workspace from now on stop soon after *flag becomes
 * non-zero (from another thread), with VSX_EINVAL "cancelled"; NULL:
 * never. */
void vsx_optim_cancel_on(vsx_optim *o, const atomic_int *flag);

/* One optimum: a workspace for it, vsx_optim_run, the workspace freed;
 * cancel as vsx_optim_cancel_on. */
int vsx_optim_once(const vsx_params *base, const vsx_optim_axis *ax, int nax, vsx_metric metric,
		   const atomic_int *cancel, vsx_optim_result *r, vsx_err *e);

/* The interval of key k around r->x (the other keys held, within the
 * box) in which the metric stays at or below limit. */
int vsx_optim_interval(vsx_optim *o, const vsx_params *base, const vsx_optim_result *r, int k,
		       double limit, double *lo, double *hi, vsx_err *e);

/* For every key, band_lo and band_hi of r: its interval around r->x
 * (the others held, within the box) in which the metric stays at or
 * below r->value + rel |r->value|. */
int vsx_optim_band(vsx_optim *o, const vsx_params *base, vsx_optim_result *r, double rel,
		   vsx_err *e);

/* One optimum per value of the swept key over (an axis of a map: not one
 * of ax), out[over->n], spread over nthreads threads (<= 0: one per
 * processor); band > 0: with vsx_optim_band(band) of each. */
int vsx_optim_sweep(const vsx_params *base, const vsx_optim_axis *ax, int nax,
		    vsx_metric metric, const vsx_axis *over, double band, int nthreads,
		    vsx_optim_result *out, vsx_err *e);

#endif
