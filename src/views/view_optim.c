/* What the map and laws views draw of the optimiser (vsx/optim.h): the
 * optimum of the map's plane and the optimal stiffness over frequency,
 * computed by their callers before the drawing (the explorer: on a
 * worker thread). */
#include <stddef.h>
#include <string.h>

#include "vsx/slider.h"
#include "vsx/views.h"

int vsx_view_map_optimum_request(const vsx_params *p, const vsx_params *base,
				 const vsx_axis ax[2], vsx_params *q, vsx_optim_axis oa[2])
{
	*q = *base;
	int n = 0;
	for (int i = 0; i < 2; i++)
		if (strcmp(ax[i].key->name, "freq_hz"))
			oa[n++] = (vsx_optim_axis){ ax[i].key, ax[i].from, ax[i].to };
		else
			q->freq_hz = p->freq_hz;
	return n;
}

/* the result over the request's axes as one over the plane's two, the
 * frequency the request's where it was held */
static void place(const vsx_params *q, const vsx_axis ax[2], int nax, vsx_optim_result *r)
{
	if (nax == 2)
		return;
	int s = strcmp(ax[0].key->name, "freq_hz") ? 0 : 1, f = 1 - s;
	double fr = q->freq_hz;
	r->nkeys = 2;
	r->x[s] = r->x[0];
	r->x[f] = fr;
	for (int t = 0; t < r->nties && t < VSX_OPTIM_MAX_TIES; t++) {
		r->tie[t][s] = r->tie[t][0];
		r->tie[t][f] = fr;
	}
	r->flat_lo[s] = r->flat_lo[0];
	r->flat_hi[s] = r->flat_hi[0];
	r->flat_lo[f] = r->flat_hi[f] = fr;
	r->band_lo[s] = r->band_lo[0];
	r->band_hi[s] = r->band_hi[0];
	r->band_lo[f] = r->band_hi[f] = fr;
	r->flat = (r->flat & 1u) << s;
	r->at_bound = (r->at_bound & 1u) << s;
}

void vsx_view_map_optimum_place(const vsx_params *q, const vsx_axis ax[2],
				const vsx_optim_result *r, vsx_optim_result *out)
{
	*out = *r;
	place(q, ax, r->nkeys, out);
}

int vsx_view_map_optimum(const vsx_params *p, const vsx_params *base, const vsx_axis ax[2],
			 vsx_metric k, const atomic_int *cancel, vsx_optim_result *r, vsx_err *e)
{
	vsx_params q;
	vsx_optim_axis oa[2];
	int n = vsx_view_map_optimum_request(p, base, ax, &q, oa);
	int st = vsx_optim_once(&q, oa, n, k, cancel, r, e);
	if (st == VSX_OK)
		place(&q, ax, n, r);
	return st;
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
