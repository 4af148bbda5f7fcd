#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "absint.h"
#include "power_impl.h"
#include "vsx/fft.h"
#include "vsx/power.h"

#define NMIN 64
#define NMAX 65536
#define LOC0 ABS_LOC0
#define PADDED(n) (ABS_LOC0 + (n) + ABS_PAD_AFTER + 1)

static const int TI_BASIS[4] = { Q2, T2, T0, Q0 };
static const int QI_BASIS[2] = { Q1, T1 };

static pthread_once_t init_once = PTHREAD_ONCE_INIT;

int vsx_power_n(const vsx_power *w)
{
	return w->n;
}

int vsx_power_scratch_len(const vsx_power *w)
{
	/* three padded sample arrays, a flag per sample, absint's work */
	return 3 * PADDED(w->n) + 2 * w->n + 3 + ABS_WORK(w->n);
}

/* the arrays in a scratch block */
static void layout(const vsx_power *w, double *s, double **A, double **B, double **P,
		   long long **f, double **work)
{
	*A = s + LOC0;
	*B = *A + PADDED(w->n);
	*P = *B + PADDED(w->n);
	*f = (long long *)(*P - LOC0 + PADDED(w->n));
	*work = (double *)*f + 2 * w->n + 3;
}

double vsx_power_dd(const vsx_power *w)
{
	return w->p_dd;
}

static int pow2_at_least(int v)
{
	int n = NMIN;
	while (n < v && n < NMAX)
		n *= 2;
	return n;
}

static int size_of(const vsx_traj *tr)
{
	int B = tr->nh;
	for (int np = pow2_at_least(16 * tr->nh + 256);; np *= 2) {
		vsx_fft *f = vsx_fft_init(np);
		double *q = malloc(sizeof *q * (size_t)np);
		if (!f || !q) {
			vsx_fft_destroy(f);
			free(q);
			return NMAX;
		}
		vsx_fft_synthesize(f, tr->c0, tr->nh, tr->a, tr->b, q);
		double *in = vsx_fft_input(f);
		for (int i = 0; i < np; i++)
			in[i] = sin(q[i]);
		vsx_fft_execute(f);
		double top = 0;
		for (int k = 0; k <= np / 2; k++)
			if (vsx_fft_harmonic(f, k) > top)
				top = vsx_fft_harmonic(f, k);
		int bs = 0;
		for (int k = 0; k <= np / 2; k++)
			if (vsx_fft_harmonic(f, k) > 1e-15 * top)
				bs = k;
		vsx_fft_destroy(f);
		free(q);
		if (bs < np / 4 || np >= NMAX) {
			if (bs > B)
				B = bs;
			break;
		}
	}
	/* products of two band-B signals need 4B; margin for the local
	 * polynomials of the integral */
	return pow2_at_least(6 * B + 8);
}

/* the size for tr, planned and transformed again only for a series the
 * thread did not ask about last (the explorer asks for each pane) */
int vsx_power_size(const vsx_traj *tr)
{
	static _Thread_local vsx_traj last;
	static _Thread_local int last_n;
	if (last_n && vsx_traj_same(&last, tr))
		return last_n;
	int n = size_of(tr);
	if (n < NMAX) { /* NMAX: also out of memory, asked again next time */
		last = *tr;
		last_n = n;
	}
	return n;
}

