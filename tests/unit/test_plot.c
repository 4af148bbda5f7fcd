/* The plot: ticks, autoscaling, infinite and missing values, the heat
 * map, frame, legend, and that no size crashes or draws outside. */
#include <limits.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "vsx/plot.h"

#define TOL 1e-12

static void check_ticks(const vsx_tick *t, int n, int want_n, const double *v,
			const char *const *labels)
{
	assert_int_equal(n, want_n);
	for (int i = 0; i < n; i++) {
		assert_true(fabs(t[i].v - v[i]) <= TOL * fmax(1, fabs(v[i])));
		assert_string_equal(t[i].label, labels[i]);
	}
}

static void test_ticks_linear(void **state)
{
	(void)state;
	vsx_tick t[64];
	int n = vsx_ticks_linear(0, 10, 6, t, 64);
	check_ticks(t, n, 6, (double[]){ 0, 2, 4, 6, 8, 10 },
		    (const char *const[]){ "0", "2", "4", "6", "8", "10" });
	/* every label with the decimals of the step */
	n = vsx_ticks_linear(0, 1, 6, t, 64);
	check_ticks(t, n, 6, (double[]){ 0, 0.2, 0.4, 0.6, 0.8, 1 },
		    (const char *const[]){ "0.0", "0.2", "0.4", "0.6", "0.8", "1.0" });
	n = vsx_ticks_linear(-1.5, 2.5, 5, t, 64);
	check_ticks(t, n, 4, (double[]){ -1, 0, 1, 2 },
		    (const char *const[]){ "-1", "0", "1", "2" });
	n = vsx_ticks_linear(0.003, 0, 4, t, 64); /* reversed */
	check_ticks(t, n, 4, (double[]){ 0, 0.001, 0.002, 0.003 },
		    (const char *const[]){ "0.000", "0.001", "0.002", "0.003" });
	n = vsx_ticks_linear(-100, 20, 7, t, 64);
	check_ticks(t, n, 7, (double[]){ -100, -80, -60, -40, -20, 0, 20 },
		    (const char *const[]){ "-100", "-80", "-60", "-40", "-20", "0", "20" });
	n = vsx_ticks_linear(0.1, 3.5, 8, t, 64);
	check_ticks(t, n, 7, (double[]){ 0.5, 1, 1.5, 2, 2.5, 3, 3.5 },
		    (const char *const[]){ "0.5", "1.0", "1.5", "2.0", "2.5", "3.0", "3.5" });
	/* big numbers in exponent form */
	n = vsx_ticks_linear(0, 2e6, 3, t, 64);
	check_ticks(t, n, 3, (double[]){ 0, 1e6, 2e6 },
		    (const char *const[]){ "0", "1e6", "2e6" });
	/* no "-0" from rounding noise */
	n = vsx_ticks_linear(-0.3, 0.3, 7, t, 64);
	assert_int_equal(n, 7);
	assert_string_equal(t[3].label, "0.0");
	/* the cap, and input that gives nothing */
	assert_int_equal(vsx_ticks_linear(0, 10, 6, t, 3), 3);
	assert_int_equal(vsx_ticks_linear(NAN, 10, 6, t, 64), 0);
	assert_int_equal(vsx_ticks_linear(0, INFINITY, 6, t, 64), 0);
	/* never too many, even for absurd requests */
	assert_true(vsx_ticks_linear(-1e308, 1e308, 1000000, t, 64) <= 64);
	assert_true(vsx_ticks_linear(1e15, 1e15 + 1, 5, t, 64) <= 64);
}

static void test_ticks_round_out(void **state)
{
	(void)state;
	double lo = 0.3, hi = 9.7;
	vsx_ticks_round_out(&lo, &hi, 6, 0);
	assert_true(lo == 0 && hi == 10);
	lo = -3.7;
	hi = 12.2;
	vsx_ticks_round_out(&lo, &hi, 5, 0);
	assert_true(lo == -5 && hi == 15);
	lo = -95.3;
	hi = 17.1;
	vsx_ticks_round_out(&lo, &hi, 7, 0);
	assert_true(lo == -100 && hi == 20);
	/* a constant is widened, never divided by */
	lo = hi = 5;
	vsx_ticks_round_out(&lo, &hi, 5, 0);
	assert_true(lo == 4.5 && hi == 5.5);
	lo = hi = 0;
	vsx_ticks_round_out(&lo, &hi, 5, 0);
	assert_true(lo == -1 && hi == 1);
	lo = hi = -2e-7;
	vsx_ticks_round_out(&lo, &hi, 5, 0);
	assert_true(lo < -2e-7 && hi > -2e-7 && isfinite(lo) && isfinite(hi));
	/* spanning zero with maxn 2 still ends near the data */
	lo = -100;
	hi = 20;
	vsx_ticks_round_out(&lo, &hi, 2, 0);
	assert_true(lo == -100 && hi == 100);
	/* log: to decades */
	lo = 0.5;
	hi = 3.5;
	vsx_ticks_round_out(&lo, &hi, 5, 1);
	assert_true(lo == 0.1 && hi == 10);
	lo = 1;
	hi = 1000;
	vsx_ticks_round_out(&lo, &hi, 5, 1);
	assert_true(lo == 1 && hi == 1000);
	lo = hi = 10;
	vsx_ticks_round_out(&lo, &hi, 5, 1);
	assert_true(lo == 1 && hi == 100);
	lo = hi = 3;
	vsx_ticks_round_out(&lo, &hi, 5, 1);
	assert_true(lo == 1 && hi == 10);
	/* non-finite input is left alone */
	lo = NAN;
	hi = 1;
	vsx_ticks_round_out(&lo, &hi, 5, 0);
	assert_true(isnan(lo) && hi == 1);
}

