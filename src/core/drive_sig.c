/* tau_i and q_i' of one stiffness model for the drive: samples and
 * sign masks for the sweep, Fourier series for everything between the
 * samples. The series of tau_i and q_i' are the basis signals' weighted
 * by the model's coefficients, those of the integrands X^2 and X q_i'
 * (X = tau_i + d_fric q_i') their products: so every value, root and
 * antiderivative is that of the band-limited signals, to rounding. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "drive_sig.h"

static const int TI[4] = { Q2, T2, T0, Q0 }, QI[2] = { Q1, T1 };

static int words(int end)
{
	return (end + 1 + 63) / 64;
}

int dsig_scratch_len(const vsx_power *w)
{
	int n = w->n, nh = w->nser;
	return 2 * (n + 1) + NVAR * words(n) + 10 * nh + 4 * (2 * nh + 1) + n + 2;
}

/* cos and sin of 2 pi t / n: the table at the nearest sample and the
 * Taylor series of the rest (|phi| <= pi / n <= pi / 64) */
static void angle(const dsig *s, double t, double *c, double *sn)
{
	int n = s->n;
	if (!(t >= 0 && t <= n))
		t -= floor(t / n) * n;
	int i = (int)floor(t + 0.5);
	if (i > n)
		i = n;
	double p = 2 * M_PI * (t - i) / n, p2 = p * p;
	double cp = 1 + p2 * (-1.0 / 2 + p2 * (1.0 / 24 + p2 * (-1.0 / 720 + p2 * (1.0 / 40320))));
	double sp = p * (1 + p2 * (-1.0 / 6 + p2 * (1.0 / 120 + p2 * (-1.0 / 5040 + p2 / 362880))));
	*c = s->cos_i[i] * cp - s->sin_i[i] * sp;
	*sn = s->sin_i[i] * cp + s->cos_i[i] * sp;
}

/* e^{i k0 theta} and the step e^{i step theta} */
static void start_step(const dsig *s, double c1, double s1, double *ck, double *sk, double *cr,
		       double *sr)
{
	if (s->step == 2) {
		*cr = c1 * c1 - s1 * s1;
		*sr = 2 * c1 * s1;
	} else {
		*cr = c1;
		*sr = s1;
	}
	*ck = s->k0 ? c1 : 1;
	*sk = s->k0 ? s1 : 0;
}

void dsig_at(const dsig *s, double t, int nder, double tau[3], double v[3])
{
	double c1, s1, ck, sk, cr, sr;
	double x[3] = { 0 }, y[3] = { 0 };
	angle(s, t, &c1, &s1);
	start_step(s, c1, s1, &ck, &sk, &cr, &sr);
	for (int j = 0; j < s->nh; j++) {
		double k = s->k0 + j * s->step;
		double tc = s->ta[j] * ck + s->tb[j] * sk, vc = s->va[j] * ck + s->vb[j] * sk;
		x[0] += tc;
		y[0] += vc;
		if (nder > 0) {
			x[1] += k * (s->tb[j] * ck - s->ta[j] * sk);
			y[1] += k * (s->vb[j] * ck - s->va[j] * sk);
			x[2] -= k * k * tc;
			y[2] -= k * k * vc;
		}
		double cn = ck * cr - sk * sr;
		sk = sk * cr + ck * sr;
		ck = cn;
	}
	double dth = 2 * M_PI / s->n;
	tau[0] = x[0];
	v[0] = y[0];
	for (int d = 1; d <= nder; d++) {
		double sc = d == 1 ? dth : dth * dth;
		tau[d] = sc * x[d];
		v[d] = sc * y[d];
	}
}

/* the value and derivative (sample units) at t of the series fa, fb
 * plus g */
static double lin_val(const dsig *s, const double *fa, const double *fb, double g, double t,
		      double *dy)
{
	double c1, s1, ck, sk, cr, sr, y = g, d = 0;
	angle(s, t, &c1, &s1);
	start_step(s, c1, s1, &ck, &sk, &cr, &sr);
	for (int j = 0; j < s->nh; j++) {
		double k = s->k0 + j * s->step;
		y += fa[j] * ck + fb[j] * sk;
		d += k * (fb[j] * ck - fa[j] * sk);
		double cn = ck * cr - sk * sr;
		sk = sk * cr + ck * sr;
		ck = cn;
	}
	*dy = 2 * M_PI / s->n * d;
	return y;
}