vsx_power *vsx_power_alloc(int n)
{
	vsx_power *w = calloc(1, sizeof *w);
	if (!w)
		return NULL;
	pthread_once(&init_once, absint_init);
	w->n = n;
	w->fft = vsx_fft_init(n);
	int ok = w->fft != NULL;
	for (int b = 0; b < NBASIS; b++)
		ok &= (w->x[b] = malloc(sizeof(double) * (size_t)n)) != NULL;
	for (int j = 0; j < 4; j++)
		for (int k = 0; k < 2; k++)
			ok &= (w->phi[j][k] = malloc(sizeof(double) * (size_t)(n + 1))) != NULL;
	ok &= (w->phi_dd = malloc(sizeof(double) * (size_t)(n + 1))) != NULL;
	for (int b = 0; b < NBASIS; b++)
		ok &= (w->ser[b] = malloc(sizeof(double) * (size_t)n)) != NULL;
	ok &= (w->cos_i = malloc(sizeof(double) * (size_t)(n + 1))) != NULL;
	ok &= (w->sin_i = malloc(sizeof(double) * (size_t)(n + 1))) != NULL;
	ok &= (w->dd_buf = malloc(sizeof(double) * (size_t)vsx_power_scratch_len(w))) != NULL;
	if (ok) {
		layout(w, w->dd_buf, &w->ddA, &w->ddB, &w->ddP, &w->dd_flags, &w->dd_work);
		for (int i = 0; i <= n; i++) {
			w->cos_i[i] = cos(2 * M_PI * i / n);
			w->sin_i[i] = sin(2 * M_PI * i / n);
		}
	}
	if (!ok) {
		vsx_power_free(w);
		return NULL;
	}
	return w;
}

void vsx_power_free(vsx_power *w)
{
	if (!w)
		return;
	vsx_fft_destroy(w->fft);
	for (int b = 0; b < NBASIS; b++)
		free(w->x[b]);
	for (int j = 0; j < 4; j++)
		for (int k = 0; k < 2; k++)
			free(w->phi[j][k]);
	free(w->phi_dd);
	for (int b = 0; b < NBASIS; b++)
		free(w->ser[b]);
	free(w->cos_i);
	free(w->sin_i);
	free(w->dd_buf);
	free(w);
}

static void antiderivative_of_product(vsx_power *w, const double *a, const double *b,
				      double omega, double *out)
{
	double *in = vsx_fft_input(w->fft);
	for (int i = 0; i < w->n; i++)
		in[i] = a[i] * b[i];
	vsx_fft_execute(w->fft);
	vsx_fft_antiderivative(w->fft, omega, out);
}

static double max_abs(const double *x, int n)
{
	double m = 0;
	for (int i = 0; i < n; i++)
		m = fmax(m, fabs(x[i]));
	return m;
}

/* the last harmonic + 1 of series x (nh cosine, then nh sine
 * coefficients) above tol of its largest and, with floor, above ten
 * times the largest of its top third (harmonics beyond any band N >= 6
 * B + 8 samples resolve: rounding alone), at least 1 */
static int band(const double *x, int nh, double tol, int floor)
{
	double top = 0, noise = 0;
	for (int k = 0; k < nh; k++) {
		double a = fmax(fabs(x[k]), fabs(x[nh + k]));
		top = fmax(top, a);
		if (floor && 3 * k >= 2 * nh)
			noise = fmax(noise, a);
	}
	double lim = fmax(tol * top, 10 * noise);
	for (int k = nh - 1; k > 0; k--)
		if (fabs(x[k]) > lim || fabs(x[nh + k]) > lim)
			return k + 1;
	return 1;
}

/* the basis signals' Fourier series, to the last harmonic any of them
 * has above rounding; nband: the last of q_o and tau_o above 1e-16 of
 * their largest and above their rounding (beyond, the derivatives'
 * rounding) */
static void series(vsx_power *w)
{
	int n = w->n, nh = n / 2;
	w->nser = 1;
	for (int b = 0; b < NBASIS; b++) {
		memcpy(vsx_fft_input(w->fft), w->x[b], sizeof(double) * (size_t)n);
		vsx_fft_execute(w->fft);
		vsx_fft_series(w->fft, nh, w->ser[b], w->ser[b] + nh);
		int k = band(w->ser[b], nh, 1e-17, 0);
		if (k > w->nser)
			w->nser = k;
	}
	int bq = band(w->ser[Q0], nh, 1e-16, 1), bt = band(w->ser[T0], nh, 1e-16, 1);
	w->nband = bq > bt ? bq : bt;
}

/* Symmetry of the trajectory (see absint.h): half-wave when q_o(t +
 * T/2) = -q_o(t), quarter-wave when also q_o(T/2 - t) = q_o(t). Then
 * tau_i (A) changes sign with q_o and q_i' (B) too, and A is odd, B
 * even about t = 0. */