static void test_ticks_log(void **state)
{
	(void)state;
	vsx_tick t[256];
	/* decades labelled, 2..9 minor */
	int n = vsx_ticks_log(0.1, 10, 10, t, 256);
	assert_int_equal(n, 19);
	for (int i = 0; i < n; i++) {
		int decade = i % 9 == 0;
		assert_int_equal(t[i].major, decade);
		assert_int_equal(t[i].label[0] != '\0', decade);
	}
	assert_string_equal(t[0].label, "0.1");
	assert_string_equal(t[9].label, "1");
	assert_string_equal(t[18].label, "10");
	assert_true(fabs(t[1].v - 0.2) < TOL && fabs(t[10].v - 2) < TOL);
	/* too many decades for maxn: every third labelled, exponent form */
	n = vsx_ticks_log(1, 1e6, 3, t, 256);
	int nl = 0;
	const char *want[] = { "1", "1e3", "1e6" };
	for (int i = 0; i < n; i++)
		if (t[i].label[0]) {
			assert_true(nl < 3);
			assert_string_equal(t[i].label, want[nl]);
			nl++;
		}
	assert_int_equal(nl, 3);
	/* 1e-3 .. 1e4 (8 decades) with room for 2 labels: every fifth
	 * decade, and of the two residues the one labelling two of them
	 * (1e-3 and 1e2), not exponents divisible by 5 (only 1) */
	n = vsx_ticks_log(1e-3, 1e4, 2, t, 256);
	nl = 0;
	const char *want2[] = { "0.001", "100" };
	for (int i = 0; i < n; i++)
		if (t[i].label[0]) {
			assert_true(nl < 2);
			assert_string_equal(t[i].label, want2[nl]);
			nl++;
		}
	assert_int_equal(nl, 2);
	/* under two decades: 2 and 5 labelled too */
	n = vsx_ticks_log(0.3, 5, 6, t, 256);
	assert_int_equal(n, 12); /* 0.3 .. 0.9, 1 .. 5 */
	const char *lab[] = { "", "", "0.5", "", "", "", "", "1", "2", "", "", "5" };
	for (int i = 0; i < n; i++)
		assert_string_equal(t[i].label, lab[i]);
	/* narrower still: linear ticks */
	n = vsx_ticks_log(2, 4, 5, t, 256);
	check_ticks(t, n, 5, (double[]){ 2, 2.5, 3, 3.5, 4 },
		    (const char *const[]){ "2.0", "2.5", "3.0", "3.5", "4.0" });
	/* many decades: no minors, within the cap */
	n = vsx_ticks_log(1e-300, 1e300, 7, t, 256);
	assert_true(n > 0 && n <= 256);
	for (int i = 0; i < n; i++)
		assert_int_equal(t[i].major, 1);
	assert_int_equal(vsx_ticks_log(0, 10, 5, t, 256), 0);
	assert_int_equal(vsx_ticks_log(-1, 10, 5, t, 256), 0);
	assert_int_equal(vsx_ticks_log(10, 1, 5, t, 256), 0);
}

/* ---- plots ---- */

static vsx_plot_spec spec(int mode)
{
	vsx_plot_spec s = { NULL, NULL, NULL, NAN, NAN, NAN, NAN, 0, 0, mode, 0, 0, 0, 0, 0 };
	return s;
}

static const char *cell(const vsx_grid *g, int col, int row)
{
	return g->cells[row * g->cols + col].text;
}

static int blank(const vsx_grid *g, int col, int row)
{
	const char *t = cell(g, col, row);
	return !*t || !strcmp(t, " ");
}

/* a row as text, blanks as spaces, trailing blanks dropped */
static char *row_text(const vsx_grid *g, int row, char *buf, size_t n)
{
	size_t len = 0;
	buf[0] = '\0';
	for (int c = 0; c < g->cols; c++) {
		const char *t = cell(g, c, row);
		if (!*t)
			t = " ";
		size_t l = strlen(t);
		assert_true(len + l < n);
		memcpy(buf + len, t, l);
		len += l;
	}
	while (len && buf[len - 1] == ' ')
		len--;
	buf[len] = '\0';
	return buf;
}

static void test_autoscale(void **state)
{
	(void)state;
	vsx_plot_spec s = spec(VSX_CANVAS_ASCII);
	/* the data range, y rounded outward to ticks */
	vsx_plot *p = vsx_plot_alloc(40, 20, &s);
	double x[] = { 1, 2, 3, 4 }, y[] = { 0.3, 9.7, 4, NAN };
	vsx_plot_series(p, 4, x, y, 0, NULL);
	double x0, x1, y0, y1;
	vsx_plot_range(p, &x0, &x1, &y0, &y1);
	assert_true(x0 == 1 && x1 == 3); /* x of a NAN y is no data */
	assert_true(y0 == 0 && y1 == 10);
	vsx_plot_free(p);

	/* a constant series */
	p = vsx_plot_alloc(40, 20, &s);
	double c[] = { 5, 5, 5, 5 };
	vsx_plot_series(p, 4, x, c, 0, NULL);
	vsx_plot_range(p, &x0, &x1, &y0, &y1);
	assert_true(isfinite(y0) && isfinite(y1) && y0 < 5 && y1 > 5);
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 40, 20), 0);
	vsx_plot_render(p, &g, 0, 0);
	vsx_plot_free(p);

	/* one point: both ranges widened */
	p = vsx_plot_alloc(40, 20, &s);
	vsx_plot_series(p, 1, x, c, 0, NULL);
	vsx_plot_range(p, &x0, &x1, &y0, &y1);
	assert_true(x0 < 1 && x1 > 1 && y0 < 5 && y1 > 5);
	vsx_plot_render(p, &g, 0, 0);
	vsx_plot_free(p);

	/* infinities do not take part; a fixed end stays */
	s.ymin = 0;
	p = vsx_plot_alloc(40, 20, &s);
	double yi[] = { 1, INFINITY, 7.5, -INFINITY };
	vsx_plot_series(p, 4, x, yi, 0, NULL);
	vsx_plot_range(p, &x0, &x1, &y0, &y1);
	assert_true(x0 == 1 && x1 == 4 && y0 == 0 && y1 == 8);
	vsx_plot_free(p);

	/* fixed ranges, and no data at all */
	s.ymin = -1;
	s.ymax = 2;
	s.xmin = 10;
	s.xmax = 0; /* reversed: swapped */
	p = vsx_plot_alloc(40, 20, &s);
	vsx_plot_range(p, &x0, &x1, &y0, &y1);
	assert_true(x0 == 0 && x1 == 10 && y0 == -1 && y1 == 2);
	vsx_plot_free(p);
	s = spec(VSX_CANVAS_ASCII);
	s.xlog = s.ylog = 1;
	p = vsx_plot_alloc(40, 20, &s);
	vsx_plot_range(p, &x0, &x1, &y0, &y1);
	assert_true(x0 > 0 && x1 > x0 && y0 > 0 && y1 > y0);
	/* log: non-positive values take no part */
	double lx[] = { -1, 0, 0.2, 30 }, ly[] = { 5, 5, 0.5, 0 };
	vsx_plot_series(p, 4, lx, ly, 0, NULL);
	vsx_plot_range(p, &x0, &x1, &y0, &y1);
	assert_true(x0 == 0.2 && x1 == 30);
	assert_true(y0 == 0.1 && y1 == 1);
	vsx_plot_render(p, &g, 0, 0);
	vsx_plot_free(p);
	vsx_grid_free(&g);
}

/* the grid cell of data (x, y) for a plot whose area is (c, r, w, h)
 * and ranges [x0, x1] x [y0, y1], linear */
static void data_cell(int mode, int c, int r, int w, int h, double x0, double x1, double y0,
		      double y1, double x, double y, int *col, int *row)
{
	int dx = mode == VSX_CANVAS_BRAILLE ? 2 : 1, dy = mode == VSX_CANVAS_BRAILLE ? 4 : 2;
	*col = c + (int)lround((x - x0) / (x1 - x0) * (w * dx - 1)) / dx;
	*row = r + (int)lround((y1 - y) / (y1 - y0) * (h * dy - 1)) / dy;
}

