#include <ctype.h>
#include <stdint.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/num.h"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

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

#ifdef __SIZEOF_INT128__
__extension__ typedef unsigned __int128 u128;

static const uint64_t p5[23] = {
	1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL, 390625ULL,
	1953125ULL, 9765625ULL, 48828125ULL, 244140625ULL, 1220703125ULL, 6103515625ULL,
	30517578125ULL, 152587890625ULL, 762939453125ULL, 3814697265625ULL, 19073486328125ULL,
	95367431640625ULL, 476837158203125ULL, 2384185791015625ULL
};
#define E16 10000000000000000ULL

/* Exact shortest digits for 1e-5 <= v < 1e15 (nearly every value vsx
 * prints): v = M 2^E; with k such that v 10^k = N / 2^d has 17 digits
 * before the point, x = v 10^k = t + r / 2^d. The decimals that read
 * back as v are the integers strictly within half an ulp of x, tl ..
 * tu (when M is 2^52 the gap below is half the gap above). The
 * shortest text is the nearest decimal of 15, 16 or 17 digits (x
 * rounded to a multiple of 100, 10, 1), the first of them in tl .. tu:
 * v has 15.95 digits, so no shorter text is nearer than the 15-digit
 * one, and tl .. tu (under 23 wide) holds at most one multiple of 100.
 * The digits as 17 in *m, v ~ m 10^(e - 16). */
static void exact_digits(double v, uint64_t *m, int *eout)
{
	uint64_t bits;
	memcpy(&bits, &v, sizeof bits);
	uint64_t M = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
	int E = (int)((bits >> 52) & 0x7ff) - 1075;
	/* floor(log10(v)) or one less: log10(2) ~ 78913 / 2^18; over the
	 * range's exponents k is 1 to 22 and d 1 to 48 */
	int e = ((E + 52) * 78913) >> 18, k = 16 - e, d = -(E + k);
	/* t = floor(N / 2^d) < 10^18 fits in 64 bits; r = N mod 2^d */
	u128 N = (u128)M * p5[k];
	uint64_t lo = (uint64_t)N, hi = (uint64_t)(N >> 64), t = lo >> d | hi << (64 - d);
	if (t >= 10 * E16) { /* e was one too small */
		e++, k--, d++;
		N = (u128)M * p5[k];
		lo = (uint64_t)N, hi = (uint64_t)(N >> 64);
		t = lo >> d | hi << (64 - d);
	}
	/* branch-free from here: which way x rounds is a coin toss. An ulp
	 * is p5[k] / 2^d (1.1 to 22.2); tl uses a bias of 16 to stay
	 * unsigned. */
	uint64_t r = lo & ((1ULL << d) - 1), ulp = p5[k];
	int pow2 = M == 1ULL << 52, s = d + 1 + pow2;
	uint64_t tu = t + ((2 * r + ulp - 1) >> (d + 1));
	uint64_t tl = t + (((r << (1 + pow2)) + (16ULL << s) - ulp) >> s) - 15;
	uint64_t q15 = tu / 100 * 100;
	uint64_t c = t / 10, frac = ((t - 10 * c) << d) + r, half = 5ULL << d;
	uint64_t q16 = 10 * (c + ((frac > half) | ((frac == half) & c)));
	uint64_t q17 = t + ((2 * r > 1ULL << d) | ((2 * r == 1ULL << d) & t));
	uint64_t q = q16 - tl <= tu - tl ? q16 : q17; /* tl <= q16 <= tu: one test */
	q = q15 >= tl ? q15 : q;
	/* rounded up to the next decade: 10^(e + 1) */
	*m = q == 10 * E16 ? E16 : q;
	*eout = q == 10 * E16 ? e + 1 : e;
}

/* hi, lo < 10^8 as eight digit values each, the first in the lowest
 * byte (add '0' to each for the text) */
#ifdef __SSE2__
static inline void digits16(uint32_t hi, uint32_t lo, uint64_t *dhi, uint64_t *dlo)
{
	/* both halves at once: x / 10000 and x % 10000, then each 4-digit
	 * group's digits as x / 1000, x / 100, x / 10, x (mulhi by 2^16 /
	 * 10^j, then a shift) less ten times the one before */
	const __m128i div_pow = _mm_set_epi16(-32768, 13108, 5243, 8389, -32768, 13108, 5243, 8389);
	const __m128i shift = _mm_set_epi16(-32768, 8192, 2048, 128, -32768, 8192, 2048, 128);
	__m128i x = _mm_set_epi64x(lo, hi);
	__m128i q = _mm_srli_epi64(_mm_mul_epu32(x, _mm_set1_epi32((int)0xd1b71759)), 45);
	__m128i rem = _mm_sub_epi32(x, _mm_mul_epu32(q, _mm_set1_epi32(10000)));
	__m128i g[2] = { _mm_unpacklo_epi16(q, rem), _mm_unpackhi_epi16(q, rem) };
	for (int i = 0; i < 2; i++) {
		__m128i v = _mm_slli_epi64(g[i], 2);
		v = _mm_unpacklo_epi16(v, v);
		v = _mm_unpacklo_epi32(v, v);
		v = _mm_mulhi_epu16(_mm_mulhi_epu16(v, div_pow), shift);
		g[i] = _mm_sub_epi16(v, _mm_slli_epi64(_mm_mullo_epi16(v, _mm_set1_epi16(10)), 16));
	}
	__m128i d = _mm_packus_epi16(g[0], g[1]);
	*dhi = (uint64_t)_mm_cvtsi128_si64(d);
	*dlo = (uint64_t)_mm_cvtsi128_si64(_mm_unpackhi_epi64(d, d));
}
#else
static inline uint64_t digits8(uint32_t n)
{
	uint64_t x = n / 10000 | (uint64_t)(n % 10000) << 32;
	uint64_t hundreds = ((x * 10486) >> 20) & 0x0000007f0000007fULL; /* x / 100 */
	x = (x - 100 * hundreds) << 16 | hundreds;
	uint64_t tens = ((x * 103) >> 10) & 0x000f000f000f000fULL; /* x / 10 */
	return (x - 10 * tens) << 8 | tens;
}

static inline void digits16(uint32_t hi, uint32_t lo, uint64_t *dhi, uint64_t *dlo)
{
	*dhi = digits8(hi);
	*dlo = digits8(lo);
}
#endif

/* the text is built in 64-bit words, its first byte the lowest */
static void put64(char *o, uint64_t x)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
	x = __builtin_bswap64(x);
#endif
	memcpy(o, &x, 8);
}

/* the fixed-point text of m 10^(e - 16) (17 digits, -5 <= e <= 14)
 * at o, from registers (no bytes read back) */
static char *put_fixed(char *o, uint64_t m, int e)
{
	const uint64_t zeros = 0x3030303030303030ULL;
	uint64_t top = m / 100000000, first = m / E16, hi, lo;
	digits16((uint32_t)(top - first * 100000000), (uint32_t)(m - top * 100000000), &hi, &lo);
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

/* outside the fast path: the C library's shortest "%.Ng" that reads
 * back */
static int fmt_general(char *buf, double v)
{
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

int vsx_fmt_double(char *buf, double v)
{
#ifdef __SIZEOF_INT128__
	uint64_t m;
	int e;
	if (fabs(v) >= 1e-5 && fabs(v) < 1e15) {
		exact_digits(fabs(v), &m, &e);
		char *o = buf;
		*o = '-';
		o = put_fixed(o + (v < 0), m, e);
		*o = '\0';
		return (int)(o - buf);
	}
#endif
	return fmt_general(buf, v);
}
