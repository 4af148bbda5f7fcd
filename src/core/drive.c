#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "absint.h"
#include "drive_impl.h"
#include "power_impl.h"
#include "vsx/drive.h"

static double sgn(double x)
{
	return (x > 0) - (x < 0);
}

int vsx_drive_scratch_len(const vsx_power *w)
{
	int a = dsig_scratch_len(w), b = drive_lanes_scratch_len(w);
	return a > b ? a : b;
}

/* q_o(t + T/2) = -q_o(t): so are tau_i, q_i' and tau_a, and every
 * product and peak of the drive repeats over the second half */
static int half_wave(const vsx_power *w)
{
	return w->sym != SYM_FULL;
}

void vsx_drive_from_params(const vsx_params *p, vsx_drive *d)
{
	d->n = p->gear_ratio;
	d->eta = p->eta_gear;
	d->k_t = p->k_t;
	d->R = p->R_a;
	d->regen = p->regen;
	d->tau_fric = p->tau_fric;
	d->d_fric = p->d_fric;
	d->tau_m_max = p->tau_m_max;
	d->w_m_max = p->w_m_max;
	d->u_max = p->u_max;
}

static double elec(const vsx_drive *dr, const dsums *r, double T)
{
	return (r->pe_pos + dr->regen * r->pe_neg) / T;
}

void drive_results(const vsx_drive *dr, const dsums *t, double T, int peaks, vsx_drive_result *r)
{
	double kn = dr->k_t * dr->n;
	r->p_pos = t->ppos / T;
	r->p_elec = elec(dr, t, T);
	r->p_joule = dr->R * t->g2ta2 / (kn * kn) / T;
	r->tau_rms = sqrt(t->ta2 / T);
	r->tau_peak = t->tau_peak;
	r->qd_peak = t->qd_peak;
	r->i_rms = sqrt(t->g2ta2 / T) / kn;
	r->i_peak = t->itau_peak / kn;
	r->u_peak = t->u_peak;
	r->tau_m_peak = t->itau_peak / dr->n;
	r->w_m_peak = dr->n * t->qd_peak;
	int any = dr->tau_m_max > 0 || dr->w_m_max > 0 || dr->u_max > 0;
	int ok = !(dr->tau_m_max > 0 && r->tau_m_peak > dr->tau_m_max) &&
		 !(dr->w_m_max > 0 && r->w_m_peak > dr->w_m_max) &&
		 !(dr->u_max > 0 && r->u_peak > dr->u_max);
	r->ok = !peaks ? NAN : any ? ok : NAN;
	if (!peaks)
		r->tau_peak = r->qd_peak = r->i_peak = r->u_peak = r->tau_m_peak = r->w_m_peak = NAN;
	r->p_dd_elec = NAN;
}

static void eval_model(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr, int peaks,
		       double *scratch, vsx_drive_result *r)
{
	double c[4], d[2];
	dsums t;
	dmodel md;
	dmodel_init(&md, dr);
	vsx_power_coefficients(m, c, d);
	dsweep_point(w, &md, c, d, peaks, half_wave(w), scratch, &t);
	drive_results(dr, &t, w->T, peaks, r);
}

void vsx_drive_eval_model(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr,
			  double *scratch, vsx_drive_result *r)
{
	eval_model(w, m, dr, 1, scratch, r);
}

void vsx_drive_eval_means(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr,
			  double *scratch, vsx_drive_result *r)
{
	eval_model(w, m, dr, 0, scratch, r);
}

void vsx_drive_eval_means_many(const vsx_power *w, const vsx_power_model *m, int count,
			       const vsx_drive *dr, double *scratch, vsx_drive_result *r)
{
	dmodel md;
	dmodel_init(&md, dr);
	for (int i0 = 0; i0 < count; i0 += DRIVE_LANES) {
		int n = count - i0 < DRIVE_LANES ? count - i0 : DRIVE_LANES;
		double cd[6 * DRIVE_LANES];
		for (int l = 0; l < DRIVE_LANES; l++) {
			double c[4], d[2];
			vsx_power_coefficients(&m[i0 + (l < n ? l : n - 1)], c, d);
			for (int k = 0; k < 4; k++)
				cd[k * DRIVE_LANES + l] = c[k];
			for (int k = 0; k < 2; k++)
				cd[(4 + k) * DRIVE_LANES + l] = d[k];
		}
		if (drive_lanes(w, &md, cd, n, half_wave(w), scratch, r + i0))
			for (int l = 0; l < n; l++)
				eval_model(w, &m[i0 + l], dr, 0, scratch, &r[i0 + l]);
	}
}