static void test_inf_and_nan(void **state)
{
	(void)state;
	for (int mode = 0; mode < 2; mode++) {
		vsx_plot_spec s = spec(mode);
		s.xmin = 0;
		s.xmax = 20;
		vsx_plot *p = vsx_plot_alloc(50, 16, &s);
		double x[21], y[21];
		for (int i = 0; i <= 20; i++) {
			x[i] = i;
			y[i] = 0;
		}
		y[5] = INFINITY;
		y[15] = -INFINITY;
		y[10] = NAN;
		vsx_plot_series(p, 21, x, y, 0, NULL);
		double x0, x1, y0, y1;
		vsx_plot_range(p, &x0, &x1, &y0, &y1);
		assert_true(y0 < 0 && y1 > 0); /* the finite zeros, widened */
		int c, r, w, h;
		assert_int_equal(vsx_plot_area(p, &c, &r, &w, &h), 1);
		vsx_grid g;
		assert_int_equal(vsx_grid_alloc(&g, 50, 16), 0);
		vsx_plot_render(p, &g, 0, 0);
		int col, row;
		/* +inf reaches the top row, -inf the bottom one */
		data_cell(mode, c, r, w, h, x0, x1, y0, y1, 5, 0, &col, &row);
		assert_false(blank(&g, col, r));
		data_cell(mode, c, r, w, h, x0, x1, y0, y1, 15, 0, &col, &row);
		assert_false(blank(&g, col, r + h - 1));
		/* the top dot row in ASCII is the upper dot: '\'' or ':' */
		if (mode == VSX_CANVAS_ASCII) {
			data_cell(mode, c, r, w, h, x0, x1, y0, y1, 5, 0, &col, &row);
			assert_true(!strcmp(cell(&g, col, r), "'") || !strcmp(cell(&g, col, r), ":"));
		}
		/* NAN breaks the line: a gap between x = 9 and x = 11 */
		int c9, c11;
		data_cell(mode, c, r, w, h, x0, x1, y0, y1, 9, 0, &c9, &row);
		data_cell(mode, c, r, w, h, x0, x1, y0, y1, 11, 0, &c11, &row);
		assert_true(c11 - c9 >= 2);
		for (int k = c9 + 1; k < c11; k++)
			assert_true(blank(&g, k, row));
		assert_false(blank(&g, c9 - 1, row));
		assert_false(blank(&g, c11 + 1, row));
		vsx_grid_free(&g);
		vsx_plot_free(p);
	}
}

static void test_heat(void **state)
{
	(void)state;
	/* quadrants: bottom-left 0, bottom-right 1, top-left 0.5, top-right NAN */
	const double z[4] = { 0, 1, 0.5, NAN };
	const char *ascii[4] = { "", "@", "+", "" }; /* " .:-=+*#%@": levels 0, 9, 5 */
	const char *utf8[4] = { "", "\xe2\x96\x88", "\xe2\x96\x92", "" }; /* " ░▒▓█": 0, 4, 2 */
	for (int mode = 0; mode < 2; mode++) {
		vsx_plot_spec s = spec(mode);
		s.xmin = s.ymin = 0;
		s.xmax = s.ymax = 1;
		vsx_plot *p = vsx_plot_alloc(24, 11, &s);
		vsx_plot_heat(p, 2, 2, z, 0, 1, 0);
		int c, r, w, h;
		assert_int_equal(vsx_plot_area(p, &c, &r, &w, &h), 1);
		assert_true(w % 2 == 0 && h % 2 == 0 && w >= 4 && h >= 4);
		vsx_grid g;
		assert_int_equal(vsx_grid_alloc(&g, 24, 11), 0);
		vsx_plot_render(p, &g, 0, 0);
		const char *const *want = mode == VSX_CANVAS_ASCII ? ascii : utf8;
		for (int row = 0; row < h; row++)
			for (int k = 0; k < w; k++) {
				int iz = (row < h / 2 ? 2 : 0) + (k < w / 2 ? 0 : 1);
				assert_string_equal(cell(&g, c + k, r + row), want[iz]);
			}
		/* a line is drawn over the shading; in ASCII with characters
		 * that are no shade where it crosses one */
		double lx[] = { 0, 1 }, ly[] = { 0.75, 0.75 };
		vsx_plot_series(p, 2, lx, ly, 0, NULL);
		vsx_plot_render(p, &g, 0, 0);
		int row = r + (int)lround(0.25 * (h * (mode ? 4 : 2) - 1)) / (mode ? 4 : 2);
		for (int k = 0; k < w; k++) {
			const unsigned char *t = (const unsigned char *)cell(&g, c + k, row);
			if (mode)
				assert_true(t[0] == 0xE2 && (t[1] & 0xFC) == 0xA0); /* braille */
			else if (k < w / 2)
				assert_true(t[0] && strchr("',;", t[0]) != NULL);
			else
				assert_true(t[0] && strchr("'.:", t[0]) != NULL);
		}
		vsx_grid_free(&g);
		vsx_plot_free(p);
	}
	/* a log scale, and the range from the data */
	vsx_plot_spec s = spec(VSX_CANVAS_ASCII);
	s.xmin = s.ymin = 0;
	s.xmax = s.ymax = 1;
	vsx_plot *p = vsx_plot_alloc(24, 11, &s);
	const double zl[4] = { 1, 10, 100, 1000 }; /* t = 0, 1/3, 2/3, 1 */
	vsx_plot_heat(p, 4, 1, zl, NAN, NAN, 1);
	int c, r, w, h;
	vsx_plot_area(p, &c, &r, &w, &h);
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 24, 11), 0);
	vsx_plot_render(p, &g, 0, 0);
	const char *want[4] = { "", "-", "*", "@" };
	for (int k = 0; k < w; k++) {
		int iz = (int)((k + 0.5) / w * 4);
		assert_string_equal(cell(&g, c + k, r), want[iz]);
	}
	vsx_grid_free(&g);
	vsx_plot_free(p);
}

/* no_legend: the series keep their glyphs (the legend is a plot's
 * above), the legend's row goes to the data */
