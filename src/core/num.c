#include <ctype.h>
#include <stdint.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/num.h"

static const char *skip_blank(const char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	return s;
}

int vsx_parse_double(const char *s, double *out)
{
	char *end;
	s = skip_blank(s);
	/* strtod accepts hex floats, "nan" and "inf": refuse them */
	if (!*s || !(isdigit((unsigned char)*s) || *s == '-' || *s == '+' ||
		     *s == '.'))
		return -1;
	for (const char *c = s; *c; c++)
		if (*c == 'x' || *c == 'X' || *c == 'n' || *c == 'N' ||
		    *c == 'i' || *c == 'I')
			return -1;
	errno = 0;
	double v = strtod(s, &end);
	/* ERANGE on underflow to a subnormal is fine; to zero or overflow not */
	if (end == s || !isfinite(v) || (errno == ERANGE && (v == 0 || fabs(v) >= 1)))
		return -1;
	if (*skip_blank(end))
		return -1;
	*out = v;
	return 0;
}

int vsx_parse_int(const char *s, long *out)
{
	char *end;
	s = skip_blank(s);
	if (!*s)
		return -1;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (end == s || errno == ERANGE || *skip_blank(end))
		return -1;
	*out = v;
	return 0;
}

static const unsigned long long p10[20] = {
	1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL, 10000000ULL,
	100000000ULL, 1000000000ULL, 10000000000ULL, 100000000000ULL, 1000000000000ULL,
	10000000000000ULL, 100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
	100000000000000000ULL, 1000000000000000000ULL, 10000000000000000000ULL
};

#ifdef __SIZEOF_INT128__
__extension__ typedef unsigned __int128 u128;

/* Exact shortest digits for 1e-5 <= v < 1e15 (nearly every value vsx
 * prints): v = M 2^E, candidate m of prec digits is round(v 10^k),
 * kept when |m 10^-k - v| is below half an ulp. */
static int exact_digits(double v, unsigned long long *mout, int *eout)
{
	uint64_t bits;
	memcpy(&bits, &v, sizeof bits);
	int be = (int)((bits >> 52) & 0x7ff);
	if (be == 0)
		return -1; /* subnormal: not in range anyway */
	unsigned long long M = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
	int E = be - 1075;
	/* floor(log10(v)) or one less: log10(2) ~ 78913 / 2^18 */
	int e0 = ((E + 52) * 78913) >> 18;
	static const unsigned long long p5[28] = {
		1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL, 390625ULL,
		1953125ULL, 9765625ULL, 48828125ULL, 244140625ULL, 1220703125ULL,
		6103515625ULL, 30517578125ULL, 152587890625ULL, 762939453125ULL,
		3814697265625ULL, 19073486328125ULL, 95367431640625ULL, 476837158203125ULL,
		2384185791015625ULL, 11920928955078125ULL, 59604644775390625ULL,
		298023223876953125ULL, 1490116119384765625ULL, 7450580596923828125ULL
	};
	for (int prec = 15; prec <= 17; prec++) {
		int e = e0; /* a carry at one precision is not one at the next */
		for (int tries = 0; tries < 3; tries++) {
			int k = prec - 1 - e, s = E + k;
			if (k < 0 || k > 27 || s > 0 || s < -100)
				return -1;
			int d = -s;
			u128 N = (u128)M * p5[k]; /* v 10^k = N / 2^d */
			u128 q = d >= 128 ? 0 : N >> d;
			u128 r = N - (q << d);
			u128 half = (u128)1 << (d - 1 + (d == 0));
			if (d == 0)
				r = 0;
			if (r > half || (r == half && (q & 1)))
				q++;
			unsigned long long lo = p10[prec - 1], hi = p10[prec];
			if (q >= hi) {
				e++;
				continue;
			}
			if (q < lo) {
				e--;
				continue;
			}
			/* error |q 2^d - N| against half an ulp, 5^k 2^(d-d)/2 */
			u128 qd = q << d;
			u128 err = qd > N ? qd - N : N - qd;
			u128 lim = p5[k];
			int lower_gap_small = (M == (1ULL << 52)) && qd < N;
			if (prec == 17 || (lower_gap_small ? 4 * err < lim : 2 * err < lim)) {
				*mout = (unsigned long long)q;
				*eout = e;
				return prec;
			}
			break;
		}
	}
	return -1;
}
#endif

int vsx_fmt_double(char *buf, double v)
{
	if (isnan(v))
		return snprintf(buf, VSX_NUM_BUF, "nan");
	if (isinf(v))
		return snprintf(buf, VSX_NUM_BUF, v > 0 ? "inf" : "-inf");
	if (v == 0)
		return snprintf(buf, VSX_NUM_BUF, signbit(v) ? "-0" : "0");
	double av = fabs(v);
	unsigned long long m = 0;
	int e = 0;
#ifdef __SIZEOF_INT128__
	if (!(av >= 1e-5 && av < 1e15) || exact_digits(av, &m, &e) < 0)
		goto slow;
#else
	goto slow;
#endif
	static const char pairs[] =
		"00010203040506070809101112131415161718192021222324252627282930313233343536373839"
		"40414243444546474849505152535455565758596061626364656667686970717273747576777879"
		"8081828384858687888990919293949596979899";
	char d[24], *end = d + sizeof d, *q = end;
	while (m % 10 == 0)
		m /= 10;
	for (; m >= 100; m /= 100) {
		q -= 2;
		memcpy(q, pairs + 2 * (m % 100), 2);
	}
	if (m >= 10) {
		q -= 2;
		memcpy(q, pairs + 2 * m, 2);
	} else {
		*--q = (char)('0' + m);
	}
	int nd = (int)(end - q); /* significant digits, first at q */
	char *o = buf;
	if (v < 0)
		*o++ = '-';
	if (e < 0) {
		*o++ = '0';
		*o++ = '.';
		for (int z = -1; z > e; z--)
			*o++ = '0';
		memcpy(o, q, (size_t)nd);
		o += nd;
	} else if (nd <= e + 1) {
		memcpy(o, q, (size_t)nd);
		o += nd;
		for (int z = nd; z <= e; z++)
			*o++ = '0';
	} else {
		memcpy(o, q, (size_t)e + 1);
		o += e + 1;
		*o++ = '.';
		memcpy(o, q + e + 1, (size_t)(nd - e - 1));
		o += nd - e - 1;
	}
	*o = '\0';
	return (int)(o - buf);
slow:
	for (int p = 1; p < 17; p++) {
		int n = snprintf(buf, VSX_NUM_BUF, "%.*g", p, v);
		if (strtod(buf, NULL) == v)
			return n;
	}
	return snprintf(buf, VSX_NUM_BUF, "%.17g", v);
}