/* safeguarded Newton from the secant's root; the bracket [a, b] keeps
 * the side of ylo */
double dsig_root(const dsig *s, const dlin *f, int i, double lo, double ylo, double yhi)
{
	double *fa = s->work, *fb = s->work + s->nh;
	for (int j = 0; j < s->nh; j++) {
		fa[j] = f->a * s->ta[j] + f->b * s->va[j];
		fb[j] = f->a * s->tb[j] + f->b * s->vb[j];
	}
	double a = lo, b = 1, u = lo + (1 - lo) * ylo / (ylo - yhi);
	if (!(u > lo && u < 1))
		u = 0.5 * (lo + 1);
	for (int it = 0; it < 100; it++) {
		double dy, y = lin_val(s, fa, fb, f->g, i + u, &dy);
		if (y == 0)
			return u;
		if ((y < 0) == (ylo < 0))
			a = u;
		else
			b = u;
		double un = dy != 0 ? u - y / dy : 0.5 * (a + b);
		if (!(un > a && un < b))
			un = 0.5 * (a + b);
		if (fabs(un - u) <= 1e-14)
			return un;
		u = un;
	}
	return u;
}

void dsig_phi(const dsig *s, double t, double out[NB])
{
	double c1, s1, ck, sk, cr, sr, acc[4] = { 0 };
	angle(s, t, &c1, &s1);
	start_step(s, c1, s1, &ck, &sk, &cr, &sr);
	/* the products' harmonics step, 2 step, ... */
	double pc = cr, ps = sr;
	for (int j = 1; j < s->np; j++) {
		acc[0] += s->pa[0][j] * ps - s->pb[0][j] * pc;
		acc[1] += s->pa[1][j] * ps - s->pb[1][j] * pc;
		double cn = pc * cr - ps * sr;
		ps = ps * cr + pc * sr;
		pc = cn;
	}
	/* the signals' from k = 1 */
	int j0 = s->k0 ? 0 : 1;
	ck = c1;
	sk = s1;
	for (int j = j0; j < s->nh; j++) {
		acc[2] += s->xa[j] * sk - s->xb[j] * ck;
		acc[3] += s->ua[j] * sk - s->ub[j] * ck;
		double cn = ck * cr - sk * sr;
		sk = sk * cr + ck * sr;
		ck = cn;
	}
	double tau = t * s->h;
	for (int k = 0; k < 4; k++)
		out[k] = s->mean[k] * tau + s->c0[k] + acc[k];
	out[B1] = tau;
}

int dsig_next_change(const dsig *s, const int var[3], int from)
{
	const uint64_t *a = s->chg[var[0]], *b = s->chg[var[1]], *c = s->chg[var[2]];
	int nw = words(s->end);
	for (int w = from >> 6; w < nw; w++) {
		uint64_t x = a[w] | b[w] | c[w];
		if (w == from >> 6)
			x &= ~0ULL << (from & 63);
		if (x)
			return w * 64 + __builtin_ctzll(x);
	}
	return s->end;
}

/* the product x y of two series on the signals' harmonics, on the
 * products' harmonics 0, step, 2 step, ... (np of them) */
static void convolve(const dsig *s, const double *xa, const double *xb, const double *ya,
		     const double *yb, double *pa, double *pb)
{
	int st = s->step;
	memset(pa, 0, sizeof(double) * (size_t)s->np);
	memset(pb, 0, sizeof(double) * (size_t)s->np);
	for (int j = 0; j < s->nh; j++) {
		int k = s->k0 + j * st;
		for (int l = 0; l < s->nh; l++) {
			int kl = s->k0 + l * st, sum = (k + kl) / st, dif = k - kl;
			double p = xa[j] * ya[l], q = xb[j] * yb[l], r = xa[j] * yb[l], u = xb[j] * ya[l];
			pa[sum] += 0.5 * (p - q);
			pb[sum] += 0.5 * (r + u);
			pa[abs(dif) / st] += 0.5 * (p + q);
			pb[abs(dif) / st] += dif >= 0 ? 0.5 * (u - r) : -0.5 * (u - r);
		}
	}
}