static void test_no_legend(void **state)
{
	(void)state;
	char buf[1024];
	double x[] = { 0.1, 1, 10 }, y1[] = { 0, 1, 2 }, y2[] = { 2, 1, 0 };
	int h[2], c, r, w;
	for (int nl = 0; nl < 2; nl++) {
		vsx_plot_spec s = { "phase", "f [Hz]", "deg", 0.1, 10, NAN, NAN, 1, 0,
				    VSX_CANVAS_ASCII, 0, 0, nl, 0, 0 };
		vsx_plot *p = vsx_plot_alloc(60, 12, &s);
		assert_non_null(p);
		vsx_plot_series(p, 3, x, y1, VSX_COL_RED, "a");
		vsx_plot_series(p, 3, x, y2, VSX_COL_BLUE, "b");
		assert_int_equal(vsx_plot_area(p, &c, &r, &w, &h[nl]), 1);
		vsx_grid g;
		assert_int_equal(vsx_grid_alloc(&g, 60, 12), 0);
		vsx_plot_render(p, &g, 0, 0);
		int legend = 0, found_o = 0, found_x = 0;
		for (int rr = 0; rr < 12; rr++) {
			row_text(&g, rr, buf, sizeof buf);
			legend += strstr(buf, "'o. a") != NULL;
			for (int k = c; k < c + w; k++) {
				found_o += rr >= r && rr < r + h[nl] && !strcmp(cell(&g, k, rr), "o");
				found_x += rr >= r && rr < r + h[nl] && !strcmp(cell(&g, k, rr), "x");
			}
		}
		assert_int_equal(legend, !nl);
		assert_true(found_o >= 1 && found_x >= 1);
		vsx_grid_free(&g);
		vsx_plot_free(p);
	}
	assert_int_equal(h[1], h[0] + 1);
}

/* a NAN marker line keeps its tag letter but is neither drawn nor in
 * the legend: the next line is still C */
static void test_nan_vline_keeps_tag(void **state)
{
	(void)state;
	char buf[1024];
	vsx_plot_spec s = { NULL, "f [Hz]", NULL, 0.1, 10, 0, 1, 1, 0, VSX_CANVAS_ASCII, 0, 0, 0, 0, 0 };
	vsx_plot *p = vsx_plot_alloc(60, 12, &s);
	assert_non_null(p);
	double x[] = { 0.1, 10 }, y[] = { 0.5, 0.5 };
	vsx_plot_series(p, 2, x, y, 0, "a");
	vsx_plot_vline(p, 0.3, 0, "one");
	vsx_plot_vline(p, NAN, 0, "two");
	vsx_plot_vline(p, 3, 0, "three");
	int c, r, w, h;
	assert_int_equal(vsx_plot_area(p, &c, &r, &w, &h), 1);
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 60, 12), 0);
	vsx_plot_render(p, &g, 0, 0);
	row_text(&g, r - 1, buf, sizeof buf);
	assert_non_null(strchr(buf, 'A'));
	assert_null(strchr(buf, 'B'));
	assert_non_null(strchr(buf, 'C'));
	/* C above x = 3 */
	int col = c + (int)lround((log10(3) + 1) / 2 * (w - 1));
	assert_string_equal(cell(&g, col, r - 1), "C");
	int legend = -1;
	for (int rr = r + h; rr < 12; rr++)
		if (strstr(row_text(&g, rr, buf, sizeof buf), "A: one"))
			legend = rr;
	assert_true(legend > 0);
	row_text(&g, legend, buf, sizeof buf);
	assert_non_null(strstr(buf, "C: three"));
	assert_null(strstr(buf, "two"));
	vsx_grid_free(&g);
	vsx_plot_free(p);
}

static void test_frame_legend(void **state)
{
	(void)state;
	char buf[1024];
	vsx_plot_spec s = { "Title", "f [Hz]", "|G| [dB]", 0.1, 10, NAN, NAN, 1, 0,
			    VSX_CANVAS_ASCII, 1, 0, 0, 0, 0 };
	vsx_plot *p = vsx_plot_alloc(60, 20, &s);
	double x[] = { 0.1, 1, 10 }, y1[] = { 0, 1, 2 }, y2[] = { 2, 1, 0 };
	vsx_plot_series(p, 3, x, y1, VSX_COL_RED, "a");
	vsx_plot_series(p, 3, x, y2, VSX_COL_BLUE, "b");
	vsx_plot_vline(p, 2, VSX_COL_GREEN, "f_n");
	vsx_plot_hline(p, 1.5, VSX_COL_YELLOW, "lvl");
	vsx_plot_vline(p, 3, VSX_COL_GREEN, NULL); /* unlabelled: no legend entry */
	vsx_plot_mark(p, 1, 1, "*", VSX_COL_CYAN);
	int c, r, w, h;
	assert_int_equal(vsx_plot_area(p, &c, &r, &w, &h), 1);
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 60, 20), 0);
	vsx_plot_render(p, &g, 0, 0);
	/* the frame around the area */
	assert_string_equal(cell(&g, c - 1, r - 1), "+");
	assert_string_equal(cell(&g, c + w, r - 1), "+");
	assert_string_equal(cell(&g, c - 1, r + h), "+");
	assert_string_equal(cell(&g, c + w, r + h), "+");
	assert_string_equal(cell(&g, c + w, r + 1), "|");
	/* title and y label share the top row, then the frame */
	assert_int_equal(r, 2);
	row_text(&g, 0, buf, sizeof buf);
	assert_true(!strncmp(buf, "|G| [dB]", 8));
	assert_non_null(strstr(buf, "Title"));
	/* log x: decade labels under the frame, then the x label */
	row_text(&g, r + h + 1, buf, sizeof buf);
	assert_non_null(strstr(buf, "0.1"));
	assert_non_null(strstr(buf, " 1 "));
	assert_non_null(strstr(buf, "10"));
	assert_non_null(strstr(row_text(&g, r + h + 2, buf, sizeof buf), "f [Hz]"));
	/* the legend: each labelled item with its glyph, drawn as the plot
	 * draws it (ASCII lines are dots ' . :, a vline :, an hline - - -) */
	row_text(&g, r + h + 3, buf, sizeof buf);
	assert_non_null(strstr(buf, "'o. a"));
	assert_non_null(strstr(buf, "'x. b"));
	assert_non_null(strstr(buf, "A: f_n"));
	assert_non_null(strstr(buf, "- -B lvl"));
	assert_int_equal(r + h + 4, 20); /* nothing below */
	/* glyphs: the vline's tag on the top frame, the hline's on the right,
	 * the series' along their lines, the mark where it was put */
	int col = c + (int)lround((log10(2) + 1) / 2 * (w - 1));
	assert_string_equal(cell(&g, col, r - 1), "A");
	assert_int_equal(g.cells[(r - 1) * 60 + col].fg, VSX_COL_GREEN);
	int found_o = 0, found_x = 0, found_b = 0, found_mark = 0;
	for (int i = 0; i < 60 * 20; i++) {
		const vsx_cell *e = &g.cells[i];
		int k = i % 60, rr = i / 60;
		int in = k >= c && k < c + w && rr >= r && rr < r + h;
		found_o += in && !strcmp(e->text, "o") && e->fg == VSX_COL_RED;
		found_x += in && !strcmp(e->text, "x") && e->fg == VSX_COL_BLUE;
		found_mark += in && !strcmp(e->text, "*") && e->fg == VSX_COL_CYAN;
		found_b += k == c + w && !strcmp(e->text, "B");
	}
	assert_true(found_o >= 1 && found_x >= 1 && found_b == 1 && found_mark == 1);
	/* y tick labels right-aligned left of the frame, with their ticks */
	for (int rr = r; rr < r + h; rr++)
		if (!blank(&g, c - 3, rr))
			assert_string_equal(cell(&g, c - 1, rr), "+");
	vsx_grid_free(&g);
	vsx_plot_free(p);

	/* monochrome: no colour anywhere */
	s.color = 0;
	s.mode = VSX_CANVAS_BRAILLE;
	p = vsx_plot_alloc(60, 20, &s);
	vsx_plot_series(p, 3, x, y1, VSX_COL_RED, "a");
	vsx_plot_series(p, 3, x, y2, VSX_COL_BLUE, "b");
	vsx_plot_vline(p, 2, VSX_COL_GREEN, "f_n");
	assert_int_equal(vsx_grid_alloc(&g, 60, 20), 0);
	vsx_plot_render(p, &g, 0, 0);
	for (int i = 0; i < 60 * 20; i++)
		assert_int_equal(g.cells[i].fg, 0);
	vsx_plot_area(p, &c, &r, &w, &h);
	/* box drawing in UTF-8 mode */
	assert_string_equal(cell(&g, c - 1, r - 1), "\xe2\x94\x8c");
	assert_string_equal(cell(&g, c + w, r + h), "\xe2\x94\x98");
	row_text(&g, r + h + 3, buf, sizeof buf);
	assert_non_null(strstr(buf, "\xe2\x94\x80o\xe2\x94\x80 a"));
	vsx_grid_free(&g);
	vsx_plot_free(p);
}

