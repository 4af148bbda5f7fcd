#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/fft.h"
#include "vsx/power.h"

#define NMIN 64
#define NLOC 8     /* samples in a local polynomial */
#define LOC0 3     /* samples before the segment start */
#define NMAX 65536

enum { Q0, Q1, Q2, T0, T1, T2, NBASIS };
/* tau_i = cq2 q'' + ct2 tau'' + ct0 tau + cq0 q ; q_i' = dq1 q' + dt1 tau' */
static const int TI_BASIS[4] = { Q2, T2, T0, Q0 };
static const int QI_BASIS[2] = { Q1, T1 };

static void build_L(void);
static pthread_once_t Lonce = PTHREAD_ONCE_INIT;

struct vsx_power {
	int n;
	double T;
	vsx_fft *fft;
	double *x[NBASIS];  /* n samples each */
	double *phi[4][2];  /* antiderivative of TI_BASIS[j] * QI_BASIS[k], n+1 */
	double *phi_dd;     /* antiderivative of tau_o q_o' */
	double *pdd_buf;    /* tau_o q_o' samples, padded */
	double *pdd;
	long long *pdd_flags;
	double p_dd;
	int sym;            /* SYM_* of the prepared trajectory */
};

int vsx_power_n(const vsx_power *w)
{
	return w->n;
}

int vsx_power_scratch_len(const vsx_power *w)
{
	/* padded samples, then one flag byte per sample */
	return LOC0 + w->n + NLOC + w->n + 1;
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

int vsx_power_size(const vsx_traj *tr)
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
	return pow2_at_least(4 * B + 4);
}