static int symmetry(const vsx_traj *tr)
{
	if (tr->c0 != 0)
		return SYM_FULL;
	int quarter = 1;
	for (int k = 1; k <= tr->nh; k++) {
		if (k % 2 == 0 && (tr->a[k - 1] != 0 || tr->b[k - 1] != 0))
			return SYM_FULL;
		if (k % 2 == 1 && tr->a[k - 1] != 0)
			quarter = 0;
	}
	return quarter ? SYM_QUARTER : SYM_HALF;
}

void vsx_power_prepare(vsx_power *w, const vsx_traj *tr, double freq_hz, double I_o, double G)
{
	int n = w->n;
	double omega = 2 * M_PI * freq_hz;
	w->T = 1 / freq_hz;
	vsx_fft_synthesize(w->fft, tr->c0, tr->nh, tr->a, tr->b, w->x[Q0]);
	vsx_fft_derivative(w->fft, 1, omega, w->x[Q1]);
	vsx_fft_derivative(w->fft, 2, omega, w->x[Q2]);
	double *in = vsx_fft_input(w->fft);
	for (int i = 0; i < n; i++)
		w->x[T0][i] = in[i] = I_o * w->x[Q2][i] + G * sin(w->x[Q0][i]);
	vsx_fft_execute(w->fft);
	vsx_fft_derivative(w->fft, 1, omega, w->x[T1]);
	vsx_fft_derivative(w->fft, 2, omega, w->x[T2]);
	for (int j = 0; j < 4; j++)
		for (int k = 0; k < 2; k++)
			antiderivative_of_product(w, w->x[TI_BASIS[j]], w->x[QI_BASIS[k]], omega,
						  w->phi[j][k]);
	antiderivative_of_product(w, w->x[T0], w->x[Q1], omega, w->phi_dd);
	series(w);
	for (int j = 0; j < 4; j++)
		for (int l = 0; l < 2; l++)
			w->phimax[j][l] = max_abs(w->phi[j][l], n + 1);
	w->omega = omega;
	w->sym = symmetry(tr);
	int m = n / w->sym;
	for (int i = 0; i <= m && i < n; i++) {
		w->ddA[i] = w->x[T0][i];
		w->ddB[i] = w->x[Q1][i];
		w->ddP[i] = w->ddA[i] * w->ddB[i];
	}
	absint_pad(w->ddA, m, w->sym, 'A');
	absint_pad(w->ddB, m, w->sym, 'B');
	absint_pad(w->ddP, m, w->sym, 'P');
	absint_F F = { { w->phi_dd }, { 1 }, 1, max_abs(w->phi_dd, n + 1) };
	absint_series S = { { w->ser[T0] }, { w->ser[Q1] }, { 1 }, { 1 }, 1, 1, w->nser, n / 2, omega,
			    w->fft };
	w->p_dd = absint(w->ddA, w->ddB, w->ddP, m, w->sym, w->T / n, &F, &S, w->dd_flags,
			 w->dd_work) / w->T;
}

void vsx_power_model_from_params(const vsx_params *p, vsx_power_model *m)
{
	vsx_topology t = p->topology;
	m->I_i = p->input_inertia ? p->I_i : 0;
	if (t == VSX_PEA) {
		m->inv_ks = 0;
		m->k_pi = 0;
		m->k_po = p->k_p;
		return;
	}
	m->inv_ks = 1 / p->k_s;
	m->k_pi = (t == VSX_SIPEA || t == VSX_SIOPEA) ? p->k_pi : 0;
	m->k_po = (t == VSX_SOPEA || t == VSX_SIOPEA) ? p->k_po : 0;
}

static inline void coefficients(const vsx_power_model *m, double c[4], double d[2])
{
	double alpha = 1 + m->k_po * m->inv_ks;
	c[0] = m->I_i * alpha;
	c[1] = m->I_i * m->inv_ks;
	c[2] = 1 + m->k_pi * m->inv_ks;
	c[3] = m->k_po + m->k_pi * alpha;
	d[0] = alpha;
	d[1] = m->inv_ks;
}

void vsx_power_coefficients(const vsx_power_model *m, double c[4], double d[2])
{
	coefficients(m, c, d);
}