/* everything at once, at every small size, in both modes, placed
 * inside a bigger grid: nothing may change outside the plot */
static vsx_plot *busy_plot(int cols, int rows, int mode)
{
	vsx_plot_spec s = { "A title that is rather long", "f [Hz]", "|q_o/tau_i| [dB]", NAN, NAN,
			    NAN, NAN, 1, 0, mode, 1, 0, 0, 0, 0 };
	vsx_plot *p = vsx_plot_alloc(cols, rows, &s);
	assert_non_null(p);
	double x[40], y[40], y2[40];
	for (int i = 0; i < 40; i++) {
		x[i] = 0.1 * pow(1.2, i);
		y[i] = 20 * log10(1 / fabs(1 - x[i] * x[i] + 1e-300));
		y2[i] = i % 7 == 3 ? NAN : -y[i];
	}
	y[10] = INFINITY;
	y2[20] = -INFINITY;
	vsx_plot_series(p, 40, x, y, VSX_COL_CYAN, "q_o/tau_i");
	vsx_plot_series(p, 40, x, y2, VSX_COL_YELLOW, "q_i/tau_i");
	vsx_plot_vline(p, 1, VSX_COL_RED, "f_n");
	vsx_plot_vline(p, INFINITY, VSX_COL_RED, "edge");
	vsx_plot_hline(p, 0, VSX_COL_GREEN, "0 dB");
	vsx_plot_mark(p, 2, 3, "\xe2\x97\x8f", VSX_COL_MAGENTA);
	double z[12] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, NAN, 10, 11 };
	vsx_plot_heat(p, 4, 3, z, NAN, NAN, 0);
	return p;
}

#define SENTINEL "\xc2\xa7" /* U+00A7, which no plot draws */

static void test_tiny_sizes(void **state)
{
	(void)state;
	for (int mode = 0; mode < 2; mode++)
		for (int cols = 1; cols <= 30; cols++)
			for (int rows = 1; rows <= 12; rows++) {
				vsx_plot *p = busy_plot(cols, rows, mode);
				vsx_grid g;
				assert_int_equal(vsx_grid_alloc(&g, cols + 4, rows + 4), 0);
				for (int i = 0; i < g.cols * g.rows; i++)
					strcpy(g.cells[i].text, SENTINEL);
				vsx_plot_render(p, &g, 2, 2);
				for (int rr = 0; rr < g.rows; rr++)
					for (int k = 0; k < g.cols; k++) {
						const char *t = cell(&g, k, rr);
						int in = k >= 2 && k < cols + 2 && rr >= 2 &&
							 rr < rows + 2;
						if (!in)
							assert_string_equal(t, SENTINEL);
						else
							assert_true(vsx_utf8_cols(t) <= 1 &&
								    strcmp(t, SENTINEL));
					}
				/* partly off the grid, and into a smaller one */
				vsx_plot_render(p, &g, -3, -2);
				vsx_plot_render(p, &g, g.cols - 1, g.rows - 1);
				vsx_grid_free(&g);
				assert_int_equal(vsx_grid_alloc(&g, 1, 1), 0);
				vsx_plot_render(p, &g, 0, 0);
				vsx_grid_free(&g);
				int c, r, w, h;
				vsx_plot_area(p, &c, &r, &w, &h);
				assert_true(c >= 0 && r >= 0 && w >= 1 && h >= 1);
				assert_true(c + w <= cols && r + h <= rows);
				vsx_plot_free(p);
			}
}

/* far offsets and a big plot: no overflow, ticks across the whole axis */
static void test_offsets_and_big(void **state)
{
	(void)state;
	vsx_plot *p = busy_plot(40, 12, VSX_CANVAS_BRAILLE);
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 10, 5), 0);
	int far[] = { INT_MIN, INT_MIN + 1, -1000000, 1000000, INT_MAX - 1, INT_MAX };
	for (int i = 0; i < 6; i++)
		for (int j = 0; j < 6; j++)
			vsx_plot_render(p, &g, far[i], far[j]);
	for (int i = 0; i < 50; i++)
		assert_string_equal(g.cells[i].text, "");
	vsx_grid_free(&g);
	vsx_plot_free(p);

	vsx_plot_spec s = spec(VSX_CANVAS_ASCII);
	s.xmin = 0;
	s.xmax = 1000;
	p = vsx_plot_alloc(3000, 400, &s);
	double x[2] = { 0, 1000 }, y[2] = { 0, 1 };
	vsx_plot_series(p, 2, x, y, 0, NULL);
	assert_int_equal(vsx_grid_alloc(&g, 3000, 400), 0);
	vsx_plot_render(p, &g, 0, 0);
	int c, r, w, h;
	vsx_plot_area(p, &c, &r, &w, &h);
	/* the last x tick label, 1000, sits under the right end */
	char buf[4096];
	row_text(&g, r + h + 1, buf, sizeof buf);
	size_t len = strlen(buf);
	assert_true(len > 4 && !strcmp(buf + len - 4, "1000"));
	assert_true((int)len >= c + w - 3);
	vsx_grid_free(&g);
	vsx_plot_free(p);
}

