/* The integral of |P| over a period, P = A B: the sum of |F(z_k+1) -
 * F(z_k)| over the runs between the zeros z_k of P, F the exact
 * antiderivative. The zeros of P are those of its factors, which are
 * smooth and simple where P's are not (a zero of A next to one of B):
 * each factor's sign changes between samples find them, its degree-7
 * polynomial through 8 neighbouring samples places them, and that of P
 * gives F from the sample before. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "absint.h"
#include "locpoly.h"



/* monomial coefficients of the interpolant through nodes u = -3..4 */
double absint_Lmat[NLOC][NLOC];

void absint_init(void)
{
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
			absint_Lmat[k][j] = c[k] / den;
	}
}

void absint_pad(double *X, int m, int sym, char kind)
{
	/* sign of the reflection: about 0 (s0) and about m (s1) */
	double s0, s1;
	if (sym == SYM_QUARTER) {
		s0 = kind == 'B' ? 1 : -1;
		s1 = kind == 'A' ? 1 : -1;
		if (s0 < 0)
			X[0] = 0; /* odd about 0 */
		if (s1 < 0)
			X[m] = 0; /* odd about T/4 */
		for (int k = 1; k <= LOC0; k++)
			X[-k] = s0 * X[k];
		for (int k = 1; k <= ABS_PAD_AFTER; k++)
			X[m + k] = s1 * X[m - k];
		return;
	}
	/* periodic over m, with a sign change for the factors at half */
	s0 = (sym == SYM_HALF && kind != 'P') ? -1 : 1;
	for (int k = 1; k <= LOC0; k++)
		X[-k] = s0 * X[m - k];
	for (int k = 0; k <= ABS_PAD_AFTER; k++)
		X[m + k] = s0 * X[k];
}

static double F_at(const absint_F *F, int i)
{
	double s = 0;
	for (int k = 0; k < F->nphi; k++)
		s += F->wt[k] * F->phi[k][i];
	return s;
}

/* The roots of X's local polynomial in [lo, hi] (u units of segment
 * i) found at SUB sub-points; used where samples of one sign may hide
 * two roots. */
#define SUB 16

static int roots_sub(const double c[NLOC], double lo, double hi, double *out, int max)
{
	int n = 0;
	double ulo = lo, ylo = poly_val(c, lo);
	for (int k = 1; k <= SUB && n < max; k++) {
		double uhi = lo + (hi - lo) * k / SUB, yhi = poly_val(c, uhi);
		if ((ylo < 0) != (yhi < 0)) {
			/* root01 works on [0, 1]: map the sub-interval onto it */
			double cc[NLOC], w = uhi - ulo, p = 1;
			double t[NLOC] = { 0 };
			/* cc(v) = c(ulo + w v): Taylor shift by Horner */
			for (int j = 0; j < NLOC; j++)
				t[j] = c[j];
			for (int j = 0; j < NLOC; j++)
				for (int k2 = NLOC - 2; k2 >= j; k2--)
					t[k2] += ulo * t[k2 + 1];
			for (int j = 0; j < NLOC; j++, p *= w)
				cc[j] = t[j] * p;
			out[n++] = ulo + w * root01(cc, ylo);
		}
		ulo = uhi;
		ylo = yhi;
	}
	return n;
}

/* Bit sets over the samples of a factor X, 64 per word: cross, X
 * changes sign over segment i; dip, |X| has a local minimum at i, X has
 * one sign around it and its parabola reaches half way to zero (X may
 * touch or cross zero twice nearby). */
#define WORDS(m) (((m) + 2 + 63) / 64)