void vsx_drive_direct(const vsx_power_model *m, vsx_power_model *dd)
{
	dd->I_i = m->I_i;
	dd->inv_ks = dd->k_pi = dd->k_po = 0;
}

void vsx_drive_eval(const vsx_power *w, const vsx_power_model *m, const vsx_drive *dr,
		    double *scratch, vsx_drive_result *r)
{
	vsx_drive_result rd;
	vsx_power_model dd;
	vsx_drive_eval_model(w, m, dr, scratch, r);
	vsx_drive_direct(m, &dd);
	vsx_drive_eval_model(w, &dd, dr, scratch, &rd);
	r->p_dd_elec = rd.p_elec;
}

static void points(const dsig *s, const vsx_drive *dr, int npts, vsx_drive_point *out)
{
	for (int j = 0; j < npts; j++) {
		double t = (double)j * s->n / npts, tau[3], v[3];
		dsig_at(s, t, 0, tau, v);
		double ta = tau[0] + dr->tau_fric * sgn(v[0]) + dr->d_fric * v[0];
		double g = ta * v[0] >= 0 ? 1 / dr->eta : dr->eta;
		vsx_drive_point *o = &out[j];
		o->t = t * s->h;
		o->qd = v[0];
		o->tau_a = ta;
		o->w_m = dr->n * v[0];
		o->tau_m = g * ta / dr->n;
		o->i = o->tau_m / dr->k_t;
		o->u = dr->R * o->i + dr->k_t * o->w_m;
		o->p_e = o->u * o->i;
	}
}

/* the trajectory's prepared power workspace and a scratch for it */
static int prepared(const vsx_params *p, vsx_traj **tr, vsx_power **w, double **scratch,
		    vsx_err *e)
{
	*w = NULL;
	*scratch = NULL;
	int st = vsx_traj_alloc(p, tr, e);
	if (st)
		return st;
	*w = vsx_power_alloc(vsx_power_size(*tr));
	int len = *w ? vsx_drive_scratch_len(*w) : 0;
	if (*w && vsx_power_scratch_len(*w) > len)
		len = vsx_power_scratch_len(*w);
	*scratch = *w ? malloc(sizeof(double) * (size_t)len) : NULL;
	if (!*scratch) {
		vsx_power_free(*w);
		vsx_traj_free(*tr);
		return vsx_err_set(e, VSX_ENOMEM, "out of memory");
	}
	vsx_power_prepare(*w, *tr, p->freq_hz, p->I_o, p->gravity ? p->m_o * p->g * p->l : 0);
	return VSX_OK;
}

int vsx_drive_trajectory(const vsx_params *p, int npts, vsx_drive_point *spring,
			 vsx_drive_point *direct, vsx_err *e)
{
	vsx_traj *tr;
	vsx_power *w;
	double *scratch, c[4], d[2];
	if (npts < 1)
		return vsx_err_set(e, VSX_EINVAL, "at least one point");
	int st = prepared(p, &tr, &w, &scratch, e);
	if (st)
		return st;
	vsx_power_model m;
	vsx_drive dr;
	dmodel md;
	dsig s;
	vsx_power_model_from_params(p, &m);
	vsx_drive_from_params(p, &dr);
	dmodel_init(&md, &dr);
	vsx_power_coefficients(&m, c, d);
	dsig_init(&s, w, c, d, md.var, md.motoring, dr.d_fric, dr.tau_fric != 0, 0, scratch);
	points(&s, &dr, npts, spring);
	if (direct) {
		vsx_power_model dd;
		vsx_drive_direct(&m, &dd);
		vsx_power_coefficients(&dd, c, d);
		dsig_init(&s, w, c, d, md.var, md.motoring, dr.d_fric, dr.tau_fric != 0, 0,
			  scratch);
		points(&s, &dr, npts, direct);
	}
	free(scratch);
	vsx_power_free(w);
	vsx_traj_free(tr);
	return VSX_OK;
}

int vsx_drive_compute(const vsx_params *p, vsx_power_result *pr, vsx_drive_result *r,
		      vsx_err *e)
{
	vsx_traj *tr;
	vsx_power *w;
	double *scratch;
	int st = prepared(p, &tr, &w, &scratch, e);
	if (st)
		return st;
	vsx_power_model m;
	vsx_drive d;
	vsx_power_model_from_params(p, &m);
	vsx_drive_from_params(p, &d);
	if (pr) {
		vsx_power_eval(w, &m, scratch, pr);
		pr->harmonics = tr->nh;
	}
	vsx_drive_eval(w, &m, &d, scratch, r);
	free(scratch);
	vsx_power_free(w);
	vsx_traj_free(tr);
	return VSX_OK;
}
