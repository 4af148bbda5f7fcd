/* The grid as SVG: each kind of cell becomes the element it should, at
 * the place computed by hand from the 8 x 16 px cell (braille dot
 * (i, j) of a cell at (col, row) sits at x = 8 col + 2 + 4 i,
 * y = 16 row + 2 + 4 j), text escaped, colours, the heat map's shade. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "vsx/canvas.h"

/* the SVG of g, in a malloc'ed string */
static char *svg_of(const vsx_grid *g, int color)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&buf, &len);
	assert_non_null(fp);
	assert_int_equal(vsx_grid_svg(g, fp, color), 0);
	assert_int_equal(fclose(fp), 0);
	return buf;
}

static int count(const char *s, const char *what)
{
	int n = 0;
	for (const char *p = s; (p = strstr(p, what)); p += strlen(what))
		n++;
	return n;
}

static void test_frame_and_size(void **state)
{
	(void)state;
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 3, 2), 0);
	char *s = svg_of(&g, 1);
	assert_non_null(strstr(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
	assert_non_null(strstr(s, "width=\"24\" height=\"32\" viewBox=\"0 0 24 32\""));
	assert_non_null(strstr(s, "</svg>"));
	/* an empty grid: the white page only */
	assert_int_equal(count(s, "<circle"), 0);
	assert_int_equal(count(s, "<line"), 0);
	assert_int_equal(count(s, "<text"), 0);
	free(s);
	vsx_grid_free(&g);
}

static void test_braille_dots(void **state)
{
	(void)state;
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 4, 2), 0);
	/* U+2841: dot bits 0 (left, top) and 6 (left, bottom), at (1, 1);
	 * U+28FF: all eight at (3, 0) */
	vsx_grid_text(&g, 1, 1, "\xe2\xa1\x81", VSX_COL_RED, 0);
	vsx_grid_text(&g, 3, 0, "\xe2\xa3\xbf", 0, 0);
	char *s = svg_of(&g, 1);
	assert_int_equal(count(s, "<circle"), 10);
	assert_non_null(strstr(s, "<circle cx=\"10\" cy=\"18\" r=\"1.3\" fill=\"#c0392b\"/>"));
	assert_non_null(strstr(s, "<circle cx=\"10\" cy=\"30\" r=\"1.3\" fill=\"#c0392b\"/>"));
	assert_non_null(strstr(s, "<circle cx=\"26\" cy=\"2\""));
	assert_non_null(strstr(s, "<circle cx=\"30\" cy=\"14\""));
	free(s);
	/* no colour: every dot in the default ink */
	s = svg_of(&g, 0);
	assert_int_equal(count(s, "fill=\"#1a1a1a\"/>"), 10);
	free(s);
	vsx_grid_free(&g);
}

static void test_box_lines(void **state)
{
	(void)state;
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 3, 1), 0);
	vsx_grid_text(&g, 0, 0, "\xe2\x94\x80\xe2\x94\x90\xe2\x94\x86", 0, 0); /* ─ ┐ ┆ */
	char *s = svg_of(&g, 0);
	/* ─: across the cell at mid height */
	assert_non_null(strstr(s, "<line x1=\"0\" y1=\"8\" x2=\"8\" y2=\"8\""));
	/* ┐: from the left edge to the centre, and from the centre down */
	assert_non_null(strstr(s, "<line x1=\"8\" y1=\"8\" x2=\"12\" y2=\"8\""));
	assert_non_null(strstr(s, "<line x1=\"12\" y1=\"8\" x2=\"12\" y2=\"16\""));
	/* ┆: dashed, top to bottom */
	assert_non_null(strstr(s, "<line x1=\"20\" y1=\"0\" x2=\"20\" y2=\"16\" stroke=\"#1a1a1a\" stroke-dasharray"));
	assert_int_equal(count(s, "<line"), 4);
	assert_int_equal(count(s, "<text"), 0);
	free(s);
	vsx_grid_free(&g);
}