static void bits_of(const double *restrict X, int m, uint64_t *restrict cross,
		    uint64_t *restrict dip)
{
	int nw = WORDS(m);
	uint64_t sgn[nw], dec[nw];
	double prev = fabs(X[-1]);
	for (int w = 0; w < nw; w++) {
		uint64_t sw = 0, dw = 0;
		int end = w * 64 + 64 < m + 2 ? 64 : m + 2 - w * 64;
		const double *x = X + w * 64;
		int k = 0;
#ifdef __SSE2__
		/* two samples at a time: the same compares, as bit masks */
		const __m128d zero = _mm_setzero_pd(), sign = _mm_set1_pd(-0.0);
		for (; k + 2 <= end; k += 2) {
			__m128d v = _mm_loadu_pd(x + k), pv = _mm_loadu_pd(x + k - 1);
			__m128d av = _mm_andnot_pd(sign, v), ap = _mm_andnot_pd(sign, pv);
			sw |= (uint64_t)_mm_movemask_pd(_mm_cmplt_pd(v, zero)) << k;
			dw |= (uint64_t)_mm_movemask_pd(_mm_cmplt_pd(av, ap)) << k;
		}
		if (k)
			prev = fabs(x[k - 1]);
#endif
		for (; k < end; k++) {
			double ax = fabs(x[k]);
			sw |= (uint64_t)(x[k] < 0) << k;
			dw |= (uint64_t)(ax < prev) << k;
			prev = ax;
		}
		sgn[w] = sw;
		dec[w] = dw;
	}
	for (int w = 0; w < nw; w++) {
		uint64_t nexts = w + 1 < nw ? sgn[w + 1] << 63 : 0;
		uint64_t nextd = w + 1 < nw ? dec[w + 1] << 63 : 0;
		uint64_t prevc = w > 0 ? cross[w - 1] >> 63 : (X[-1] < 0) != (X[0] < 0);
		cross[w] = sgn[w] ^ ((sgn[w] >> 1) | nexts);
		uint64_t lmin = dec[w] & ~((dec[w] >> 1) | nextd);
		dip[w] = lmin & ~cross[w] & ~((cross[w] << 1) | prevc);
	}
	/* bits past m belong to no segment */
	cross[m >> 6] &= ~(~0ULL << (m & 63));
	for (int w = (m >> 6) + 1; w < nw; w++)
		cross[w] = 0;
	/* the parabola test, on the few candidates */
	for (int w = 0; w < nw; w++)
		for (uint64_t d = dip[w]; d; d &= d - 1) {
			int i = w * 64 + __builtin_ctzll(d);
			double xa = fabs(X[i - 1]), xb = fabs(X[i]), xc = fabs(X[i + 1]);
			double kap = xa + xc - 2 * xb;
			if (i > m || !(kap > 0 && 4 * kap * xb < (xc - xa) * (xc - xa)))
				dip[w] &= ~(1ULL << (i & 63));
		}
}

static int bit(const uint64_t *b, int i)
{
	return (int)((b[i >> 6] >> (i & 63)) & 1);
}

typedef struct {
	double first, prev, total;
	int found;
} runs;

static void crossing(runs *r, double Fz)
{
	if (r->found)
		r->total += fabs(Fz - r->prev);
	else
		r->first = Fz;
	r->prev = Fz;
	r->found++;
}

static double runs_total(const runs *r, int sym, double Fend)
{
	if (sym == SYM_QUARTER)
		return r->found ? r->total + fabs(r->first) + fabs(Fend - r->prev) : fabs(Fend);
	return r->found ? r->total + fabs(Fend - r->prev + r->first) : fabs(Fend);
}

/* The exact path: the factors' series summed for one point, and P's
 * own series from its samples (band-limited, so exact) */
typedef struct {
	const double *ca, *cb; /* A's and B's nh cosine then nh sine coefficients */
	const double *pa, *pb; /* P's, np each */
	int nh, np;
	double omega, h;
} exact;

/* A, B, dA/dt, dB/dt at t */
static void exact_at(const exact *x, double t, double v[4])
{
	double c1 = cos(x->omega * t), s1 = sin(x->omega * t), ck = 1, sk = 0;
	double a = 0, b = 0, da = 0, db = 0;
	for (int k = 0; k < x->nh; k++) {
		a += x->ca[k] * ck + x->ca[x->nh + k] * sk;
		b += x->cb[k] * ck + x->cb[x->nh + k] * sk;
		da += k * (x->ca[x->nh + k] * ck - x->ca[k] * sk);
		db += k * (x->cb[x->nh + k] * ck - x->cb[k] * sk);
		double cn = ck * c1 - sk * s1;
		sk = sk * c1 + ck * s1;
		ck = cn;
	}
	v[0] = a;
	v[1] = b;
	v[2] = x->omega * da;
	v[3] = x->omega * db;
}

/* the antiderivative of P from 0 to t, on P's series */
static double exact_F(const exact *x, double t)
{
	double c1 = cos(x->omega * t), s1 = sin(x->omega * t), ck = c1, sk = s1, F = 0;
	for (int k = 1; k < x->np; k++) {
		F += (x->pa[k] * sk + x->pb[k] * (1 - ck)) / k;
		double cn = ck * c1 - sk * s1;
		sk = sk * c1 + ck * s1;
		ck = cn;
	}
	return x->pa[0] * t + F / x->omega;
}

