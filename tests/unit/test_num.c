/* Unit tests of src/core/num.c: strict parsing and shortest round-trip
 * formatting. Expected values come from the C library (strtod, "%.*g"),
 * which is independent of vsx's own digit generation. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "check.h"

#include "vsx/num.h"

static uint64_t rng_state = 0x9e3779b97f4a7c15ULL;

static uint64_t rng(void)
{
	return test_rng(&rng_state);
}

static double uniform(void)
{
	return test_uniform(&rng_state);
}

static double from_bits(uint64_t b)
{
	double v;
	memcpy(&v, &b, sizeof v);
	return v;
}

static int same_bits(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

/* significant digits of a decimal text (leading and trailing zeros and
 * the exponent dropped), e.g. "-0.00120" -> "12", "1.5e+07" -> "15" */
static void digits_of(const char *s, char *out)
{
	char tmp[64];
	size_t n = 0;
	for (; *s && *s != 'e' && *s != 'E'; s++)
		if (*s >= '0' && *s <= '9')
			tmp[n++] = *s;
	tmp[n] = '\0';
	size_t a = 0;
	while (a < n && tmp[a] == '0')
		a++;
	while (n > a && tmp[n - 1] == '0')
		n--;
	memcpy(out, tmp + a, n - a);
	out[n - a] = '\0';
}

static int roundtrips_at(double v, int p, char *buf)
{
	snprintf(buf, 64, "%.*g", p, v);
	return strtod(buf, NULL) == v;
}

/* The text vsx must print for v (finite, not zero), from the C
 * library's d significant digits ("%.*e"): fixed-point for 1e-5 <= |v|
 * < 1e15, trailing zeros dropped; outside, the "%.*g" text. */
static void reference_text(double v, int d, char *out)
{
	char sci[64], dig[32];
	if (!(fabs(v) >= 1e-5 && fabs(v) < 1e15)) {
		snprintf(out, 64, "%.*g", d, v);
		return;
	}
	snprintf(sci, sizeof sci, "%.*e", d - 1, v); /* -d.ddde+XX */
	const char *s = sci;
	char *o = out;
	int n = 0;
	if (*s == '-')
		*o++ = *s++;
	for (; *s != 'e'; s++)
		if (*s != '.')
			dig[n++] = *s;
	int x = atoi(s + 1);
	while (n > 1 && dig[n - 1] == '0')
		n--;
	if (x < 0) { /* 0.000ddd */
		o += sprintf(o, "0.");
		for (int z = -1; z > x; z--)
			*o++ = '0';
		memcpy(o, dig, (size_t)n);
		o += n;
	} else if (n <= x + 1) { /* an integer: ddd000 */
		memcpy(o, dig, (size_t)n);
		o += n;
		for (int z = n; z <= x; z++)
			*o++ = '0';
	} else { /* ddd.ddd */
		memcpy(o, dig, (size_t)x + 1);
		o += x + 1;
		*o++ = '.';
		memcpy(o, dig + x + 1, (size_t)(n - x - 1));
		o += n - x - 1;
	}
	*o = '\0';
}

static unsigned long nfail;

/* One value: vsx_fmt_double must read back bit for bit, have as many
 * significant digits as the shortest "%.Ng" that reads back (and the
 * same digits: both are the nearest decimal of that length), and be
 * laid out as reference_text says. The shortest N is found from vsx's
 * own count d: "%.dg" must read back and "%.(d-1)g" must not (reading
 * back is monotone in N, since the nearest N+1-digit decimal is at
 * least as close as the N-digit one). */
static void check_one(double v)
{
	char buf[VSX_NUM_BUF + 8], ref[64] = "", dv[64] = "", dr[64];
	const char *why = NULL;
	memset(buf, 'X', sizeof buf);
	int len = vsx_fmt_double(buf, v);
	if (!(len > 0 && len < VSX_NUM_BUF && (size_t)len == strlen(buf)))
		why = "bad length";
	else if (buf[VSX_NUM_BUF] != 'X')
		why = "wrote past VSX_NUM_BUF bytes";
	else if (!same_bits(strtod(buf, NULL), v))
		why = "does not read back";
	else if (v != 0) { /* zero has no significant digits: read-back suffices */
		digits_of(buf, dv);
		int d = (int)strlen(dv);
		if (d < 1 || d > 17 || !roundtrips_at(v, d, ref))
			why = "as many digits in %g do not read back";
		else if (digits_of(ref, dr), strcmp(dv, dr) != 0)
			why = "digits differ from the nearest decimal of that length";
		else if (d > 1 && roundtrips_at(v, d - 1, ref))
			why = "not the shortest: one digit fewer reads back";
		else if (reference_text(v, d, ref), strcmp(buf, ref) != 0)
			why = "laid out unlike the reference";
	}
	if (why && nfail++ < 10)
		print_error("vsx_fmt_double(%.17g) = \"%s\": %s (\"%s\")\n", v, buf, why, ref);
}

