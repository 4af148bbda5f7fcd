/* Axis ticks: nice 1-2-5 steps, log decades with minor ticks, labels
 * with a consistent number of decimals, outward rounding. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/plot.h"
#include "internal.h"

#define EPS 1e-9
#define MAX_TICKS 4096 /* a guard against absurd ranges */

static double p10(int e)
{
	static const double t[23] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
				      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21,
				      1e22 };
	if (e >= 0 && e <= 22)
		return t[e];
	return pow(10.0, e);
}

/* i * m * 10^e with as little rounding as the doubles allow */
static double scaled(double i, int m, int e)
{
	return e < 0 ? i * m / p10(-e) : i * m * p10(e);
}

/* the exponent and mantissa (1, 2 or 5) of a 1-2-5 step */
static void step_parts(double step, int *m, int *e)
{
	*e = (int)floor(log10(step) + EPS);
	*m = (int)lround(step / p10(*e));
	if (*m < 1)
		*m = 1;
}

/* drops the sign of a label that reads as zero ("-0.00") */
static void unsign_zero(char *b)
{
	if (b[0] != '-')
		return;
	for (const char *c = b + 1; *c; c++)
		if (*c != '0' && *c != '.')
			return;
	memmove(b, b + 1, strlen(b));
}

/* "1.5e+06" -> "1.5e6", "2e-07" -> "2e-7" */
static void compact_exp(char *b)
{
	char *e = strchr(b, 'e');
	if (!e)
		return;
	char *d = e + 1;
	int neg = *d == '-';
	if (*d == '+' || *d == '-')
		d++;
	while (*d == '0' && d[1])
		d++;
	char tail[16];
	snprintf(tail, sizeof tail, "%s%s", neg ? "-" : "", d);
	strcpy(e + 1, tail);
}

int vsx_plot_fmt(char *buf, size_t n, double v, int digits)
{
	if (!buf || n == 0)
		return 0;
	digits = digits < 1 ? 1 : digits > 17 ? 17 : digits;
	char g[40];
	snprintf(g, sizeof g, "%.*g", digits, v);
	double r = strtod(g, NULL), a = fabs(r);
	if (a >= 1e-3 && a < 1e5) {
		/* plain: 0.0045, 3.2, 130 */
		int d = digits - 1 - (int)floor(log10(a) + EPS);
		snprintf(buf, n, "%.*f", d > 0 ? d : 0, r);
		char *e = buf + strlen(buf); /* as %g: no trailing zeros */
		if (strchr(buf, '.')) {
			while (e[-1] == '0')
				*--e = '\0';
			if (e[-1] == '.')
				e[-1] = '\0';
		}
	} else {
		snprintf(buf, n, "%s", g);
		compact_exp(buf);
	}
	return (int)strlen(buf);
}

static void fmt_sci(char *b, size_t n, double v, int step_e)
{
	if (v == 0) {
		snprintf(b, n, "0");
		return;
	}
	int ve = (int)floor(log10(fabs(v)) + EPS);
	int md = ve - step_e;
	if (md < 0)
		md = 0;
	if (md > 6)
		md = 6;
	snprintf(b, n, "%.*e", md, v);
	compact_exp(b);
	unsign_zero(b);
}

int vsx_ticks_step(double lo, double hi, double step, vsx_tick *t, int cap)
{
	if (!t || cap <= 0 || !isfinite(lo) || !isfinite(hi) || !(step > 0) || !isfinite(step) ||
	    hi < lo)
		return 0;
	int m, e;
	step_parts(step, &m, &e);
	double unit = m * p10(e);
	double i0 = ceil(lo / unit - EPS), i1 = floor(hi / unit + EPS);
	if (!(i1 - i0 < MAX_TICKS))
		return 0;
	double maxabs = fmax(fabs(scaled(i0, m, e)), fabs(scaled(i1, m, e)));
	int sci = maxabs >= 1e6 || e < -4;
	int dec = e < 0 ? -e : 0;
	int n = 0;
	for (double i = i0; i <= i1 && n < cap && n < MAX_TICKS; i++) {
		vsx_tick *k = &t[n++];
		k->v = scaled(i, m, e);
		if (k->v == 0)
			k->v = 0; /* no -0 */
		k->major = 1;
		if (sci)
			fmt_sci(k->label, sizeof k->label, k->v, e);
		else
			snprintf(k->label, sizeof k->label, "%.*f", dec, k->v);
		unsign_zero(k->label);
	}
	return n;
}