/* F at the root of factor kind (0: A, 1: B) near u in segment i, the
 * root placed by Newton on the factor's series */
static double exact_crossing(const exact *x, int i, double u, int kind)
{
	double h = x->h, z0 = (i + u) * h, z = z0, v[4];
	for (int it = 0; it < 4 && u > 0 && u < 1; it++) {
		exact_at(x, z, v);
		if (v[2 + kind] == 0)
			break;
		double zn = z - v[kind] / v[2 + kind];
		if (!(fabs(zn - z0) < 1e-3 * h) || zn == z) /* stay by the root found */
			break;
		z = zn;
	}
	return exact_F(x, z);
}

/* the series of one point into work: A's and B's from the basis, P's
 * by a transform of its samples over the period (from P[0 .. m] by the
 * symmetry) */
static void exact_init(exact *x, const absint_series *S, const double *P, int m, int sym,
		       double h, double *work)
{
	int nh = S->nh, n = m * sym;
	double *ca = work, *cb = work + 2 * nh, *pa = cb + 2 * nh, *pb = pa + n / 2;
	memset(work, 0, sizeof(double) * (size_t)(4 * nh));
	for (int k = 0; k < nh; k++) {
		for (int j = 0; j < S->na; j++) {
			ca[k] += S->wa[j] * S->a[j][k];
			ca[nh + k] += S->wa[j] * S->a[j][S->stride + k];
		}
		for (int j = 0; j < S->nb; j++) {
			cb[k] += S->wb[j] * S->b[j][k];
			cb[nh + k] += S->wb[j] * S->b[j][S->stride + k];
		}
	}
	double *in = vsx_fft_input(S->fft);
	for (int i = 0; i < n; i++) {
		int r = sym == SYM_FULL ? i : i % (n / 2); /* P has period T/2 */
		double sg = 1;
		if (sym == SYM_QUARTER && r > m) /* odd about T/4 */
			r = 2 * m - r, sg = -1;
		in[i] = sg * P[r];
	}
	vsx_fft_execute(S->fft);
	vsx_fft_series(S->fft, n / 2, pa, pb);
	*x = (exact){ ca, cb, pa, pb, nh, n / 2, S->omega, h };
}

/* Each root's F from the local polynomial of P is off by about as
 * much as it differs from that of the stencil one sample later, and
 * the sum of the antiderivatives by their rounding: where those
 * differences, EXACT_FACTOR times, and the rounding exceed ABS_EXACT_TOL of
 * the total, the roots are placed on the factors' series and P
 * integrated on its own instead. */
#define EXACT_FACTOR 4

/* slope sign of an odd-about-the-sample factor against its next sample:
 * a root inside the segment when they differ */
static int odd_end_root(const double *X, int i, int dir)
{
	double c1 = 0;
	for (int j = 0; j < NLOC; j++)
		c1 += absint_Lmat[1][j] * X[i + j - LOC0];
	double next = X[i + dir];
	return (c1 * dir < 0) != (next < 0) && c1 != 0;
}

/* the roots of factor X within segment i, ascending */
static int factor_roots(const double *X, const uint64_t *cross, const uint64_t *dips, int i, int m,
			int sym, char kind, double *u)
{
	double c[NLOC];
	int dip = bit(dips, i) || bit(dips, i + 1);
	int end = sym == SYM_QUARTER &&
		  ((kind == 'A' && i == 0 && odd_end_root(X, 0, 1)) ||
		   (kind == 'B' && i == m - 1 && odd_end_root(X, m, -1)));
	if (!bit(cross, i) && !dip && !end)
		return 0;
	local_poly(X, i, c);
	if (dip || end)
		return roots_sub(c, 0, 1, u, 4);
	u[0] = root01(c, X[i]);
	return 1;
}

