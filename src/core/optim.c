/* The optimiser's workspace, its ranges, and the metric at a point. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "optim_impl.h"
#include "vsx/num.h"

int vsx_optim_axis_parse(const char *spec, vsx_optim_axis *a, vsx_err *e)
{
	char buf[256], *f[4];
	int nf = vsx_axis_fields(spec, buf, sizeof buf, f, 3), st;
	if (nf < 0)
		return vsx_err_set(e, VSX_EINVAL, "range too long: '%.40s...'", spec);
	if (nf != 3)
		return vsx_err_set(e, VSX_EINVAL, "a range is KEY:FROM:TO, got '%s'", spec);
	if ((st = vsx_axis_key(f[0], "", &a->key, e)))
		return st;
	if (vsx_parse_double(f[1], &a->lo) || vsx_parse_double(f[2], &a->hi))
		return vsx_err_set(e, VSX_EINVAL, "%s: FROM and TO must be finite numbers, got '%s'",
				   f[0], spec);
	if (!(a->lo < a->hi))
		return vsx_err_set(e, VSX_EINVAL, "%s: FROM must be below TO, got '%s'", f[0], spec);
	return VSX_OK;
}

int vsx_optim_check(const vsx_params *base, const vsx_optim_axis *ax, int nax, vsx_err *e)
{
	if (nax < 1 || nax > VSX_OPTIM_MAX_KEYS)
		return vsx_err_set(e, VSX_ELIMIT, "one to %d keys can be varied, got %d",
				   VSX_OPTIM_MAX_KEYS, nax);
	for (int i = 0; i < nax; i++) {
		const vsx_param_info *pi = ax[i].key;
		char why[64];
		for (int j = 0; j < i; j++)
			if (ax[j].key == pi)
				return vsx_err_set(e, VSX_EINVAL, "%s varied twice", pi->name);
		if (!(pi->flags & VSX_PF_MAPPABLE) || !(ax[i].lo < ax[i].hi))
			return vsx_err_set(e, VSX_EINVAL, "%s: not a range of a mappable key", pi->name);
		if (vsx_param_unused_why(base, pi, why, sizeof why))
			return vsx_err_set(e, VSX_EINVAL, "%s has no effect %s", pi->name, why);
		vsx_params tmp = *base;
		vsx_err ve;
		if (vsx_param_set_double(&tmp, pi, ax[i].lo, &ve) ||
		    vsx_param_set_double(&tmp, pi, ax[i].hi, &ve))
			return vsx_err_set(e, VSX_ERANGE, "%s", ve.msg);
	}
	return VSX_OK;
}

static int is_amp(const vsx_param_info *pi)
{
	return !strcmp(pi->name, "amp_deg");
}

double optim_amp_needed(const vsx_params *base, const vsx_optim_axis *ax, int nax)
{
	double a = base->amp_deg;
	for (int k = 0; k < nax; k++)
		if (is_amp(ax[k].key))
			a = fmax(a, ax[k].hi);
	return a;
}

vsx_optim *vsx_optim_alloc(const vsx_params *base, const vsx_optim_axis *ax, int nax,
			   vsx_metric metric, double amp_max, vsx_err *e)
{
	if (vsx_optim_check(base, ax, nax, e))
		return NULL;
	if ((int)metric < 0 || metric >= VSX_NMET) {
		vsx_err_set(e, VSX_EINVAL, "no such metric");
		return NULL;
	}
	vsx_optim *o = calloc(1, sizeof *o);
	if (!o || !(o->traj = malloc(sizeof *o->traj))) {
		free(o);
		vsx_err_set(e, VSX_ENOMEM, "out of memory");
		return NULL;
	}
	o->nax = nax;
	memcpy(o->ax, ax, sizeof ax[0] * (size_t)nax);
	o->metric = metric;
	o->sine = base->trajectory == VSX_TRAJ_SINE;
	vsx_params big = *base;
	big.amp_deg = o->amp_cap = fmax(optim_amp_needed(base, ax, nax), amp_max);
	if (vsx_traj_init(o->traj, &big, e)) {
		vsx_optim_free(o);
		return NULL;
	}
	o->w = vsx_power_alloc(vsx_power_size(o->traj));
	o->ngrid = optim_grid_size(nax);
	o->scratch = o->w ? malloc(sizeof(double) * (size_t)vsx_metric_scratch_len(o->w)) : NULL;
	o->grid = malloc(sizeof(double) * o->ngrid);
	if (!o->scratch || !o->grid) {
		vsx_optim_free(o);
		vsx_err_set(e, VSX_ENOMEM, "out of memory");
		return NULL;
	}
	o->at_freq = NAN;
	return o;
}

void vsx_optim_free(vsx_optim *o)
{
	if (!o)
		return;
	vsx_power_free(o->w);
	free(o->scratch);
	free(o->grid);
	free(o->traj);
	free(o);
}

void vsx_optim_cancel_on(vsx_optim *o, const atomic_int *flag)
{
	o->cancel = flag;
}

int vsx_optim_once(const vsx_params *base, const vsx_optim_axis *ax, int nax, vsx_metric metric,
		   const atomic_int *cancel, vsx_optim_result *r, vsx_err *e)
{
	vsx_optim *o = vsx_optim_alloc(base, ax, nax, metric, 0, e);
	if (!o)
		return VSX_EINVAL; /* e says why */
	vsx_optim_cancel_on(o, cancel);
	int st = vsx_optim_run(o, base, r, e);
	vsx_optim_free(o);
	return st;
}

double optim_eval(vsx_optim *o, const double *x)
{
	if (optim_cancelled(o))
		return HUGE_VAL;
	vsx_params *p = &o->p;
	for (int k = 0; k < o->nax; k++)
		vsx_param_put_double(p, o->ax[k].key, x[k]);
	double G = p->gravity ? p->m_o * p->g * p->l : 0;
	if (!(p->freq_hz == o->at_freq && (!o->sine || p->amp_deg == o->at_amp) &&
	      p->I_o == o->at_Io && G == o->at_G)) {
		if (o->sine)
			vsx_traj_init(o->traj, p, NULL); /* a sine: cannot fail */
		vsx_power_prepare(o->w, o->traj, p->freq_hz, p->I_o, G);
		o->at_freq = p->freq_hz;
		o->at_amp = p->amp_deg;
		o->at_Io = p->I_o;
		o->at_G = G;
	}
	vsx_power_model m;
	vsx_drive d;
	vsx_power_model_from_params(p, &m);
	vsx_drive_from_params(p, &d);
	double v = vsx_metric_value(o->metric, o->w, &m, &d, o->scratch);
	o->evals++;
	return isfinite(v) ? v : HUGE_VAL;
}