static void test_text_runs(void **state)
{
	(void)state;
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 10, 1), 0);
	vsx_grid_text(&g, 1, 0, "a<&\" b", 0, VSX_ATTR_BOLD);
	vsx_grid_text(&g, 8, 0, "z", VSX_COL_BLUE, 0);
	char *s = svg_of(&g, 1);
	/* one run of six cells from column 1, escaped, stretched to 48 px */
	assert_non_null(strstr(s, "<text x=\"8\" y=\"12\" textLength=\"48\" lengthAdjust=\"spacingAndGlyphs\" fill=\"#1a1a1a\" font-weight=\"bold\">a&lt;&amp;&quot; b</text>"));
	/* another colour, another run */
	assert_non_null(strstr(s, "<text x=\"64\" y=\"12\" textLength=\"8\" lengthAdjust=\"spacingAndGlyphs\" fill=\"#2058b0\">z</text>"));
	assert_int_equal(count(s, "<text"), 2);
	free(s);
	vsx_grid_free(&g);
}

static void test_shades(void **state)
{
	(void)state;
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 2, 1), 0);
	/* a shade block by itself: a filled cell at its opacity (2 quarters) */
	vsx_grid_text(&g, 0, 0, "\xe2\x96\x92", 0, 0);
	/* a dot drawn over the heat map: the value under it first (shade 255:
	 * the top of the scale, viridis #fde725), then the dot */
	vsx_grid_text(&g, 1, 0, "\xe2\xa0\x81", VSX_COL_GREEN, 0);
	g.cells[1].shade = 255;
	char *s = svg_of(&g, 1);
	assert_non_null(strstr(s, "<rect x=\"0\" y=\"0\" width=\"8\" height=\"16\" fill=\"#1a1a1a\" fill-opacity=\"0.5\"/>"));
	char *r = strstr(s, "<rect x=\"8\" y=\"0\" width=\"8\" height=\"16\" fill=\"#fde725\"/>");
	char *c = strstr(s, "<circle cx=\"10\" cy=\"2\" r=\"1.3\" fill=\"#1e8449\"/>");
	assert_non_null(r);
	assert_non_null(c);
	assert_true(r < c);
	assert_int_equal(count(s, "<text"), 0);
	free(s);
	vsx_grid_free(&g);
}

/* cells a recorded drawing shows (VSX_ATTR_VEC) are left to it: no dots,
 * lines or text of theirs; a recorded grid's vectors come on top */
static void test_vec_cells(void **state)
{
	(void)state;
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 4, 1), 0);
	vsx_grid_text(&g, 0, 0, "\xe2\xa3\xbf", 0, VSX_ATTR_VEC);       /* braille */
	vsx_grid_text(&g, 1, 0, "\xe2\x94\x80", 0, VSX_ATTR_VEC);       /* box */
	vsx_grid_text(&g, 2, 0, "o", 0, VSX_ATTR_VEC);
	vsx_grid_text(&g, 3, 0, "z", 0, 0);
	char *s = svg_of(&g, 1);
	assert_int_equal(count(s, "<circle"), 0);
	assert_int_equal(count(s, "<line"), 0);
	assert_int_equal(count(s, "<text"), 1);
	assert_non_null(strstr(s, ">z</text>"));
	free(s);
	/* printing ignores the flag */
	char *buf = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&buf, &len);
	assert_int_equal(vsx_grid_print(&g, fp, 1), 0);
	fclose(fp);
	assert_string_equal(buf, "\xe2\xa3\xbf\xe2\x94\x80oz\n");
	free(buf);
	vsx_grid_free(&g);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_frame_and_size), cmocka_unit_test(test_braille_dots),
		cmocka_unit_test(test_box_lines),      cmocka_unit_test(test_text_runs),
		cmocka_unit_test(test_shades),	       cmocka_unit_test(test_vec_cells),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