double absint(const double *A, const double *B, const double *P, int m, int sym, double h,
	      const absint_F *F, const absint_series *S, long long *flags, double *work)
{
	double Fend = F_at(F, m), cp[NLOC], cq[NLOC], est = 0;
	int nw = WORDS(m);
	uint64_t *ca = (uint64_t *)flags, *da = ca + nw, *cb = da + nw, *db = cb + nw;
	uint64_t *any = db + nw;
	/* the roots in order (segment, u, factor), for the exact path */
	int nroot = 0, cap = S ? (ABS_WORK(m * sym) - 4 * S->nh - m * sym) / 3 : 0;
	double *root = S ? work + 4 * S->nh + m * sym : NULL;
	runs r = { 0, 0, 0, 0 };
	bits_of(A, m, ca, da);
	bits_of(B, m, cb, db);
	for (int w = 0; w < nw; w++) {
		/* segment i may hold zeros: a factor crosses, or dips at i or i + 1 */
		uint64_t dd = da[w] | db[w];
		uint64_t next = w + 1 < nw ? (da[w + 1] | db[w + 1]) << 63 : 0;
		any[w] = ca[w] | cb[w] | dd | (dd >> 1) | next;
	}
	if (sym == SYM_QUARTER) {
		any[0] |= 1;
		any[(m - 1) >> 6] |= 1ULL << ((m - 1) & 63);
	}
	for (int w = 0; w < nw; w++)
		for (uint64_t bits = any[w]; bits; bits &= bits - 1) {
			int i = w * 64 + __builtin_ctzll(bits);
			if (i >= m)
				break;
			double u[8];
			int nu = factor_roots(A, ca, da, i, m, sym, 'A', u);
			int na = nu;
			nu += factor_roots(B, cb, db, i, m, sym, 'B', u + nu);
			if (!nu)
				continue;
			int kind[8]; /* of each root: 0 a root of A, 1 of B */
			for (int k = 0; k < nu; k++)
				kind[k] = k >= na;
			for (int k = 1; k < nu; k++) /* insertion sort: a few entries */
				for (int j = k; j > 0 && u[j] < u[j - 1]; j--) {
					double t = u[j];
					int kt = kind[j];
					u[j] = u[j - 1];
					u[j - 1] = t;
					kind[j] = kind[j - 1];
					kind[j - 1] = kt;
				}
			/* roots at a sample (symmetry) need no polynomial */
			int inner = 0;
			for (int k = 0; k < nu; k++)
				inner |= u[k] > 0 && u[k] < 1;
			if (inner) {
				local_poly(P, i, cp);
				if (S) /* the stencil one sample later, for the error */
					local_poly(P, i + 1, cq);
			}
			double Fi = F_at(F, i), Fn = NAN;
			for (int k = 0; k < nu; k++) {
				/* from the nearer sample: u > 1/2, back from i + 1 */
				int back = u[k] > 0.5;
				double a = back ? 1 : 0, I = 0;
				if (u[k] > 0 && u[k] < 1) {
					I = poly_int(cp, u[k]) - poly_int(cp, a);
					if (S)
						est += fabs(poly_int(cq, u[k] - 1) - poly_int(cq, a - 1) - I);
				}
				if (back && isnan(Fn))
					Fn = F_at(F, i + 1);
				crossing(&r, (back ? Fn : Fi) + h * I);
				if (nroot < cap) {
					root[3 * nroot] = i;
					root[3 * nroot + 1] = u[k];
					root[3 * nroot + 2] = kind[k];
				}
				nroot++;
			}
		}
	double total = runs_total(&r, sym, Fend);
	double err = EXACT_FACTOR * h * est + 2 * DBL_EPSILON * F->scale;
	if (S && nroot <= cap && err > ABS_EXACT_TOL * total) {
		exact x;
		exact_init(&x, S, P, m, sym, h, work);
		runs e = { 0, 0, 0, 0 };
		for (int k = 0; k < nroot; k++)
			crossing(&e, exact_crossing(&x, (int)root[3 * k], root[3 * k + 1],
						    (int)root[3 * k + 2]));
		total = runs_total(&e, sym, exact_F(&x, m * h));
	}
	return sym * total;
}

double absint_peak(const double *P, int m)
{
	int im = 0;
	for (int i = 1; i <= m; i++)
		if (fabs(P[i]) > fabs(P[im]))
			im = i;
	/* the extremum of the local polynomial next to the largest sample */
	double c[NLOC], d1[NLOC] = { 0 }, d2[NLOC] = { 0 };
	local_poly(P, im, c);
	for (int k = 1; k < NLOC; k++)
		d1[k - 1] = k * c[k];
	for (int k = 1; k < NLOC - 1; k++)
		d2[k - 1] = k * d1[k];
	double u = 0, best = fabs(P[im]);
	for (int it = 0; it < 30; it++) {
		double g = poly_val(d1, u), H = poly_val(d2, u);
		if (H == 0)
			break;
		double un = u - g / H;
		if (!(un >= -1 && un <= 1))
			break;
		if (fabs(un - u) < 1e-14) {
			u = un;
			break;
		}
		u = un;
	}
	double v = fabs(poly_val(c, u));
	return v > best && fabs(u) <= 1 ? v : best;
}
