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

/* the fast path builds the text in 64-bit words, first byte lowest */
#if defined(__SIZEOF_INT128__) && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#define FAST_FMT 1
__extension__ typedef unsigned __int128 u128;

static const uint64_t p5[23] = {
	1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL, 390625ULL,
	1953125ULL, 9765625ULL, 48828125ULL, 244140625ULL, 1220703125ULL, 6103515625ULL,
	30517578125ULL, 152587890625ULL, 762939453125ULL, 3814697265625ULL, 19073486328125ULL,
	95367431640625ULL, 476837158203125ULL, 2384185791015625ULL
};
#define E16 10000000000000000ULL

/* The nearest multiple of p to x = t + r 2^-d (ties to an even one),
 * with c = t / p, in *q; whether it reads back as v, whose ulp is
 * lim 2^-d (when v's significand is 2^52, pow2, the gap below is half
 * that). */
static inline int near_multiple(uint64_t t, uint64_t c, uint64_t r, int d, uint64_t p,
				uint64_t lim, uint64_t pow2, uint64_t *q)
{
	/* branch-free: which way it rounds is a coin toss */
	uint64_t frac = ((t - c * p) << d) + r, full = p << d, half = full >> 1;
	uint64_t up = (frac > half) | ((frac == half) & c);
	uint64_t err = up ? full - frac : frac;
	*q = (c + up) * p;
	return err << (1 + (pow2 & !up & (frac != 0))) < lim;
}

/* Exact shortest digits for 1e-5 <= v < 1e15 (nearly every value vsx
 * prints): v = M 2^E; with k such that v 10^k = N / 2^d has 17 digits
 * before the point, t = floor(v 10^k), the nearest decimals of 15, 16
 * and 17 digits are t rounded to a multiple of 100, 10 and 1. The first
 * that reads back is the shortest (v has 15.95 digits: no shorter text
 * can be nearer than the 15-digit one, and none other is within half
 * an ulp). The digits as 17 in *m, v ~ m 10^(e - 16); -1 outside the
 * range (not reached). */
static int exact_digits(double v, uint64_t *m, int *eout)
{
	uint64_t bits;
	memcpy(&bits, &v, sizeof bits);
	uint64_t M = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
	int E = (int)((bits >> 52) & 0x7ff) - 1075;
	/* floor(log10(v)) or one less: log10(2) ~ 78913 / 2^18 */
	int e = ((E + 52) * 78913) >> 18, k = 16 - e, d = -(E + k);
	if (k < 1 || k > 22 || d < 0 || d > 52)
		return -1;
	u128 N = (u128)M * p5[k], T = N >> d;
	if (T >= 10 * E16) { /* e was one too small */
		e++, k--, d++;
		N = (u128)M * p5[k];
		T = N >> d;
	}
	uint64_t t = (uint64_t)T, r = (uint64_t)N & ((1ULL << d) - 1), q15, q16, q17;
	uint64_t pow2 = M == 1ULL << 52;
	int ok15 = near_multiple(t, t / 100, r, d, 100, p5[k], pow2, &q15);
	int ok16 = near_multiple(t, t / 10, r, d, 10, p5[k], pow2, &q16);
	near_multiple(t, t, r, d, 1, p5[k], pow2, &q17);
	uint64_t q = ok15 ? q15 : ok16 ? q16 : q17;
	/* rounded up to the next decade: 10^(e + 1) */
	*m = q == 10 * E16 ? E16 : q;
	*eout = q == 10 * E16 ? e + 1 : e;
	return 0;
}

/* n < 10^8 as eight digit values, the first in the lowest byte (add
 * '0' to each for the text) */
static inline uint64_t digits8(uint32_t n)
{
	uint64_t x = n / 10000 | (uint64_t)(n % 10000) << 32;
	uint64_t hundreds = ((x * 10486) >> 20) & 0x0000007f0000007fULL; /* x / 100 */
	x = (x - 100 * hundreds) << 16 | hundreds;
	uint64_t tens = ((x * 103) >> 10) & 0x000f000f000f000fULL; /* x / 10 */
	return (x - 10 * tens) << 8 | tens;
}

static void put64(char *o, uint64_t x)
{
	memcpy(o, &x, 8);
}

/* the fixed-point text of m 10^(e - 16) (17 digits, -5 <= e <= 14)
 * at o, from registers (no bytes read back) */
static char *put_fixed(char *o, uint64_t m, int e)
{
	const uint64_t zeros = 0x3030303030303030ULL;
	uint64_t top = m / 100000000, first = top / 100000000;
	uint64_t hi = digits8((uint32_t)(top - first * 100000000)),
		 lo = digits8((uint32_t)(m - top * 100000000));
	/* significant digits: trailing zeros are zero bytes at the top */
	int nd = lo ? 17 - __builtin_clzll(lo) / 8 : hi ? 9 - __builtin_clzll(hi) / 8 : 1;
	/* the 17 digits: a = S[0..7], b = S[8..15], c = S[16] */
	hi += zeros, lo += zeros;
	uint64_t a = (first + '0') | hi << 8, b = hi >> 56 | lo << 8, c = lo >> 56;
	if (e < 0) { /* 0.000ddd: 1 - e characters before the digits */
		put64(o, 0x3030303030302e30ULL); /* "0.000000" */
		put64(o + 1 - e, a);
		put64(o + 9 - e, b);
		o[17 - e] = (char)c;
		return o + 1 - e + nd;
	}
	put64(o, a); /* the digits before the point, zeros past nd */
	put64(o + 8, b);
	if (nd <= e + 1)
		return o + e + 1;
	o[e + 1] = '.';
	/* the digits after it, S[e + 1 ...] */
	if (e < 7) {
		int s = 8 * (e + 1);
		put64(o + e + 2, a >> s | b << (64 - s));
		put64(o + e + 10, b >> s | c << (64 - s));
	} else {
		int s = 8 * (e - 7);
		put64(o + e + 2, b >> s | (c << 1) << (63 - s));
		o[e + 10] = (char)(c >> s); /* S[16] when e is 7 */
	}
	return o + nd + 1;
}
#endif

int vsx_fmt_double(char *buf, double v)
{
#ifdef FAST_FMT
	uint64_t m;
	int e;
	if (fabs(v) >= 1e-5 && fabs(v) < 1e15 && exact_digits(fabs(v), &m, &e) == 0) {
		char *o = buf;
		*o = '-';
		o = put_fixed(o + (v < 0), m, e);
		*o = '\0';
		return (int)(o - buf);
	}
#endif
	if (isnan(v))
		return snprintf(buf, VSX_NUM_BUF, "nan");
	if (isinf(v))
		return snprintf(buf, VSX_NUM_BUF, v > 0 ? "inf" : "-inf");
	if (v == 0)
		return snprintf(buf, VSX_NUM_BUF, signbit(v) ? "-0" : "0");
	for (int p = 1; p < 17; p++) {
		int n = snprintf(buf, VSX_NUM_BUF, "%.*g", p, v);
		if (strtod(buf, NULL) == v)
			return n;
	}
	return snprintf(buf, VSX_NUM_BUF, "%.17g", v);
}