static void test_bad_input(void **state)
{
	(void)state;
	assert_null(vsx_plot_alloc(0, 10, NULL));
	assert_null(vsx_plot_alloc(10, -1, NULL));
	vsx_plot *p = vsx_plot_alloc(30, 10, NULL); /* defaults */
	assert_non_null(p);
	double x[2] = { 1, 2 };
	vsx_plot_series(p, 2, NULL, x, 0, "no y");
	vsx_plot_series(p, -5, x, x, 0, NULL);
	vsx_plot_series(p, 0, NULL, NULL, 99, "empty, odd colour");
	vsx_plot_mark(p, 1, 1, "", 0);
	vsx_plot_mark(p, 1, 1, NULL, 0);
	vsx_plot_mark(p, 1, 1, "\xff", 0);
	vsx_plot_heat(p, 0, 3, x, 0, 1, 0);
	vsx_plot_heat(p, 2, 1, x, 5, 5, 0); /* zmin == zmax */
	vsx_plot_vline(p, NAN, 0, "nan");
	vsx_plot_hline(p, -INFINITY, 0, NULL);
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 30, 10), 0);
	vsx_plot_render(p, &g, 0, 0);
	vsx_plot_render(p, NULL, 0, 0);
	vsx_grid_free(&g);
	vsx_plot_free(p);
	/* NULL plots are ignored */
	vsx_plot_series(NULL, 2, x, x, 0, NULL);
	vsx_plot_vline(NULL, 1, 0, NULL);
	vsx_plot_hline(NULL, 1, 0, NULL);
	vsx_plot_mark(NULL, 1, 1, "o", 0);
	vsx_plot_heat(NULL, 1, 1, x, 0, 1, 0);
	vsx_plot_render(NULL, NULL, 0, 0);
	vsx_plot_free(NULL);
	double a, b, c, d;
	vsx_plot_range(NULL, &a, &b, &c, &d);
	assert_true(isnan(a) && isnan(d));
	assert_int_equal(vsx_plot_area(NULL, NULL, NULL, NULL, NULL), 0);
}


/* ---- the issue's picture fixes ---- */

typedef struct {
	int c, r, w, h; /* the data area */
} area;

/* p rendered into a new cols x rows grid; its data area in *a */
static vsx_grid rendered(vsx_plot *p, int cols, int rows, area *a)
{
	vsx_grid g;
	assert_int_equal(vsx_plot_area(p, &a->c, &a->r, &a->w, &a->h), 1);
	assert_int_equal(vsx_grid_alloc(&g, cols, rows), 0);
	vsx_plot_render(p, &g, 0, 0);
	return g;
}

/* a plot of fixed ranges, nothing else specified */
static vsx_plot *plot_of(int cols, int rows, int mode, double x0, double x1, double y0,
			 double y1)
{
	vsx_plot_spec s = { NULL, NULL, NULL, x0, x1, y0, y1, 0, 0, mode, 0, 0, 0, 0, 0 };
	vsx_plot *p = vsx_plot_alloc(cols, rows, &s);
	assert_non_null(p);
	return p;
}

/* whether a row from `from` down holds all of the NULL-ended strings */
static int rows_have(const vsx_grid *g, int from, const char *const *want)
{
	char buf[1024];
	for (int rr = from; rr < g->rows; rr++) {
		row_text(g, rr, buf, sizeof buf);
		int all = 1;
		for (int i = 0; want[i]; i++)
			all &= strstr(buf, want[i]) != NULL;
		if (all)
			return 1;
	}
	return 0;
}

/* a range of under two decades (0.1 to 3.5 Hz) labels 2 and 5 too */
static void test_ticks_log_short(void **state)
{
	(void)state;
	vsx_tick t[64];
	int n = vsx_ticks_log(0.1, 3.5, 8, t, 64);
	const char *want[] = { "0.1", "0.2", "0.5", "1", "2" };
	int nl = 0;
	for (int i = 0; i < n; i++)
		if (t[i].label[0]) {
			assert_true(nl < 5);
			assert_string_equal(t[i].label, want[nl++]);
		}
	assert_int_equal(nl, 5);
	/* exactly two decades: the decades only, as before */
	n = vsx_ticks_log(0.1, 10, 8, t, 64);
	nl = 0;
	for (int i = 0; i < n; i++)
		nl += t[i].label[0] != '\0';
	assert_int_equal(nl, 3);
}

/* the y tick labels of a rendered plot, top to bottom */
static int y_labels(const vsx_grid *g, int c, int r, int h, char lab[][16], int cap)
{
	int n = 0;
	for (int rr = r; rr < r + h && n < cap; rr++) {
		char buf[256];
		row_text(g, rr, buf, sizeof buf);
		buf[c - 2 > 0 && c - 2 < 16 ? c - 2 : 15] = '\0';
		char *p = buf;
		while (*p == ' ')
			p++;
		if (*p)
			memcpy(lab[n++], p, strlen(p) + 1);
	}
	return n;
}

/* log_sci: every decade but 0.1 1 10 as 1e5, whatever the range */
static void test_log_sci(void **state)
{
	(void)state;
	double x[] = { 0, 1 }, y[] = { 0.01, 1e4 };
	/* 8 rows: every third decade labelled */
	const char *want[2][3] = { { "10000", "10", "0.01" }, { "1e4", "10", "1e-2" } };
	for (int sci = 0; sci < 2; sci++) {
		vsx_plot_spec s = { NULL, NULL, "W", 0, 1, 0.01, 1e4, 0, 1, VSX_CANVAS_ASCII, 0, 0, 0,
				    sci, 0 };
		vsx_plot *p = vsx_plot_alloc(40, 12, &s);
		vsx_plot_series(p, 2, x, y, 0, NULL);
		area a;
		vsx_grid g = rendered(p, 40, 12, &a);
		char lab[16][16];
		int n = y_labels(&g, a.c, a.r, a.h, lab, 16);
		assert_int_equal(n, 3);
		for (int i = 0; i < 3; i++)
			assert_string_equal(lab[i], want[sci][i]);
		vsx_grid_free(&g);
		vsx_plot_free(p);
	}
}

/* tag0 starts the letters later; a key adds a legend entry, no letter;
 * two lines in one cell show both tags, in the order of their x */