/* the samples of the factors tau_i (A) and q_i' (B), padded */
static void factors(const vsx_power *w, const double c[4], const double d[2],
		    double *restrict A, double *restrict B)
{
	const double *restrict q0 = w->x[Q0], *restrict q1 = w->x[Q1], *restrict q2 = w->x[Q2];
	const double *restrict t0 = w->x[T0], *restrict t1 = w->x[T1], *restrict t2 = w->x[T2];
	const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], d0 = d[0], d1 = d[1];
	int m = w->n / w->sym, last = w->sym == SYM_QUARTER ? m : m - 1;
	for (int i = 0; i <= last; i++) {
		A[i] = c0 * q2[i] + c1 * t2[i] + c2 * t0[i] + c3 * q0[i];
		B[i] = d0 * q1[i] + d1 * t1[i];
	}
	absint_pad(A, m, w->sym, 'A');
	absint_pad(B, m, w->sym, 'B');
}

/* P = A B at the samples, padded */
static void product(const vsx_power *w, const double *restrict A, const double *restrict B,
		    double *restrict P)
{
	int m = w->n / w->sym, last = w->sym == SYM_QUARTER ? m : m - 1;
	for (int i = 0; i <= last; i++)
		P[i] = A[i] * B[i];
	absint_pad(P, m, w->sym, 'P');
}

static void weights(const vsx_power *w, const double c[4], const double d[2], absint_F *F,
		    absint_series *S)
{
	F->nphi = 8;
	F->scale = 0;
	for (int j = 0; j < 4; j++)
		for (int k = 0; k < 2; k++) {
			F->phi[2 * j + k] = w->phi[j][k];
			F->wt[2 * j + k] = c[j] * d[k];
			F->scale += fabs(c[j] * d[k]) * w->phimax[j][k];
		}
	*S = (absint_series){ .na = 4, .nb = 2, .nh = w->nser, .stride = w->n / 2, .omega = w->omega,
			      .fft = w->fft };
	for (int j = 0; j < 4; j++) {
		S->a[j] = w->ser[TI_BASIS[j]];
		S->wa[j] = c[j];
	}
	for (int k = 0; k < 2; k++) {
		S->b[k] = w->ser[QI_BASIS[k]];
		S->wb[k] = d[k];
	}
}

/* absint over the samples of one point */
static double avg_one(const vsx_power *w, const double c[4], const double d[2], double *scratch)
{
	double *A, *B, *P, *work;
	long long *f;
	absint_F F;
	absint_series S;
	layout(w, scratch, &A, &B, &P, &f, &work);
	factors(w, c, d, A, B);
	product(w, A, B, P);
	weights(w, c, d, &F, &S);
	return absint(A, B, P, w->n / w->sym, w->sym, w->T / w->n, &F, &S, f, work) / w->T;
}

void vsx_power_avg_many(const vsx_power *w, const vsx_power_model *m, int count,
			double *scratch, double *out)
{
	int lanes = w->sym == SYM_QUARTER && w->n / w->sym >= ABS_NLOC;
	for (int k0 = 0; k0 < count; k0 += POWER_LANES) {
		double cd[6 * POWER_LANES], c[4], d[2], v[POWER_LANES];
		int nk = count - k0 < POWER_LANES ? count - k0 : POWER_LANES;
		uint64_t done = 0;
		/* up to the widest vector's multiple: the lanes past nk copy a point */
		for (int l = 0; l < (nk + POWER_WIDEST - 1) / POWER_WIDEST * POWER_WIDEST; l++) {
			double *x = cd + l;
			coefficients(&m[k0 + (l < nk ? l : 0)], c, d);
			x[0] = c[0];
			x[POWER_LANES] = c[1];
			x[2 * POWER_LANES] = c[2];
			x[3 * POWER_LANES] = c[3];
			x[4 * POWER_LANES] = d[0];
			x[5 * POWER_LANES] = d[1];
		}
		if (lanes)
			done = power_lanes(w, cd, nk, v);
		for (int l = 0; l < nk; l++) {
			if (done >> l & 1) {
				out[k0 + l] = v[l];
				continue;
			}
			for (int j = 0; j < 6; j++)
				*(j < 4 ? &c[j] : &d[j - 4]) = cd[j * POWER_LANES + l];
			out[k0 + l] = avg_one(w, c, d, scratch);
		}
	}
}