/* the same from the samples: over the period (half: P(t + T/2) = P(t))
 * by the power module's transform, for many harmonics */
static void transform(const dsig *s, const vsx_power *w, double dfr, int which, double *pa,
		      double *pb)
{
	vsx_fft *f = w->fft;
	double *in = vsx_fft_input(f);
	int n = s->n, m = s->end < n ? s->end : n;
	for (int i = 0; i < n; i++) {
		int r = i % m;
		double x = s->tau[r] + dfr * s->v[r];
		in[i] = x * (which ? s->v[r] : x);
	}
	vsx_fft_execute(f);
	int nk = (s->np - 1) * s->step + 1;
	if (nk > n / 2)
		nk = n / 2;
	double *a = s->ft, *b = s->ft + nk;
	vsx_fft_series(f, nk, a, b);
	for (int j = 0; j < s->np; j++) {
		int k = j * s->step;
		pa[j] = k < nk ? a[k] : 0;
		pb[j] = k < nk ? b[k] : 0;
	}
}

/* a series into that of its antiderivative (over k Omega) with its
 * mean apart and the constant that makes it 0 at t = 0 */
static void antiderivative(const dsig *s, double *a, double *b, int cnt, int k0, int step,
			   double *mean, double *c0)
{
	double om = 2 * M_PI / (s->n * s->h), c = 0;
	*mean = 0;
	for (int j = 0; j < cnt; j++) {
		int k = k0 + j * step;
		if (k == 0) {
			*mean = a[j];
			a[j] = b[j] = 0;
			continue;
		}
		a[j] /= k * om;
		b[j] /= k * om;
		c += b[j];
	}
	*c0 = c;
}

static void samples(dsig *s, const vsx_power *w, const double c[4], const double d[2])
{
	const double *restrict x0 = w->x[TI[0]], *restrict x1 = w->x[TI[1]];
	const double *restrict x2 = w->x[TI[2]], *restrict x3 = w->x[TI[3]];
	const double *restrict q0 = w->x[QI[0]], *restrict q1 = w->x[QI[1]];
	double *restrict tau = s->tau, *restrict v = s->v;
	const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], d0 = d[0], d1 = d[1];
	int upto = s->end < s->n ? s->end + 1 : s->n;
	for (int i = 0; i < upto; i++) {
		tau[i] = c0 * x0[i] + c1 * x1[i] + c2 * x2[i] + c3 * x3[i];
		v[i] = d0 * q0[i] + d1 * q1[i];
	}
	if (s->end == s->n) {
		tau[s->n] = tau[0];
		v[s->n] = v[0];
	}
}

/* bit i of sg[k]: variant k < 0 at sample i; then chg from them */
static void masks(dsig *s, const dlin var[NVAR])
{
	int ns = s->end + 1, nw = words(s->end), i = 0;
	const double *tau = s->tau, *v = s->v;
	for (int k = 0; k < NVAR; k++)
		memset(s->chg[k], 0, sizeof(uint64_t) * (size_t)nw);
#ifdef __SSE2__
	__m128d A[NVAR], B[NVAR], G[NVAR];
	const __m128d zero = _mm_setzero_pd();
	for (int k = 0; k < NVAR; k++) {
		A[k] = _mm_set1_pd(var[k].a);
		B[k] = _mm_set1_pd(var[k].b);
		G[k] = _mm_set1_pd(var[k].g);
	}
	for (; i + 2 <= ns; i += 2) {
		__m128d t = _mm_loadu_pd(tau + i), u = _mm_loadu_pd(v + i);
		for (int k = 0; k < NVAR; k++) {
			__m128d y = _mm_add_pd(_mm_add_pd(_mm_mul_pd(A[k], t), _mm_mul_pd(B[k], u)), G[k]);
			s->chg[k][i >> 6] |= (uint64_t)_mm_movemask_pd(_mm_cmplt_pd(y, zero)) << (i & 63);
		}
	}
#endif
	for (; i < ns; i++)
		for (int k = 0; k < NVAR; k++)
			s->chg[k][i >> 6] |= (uint64_t)(dsig_sample(s, &var[k], i) < 0) << (i & 63);
	for (int k = 0; k < NVAR; k++) {
		uint64_t *m = s->chg[k];
		for (int w = 0; w < nw; w++)
			m[w] ^= (m[w] >> 1) | (w + 1 < nw ? m[w + 1] << 63 : 0);
		/* segments end on belong to no sweep */
		m[s->end >> 6] &= ~(~0ULL << (s->end & 63));
	}
}