static void test_tags(void **state)
{
	(void)state;
	vsx_plot_spec s = { NULL, NULL, NULL, 0, 10, 0, 1, 0, 0, VSX_CANVAS_ASCII, 0, 0, 0, 0, 1 };
	vsx_plot *p = vsx_plot_alloc(50, 14, &s);
	double x[] = { 0, 10 }, y[] = { 0.5, 0.5 };
	vsx_plot_series(p, 2, x, y, 0, "a");
	vsx_plot_vline(p, 5.02, 0, "second");  /* added first, further right */
	vsx_plot_vline(p, 5, 0, "first");
	vsx_plot_key(p, "*", 0, "star");
	area a;
	vsx_grid g = rendered(p, 50, 14, &a);
	/* the cell of x = 5 by hand: ASCII, one dot a column */
	int col = a.c + (int)lround(0.5 * (a.w - 1));
	assert_int_equal(col, a.c + (int)lround(0.502 * (a.w - 1))); /* the same cell */
	assert_string_equal(cell(&g, col, a.r - 1), "C");     /* "first", tag0 1: B, C */
	assert_string_equal(cell(&g, col + 1, a.r - 1), "B"); /* moved aside to the right */
	assert_true(rows_have(&g, a.r + a.h, (const char *[]){ "B: second", "C: first", "* star", NULL }));
	vsx_grid_free(&g);
	vsx_plot_free(p);
}

/* dashed: a flat line drawn in dashes of 4 dots with gaps of 2 (braille,
 * 2 dots a cell: two cells on, one off); its legend sample */
static void test_dashed(void **state)
{
	(void)state;
	vsx_plot *p = plot_of(60, 12, VSX_CANVAS_BRAILLE, 0, 1, 0, 1);
	double x[] = { 0, 1 }, y[] = { 0.5, 0.5 }, y2[] = { 0.9, 0.9 };
	vsx_plot_series(p, 2, x, y, 0, "ref");
	vsx_plot_style(p, VSX_LINE_DASHED);
	vsx_plot_series(p, 2, x, y2, 0, "data");
	area a;
	vsx_grid g = rendered(p, 60, 12, &a);
	int w = a.w, row = a.r + (int)lround(0.5 * (a.h * 4 - 1)) / 4, on = 0, off = 0;
	for (int k = a.c; k < a.c + w; k++) {
		const char *t = cell(&g, k, row);
		if (!strcmp(t, "o") || !strcmp(t, "x"))
			continue;
		if (blank(&g, k, row))
			off++;
		else
			on++;
	}
	/* 2 of 3 cells on, give or take the ends and the glyphs */
	assert_true(off >= w / 3 - 3 && off <= w / 3 + 3);
	assert_true(on >= 2 * w / 3 - 6);
	assert_true(rows_have(&g, a.r + a.h, (const char *[]){ "\xe2\x94\x84o\xe2\x94\x84 ref", NULL }));
	vsx_grid_free(&g);
	vsx_plot_free(p);
}

/* stems: a column from the area's bottom to each point, its glyph on top */
static void test_stems(void **state)
{
	(void)state;
	vsx_plot *p = plot_of(40, 16, VSX_CANVAS_ASCII, 0, 4, 0, 1);
	double x[] = { 1, 3 }, y[] = { 1, 0.5 }, x2[] = { 2 }, y2[] = { 0.25 };
	vsx_plot_series(p, 2, x, y, 0, "a");
	vsx_plot_style(p, VSX_LINE_STEMS);
	vsx_plot_series(p, 1, x2, y2, 0, "b");
	vsx_plot_style(p, VSX_LINE_STEMS);
	area a;
	vsx_grid g = rendered(p, 40, 16, &a);
	int c = a.c, r = a.r, w = a.w, h = a.h;
	double px[] = { 1, 3, 2 }, py[] = { 1, 0.5, 0.25 };
	const char *glyph[] = { "o", "o", "x" };
	for (int i = 0; i < 3; i++) {
		int col, top;
		data_cell(VSX_CANVAS_ASCII, c, r, w, h, 0, 4, 0, 1, px[i], py[i], &col, &top);
		assert_string_equal(cell(&g, col, top), glyph[i]);
		for (int rr = top + 1; rr < r + h; rr++)
			assert_false(blank(&g, col, rr));
		assert_true(blank(&g, col - 2, r + h - 1) || col - 2 < c);
	}
	vsx_grid_free(&g);
	vsx_plot_free(p);
}

/* ASCII over a heat map: every cell of a labelled line is its glyph, and
 * so is its legend sample */
static void test_glyph_lines(void **state)
{
	(void)state;
	vsx_plot *p = plot_of(40, 14, VSX_CANVAS_ASCII, 0, 1, 0, 1);
	const double z[4] = { 1, 2, 3, 4 };
	vsx_plot_heat(p, 2, 2, z, NAN, NAN, 0);
	double x[] = { 0, 1 }, y[] = { 0, 1 };
	vsx_plot_series(p, 2, x, y, 0, "law");
	area a;
	vsx_grid g = rendered(p, 40, 14, &a);
	for (int k = 0; k < a.w; k++) {
		int col, row;
		double f = (double)k / (a.w - 1);
		data_cell(VSX_CANVAS_ASCII, a.c, a.r, a.w, a.h, 0, 1, 0, 1, f, f, &col, &row);
		assert_string_equal(cell(&g, col, row), "o");
	}
	assert_true(rows_have(&g, a.r + a.h, (const char *[]){ "ooo law", NULL }));
	/* the shades and their count */
	const char *const *gl;
	assert_int_equal(vsx_plot_shades(VSX_CANVAS_ASCII, &gl), 10);
	assert_string_equal(gl[9], "@");
	assert_int_equal(vsx_plot_shades(VSX_CANVAS_BRAILLE, &gl), 5);
	assert_string_equal(gl[4], "\xe2\x96\x88");
	vsx_grid_free(&g);
	vsx_plot_free(p);
}

static void test_fmt(void **state)
{
	(void)state;
	char b[32];
	const double v[] = { 0.0045, 0.00449, 3.24, 130.2, 5099, 2e5, 1.5e-7, 0.08, -12.34 };
	const char *want[] = { "0.0045", "0.0045", "3.2", "130", "5100", "2e5", "1.5e-7", "0.08", "-12" };
	for (int i = 0; i < 9; i++) {
		vsx_plot_fmt(b, sizeof b, v[i], 2);
		assert_string_equal(b, want[i]);
	}
}

/* the SVG of a plot in a recording grid */
static char *plot_svg(vsx_plot *p, int cols, int rows, int col0, int row0, int color)
{
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, cols, rows), 0);
	assert_int_equal(vsx_grid_record(&g), 0);
	vsx_plot_render(p, &g, col0, row0);
	char *buf = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&buf, &len);
	assert_non_null(fp);
	assert_int_equal(vsx_grid_svg(&g, fp, color), 0);
	assert_int_equal(fclose(fp), 0);
	vsx_grid_free(&g);
	return buf;
}

/* the points of the n-th <polyline> of an SVG, in px */
static int polyline(const char *svg, int nth, double *x, double *y, int cap)
{
	const char *q = svg;
	for (int i = 0; i <= nth; i++) {
		q = strstr(q, "<polyline points=\"");
		if (!q)
			return 0;
		q += strlen("<polyline points=\"");
	}
	int n = 0;
	while (*q != '"' && n < cap) {
		char *e;
		x[n] = strtod(q, &e);
		assert_true(*e == ',');
		y[n] = strtod(e + 1, &e);
		n++;
		q = *e == ' ' ? e + 1 : e;
	}
	return n;
}