static double count_ticks(double lo, double hi, double s, int outward)
{
	if (outward)
		return ceil(hi / s - EPS) - floor(lo / s + EPS) + 1;
	return floor(hi / s + EPS) - ceil(lo / s - EPS) + 1;
}

double vsx_ticks_nice_step(double lo, double hi, int maxn, int outward)
{
	static const int mant[3] = { 1, 2, 5 };
	if (maxn < 2)
		maxn = 2;
	if (maxn < 3 && lo < 0 && hi > 0)
		maxn = 3; /* -s, 0, s: fewer would leave only 0 */
	double span = hi / 2 - lo / 2; /* no overflow for huge ranges */
	if (!(span > 0) || !isfinite(span))
		return 1;
	double raw = span / (maxn - 1) * 2;
	if (!(raw > 0) || !isfinite(raw))
		return 1;
	int e = (int)floor(log10(raw)) - 1;
	double s = 1;
	for (int tries = 0; tries < 12; tries++, e++)
		for (int k = 0; k < 3; k++) {
			s = mant[k] * p10(e);
			if (count_ticks(lo, hi, s, outward) <= maxn)
				return s;
		}
	return s;
}

int vsx_ticks_linear(double lo, double hi, int maxn, vsx_tick *t, int cap)
{
	if (!isfinite(lo) || !isfinite(hi))
		return 0;
	if (hi < lo) {
		double x = lo;
		lo = hi;
		hi = x;
	}
	if (hi == lo) {
		if (!t || cap < 1)
			return 0;
		/* one tick at the value, labelled to 4 significant digits */
		t[0].v = lo;
		t[0].major = 1;
		snprintf(t[0].label, sizeof t[0].label, "%.4g", lo);
		compact_exp(t[0].label);
		return 1;
	}
	return vsx_ticks_step(lo, hi, vsx_ticks_nice_step(lo, hi, maxn, 0), t, cap);
}

static int in_range(double v, double lo, double hi)
{
	return v >= lo * (1 - EPS) && v <= hi * (1 + EPS);
}

/* m * 10^d; sci: the axis has decades outside 0.001..10000, and all
 * but 0.1 1 10 take the 1e5 form */
static void fmt_pow(char *b, size_t n, int m, int d, int sci)
{
	if (sci ? d >= -1 && d <= 1 : d >= -3 && d <= 4)
		snprintf(b, n, "%.*f", d < 0 ? -d : 0, scaled(1, m, d));
	else
		snprintf(b, n, "%de%d", m, d);
}

static int mod(int a, int k)
{
	int m = a % k;
	return m < 0 ? m + k : m;
}

/* decades d0..d1 within lo..hi whose exponent is r modulo k */
static int count_decades(int d0, int d1, double lo, double hi, int k, int r)
{
	int nl = 0;
	for (int d = d0; d <= d1; d++)
		nl += in_range(p10(d), lo, hi) && mod(d - r, k) == 0;
	return nl;
}

int vsx_ticks_log(double lo, double hi, int maxn, vsx_tick *t, int cap)
{
	return vsx_ticks_log_as(lo, hi, maxn, 0, t, cap);
}