/* Just below a power of ten the 15-digit candidate rounds up to the
 * next decade; the shortest text still lies in the lower one:
 * 1 - 2^-53 = 0.99999999999999988898..., and "0.9999999999999999"
 * (16 digits) is within half an ulp (2^-54) of it, since
 * |0.9999999999999999 - (1 - 2^-53)| = 1.1e-17 < 2^-54 = 5.6e-17. */
static void test_fmt_below_power_of_ten(void **state)
{
	(void)state;
	char buf[VSX_NUM_BUF];
	vsx_fmt_double(buf, nextafter(1.0, 0));
	assert_string_equal(buf, "0.9999999999999999");
	vsx_fmt_double(buf, nextafter(10.0, 0));
	assert_string_equal(buf, "9.999999999999998");
	vsx_fmt_double(buf, nextafter(1000.0, 0));
	assert_string_equal(buf, "999.9999999999999");
}

static void test_fmt_random_bits(void **state)
{
	(void)state;
	nfail = 0;
	/* random bit patterns: every exponent, subnormals included (100000:
	 * outside 1e-5..1e15 vsx takes its slow path, ~12 us a value) */
	for (int i = 0; i < 100000; i++) {
		double v = from_bits(rng());
		if (!isfinite(v))
			continue;
		check_one(v);
	}
	assert_int_equal(nfail, 0);
}

static void test_fmt_typical(void **state)
{
	(void)state;
	nfail = 0;
	/* the magnitudes vsx prints: 1e-6 .. 1e16, random mantissas (this
	 * spans the fast exact path 1e-5 <= |v| < 1e15 and both its ends);
	 * with the 100000 random bit patterns and the short decimals, 800000
	 * values in all */
	for (int i = 0; i < 600000; i++) {
		double m = 1 + 9 * uniform();
		int e = (int)(rng() % 22) - 6;
		double v = m * pow(10, e);
		if (rng() & 1)
			v = -v;
		check_one(v);
	}
	/* short decimals: integers scaled by powers of ten */
	for (int i = 0; i < 100000; i++) {
		double v = (double)(rng() % 10000000) / pow(10, (double)(rng() % 12));
		check_one(v);
	}
	assert_int_equal(nfail, 0);
}

static void test_fmt_edges(void **state)
{
	(void)state;
	nfail = 0;
	/* powers of two (the gap below is half the gap above), their
	 * neighbours, and the neighbours of powers of ten */
	for (int k = -1074; k <= 1023; k++) {
		double v = ldexp(1, k);
		check_one(v);
		check_one(nextafter(v, 0));
		check_one(nextafter(v, INFINITY));
		check_one(-v);
	}
	for (int k = -320; k <= 308; k++) {
		double v = pow(10, k);
		if (!isfinite(v) || v == 0)
			continue;
		check_one(v);
		check_one(nextafter(v, 0));
		check_one(nextafter(v, INFINITY));
	}
	double special[] = { 1e-5, 1e15, 9.999999999999999e14, 0.1, 0.2, 0.3, 0.1 + 0.2, 1.0 / 3,
			     2.0 / 3, M_PI, 123456789012345.0, 4503599627370496.0,
			     9007199254740993.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
			     6.81, 9.81, 0.35, 0.93, 1.15, 50, 750, 2.5, 23.382135, 1e22, 1e23,
			     9007199254740992.0, 2.2250738585072009e-308, 0.00001, 0.0001, 99999.99999999999,
			     1e14, 999999999999999.9, 0.000099999999999999991, 25.102040816326532 };
	for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
		check_one(special[i]);
	assert_int_equal(nfail, 0);
}

static void expect_fmt(double v, const char *want)
{
	char buf[VSX_NUM_BUF];
	int n = vsx_fmt_double(buf, v);
	assert_string_equal(buf, want);
	assert_int_equal(n, (int)strlen(want));
}

static void test_fmt_exact_texts(void **state)
{
	(void)state;
	/* spelled by the header: nan, inf, -inf; and texts that are the
	 * shortest possible (a single digit, or one digit after the point) */
	expect_fmt(NAN, "nan");
	expect_fmt(INFINITY, "inf");
	expect_fmt(-INFINITY, "-inf");
	expect_fmt(0.0, "0");
	expect_fmt(-0.0, "-0");
	expect_fmt(0.1, "0.1");
	expect_fmt(2.5, "2.5");
	expect_fmt(-7, "-7");
	/* 0.1 + 0.2 is the double above 0.3: needs all 17 digits */
	expect_fmt(0.1 + 0.2, "0.30000000000000004");
}