double vsx_power_avg(const vsx_power *w, const vsx_power_model *m, double *scratch)
{
	double v;
	vsx_power_avg_many(w, m, 1, scratch, &v);
	return v;
}

void vsx_power_eval(const vsx_power *w, const vsx_power_model *m, double *scratch,
		    vsx_power_result *r)
{
	r->p_avg = vsx_power_avg(w, m, scratch);
	double *A, *B, *P, *work;
	long long *f;
	double c[4], d[2];
	vsx_power_coefficients(m, c, d);
	layout(w, scratch, &A, &B, &P, &f, &work);
	factors(w, c, d, A, B);
	product(w, A, B, P);
	r->p_peak = absint_peak(P, w->n / w->sym);
	r->e_cycle = r->p_avg * w->T;
	r->p_dd = w->p_dd;
}

int vsx_power_compute(const vsx_params *p, vsx_power_result *r, vsx_err *e)
{
	vsx_traj *tr;
	int st = vsx_traj_alloc(p, &tr, e);
	if (st)
		return st;
	vsx_power *w = vsx_power_alloc(vsx_power_size(tr));
	double *scratch = w ? malloc(sizeof(double) * (size_t)vsx_power_scratch_len(w)) : NULL;
	if (!scratch) {
		vsx_power_free(w);
		vsx_traj_free(tr);
		return vsx_err_set(e, VSX_ENOMEM, "out of memory");
	}
	double G = p->gravity ? p->m_o * p->g * p->l : 0;
	vsx_power_prepare(w, tr, p->freq_hz, p->I_o, G);
	vsx_power_model m;
	vsx_power_model_from_params(p, &m);
	vsx_power_eval(w, &m, scratch, r);
	r->harmonics = tr->nh;
	free(scratch);
	vsx_power_free(w);
	vsx_traj_free(tr);
	return VSX_OK;
}

static void harmonics(vsx_fft *f, const double *x, int n, int nh, double *out, double scale)
{
	double *in = vsx_fft_input(f);
	memcpy(in, x, sizeof(double) * (size_t)n);
	vsx_fft_execute(f);
	for (int k = 0; k < nh; k++)
		out[k] = scale * (k ? 2 : 1) * vsx_fft_harmonic(f, k);
}

int vsx_power_spectrum(const vsx_params *p, int nh, double *q_deg, double *tau_o, double *tau_i,
		       vsx_err *e)
{
	vsx_traj *tr;
	int st = vsx_traj_alloc(p, &tr, e);
	vsx_power *w = st ? NULL : vsx_power_alloc(vsx_power_size(tr));
	double *ti = w ? malloc(sizeof(double) * (size_t)w->n) : NULL;
	if (!ti) {
		vsx_power_free(w);
		vsx_traj_free(tr);
		return st ? -st : -vsx_err_set(e, VSX_ENOMEM, "out of memory");
	}
	vsx_power_prepare(w, tr, p->freq_hz, p->I_o, p->gravity ? p->m_o * p->g * p->l : 0);
	vsx_power_model m;
	double c[4], d[2];
	vsx_power_model_from_params(p, &m);
	vsx_power_coefficients(&m, c, d);
	for (int i = 0; i < w->n; i++)
		ti[i] = c[0] * w->x[Q2][i] + c[1] * w->x[T2][i] + c[2] * w->x[T0][i] +
			c[3] * w->x[Q0][i];
	if (nh > w->n / 2)
		nh = w->n / 2;
	harmonics(w->fft, w->x[Q0], w->n, nh, q_deg, 180 / M_PI);
	harmonics(w->fft, w->x[T0], w->n, nh, tau_o, 1);
	harmonics(w->fft, ti, w->n, nh, tau_i, 1);
	free(ti);
	vsx_power_free(w);
	vsx_traj_free(tr);
	return nh;
}