/* Recorded, a curve is one polyline through its data's places, worked
 * by hand: a dot d of the braille area sits at (d + 0.5) / 2 columns
 * (/ 4 rows), x at fraction f of the axis at dot f (2 w - 1), y at
 * (1 - f) (4 h - 1); 8 x 16 px a cell; the plot at (3, 2) of the grid */
static void test_record_curve(void **state)
{
	(void)state;
	vsx_plot_spec s = { NULL, NULL, NULL, 0, 10, -1, 1, 0, 0, VSX_CANVAS_BRAILLE, 1, 0, 0, 0, 0 };
	vsx_plot *p = vsx_plot_alloc(50, 16, &s);
	double x[11], y[11];
	for (int i = 0; i <= 10; i++) {
		x[i] = i;
		y[i] = sin(i / 3.0);
	}
	vsx_plot_series(p, 11, x, y, VSX_COL_RED, NULL);
	int c, r, w, h;
	assert_int_equal(vsx_plot_area(p, &c, &r, &w, &h), 1);
	char *svg = plot_svg(p, 60, 20, 3, 2, 1);
	double px[64], py[64];
	int n = polyline(svg, 0, px, py, 64);
	assert_int_equal(n, 11);
	for (int i = 0; i <= 10; i++) {
		double wx = 8 * (3 + c + (x[i] / 10 * (2 * w - 1) + 0.5) / 2);
		double wy = 16 * (2 + r + ((1 - (y[i] + 1) / 2) * (4 * h - 1) + 0.5) / 4);
		assert_true(fabs(px[i] - wx) < 1e-3 && fabs(py[i] - wy) < 1e-3);
	}
	assert_non_null(strstr(svg, "stroke=\"#c0392b\""));
	assert_null(strstr(svg, "<circle")); /* no braille dot as a dot */
	/* the frame and its ticks: one path, the rectangle through the middle
	 * of the border cells first */
	char want[160];
	snprintf(want, sizeof want, "<path d=\"M%g %g L%g %g L%g %g L%g %g L%g %g M", 8 * (3 + c - 0.5),
		 16 * (2 + r - 0.5), 8 * (3 + c + w + 0.5), 16 * (2 + r - 0.5), 8 * (3 + c + w + 0.5),
		 16 * (2 + r + h + 0.5), 8 * (3 + c - 0.5), 16 * (2 + r + h + 0.5), 8 * (3 + c - 0.5),
		 16 * (2 + r - 0.5));
	assert_non_null(strstr(svg, want));
	const char *f = strstr(svg, want);
	assert_null(strstr(f + 1, "<path d=\"M")); /* one path */
	free(svg);
	vsx_plot_free(p);

	/* NAN breaks a curve into pieces of one path; a point beyond the
	 * range is clipped where the line leaves the area */
	s.ymin = 0;
	s.ymax = 1;
	p = vsx_plot_alloc(50, 16, &s);
	double xs[] = { 0, 4, 5, 6, 10 }, ys[] = { 0.5, 0.5, NAN, 2, 0.5 };
	vsx_plot_series(p, 5, xs, ys, 0, NULL);
	vsx_plot_area(p, &c, &r, &w, &h);
	svg = plot_svg(p, 50, 16, 0, 0, 1);
	const char *d = strstr(svg, "<path d=\"M");
	assert_non_null(d);
	/* the first path is the curve's (the frame comes after it): two pieces */
	char piece2[64];
	double top = 16 * (r + 0.5 / 4);
	snprintf(piece2, sizeof piece2, " M");
	const char *end = strchr(d + 9, '"');
	int moves = 0;
	for (const char *q = d + 9; q < end; q++)
		moves += *q == 'M';
	assert_int_equal(moves, 2);
	/* the second piece starts on the area's top edge */
	const char *m2 = strstr(d + 10, " M") + 2;
	double mx, my;
	assert_int_equal(sscanf(m2, "%lf %lf", &mx, &my), 2);
	assert_true(fabs(my - top) < 1e-3);
	free(svg);
	vsx_plot_free(p);
}

/* a heat value t of the range under each cell: 1 + 254 t, drawn on
 * viridis: t 0 #440154, 0.5 #21918c, 1 #fde725 (log z 1, 10, 100) */
static void test_record_heat(void **state)
{
	(void)state;
	vsx_plot_spec s = { NULL, NULL, NULL, 0, 1, 0, 1, 0, 0, VSX_CANVAS_BRAILLE, 1, 0, 0, 0, 0 };
	vsx_plot *p = vsx_plot_alloc(30, 12, &s);
	const double z[3] = { 1, 10, 100 };
	vsx_plot_heat(p, 3, 1, z, NAN, NAN, 1);
	area a;
	vsx_grid g = rendered(p, 30, 12, &a);
	for (int k = 0; k < a.w; k++) {
		int iz = (int)((k + 0.5) / a.w * 3);
		assert_int_equal(g.cells[a.r * 30 + a.c + k].shade, 1 + 127 * iz);
	}
	vsx_grid_free(&g);
	char *svg = plot_svg(p, 30, 12, 0, 0, 1);
	assert_non_null(strstr(svg, "fill=\"#440154\""));
	assert_non_null(strstr(svg, "fill=\"#21918c\""));
	assert_non_null(strstr(svg, "fill=\"#fde725\""));
	free(svg);
	svg = plot_svg(p, 30, 12, 0, 0, 0); /* greys without colour */
	assert_non_null(strstr(svg, "fill=\"#f0f0f0\""));
	assert_non_null(strstr(svg, "fill=\"#303030\""));
	assert_null(strstr(svg, "fill=\"#440154\""));
	free(svg);
	vsx_plot_free(p);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ticks_linear), cmocka_unit_test(test_ticks_round_out),
		cmocka_unit_test(test_ticks_log),    cmocka_unit_test(test_autoscale),
		cmocka_unit_test(test_inf_and_nan),  cmocka_unit_test(test_heat),
		cmocka_unit_test(test_frame_legend), cmocka_unit_test(test_no_legend),
		cmocka_unit_test(test_nan_vline_keeps_tag), cmocka_unit_test(test_tiny_sizes),
		cmocka_unit_test(test_offsets_and_big), cmocka_unit_test(test_bad_input),
		cmocka_unit_test(test_ticks_log_short), cmocka_unit_test(test_log_sci),
		cmocka_unit_test(test_tags), cmocka_unit_test(test_dashed),
		cmocka_unit_test(test_stems), cmocka_unit_test(test_glyph_lines),
		cmocka_unit_test(test_fmt), cmocka_unit_test(test_record_curve),
		cmocka_unit_test(test_record_heat),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
