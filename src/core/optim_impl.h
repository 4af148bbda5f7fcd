/* Internal to the optimiser (optim.c, optim_search.c, optim_shape.c):
 * the workspace and the evaluation of the metric at one point. */
#ifndef VSX_OPTIM_IMPL_H
#define VSX_OPTIM_IMPL_H

#include "vsx/drive.h"
#include "vsx/optim.h"
#include "vsx/power.h"
#include "vsx/traj.h"

struct vsx_optim {
	int nax;
	vsx_optim_axis ax[VSX_OPTIM_MAX_KEYS];
	vsx_metric metric;
	int sine;            /* the trajectory is rebuilt per amplitude */
	vsx_traj *traj;      /* otherwise read once, at alloc */
	double amp_cap;      /* the largest amplitude the sampling serves */
	vsx_power *w;
	double *scratch;
	double at_freq, at_amp, at_Io, at_G; /* what w is prepared for (NAN: nothing) */
	vsx_params base;     /* of the run */
	vsx_params p;        /* the parameter set at the last point */
	long evals;
	double *grid;        /* the grid's values */
	size_t ngrid;
	const atomic_int *cancel; /* vsx_optim_cancel_on; NULL: none */
	void *nl;            /* the NLopt search under way, NULL: none */
};

/* the run is to stop: every evaluation is HUGE_VAL from now on */
static inline int optim_cancelled(const vsx_optim *o)
{
	return o->cancel && atomic_load(o->cancel);
}

/* the metric at x (the varied keys' values) for o->p's other keys; NAN
 * and the infinities as HUGE_VAL */
double optim_eval(vsx_optim *o, const double *x);

/* the largest amplitude base and the box ask for (optim.c) */
double optim_amp_needed(const vsx_params *base, const vsx_optim_axis *ax, int nax);
/* the points of the grid over nax keys (optim_search.c) */
size_t optim_grid_size(int nax);

/* ties and flat directions of r, whose x and value are set (optim_shape.c);
 * cand: the other local optima found, ncand of them */
void optim_shape(vsx_optim *o, vsx_optim_result *r, double (*cand)[VSX_OPTIM_MAX_KEYS],
		 const double *cand_value, int ncand, double scale);
/* max-norm distance of a and b in shares of the box, over the keys
 * whose bit is not in skip */
double optim_distance(const vsx_optim *o, const double *a, const double *b, unsigned skip);
/* the end of the interval of key k from x in direction dir (+1, -1)
 * where the metric stays at or below limit */
double optim_edge(vsx_optim *o, const double *x, int k, int dir, double limit);

#endif
