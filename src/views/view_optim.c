/* What the map and laws views draw of the optimiser (vsx/optim.h): the
 * optimum of the map's plane and the optimal stiffness over frequency,
 * computed by their callers before the drawing (the explorer: on a
 * worker thread). */
#include <stddef.h>

#include "vsx/slider.h"
#include "vsx/views.h"

int vsx_view_map_optimum(const vsx_params *base, const vsx_axis ax[2], vsx_metric k,
			 const atomic_int *cancel, vsx_optim_result *r, vsx_err *e)
{
	vsx_optim_axis oa[2];
	for (int i = 0; i < 2; i++)
		oa[i] = (vsx_optim_axis){ ax[i].key, ax[i].from, ax[i].to };
	return vsx_optim_once(base, oa, 2, k, cancel, r, e);
}

void vsx_view_laws_optimum_of(const vsx_param_info *stiffness, vsx_optim_axis *ax,
			      vsx_axis *over)
{
	vsx_slider s;
	vsx_slider_init(&s, stiffness);
	*ax = (vsx_optim_axis){ stiffness, s.lo, s.hi };
	const vsx_param_info *f = vsx_param_find("freq_hz");
	vsx_slider_init(&s, f);
	*over = (vsx_axis){ f, s.lo, s.hi, VSX_VIEW_LAWS_NOPT };
}

int vsx_view_laws_optimum(const vsx_params *p, const vsx_optim_axis *ax, const vsx_axis *over,
			  vsx_metric k, const atomic_int *cancel, vsx_optim_result *out,
			  vsx_err *e)
{
	vsx_optim *o = vsx_optim_alloc(p, ax, 1, k, 0, e);
	if (!o)
		return VSX_EINVAL; /* e says why */
	vsx_optim_cancel_on(o, cancel);
	int st = VSX_OK;
	for (int i = 0; i < over->n && !st; i++) {
		vsx_params q = *p;
		vsx_param_put_double(&q, over->key, vsx_axis_value(over, i));
		st = vsx_optim_run(o, &q, &out[i], e);
	}
	vsx_optim_free(o);
	return st;
}
