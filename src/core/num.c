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
 * prints): v = M 2^E; with k such that v 10^k = N / 2^d has 17 digits
 * before the point, t = floor(v 10^k), the nearest decimals of 15, 16
 * and 17 digits are t rounded to a multiple of 100, 10 and 1. The first
 * within half an ulp of v is the shortest (v has 15.95 digits: no
 * shorter text can be nearer than the 15-digit one). Returns the digits
 * as m, scaled so that v ~ m 10^(e - 16), or -1 outside the range. */
static int exact_digits(double v, unsigned long long *mout, int *eout)
{
	uint64_t bits;
	memcpy(&bits, &v, sizeof bits);
	int be = (int)((bits >> 52) & 0x7ff);
	if (be == 0)
		return -1; /* subnormal: not in range anyway */
	unsigned long long M = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
	int E = be - 1075;
	static const unsigned long long p5[28] = {
		1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL, 390625ULL,
		1953125ULL, 9765625ULL, 48828125ULL, 244140625ULL, 1220703125ULL,
		6103515625ULL, 30517578125ULL, 152587890625ULL, 762939453125ULL,
		3814697265625ULL, 19073486328125ULL, 95367431640625ULL, 476837158203125ULL,
		2384185791015625ULL, 11920928955078125ULL, 59604644775390625ULL,
		298023223876953125ULL, 1490116119384765625ULL, 7450580596923828125ULL
	};
	/* floor(log10(v)) or one less: log10(2) ~ 78913 / 2^18 */
	int e = ((E + 52) * 78913) >> 18;
	for (int tries = 0; tries < 2; tries++, e++) {
		int k = 16 - e, d = -(E + k);
		if (k < 0 || k > 27 || d < 0 || d > 100)
			return -1;
		u128 N = (u128)M * p5[k];
		u128 T = N >> d, r = N - (T << d); /* N / 2^d = T + r / 2^d */
		if (T >= p10[17])
			continue; /* e was one too small */
		unsigned long long t = (unsigned long long)T;
		u128 lim = p5[k]; /* one ulp of v, in units of 2^-d 10^-k, is 2 lim */
		for (int j = 2; j >= 0; j--) {
			unsigned long long p = p10[j], q = t / p;
			u128 frac = ((u128)(t % p) << d) + r, half = ((u128)p << d) >> 1;
			if (frac && (frac > half || (frac == half && (q & 1))))
				q++;
			unsigned long long Q = q * p;
			/* |Q 2^d - N| = |(Q - t) 2^d - r| */
			u128 err;
			int below;
			if (Q >= t) {
				u128 a = (u128)(Q - t) << d;
				err = a >= r ? a - r : r - a;
				below = a < r;
			} else {
				err = ((u128)(t - Q) << d) + r;
				below = 1;
			}
			int lower_gap_small = M == (1ULL << 52) && below;
			if (j == 0 || (lower_gap_small ? 4 * err < lim : 2 * err < lim)) {
				/* rounded up to the next decade: 10^(e + 1) */
				*mout = Q == p10[17] ? p10[16] : Q;
				*eout = Q == p10[17] ? e + 1 : e;
				return 17 - j;
			}
		}
	}
	return -1;
}
#endif

static const char pairs[] =
	"00010203040506070809101112131415161718192021222324252627282930313233343536373839"
	"40414243444546474849505152535455565758596061626364656667686970717273747576777879"
	"8081828384858687888990919293949596979899";

/* v < 10^8 as exactly eight digits */
static void put8(char *o, uint32_t v)
{
	uint32_t a = v / 10000, b = v % 10000;
	memcpy(o, pairs + 2 * (a / 100), 2);
	memcpy(o + 2, pairs + 2 * (a % 100), 2);
	memcpy(o + 4, pairs + 2 * (b / 100), 2);
	memcpy(o + 6, pairs + 2 * (b % 100), 2);
}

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
	char d[24], *end = d + sizeof d, *q;
	while (m % 10 == 0)
		m /= 10;
	/* m < 10^17: three blocks of eight digits, written independently */
	put8(d + 16, (uint32_t)(m % 100000000));
	m /= 100000000;
	put8(d + 8, (uint32_t)(m % 100000000));
	put8(d, (uint32_t)(m / 100000000));
	for (q = d; *q == '0'; q++)
		;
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