static void test_parse_accepts(void **state)
{
	(void)state;
	struct { const char *s; double v; } ok[] = {
		{ "0", 0 }, { "1.5", 1.5 }, { " 2.5 ", 2.5 }, { "\t-3e-2\t", -3e-2 },
		{ "+4", 4 }, { ".5", 0.5 }, { "5.", 5 }, { "1E3", 1000 }, { "1e308", 1e308 },
		{ "-1.7976931348623157e308", -1.7976931348623157e308 },
		{ "0.30000000000000004", 0.1 + 0.2 }, { "750", 750 },
	};
	for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
		double v = -12345;
		if (vsx_parse_double(ok[i].s, &v) != 0)
			fail_msg("vsx_parse_double(\"%s\") refused", ok[i].s);
		if (!same_bits(v, ok[i].v))
			fail_msg("vsx_parse_double(\"%s\") = %.17g, want %.17g", ok[i].s, v, ok[i].v);
	}
	double z = 1;
	assert_int_equal(vsx_parse_double("-0", &z), 0);
	assert_true(z == 0 && signbit(z));
}

static void test_parse_refuses(void **state)
{
	(void)state;
	const char *bad[] = {
		"", " ", "\t", "nan", "NaN", "-nan", "nan(0x1)", "inf", "-inf", "+inf", "INF",
		"infinity", "Infinity", "1e999", "-1e999", "1e309", "1.5x", "12abc", "1.0junk",
		"3 m", "0x10", "0X1A", "0x1p3", "-0x1.8p1", "1,5", "--1", "+-1", "1 2", "e5", "1e",
		"1e+", ".", "-", "+", "one", "1.2.3",
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		double v = -12345;
		if (vsx_parse_double(bad[i], &v) == 0)
			fail_msg("vsx_parse_double(\"%s\") accepted it as %.17g", bad[i], v);
		/* a refused text leaves the output alone */
		assert_true(v == -12345);
	}
}

/* The module's two halves must agree: whatever vsx prints for a finite
 * double, vsx reads back as the same double (presets are written with
 * vsx_fmt_double and read with vsx_parse_double). */
static void test_parse_reads_fmt(void **state)
{
	(void)state;
	unsigned long bad = 0;
	for (int i = 0; i < 100000; i++) {
		double m = 1 + 9 * uniform();
		double v = (rng() & 1 ? -m : m) * pow(10, (int)(rng() % 40) - 20);
		char buf[VSX_NUM_BUF];
		vsx_fmt_double(buf, v);
		double back;
		if (vsx_parse_double(buf, &back) || !same_bits(back, v))
			if (bad++ < 5)
				print_error("parse(fmt(%.17g)) fails: \"%s\"\n", v, buf);
	}
	assert_int_equal(bad, 0);
	/* the extremes of the finite doubles, subnormals included */
	const double ext[] = { 1.7976931348623157e308, 2.2250738585072014e-308, -0.0, 0.0,
			       4.9406564584124654e-324, 1e-310 };
	for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++) {
		char buf[VSX_NUM_BUF];
		vsx_fmt_double(buf, ext[i]);
		double back = 12345;
		if (vsx_parse_double(buf, &back) || !same_bits(back, ext[i]))
			fail_msg("vsx_parse_double(\"%s\") does not read back vsx_fmt_double(%.17g)",
				 buf, ext[i]);
	}
}

static void test_parse_int(void **state)
{
	(void)state;
	long v = 0;
	assert_int_equal(vsx_parse_int("12", &v), 0);
	assert_int_equal(v, 12);
	assert_int_equal(vsx_parse_int(" -7 ", &v), 0);
	assert_int_equal(v, -7);
	const char *bad[] = { "", " ", "1.5", "12abc", "1e3", "0x10x", "99999999999999999999999",
			      "five", "1 2" };
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		v = 424242;
		if (vsx_parse_int(bad[i], &v) == 0)
			fail_msg("vsx_parse_int(\"%s\") accepted it as %ld", bad[i], v);
		assert_int_equal(v, 424242);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_fmt_random_bits),
		cmocka_unit_test(test_fmt_typical),
		cmocka_unit_test(test_fmt_edges),
		cmocka_unit_test(test_fmt_below_power_of_ten),
		cmocka_unit_test(test_fmt_exact_texts),
		cmocka_unit_test(test_parse_accepts),
		cmocka_unit_test(test_parse_refuses),
		cmocka_unit_test(test_parse_reads_fmt),
		cmocka_unit_test(test_parse_int),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