int vsx_ticks_log_as(double lo, double hi, int maxn, int force_sci, vsx_tick *t, int cap)
{
	if (!t || cap <= 0 || !(lo > 0) || !isfinite(lo) || !isfinite(hi) || !(hi > lo))
		return 0;
	if (maxn < 2)
		maxn = 2;
	int d0 = (int)floor(log10(lo) + EPS), d1 = (int)floor(log10(hi) + EPS);
	int ndec = 0;
	for (int d = d0; d <= d1; d++)
		ndec += in_range(p10(d), lo, hi);
	/* label every k-th decade, the smallest k whose exponents divisible
	 * by k fit; then the residue r of k that labels most decades (on a
	 * short axis 0.001 and 100 rather than 1 alone), 0 on a tie */
	static const int ks[] = { 1, 2, 3, 5, 10, 20, 25, 50, 100, 200, 500 };
	int k = 1, r = 0;
	for (size_t i = 0; i < sizeof ks / sizeof *ks; i++) {
		k = ks[i];
		if (count_decades(d0, d1, lo, hi, k, 0) <= maxn)
			break;
	}
	for (int rr = 1, best = count_decades(d0, d1, lo, hi, k, 0); rr < k && rr <= d1 - d0; rr++) {
		int nl = count_decades(d0, d1, lo, hi, k, rr);
		if (nl > best && nl <= maxn) {
			best = nl;
			r = rr;
		}
	}
	int minors = d1 - d0 <= 12, sci = force_sci != 0;
	for (int d = d0; d <= d1; d++)
		if (in_range(p10(d), lo, hi) && mod(d - r, k) == 0 && (d < -3 || d > 4))
			sci = 1;
	/* a range of under two decades: 2 and 5 labelled too */
	int promote = 0;
	if (log10(hi) - log10(lo) < 2 - EPS) {
		int nl = 0;
		for (int d = d0; d <= d1; d++)
			for (int m = 1; m <= 5; m += m == 1 ? 1 : 3)
				nl += in_range(scaled(1, m, d), lo, hi);
		if (nl >= 2 && nl <= maxn)
			promote = 1;
		else if (nl < 2)
			return vsx_ticks_linear(lo, hi, maxn, t, cap);
	}
	int n = 0;
	for (int d = d0; d <= d1 && n < cap; d++)
		for (int m = 1; m <= 9 && n < cap; m++) {
			double v = scaled(1, m, d);
			if (!in_range(v, lo, hi) || (m > 1 && !minors))
				continue;
			int lab = (m == 1 && mod(d - r, k) == 0) || (promote && (m == 1 || m == 2 || m == 5));
			if (!lab && ndec > cap)
				continue; /* too many decades: the labelled ones only */
			vsx_tick *q = &t[n++];
			q->v = v;
			q->major = m == 1;
			q->label[0] = '\0';
			if (lab)
				fmt_pow(q->label, sizeof q->label, m, d, sci);
		}
	return n;
}

void vsx_ticks_round_out(double *lo, double *hi, int maxn, int log)
{
	vsx_ticks_round_out_step(lo, hi, maxn, log);
}

double vsx_ticks_round_out_step(double *lo, double *hi, int maxn, int log)
{
	if (!lo || !hi || !isfinite(*lo) || !isfinite(*hi))
		return 0;
	double a = fmin(*lo, *hi), b = fmax(*lo, *hi);
	if (log) {
		if (!(a > 0))
			return 0;
		double da = floor(log10(a) + EPS), db = ceil(log10(b) - EPS);
		if (db <= da) {
			if (fabs(log10(a) - da) < EPS) {
				da -= 1; /* a power of ten: one decade either side */
				db += 1;
			} else {
				db = da + 1;
			}
		}
		*lo = p10((int)da);
		*hi = p10((int)db);
		return 0;
	}
	if (a == b) {
		double w = a == 0 ? 1 : fabs(a) / 10;
		a -= w;
		b += w;
	}
	double s = vsx_ticks_nice_step(a, b, maxn, 1);
	int m, e;
	step_parts(s, &m, &e);
	*lo = scaled(floor(a / s + EPS), m, e);
	*hi = scaled(ceil(b / s - EPS), m, e);
	if (*lo == 0)
		*lo = 0;
	if (*hi == 0)
		*hi = 0;
	return s;
}
