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

int dsig_samples_len(const vsx_power *w)
{
	return 2 * (w->n + 1) + NVAR * words(w->n);
}

int dsig_scratch_len(const vsx_power *w)
{
	int n = w->n, nh = w->nser;
	return dsig_samples_len(w) + 10 * nh + 4 * (2 * nh + 1) + n + 2;
}

/* cos and sin of 2 pi t / n: the table at the nearest sample and the
 * Taylor series of the rest (|phi| <= pi / n <= pi / 64) */
static void angle(const dsig *s, double t, double *c, double *sn)
{
	int n = s->n;
	if (!(t >= 0 && t <= n))
		t -= floor(t / n) * n;
	int i = (int)(t + 0.5);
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

/* the value and first three derivatives (sample units) at t of the
 * series fa, fb plus g */
static double lin_val(const dsig *s, const double *fa, const double *fb, double g, double t,
		      double d[3])
{
	double c1, s1, ck, sk, cr, sr, y = g, d1 = 0, d2 = 0, d3 = 0;
	angle(s, t, &c1, &s1);
	start_step(s, c1, s1, &ck, &sk, &cr, &sr);
	double k = s->k0, step = s->step;
	for (int j = 0; j < s->nh; j++, k += step) {
		double yc = fa[j] * ck + fb[j] * sk, ys = k * (fb[j] * ck - fa[j] * sk);
		y += yc;
		d1 += ys;
		d2 -= k * k * yc;
		d3 -= k * k * ys;
		double cn = ck * cr - sk * sr;
		sk = sk * cr + ck * sr;
		ck = cn;
	}
	double dth = 2 * M_PI / s->n;
	d[0] = dth * d1;
	d[1] = dth * dth * d2;
	d[2] = dth * dth * dth * d3;
	return y;
}

/* the root in (0, 1) of the cubic through f at samples i - 1 .. i + 2
 * (y0 at i, y1 at i + 1, of other signs), from the secant's; -1 if none */
static double cubic_root(const dsig *s, const dlin *f, int i, double y0, double y1)
{
	if (i < 1 || i + 2 > s->end)
		return -1;
	double ym = dsig_sample(s, f, i - 1), y2 = dsig_sample(s, f, i + 2);
	double a1 = -ym / 3 - y0 / 2 + y1 - y2 / 6, a2 = (ym + y1) / 2 - y0;
	double a3 = (y2 - ym) / 6 + (y0 - y1) / 2, u = y0 / (y0 - y1);
	/* one Newton step from the secant's root: the cubic's own error,
	 * about 1e-4 at most, is what is left */
	double p = y0 + u * (a1 + u * (a2 + u * a3)), dp = a1 + u * (2 * a2 + 3 * u * a3);
	if (dp == 0)
		return -1;
	u -= p / dp;
	return u > 0 && u < 1 ? u : -1;
}

/* Halley's method from the cubic's root (or the secant's), safeguarded:
 * the bracket [a, b] keeps the side of ylo; done when the step is below
 * 1e-14, or when the error after it, about K step^3 by Halley's cubic
 * convergence (K = |f3 / (6 f1)| + (f2 / f1)^2 / 4 from the derivatives
 * f1 .. f3), is below 1e-17 */
double dsig_root(const dsig *s, const dlin *f, int i, double lo, double ylo, double yhi)
{
	double *fa = s->work, *fb = s->work + s->nh;
	for (int j = 0; j < s->nh; j++) {
		fa[j] = f->a * s->ta[j] + f->b * s->va[j];
		fb[j] = f->a * s->tb[j] + f->b * s->vb[j];
	}
	double a = lo, b = 1, u = lo == 0 ? cubic_root(s, f, i, ylo, yhi) : -1;
	if (!(u > lo && u < 1))
		u = lo + (1 - lo) * ylo / (ylo - yhi);
	if (!(u > lo && u < 1))
		u = 0.5 * (lo + 1);
	for (int it = 0; it < 100; it++) {
		double d[3], y = lin_val(s, fa, fb, f->g, i + u, d);
		if (y == 0)
			return u;
		if ((y < 0) == (ylo < 0))
			a = u;
		else
			b = u;
		double den = 2 * d[0] * d[0] - y * d[1];
		double un = den != 0 ? u - 2 * y * d[0] / den : 0.5 * (a + b);
		if (!(un > a && un < b))
			un = 0.5 * (a + b);
		double step = fabs(un - u), s3 = step * step * step;
		if (step <= 1e-14 || (step <= 1e-3 && s3 * (fabs(d[2] * d[0]) / 6 + d[1] * d[1] / 4) <=
							      1e-14 * d[0] * d[0]))
			return un;
		u = un;
	}
	return u;
}

void dsig_phi(const dsig *s, double t, double out[NB], double tv[2])
{
	double c1, s1, ck, sk, cr, sr;
	angle(s, t, &c1, &s1);
	start_step(s, c1, s1, &ck, &sk, &cr, &sr);
	/* the products' harmonics step, 2 step, ... */
	const double *restrict a0 = s->pa[0], *restrict b0 = s->pb[0];
	const double *restrict a1 = s->pa[1], *restrict b1 = s->pb[1];
	double xx = 0, xv = 0, pc = cr, ps = sr;
	for (int j = 1; j < s->np; j++) {
		xx += a0[j] * ps - b0[j] * pc;
		xv += a1[j] * ps - b1[j] * pc;
		double cn = pc * cr - ps * sr;
		ps = ps * cr + pc * sr;
		pc = cn;
	}
	/* the signals' from k = 1, and their values */
	const double *restrict xa = s->xa, *restrict xb = s->xb, *restrict ua = s->ua;
	const double *restrict ub = s->ub, *restrict ta = s->ta, *restrict tb = s->tb;
	const double *restrict va = s->va, *restrict vb = s->vb;
	int j0 = s->k0 ? 0 : 1;
	double x = 0, u = 0, tau = j0 ? ta[0] : 0, v = j0 ? va[0] : 0;
	ck = c1;
	sk = s1;
	for (int j = j0; j < s->nh; j++) {
		if (s->lin) {
			x += xa[j] * sk - xb[j] * ck;
			u += ua[j] * sk - ub[j] * ck;
		}
		tau += ta[j] * ck + tb[j] * sk;
		v += va[j] * ck + vb[j] * sk;
		double cn = ck * cr - sk * sr;
		sk = sk * cr + ck * sr;
		ck = cn;
	}
	if (tv) {
		tv[0] = tau;
		tv[1] = v;
	}
	double sec = t * s->h;
	out[BXX] = s->mean[BXX] * sec + s->c0[BXX] + xx;
	out[BXV] = s->mean[BXV] * sec + s->c0[BXV] + xv;
	out[BX] = s->mean[BX] * sec + s->c0[BX] + x;
	out[BV] = s->mean[BV] * sec + s->c0[BV] + u;
	out[B1] = sec;
}

void dsig_phi_end(const dsig *s, double out[NB])
{
	/* at T/2 the products' even harmonics are back where they started,
	 * the signals' odd ones opposite; at T all are */
	double sec = s->end * s->h, odd = s->k0 ? 2 : 0;
	for (int k = 0; k < B1; k++)
		out[k] = s->mean[k] * sec + (k >= BX ? odd * s->c0[k] : 0);
	out[B1] = sec;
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

/* The product x y of two series on the signals' nh harmonics k_j, on
 * the products' harmonics 0, step, 2 step, ... (np of them): the pair
 * (j, l) gives k_j + k_l (index j + l + k0) and |k_j - k_l| (|j - l|);
 * sq: x is y, each pair once, twice over */
static inline void product_n(int nh, int np, int k0, int sq, const double *restrict xa,
			     const double *restrict xb, const double *restrict ya,
			     const double *restrict yb, double *restrict pa, double *restrict pb)
{
	for (int m = 0; m < np; m++)
		pa[m] = pb[m] = 0;
#pragma GCC unroll 8
	for (int j = 0; j < nh; j++) {
		double a = xa[j], b = xb[j];
		if (sq) {
			pa[2 * j + k0] += 0.5 * (a * a - b * b);
			pb[2 * j + k0] += a * b;
			pa[0] += 0.5 * (a * a + b * b);
		} else {
			a *= 0.5;
			b *= 0.5;
		}
#pragma GCC unroll 8
		for (int l = sq ? j + 1 : 0; l < nh; l++) {
			double p = a * ya[l], q = b * yb[l], r = a * yb[l], u = b * ya[l];
			pa[j + l + k0] += p - q;
			pb[j + l + k0] += r + u;
			if (l > j) {
				pa[l - j] += p + q;
				pb[l - j] += r - u;
			} else {
				pa[j - l] += p + q;
				pb[j - l] += u - r;
			}
		}
	}
}

/* the same, unrolled by the compiler for the few harmonics of most
 * trajectories */
static void product(const dsig *s, int sq, const double *xa, const double *xb,
		    const double *ya, const double *yb, double *pa, double *pb)
{
	int k0 = s->k0;
#define PRODUCT_CASE(N)                                                                          \
	case N:                                                                                  \
		if (sq)                                                                          \
			product_n(N, 2 * N - 1 + k0, k0, 1, xa, xb, xa, xb, pa, pb);             \
		else                                                                             \
			product_n(N, 2 * N - 1 + k0, k0, 0, xa, xb, ya, yb, pa, pb);             \
		return;
	switch (s->nh) {
		PRODUCT_CASE(4)
		PRODUCT_CASE(5)
		PRODUCT_CASE(6)
		PRODUCT_CASE(7)
		PRODUCT_CASE(8)
	default:
		product_n(s->nh, s->np, k0, sq, xa, xb, ya, yb, pa, pb);
	}
#undef PRODUCT_CASE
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
static void antiderivative(const dsig *s, double *restrict a, double *restrict b, int cnt,
			   int k0, int step, double *mean, double *c0)
{
	double om = 2 * M_PI / (s->n * s->h), c = 0, k = k0;
	int j = 0;
	*mean = 0;
	if (k0 == 0) {
		*mean = a[0];
		a[0] = b[0] = 0;
		j = 1;
		k = step;
	}
	for (; j < cnt; j++, k += step) {
		double r = 1 / (k * om);
		a[j] *= r;
		b[j] *= r;
		c += b[j];
	}
	*c0 = c;
}

/* tau = c . TI and v = d . QI at samples 0 .. m - 1 */
static void combine(int m, const double *restrict x0, const double *restrict x1,
		    const double *restrict x2, const double *restrict x3, const double *restrict q0,
		    const double *restrict q1, const double c[4], const double d[2],
		    double *restrict tau, double *restrict v)
{
	const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], d0 = d[0], d1 = d[1];
	for (int i = 0; i < m; i++) {
		tau[i] = c0 * x0[i] + c1 * x1[i] + c2 * x2[i] + c3 * x3[i];
		v[i] = d0 * q0[i] + d1 * q1[i];
	}
}

static void samples(dsig *s, const vsx_power *w, const double c[4], const double d[2])
{
	combine(s->end < s->n ? s->end + 1 : s->n, w->x[TI[0]], w->x[TI[1]], w->x[TI[2]],
		w->x[TI[3]], w->x[QI[0]], w->x[QI[1]], c, d, s->tau, s->v);
	if (s->end == s->n) {
		s->tau[s->n] = s->tau[0];
		s->v[s->n] = s->v[0];
	}
}

/* bit i of chg[k]: variant k < 0 at sample i, then whether that
 * changes over segment i; variants that are the same function (no
 * Coulomb friction) share theirs, those in nomask have none */
static void masks(dsig *s, const dlin var[NVAR], unsigned nomask)
{
	int ns = s->end + 1, nw = words(s->end), nd = 0;
	dlin f[NVAR];
	uint64_t *m[NVAR], *none = NULL;
	for (int k = 0; k < NVAR; k++) {
		if (nomask >> k & 1) {
			if (!none) {
				none = s->chg[k];
				memset(none, 0, sizeof(uint64_t) * (size_t)nw);
			}
			s->chg[k] = none;
			continue;
		}
		int j = 0;
		while (j < nd && !(f[j].a == var[k].a && f[j].b == var[k].b && f[j].g == var[k].g))
			j++;
		if (j == nd) {
			f[nd] = var[k];
			m[nd++] = s->chg[k];
		}
		s->chg[k] = m[j];
	}
	for (int k = 0; k < nd; k++)
		for (int w = 0; w < nw; w++) {
			uint64_t bits = 0;
			int i = w * 64, top = i + 64 < ns ? i + 64 : ns;
#ifdef __SSE2__
			const __m128d zero = _mm_setzero_pd(), A = _mm_set1_pd(f[k].a);
			const __m128d B = _mm_set1_pd(f[k].b), G = _mm_set1_pd(f[k].g);
			for (; i + 2 <= top; i += 2) {
				__m128d t = _mm_loadu_pd(s->tau + i), u = _mm_loadu_pd(s->v + i);
				__m128d y = _mm_add_pd(_mm_add_pd(_mm_mul_pd(A, t), _mm_mul_pd(B, u)), G);
				bits |= (uint64_t)_mm_movemask_pd(_mm_cmplt_pd(y, zero)) << (i & 63);
			}
#endif
			for (; i < top; i++)
				bits |= (uint64_t)(dsig_sample(s, &f[k], i) < 0) << (i & 63);
			m[k][w] = bits;
		}
	for (int k = 0; k < nd; k++) {
		uint64_t *x = m[k];
		for (int w = 0; w < nw; w++)
			x[w] ^= (x[w] >> 1) | (w + 1 < nw ? x[w + 1] << 63 : 0);
		/* segments end on belong to no sweep */
		x[s->end >> 6] &= ~(~0ULL << (s->end & 63));
	}
}

void dsig_init_samples(dsig *s, const vsx_power *w, const double c[4], const double d[2],
		       const dlin var[NVAR], unsigned nomask, int lin, int half, double *scratch)
{
	s->lin = lin;
	int n = w->n, nser = w->nband;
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
	samples(s, w, c, d);
	masks(s, var, nomask);
}

void dsig_init(dsig *s, const vsx_power *w, const double c[4], const double d[2],
	       const dlin var[NVAR], unsigned nomask, double d_fric, int lin, int half,
	       double *scratch)
{
	dsig_init_samples(s, w, c, d, var, nomask, lin, half, scratch);
	int n = w->n;
	double *p = scratch + dsig_samples_len(w);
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
	int hn = n / 2;
	const double *t0 = w->ser[TI[0]], *t1 = w->ser[TI[1]], *t2 = w->ser[TI[2]];
	const double *t3 = w->ser[TI[3]], *q0 = w->ser[QI[0]], *q1 = w->ser[QI[1]];
	for (int j = 0, k = s->k0; j < s->nh; j++, k += s->step) {
		s->ta[j] = c[0] * t0[k] + c[1] * t1[k] + c[2] * t2[k] + c[3] * t3[k];
		s->tb[j] = c[0] * t0[hn + k] + c[1] * t1[hn + k] + c[2] * t2[hn + k] + c[3] * t3[hn + k];
		s->va[j] = d[0] * q0[k] + d[1] * q1[k];
		s->vb[j] = d[0] * q0[hn + k] + d[1] * q1[hn + k];
		s->xa[j] = s->ta[j] + d_fric * s->va[j];
		s->xb[j] = s->tb[j] + d_fric * s->vb[j];
	}
	if (s->nh * s->nh <= 2 * n) {
		product(s, 1, s->xa, s->xb, s->xa, s->xb, s->pa[0], s->pb[0]);
		product(s, 0, s->xa, s->xb, s->va, s->vb, s->pa[1], s->pb[1]);
	} else {
		transform(s, w, d_fric, 0, s->pa[0], s->pb[0]);
		transform(s, w, d_fric, 1, s->pa[1], s->pb[1]);
	}
	for (int k = 0; k < 2; k++)
		antiderivative(s, s->pa[k], s->pb[k], s->np, 0, s->step, &s->mean[k], &s->c0[k]);
	s->mean[BX] = s->mean[BV] = s->c0[BX] = s->c0[BV] = 0;
	if (s->lin) {
		memcpy(s->ua, s->va, sizeof(double) * (size_t)s->nh);
		memcpy(s->ub, s->vb, sizeof(double) * (size_t)s->nh);
		antiderivative(s, s->xa, s->xb, s->nh, s->k0, s->step, &s->mean[BX], &s->c0[BX]);
		antiderivative(s, s->ua, s->ub, s->nh, s->k0, s->step, &s->mean[BV], &s->c0[BV]);
	}
	s->mean[B1] = 1;
	s->c0[B1] = 0;
}
