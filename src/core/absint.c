/* The integral of |P| over a period, P = A B: the sum of |F(z_k+1) -
 * F(z_k)| over the runs between the zeros z_k of P, F the exact
 * antiderivative. The zeros of P are those of its factors, which are
 * smooth and simple where P's are not (a zero of A next to one of B):
 * each factor's sign changes between samples find them, its degree-7
 * polynomial through 8 neighbouring samples places them, and that of P
 * gives F from the sample before. */
#include <math.h>

#include "absint.h"

enum { NLOC = ABS_NLOC, LOC0 = ABS_LOC0 };

/* monomial coefficients of the interpolant through nodes u = -3..4 */
static double Lmat[NLOC][NLOC];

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
			Lmat[k][j] = c[k] / den;
	}
}

static void local_poly(const double *X, int i, double c[NLOC])
{
	const double *y = X + i - LOC0;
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

/* the root in [0, 1] of a polynomial whose samples change sign there;
 * safeguarded Newton */
static double root01(const double c[NLOC], double y0)
{
	double lo = 0, hi = 1, flo = y0;
	double fhi = poly_val(c, 1);
	if ((flo < 0) == (fhi < 0)) /* a sample and its polynomial disagree at a zero */
		return fabs(flo) < fabs(fhi) ? 0 : 1;
	double u = flo / (flo - fhi);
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
		if (fabs(un - u) <= 1e-14)
			return un;
		u = un;
	}
	return u;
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

/* per sample of a factor X: bit 0, X changes sign over segment i;
 * bit 1, |X| has a local minimum at i whose parabola reaches half way
 * to zero (X may touch or cross zero twice nearby) */
static void flags_of(const double *restrict X, int m, long long *restrict f)
{
	for (int i = 0; i <= m; i++) {
		double a = X[i - 1], b = X[i], c = X[i + 1];
		long long fl = signbit(b) != signbit(c);
		double ab = fabs(b);
		if (ab < fabs(a) && ab <= fabs(c) && !fl && signbit(a) == signbit(b)) {
			double xa = fabs(a), xc = fabs(c), kap = xa + xc - 2 * ab;
			if (kap > 0 && 4 * kap * ab < (xc - xa) * (xc - xa))
				fl |= 2;
		}
		f[i] = fl;
	}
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

/* slope sign of an odd-about-the-sample factor against its next sample:
 * a root inside the segment when they differ */
static int odd_end_root(const double *X, int i, int dir)
{
	double c1 = 0;
	for (int j = 0; j < NLOC; j++)
		c1 += Lmat[1][j] * X[i + j - LOC0];
	double next = X[i + dir];
	return (c1 * dir < 0) != (next < 0) && c1 != 0;
}

/* the roots of factor X within segment i, ascending */
static int factor_roots(const double *X, const long long *f, int i, int m, int sym, char kind,
			double *u)
{
	double c[NLOC];
	int dip = (f[i] & 2) || (f[i + 1] & 2);
	int end = sym == SYM_QUARTER &&
		  ((kind == 'A' && i == 0 && odd_end_root(X, 0, 1)) ||
		   (kind == 'B' && i == m - 1 && odd_end_root(X, m, -1)));
	if (!(f[i] & 1) && !dip && !end)
		return 0;
	local_poly(X, i, c);
	if (dip || end)
		return roots_sub(c, 0, 1, u, 4);
	u[0] = root01(c, X[i]);
	return 1;
}

double absint(const double *A, const double *B, const double *P, int m, int sym, double h,
	      const absint_F *F, long long *flags)
{
	double Fend = F_at(F, m), cp[NLOC];
	long long *fa = flags, *fb = flags + m + 1;
	runs r = { 0, 0, 0, 0 };
	flags_of(A, m, fa);
	flags_of(B, m, fb);
	for (int i = 0; i < m; i++) {
		if (!((fa[i] | fb[i]) & 1) && !((fa[i] | fa[i + 1] | fb[i] | fb[i + 1]) & 2) &&
		    !(sym == SYM_QUARTER && (i == 0 || i == m - 1)))
			continue;
		double u[8];
		int nu = factor_roots(A, fa, i, m, sym, 'A', u);
		nu += factor_roots(B, fb, i, m, sym, 'B', u + nu);
		if (!nu)
			continue;
		for (int k = 1; k < nu; k++) /* insertion sort: a few entries */
			for (int j = k; j > 0 && u[j] < u[j - 1]; j--) {
				double t = u[j];
				u[j] = u[j - 1];
				u[j - 1] = t;
			}
		local_poly(P, i, cp);
		double Fi = F_at(F, i);
		for (int k = 0; k < nu; k++)
			crossing(&r, Fi + h * poly_int(cp, u[k]));
	}
	double total;
	if (sym == SYM_QUARTER)
		total = r.found ? r.total + fabs(r.first) + fabs(Fend - r.prev) : fabs(Fend);
	else
		total = r.found ? r.total + fabs(Fend - r.prev + r.first) : fabs(Fend);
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