void dsig_init(dsig *s, const vsx_power *w, const double c[4], const double d[2],
	       const dlin var[NVAR], double d_fric, int half, double *scratch)
{
	int n = w->n, nser = w->nser;
	s->n = n;
	s->end = half ? n / 2 : n;
	s->h = w->T / n;
	s->cos_i = w->cos_i;
	s->sin_i = w->sin_i;
	s->k0 = half ? 1 : 0;
	s->step = half ? 2 : 1;
	s->nh = half ? nser / 2 : nser;
	int kmax = s->k0 + (s->nh - 1) * s->step;
	s->np = s->nh ? 2 * kmax / s->step + 1 : 1;
	double *p = scratch;
	s->tau = p, p += n + 1;
	s->v = p, p += n + 1;
	for (int k = 0; k < NVAR; k++)
		s->chg[k] = (uint64_t *)p, p += words(n);
	s->ta = p, p += s->nh;
	s->tb = p, p += s->nh;
	s->va = p, p += s->nh;
	s->vb = p, p += s->nh;
	s->xa = p, p += s->nh;
	s->xb = p, p += s->nh;
	s->ua = p, p += s->nh;
	s->ub = p, p += s->nh;
	s->work = p, p += 2 * s->nh;
	for (int k = 0; k < 2; k++) {
		s->pa[k] = p, p += s->np;
		s->pb[k] = p, p += s->np;
	}
	s->ft = p;
	samples(s, w, c, d);
	masks(s, var);
	int half_n = n / 2;
	for (int j = 0; j < s->nh; j++) {
		int k = s->k0 + j * s->step;
		double a = 0, b = 0;
		for (int l = 0; l < 4; l++) {
			a += c[l] * w->ser[TI[l]][k];
			b += c[l] * w->ser[TI[l]][half_n + k];
		}
		s->ta[j] = a;
		s->tb[j] = b;
		s->va[j] = d[0] * w->ser[QI[0]][k] + d[1] * w->ser[QI[1]][k];
		s->vb[j] = d[0] * w->ser[QI[0]][half_n + k] + d[1] * w->ser[QI[1]][half_n + k];
		s->xa[j] = s->ta[j] + d_fric * s->va[j];
		s->xb[j] = s->tb[j] + d_fric * s->vb[j];
	}
	if (s->nh * s->nh <= 2 * n) {
		convolve(s, s->xa, s->xb, s->xa, s->xb, s->pa[0], s->pb[0]);
		convolve(s, s->xa, s->xb, s->va, s->vb, s->pa[1], s->pb[1]);
	} else {
		transform(s, w, d_fric, 0, s->pa[0], s->pb[0]);
		transform(s, w, d_fric, 1, s->pa[1], s->pb[1]);
	}
	memcpy(s->ua, s->va, sizeof(double) * (size_t)s->nh);
	memcpy(s->ub, s->vb, sizeof(double) * (size_t)s->nh);
	for (int k = 0; k < 2; k++)
		antiderivative(s, s->pa[k], s->pb[k], s->np, 0, s->step, &s->mean[k], &s->c0[k]);
	antiderivative(s, s->xa, s->xb, s->nh, s->k0, s->step, &s->mean[BX], &s->c0[BX]);
	antiderivative(s, s->ua, s->ub, s->nh, s->k0, s->step, &s->mean[BV], &s->c0[BV]);
	s->mean[B1] = 1;
	s->c0[B1] = 0;
}