vsx_power *vsx_power_alloc(int n)
{
	vsx_power *w = calloc(1, sizeof *w);
	if (!w)
		return NULL;
	pthread_once(&Lonce, build_L);
	w->n = n;
	w->fft = vsx_fft_init(n);
	int ok = w->fft != NULL;
	for (int b = 0; b < NBASIS; b++)
		ok &= (w->x[b] = malloc(sizeof(double) * (size_t)n)) != NULL;
	for (int j = 0; j < 4; j++)
		for (int k = 0; k < 2; k++)
			ok &= (w->phi[j][k] = malloc(sizeof(double) * (size_t)(n + 1))) != NULL;
	ok &= (w->phi_dd = malloc(sizeof(double) * (size_t)(n + 1))) != NULL;
	ok &= (w->pdd_buf = malloc(sizeof(double) * (size_t)vsx_power_scratch_len(w))) != NULL;
	if (ok) {
		w->pdd = w->pdd_buf + LOC0;
		w->pdd_flags = (long long *)(w->pdd + n + NLOC);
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
	free(w->pdd_buf);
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

/* Integral of |P| over the period from samples P and the exact
 * antiderivative F at the samples: the sum of |F(z_k+1) - F(z_k)| over
 * the runs between the zero crossings z_k of P. Near a crossing P is
 * the degree-7 polynomial through the 8 neighbouring samples; its root
 * and its integral from the sample before give z_k and F(z_k). A dip
 * through zero between two samples is found the same way. */
typedef struct {
	const double *phi[8];
	double wt[8];
	int nphi;
} antider;

static double F_at(const antider *A, int i)
{
	double s = 0;
	for (int m = 0; m < A->nphi; m++)
		s += A->wt[m] * A->phi[m][i];
	return s;
}

/* monomial coefficients of the interpolant through nodes u = -3..4:
 * c = L y, L = inverse Vandermonde, built once */
static double Lmat[NLOC][NLOC];

static void build_L(void)
{
	/* Lagrange basis polynomials expanded: l_j(u) = prod (u - u_m)/(u_j - u_m) */
	for (int j = 0; j < NLOC; j++) {
		double c[NLOC] = { 1 };
		int deg = 0;
		double den = 1;
		for (int m = 0; m < NLOC; m++) {
			if (m == j)
				continue;
			double um = m - LOC0;
			for (int k = deg + 1; k > 0; k--)
				c[k] = c[k - 1] - um * c[k];
			c[0] = -um * c[0];
			deg++;
			den *= (double)(j - m);
		}
		for (int k = 0; k < NLOC; k++)
			Lmat[k][j] = c[k] / den;
	}
}

/* P is padded: P[-LOC0 .. n + NLOC - LOC0] hold the periodic samples */
static void local_poly(const double *P, int i, double c[NLOC])
{
	const double *y = P + i - LOC0;
	for (int k = 0; k < NLOC; k++) {
		double s = 0;
		for (int j = 0; j < NLOC; j++)
			s += Lmat[k][j] * y[j];
		c[k] = s;
	}
}

static double poly_val(const double c[NLOC], double u)
{
	double v = c[NLOC - 1];
	for (int k = NLOC - 2; k >= 0; k--)
		v = v * u + c[k];
	return v;
}

static double poly_der(const double c[NLOC], double u)
{
	double v = (NLOC - 1) * c[NLOC - 1];
	for (int k = NLOC - 2; k >= 1; k--)
		v = v * u + k * c[k];
	return v;
}

static double poly_int(const double c[NLOC], double u)
{
	double v = c[NLOC - 1] / NLOC;
	for (int k = NLOC - 2; k >= 0; k--)
		v = v * u + c[k] / (k + 1);
	return v * u;
}

/* root of the local polynomial in [lo, hi], where it changes sign */
static double bracketed_root(const double c[NLOC], double lo, double hi)
{
	double flo = poly_val(c, lo), fhi = poly_val(c, hi);
	double u = lo - flo * (hi - lo) / (fhi - flo);
	for (int it = 0; it < 100; it++) {
		double f = poly_val(c, u);
		if (f == 0)
			return u;
		if ((f < 0) == (flo < 0))
			lo = u, flo = f;
		else
			hi = u;
		double d = poly_der(c, u);
		double un = d != 0 ? u - f / d : 0.5 * (lo + hi);
		if (!(un > lo && un < hi))
			un = 0.5 * (lo + hi);
		if (fabs(un - u) <= 1e-13)
			return un;
		u = un;
	}
	return u;
}

/* Extremum of the local polynomial in (-1, 1) nearest 0 via Newton on
 * the derivative; the dip [r1, r2] where it has the opposite sign. */
static int dip(const double c[NLOC], double *r1, double *r2)
{
	double u = 0;
	for (int it = 0; it < 50; it++) {
		double d1 = poly_der(c, u);
		double h = 1e-4, d2 = (poly_der(c, u + h) - poly_der(c, u - h)) / (2 * h);
		if (d2 == 0)
			return 0;
		double un = u - d1 / d2;
		if (!(un > -1 && un < 1))
			return 0;
		if (fabs(un - u) < 1e-14) {
			u = un;
			break;
		}
		u = un;
	}
	double fm = poly_val(c, u), f0 = c[0];
	if ((fm < 0) == (f0 < 0))
		return 0;
	if ((poly_val(c, -1) < 0) == (fm < 0) || (poly_val(c, 1) < 0) == (fm < 0))
		return 0;
	*r1 = bracketed_root(c, -1, u);
	*r2 = bracketed_root(c, u, 1);
	return 1;
}

/* Symmetry of P over the period, from the trajectory: a half-wave
 * symmetric q_o (q_o(t + T/2) = -q_o(t)) makes P of period T/2; if
 * also q_o(T/2 - t) = q_o(t), P is odd about 0 and T/4. Then a half or
 * a quarter of the period carries the whole integral. */
enum { SYM_FULL = 1, SYM_HALF = 2, SYM_QUARTER = 4 };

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

/* m = n / sym segments; pad P[-LOC0 ..] and P[m ..] for local_poly and
 * the neighbour tests: periodic over m, or odd reflections (quarter) */
static void pad(double *P, int m, int sym)
{
	for (int k = 1; k <= LOC0; k++)
		P[-k] = sym == SYM_QUARTER ? -P[k] : P[m - k];
	for (int k = sym == SYM_QUARTER ? 1 : 0; k <= NLOC - LOC0; k++)
		P[m + k] = sym == SYM_QUARTER ? -P[m - k] : P[k];
}

/* per sample: bit 0, P changes sign before the next sample; bit 1, a
 * local minimum of |P| whose parabola reaches below half of it.
 * Written branch-free in 64-bit lanes so that it vectorises. */
static void flags(const double *restrict P, int n, long long *restrict f)
{
	for (int i = 0; i < n; i++) {
		double a = P[i - 1], b = P[i], c = P[i + 1];
		double aa = fabs(a), ab = fabs(b), ac = fabs(c);
		long long sa = a < 0, sb = b < 0, sc = c < 0;
		long long cross = sb ^ sc;
		long long same = (sa ^ sb) | cross;
		long long lmin = (ab < aa) & (ab <= ac);
		long long deep = (ac - aa) * (ac - aa) > 4 * ab * (aa + ac - 2 * ab);
		f[i] = cross | ((lmin & deep & (same ^ 1)) << 1);
	}
}

/* P padded as for local_poly, m segments of width h; f: scratch of m
 * flags. Full and half: periodic over the m segments; quarter: runs
 * from 0 to m, both ends zeros of P. */
static double abs_integral(const double *P, int m, int sym, double h, const antider *A,
			   long long *f)
{
	double Fend = F_at(A, m);
	double Ffirst = 0, Fprev = 0, total = 0, dips = 0;
	double c[NLOC];
	int found = 0;
	flags(P, m, f);
	for (int i = 0; i < m; i++) {
		if (!f[i])
			continue;
		local_poly(P, i, c);
		if (f[i] & 1) {
			double u = bracketed_root(c, 0, 1);
			double Fz = F_at(A, i) + h * poly_int(c, u);
			if (found)
				total += fabs(Fz - Fprev);
			else
				Ffirst = Fz;
			Fprev = Fz;
			found++;
		} else {
			double r1, r2;
			if (dip(c, &r1, &r2))
				dips += 2 * fabs(h * (poly_int(c, r2) - poly_int(c, r1)));
		}
	}
	if (sym == SYM_QUARTER)
		total = found ? total + fabs(Ffirst) + fabs(Fend - Fprev) : fabs(Fend);
	else
		total = found ? total + fabs(Fend - Fprev + Ffirst) : fabs(Fend);
	return sym * (total + dips);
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
	for (int i = 0; i < n; i++)
		w->pdd[i] = w->x[T0][i] * w->x[Q1][i];
	w->sym = symmetry(tr);
	pad(w->pdd, n / w->sym, w->sym);
	antider A = { { w->phi_dd }, { 1 }, 1 };
	w->p_dd = abs_integral(w->pdd, n / w->sym, w->sym, w->T / n, &A, w->pdd_flags) / w->T;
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

static void coefficients(const vsx_power_model *m, double c[4], double d[2])
{
	double alpha = 1 + m->k_po * m->inv_ks;
	c[0] = m->I_i * alpha;
	c[1] = m->I_i * m->inv_ks;
	c[2] = 1 + m->k_pi * m->inv_ks;
	c[3] = m->k_po + m->k_pi * alpha;
	d[0] = alpha;
	d[1] = m->inv_ks;
}

static void samples(const vsx_power *w, const double c[4], const double d[2],
		    double *restrict P)
{
	const double *restrict q0 = w->x[Q0], *restrict q1 = w->x[Q1], *restrict q2 = w->x[Q2];
	const double *restrict t0 = w->x[T0], *restrict t1 = w->x[T1], *restrict t2 = w->x[T2];
	const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], d0 = d[0], d1 = d[1];
	int m = w->n / w->sym, last = w->sym == SYM_QUARTER ? m : m - 1;
	for (int i = 0; i <= last; i++)
		P[i] = (c0 * q2[i] + c1 * t2[i] + c2 * t0[i] + c3 * q0[i]) * (d0 * q1[i] + d1 * t1[i]);
	pad(P, m, w->sym);
}

static void weights(const vsx_power *w, const double c[4], const double d[2], antider *A)
{
	A->nphi = 8;
	for (int j = 0; j < 4; j++)
		for (int k = 0; k < 2; k++) {
			A->phi[2 * j + k] = w->phi[j][k];
			A->wt[2 * j + k] = c[j] * d[k];
		}
}

double vsx_power_avg(const vsx_power *w, const vsx_power_model *m, double *scratch)
{
	double c[4], d[2];
	antider A;
	coefficients(m, c, d);
	double *P = scratch + LOC0;
	samples(w, c, d, P);
	weights(w, c, d, &A);
	return abs_integral(P, w->n / w->sym, w->sym, w->T / w->n, &A,
			    (long long *)(P + w->n + NLOC)) / w->T;
}

/* |P| at its largest sample, refined on the parabola through the
 * neighbours (P padded) */
static double peak(const double *P, int m)
{
	int im = 0;
	for (int i = 1; i <= m; i++)
		if (fabs(P[i]) > fabs(P[im]))
			im = i;
	double ym = fabs(P[im - 1]), y0 = fabs(P[im]), y1 = fabs(P[im + 1]);
	double den = ym - 2 * y0 + y1;
	if (den >= 0)
		return y0;
	double u = 0.5 * (ym - y1) / den;
	return y0 - 0.25 * (ym - y1) * u;
}

void vsx_power_eval(const vsx_power *w, const vsx_power_model *m, double *scratch,
		    vsx_power_result *r)
{
	r->p_avg = vsx_power_avg(w, m, scratch);
	r->p_peak = peak(scratch + LOC0, w->n / w->sym);
	r->e_cycle = r->p_avg * w->T;
	r->p_dd = w->p_dd;
}

int vsx_power_compute(const vsx_params *p, vsx_power_result *r, vsx_err *e)
{
	vsx_traj *tr = malloc(sizeof *tr);
	if (!tr)
		return vsx_err_set(e, VSX_ENOMEM, "out of memory");
	int st = vsx_traj_init(tr, p, e);
	if (st) {
		free(tr);
		return st;
	}
	vsx_power *w = vsx_power_alloc(vsx_power_size(tr));
	double *scratch = w ? malloc(sizeof(double) * (size_t)vsx_power_scratch_len(w)) : NULL;
	if (!scratch) {
		vsx_power_free(w);
		free(tr);
		return vsx_err_set(e, VSX_ENOMEM, "out of memory");
	}
	double G = p->gravity ? p->m_o * p->g * p->l : 0;
	vsx_power_prepare(w, tr, p->freq_hz, p->I_o, G);
	vsx_power_model m;
	vsx_power_model_from_params(p, &m);
	vsx_power_eval(w, &m, scratch, r);
	free(scratch);
	vsx_power_free(w);
	free(tr);
	return VSX_OK;
}
