/* The character grid and the dot canvas: known lines render to known
 * braille and ASCII characters (expected characters derived by hand
 * from the bit layout), clipping, UTF-8 text, printing. */
#include <limits.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "vsx/canvas.h"

/* braille dot bits: dot1 0x01 dot2 0x02 dot3 0x04 dot7 0x40 (left
 * column, top to bottom), dot4 0x08 dot5 0x10 dot6 0x20 dot8 0x80
 * (right column); U+2800 + bits is E2, A0 + (bits >> 6), 80 + (bits & 3F) */
#define BR_0x09 "\xe2\xa0\x89" /* U+2809 dots 1 4: the top dot row */
#define BR_0x11 "\xe2\xa0\x91" /* U+2811 dots 1 5 */
#define BR_0x12 "\xe2\xa0\x92" /* U+2812 dots 2 5: the second dot row */
#define BR_0x24 "\xe2\xa0\xa4" /* U+2824 dots 3 6: the third dot row */
#define BR_0x81 "\xe2\xa2\x81" /* U+2881 dots 1 8 */
#define BR_0x84 "\xe2\xa2\x84" /* U+2884 dots 3 8 */
#define BR_0xB8 "\xe2\xa2\xb8" /* U+28B8 dots 4 5 6 8: the right column */
#define BR_0xC0 "\xe2\xa3\x80" /* U+28C0 dots 7 8: the bottom dot row */
#define BR_0xFF "\xe2\xa3\xbf" /* U+28FF all eight */

static const char *cell(const vsx_grid *g, int col, int row)
{
	return g->cells[row * g->cols + col].text;
}

static vsx_grid render(const vsx_canvas *c, int cols, int rows)
{
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, cols, rows), 0);
	vsx_canvas_render(c, &g, 0, 0);
	return g;
}

static void test_sizes(void **state)
{
	(void)state;
	vsx_canvas *c = vsx_canvas_alloc(5, 3, VSX_CANVAS_BRAILLE);
	assert_non_null(c);
	assert_int_equal(vsx_canvas_dots_x(c), 10);
	assert_int_equal(vsx_canvas_dots_y(c), 12);
	vsx_canvas_free(c);
	c = vsx_canvas_alloc(5, 3, VSX_CANVAS_ASCII);
	assert_int_equal(vsx_canvas_dots_x(c), 5);
	assert_int_equal(vsx_canvas_dots_y(c), 6);
	vsx_canvas_free(c);
	assert_null(vsx_canvas_alloc(0, 3, VSX_CANVAS_ASCII));
	assert_null(vsx_canvas_alloc(3, -1, VSX_CANVAS_ASCII));
	assert_null(vsx_canvas_alloc(3, 3, 7));
	assert_null(vsx_canvas_alloc(INT_MAX, INT_MAX, VSX_CANVAS_BRAILLE));
	vsx_canvas_free(NULL);
}

static void test_braille_lines(void **state)
{
	(void)state;
	vsx_canvas *c = vsx_canvas_alloc(4, 1, VSX_CANVAS_BRAILLE);
	/* the top dot row across four cells: dots 1 and 4 in each */
	vsx_canvas_line(c, 0, 0, 7, 0, VSX_COL_RED);
	vsx_grid g = render(c, 4, 1);
	for (int i = 0; i < 4; i++) {
		assert_string_equal(cell(&g, i, 0), BR_0x09);
		assert_int_equal(g.cells[i].fg, VSX_COL_RED);
	}
	vsx_grid_free(&g);

	/* (0,0)-(7,3): Bresenham steps (0,0) (1,0) (2,1) (3,1) (4,2) (5,2)
	 * (6,3) (7,3), two dots per cell, one dot row lower each cell */
	vsx_canvas_clear(c);
	vsx_canvas_line(c, 0, 0, 7, 3, 0);
	g = render(c, 4, 1);
	assert_string_equal(cell(&g, 0, 0), BR_0x09);
	assert_string_equal(cell(&g, 1, 0), BR_0x12);
	assert_string_equal(cell(&g, 2, 0), BR_0x24);
	assert_string_equal(cell(&g, 3, 0), BR_0xC0);
	vsx_grid_free(&g);

	/* the same line drawn backwards sets the same dots */
	vsx_canvas_clear(c);
	vsx_canvas_line(c, 7, 3, 0, 0, 0);
	g = render(c, 4, 1);
	assert_string_equal(cell(&g, 0, 0), BR_0x09);
	assert_string_equal(cell(&g, 3, 0), BR_0xC0);
	vsx_grid_free(&g);
	vsx_canvas_free(c);

	/* a 45 degree diagonal: (0,0) (1,1) | (2,2) (3,3) */
	c = vsx_canvas_alloc(2, 1, VSX_CANVAS_BRAILLE);
	vsx_canvas_line(c, 0, 0, 3, 3, 0);
	g = render(c, 2, 1);
	assert_string_equal(cell(&g, 0, 0), BR_0x11);
	assert_string_equal(cell(&g, 1, 0), BR_0x84);
	vsx_grid_free(&g);
	vsx_canvas_free(c);

	/* vertical: the right column of one cell */
	c = vsx_canvas_alloc(1, 1, VSX_CANVAS_BRAILLE);
	vsx_canvas_line(c, 1, 0, 1, 3, 0);
	g = render(c, 1, 1);
	assert_string_equal(cell(&g, 0, 0), BR_0xB8);
	/* and the left one too: all eight dots */
	vsx_canvas_line(c, 0, 3, 0, 0, 0);
	vsx_canvas_render(c, &g, 0, 0);
	assert_string_equal(cell(&g, 0, 0), BR_0xFF);
	vsx_grid_free(&g);
	vsx_canvas_free(c);
}

static void test_ascii_lines(void **state)
{
	(void)state;
	/* 4 x 2 cells = 4 x 4 dots; a cell's upper dot is '\'', lower '.' */
	vsx_canvas *c = vsx_canvas_alloc(4, 2, VSX_CANVAS_ASCII);
	vsx_canvas_line(c, 0, 0, 3, 3, 0);
	vsx_grid g = render(c, 4, 2);
	assert_string_equal(cell(&g, 0, 0), "'");
	assert_string_equal(cell(&g, 1, 0), ".");
	assert_string_equal(cell(&g, 2, 0), "");
	assert_string_equal(cell(&g, 3, 0), "");
	assert_string_equal(cell(&g, 0, 1), "");
	assert_string_equal(cell(&g, 1, 1), "");
	assert_string_equal(cell(&g, 2, 1), "'");
	assert_string_equal(cell(&g, 3, 1), ".");
	vsx_grid_free(&g);

	vsx_canvas_clear(c);
	vsx_canvas_line(c, 0, 1, 3, 1, 0); /* lower dots of row 0 */
	vsx_canvas_line(c, 0, 0, 0, 3, 0); /* both dots of column 0 */
	g = render(c, 4, 2);
	assert_string_equal(cell(&g, 0, 0), ":");
	assert_string_equal(cell(&g, 1, 0), ".");
	assert_string_equal(cell(&g, 3, 0), ".");
	assert_string_equal(cell(&g, 0, 1), ":");
	assert_string_equal(cell(&g, 1, 1), "");
	vsx_grid_free(&g);
	vsx_canvas_free(c);
}

static void test_dots_or(void **state)
{
	(void)state;
	vsx_canvas *c = vsx_canvas_alloc(1, 1, VSX_CANVAS_BRAILLE);
	vsx_canvas_dot(c, 0, 0, VSX_COL_GREEN);
	vsx_canvas_dot(c, 1, 3, VSX_COL_BLUE);
	vsx_canvas_dot(c, 0, 0, VSX_COL_BLUE); /* again: no change of dots */
	vsx_grid g = render(c, 1, 1);
	assert_string_equal(cell(&g, 0, 0), BR_0x81);
	assert_int_equal(g.cells[0].fg, VSX_COL_BLUE); /* the last dot's colour */
	vsx_canvas_dot(c, 1, 3, VSX_COL_RED);
	vsx_canvas_render(c, &g, 0, 0);
	assert_int_equal(g.cells[0].fg, VSX_COL_RED);
	vsx_grid_free(&g);
	vsx_canvas_free(c);

	c = vsx_canvas_alloc(1, 1, VSX_CANVAS_ASCII);
	vsx_canvas_dot(c, 0, 1, 0);
	vsx_canvas_dot(c, 0, 0, 0);
	g = render(c, 1, 1);
	assert_string_equal(cell(&g, 0, 0), ":");
	vsx_grid_free(&g);
	vsx_canvas_free(c);
}

static void test_out_of_range(void **state)
{
	(void)state;
	vsx_canvas *c = vsx_canvas_alloc(1, 1, VSX_CANVAS_BRAILLE);
	int xs[] = { -1, 2, 0, 0, INT_MIN, INT_MAX }, ys[] = { 0, 0, -1, 4, 0, 0 };
	for (int i = 0; i < 6; i++)
		vsx_canvas_dot(c, xs[i], ys[i], 0);
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 3, 3), 0);
	vsx_canvas_render(c, &g, 1, 1);
	for (int i = 0; i < 9; i++)
		assert_string_equal(g.cells[i].text, "");
	vsx_grid_free(&g);
	vsx_canvas_free(c);

	/* lines reaching outside keep the part inside */
	c = vsx_canvas_alloc(4, 1, VSX_CANVAS_BRAILLE);
	vsx_canvas_line(c, -2, 0, 9, 0, 0);
	vsx_canvas_line(c, -1000000, 1, 1000000, 1, 0);
	vsx_canvas_line(c, INT_MIN, 2, INT_MAX, 2, 0);
	vsx_canvas_line(c, INT_MIN, INT_MIN, INT_MAX, INT_MAX, 0);
	vsx_canvas_line(c, INT_MAX, INT_MIN, INT_MIN, INT_MAX, 0);
	vsx_canvas_line(c, 5, -10, 5, -100, 0); /* wholly outside */
	g = render(c, 4, 1);
	/* rows 0 1 2 of both columns, and the two diagonals through the
	 * middle may add dots; the three rows must be there */
	for (int i = 0; i < 4; i++) {
		const unsigned char *t = (const unsigned char *)cell(&g, i, 0);
		assert_int_equal(strlen((const char *)t), 3);
		unsigned bits = (unsigned)(t[1] & 3) << 6 | (t[2] & 0x3F);
		assert_int_equal(bits & 0x3F, 0x3F);
	}
	vsx_grid_free(&g);
	vsx_canvas_free(c);

	/* a diagonal from far away is clipped onto the same dots */
	c = vsx_canvas_alloc(2, 1, VSX_CANVAS_BRAILLE);
	vsx_canvas_line(c, -100, -100, 100, 100, 0);
	g = render(c, 2, 1);
	assert_string_equal(cell(&g, 0, 0), BR_0x11);
	assert_string_equal(cell(&g, 1, 0), BR_0x84);
	vsx_grid_free(&g);
	vsx_canvas_free(c);
}

static void test_render_clip(void **state)
{
	(void)state;
	vsx_canvas *c = vsx_canvas_alloc(3, 2, VSX_CANVAS_ASCII);
	vsx_canvas_dot(c, 0, 0, 0);
	vsx_canvas_dot(c, 2, 3, 0);
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 3, 2), 0);
	for (int i = 0; i < 6; i++)
		strcpy(g.cells[i].text, "X");
	/* blank canvas cells leave the grid alone */
	vsx_canvas_render(c, &g, 0, 0);
	assert_string_equal(cell(&g, 0, 0), "'");
	assert_string_equal(cell(&g, 1, 0), "X");
	assert_string_equal(cell(&g, 2, 1), ".");
	assert_string_equal(cell(&g, 1, 1), "X");
	/* shifted: what falls outside is dropped */
	vsx_grid_clear(&g);
	vsx_canvas_render(c, &g, -2, -1);
	assert_string_equal(cell(&g, 0, 0), ".");
	for (int i = 1; i < 6; i++)
		assert_string_equal(g.cells[i].text, "");
	vsx_canvas_render(c, &g, 2, 1);
	assert_string_equal(cell(&g, 2, 1), "'");
	vsx_canvas_render(c, &g, INT_MAX, INT_MIN);
	vsx_canvas_render(c, &g, INT_MIN, INT_MAX);
	vsx_canvas_render(NULL, &g, 0, 0);
	vsx_grid_free(&g);
	vsx_canvas_free(c);
}

static void test_grid_text(void **state)
{
	(void)state;
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 5, 2), 0);
	assert_int_equal(vsx_grid_text(&g, 3, 0, "hello", VSX_COL_CYAN, VSX_ATTR_BOLD), 2);
	assert_string_equal(cell(&g, 3, 0), "h");
	assert_string_equal(cell(&g, 4, 0), "e");
	assert_int_equal(g.cells[3].fg, VSX_COL_CYAN);
	assert_int_equal(g.cells[3].attr, VSX_ATTR_BOLD);
	assert_string_equal(cell(&g, 2, 0), "");
	assert_int_equal(vsx_grid_text(&g, -2, 1, "hello", 0, 0), 3);
	assert_string_equal(cell(&g, 0, 1), "l");
	assert_string_equal(cell(&g, 1, 1), "l");
	assert_string_equal(cell(&g, 2, 1), "o");
	assert_string_equal(cell(&g, 3, 1), "");
	assert_int_equal(vsx_grid_text(&g, 0, -1, "x", 0, 0), 0);
	assert_int_equal(vsx_grid_text(&g, 0, 2, "x", 0, 0), 0);
	assert_int_equal(vsx_grid_text(&g, 5, 0, "x", 0, 0), 0);
	assert_int_equal(vsx_grid_text(&g, INT_MIN, 0, "x", 0, 0), 0);
	assert_int_equal(vsx_grid_text(&g, 0, 0, NULL, 0, 0), 0);
	assert_int_equal(vsx_grid_text(&g, 0, 0, "", 0, 0), 0);

	/* one column per code point, whatever its length */
	vsx_grid_clear(&g);
	assert_int_equal(vsx_grid_text(&g, 0, 0, "a\xc3\xa9\xe2\x94\x80" BR_0xFF "\xf0\x9f\x98\x80",
				       0, 0), 5);
	assert_string_equal(cell(&g, 0, 0), "a");
	assert_string_equal(cell(&g, 1, 0), "\xc3\xa9");
	assert_string_equal(cell(&g, 2, 0), "\xe2\x94\x80");
	assert_string_equal(cell(&g, 3, 0), BR_0xFF);
	assert_string_equal(cell(&g, 4, 0), "\xf0\x9f\x98\x80");
	/* clipping never splits a character */
	assert_int_equal(vsx_grid_text(&g, 3, 1, "\xc3\xa9\xe2\x94\x80\xc3\xa9", 0, 0), 2);
	assert_string_equal(cell(&g, 4, 1), "\xe2\x94\x80");

	/* invalid bytes and control characters become '?' */
	vsx_grid_clear(&g);
	assert_int_equal(vsx_grid_text(&g, 0, 0, "a\xff" "b\tc", 0, 0), 5);
	assert_string_equal(cell(&g, 1, 0), "?");
	assert_string_equal(cell(&g, 2, 0), "b");
	assert_string_equal(cell(&g, 3, 0), "?");
	vsx_grid_clear(&g);
	/* a truncated sequence is one '?'; the bytes of an overlong form
	 * and of a surrogate one each */
	assert_int_equal(vsx_grid_text(&g, 0, 0, "\xe2\x94", 0, 0), 1);
	assert_int_equal(vsx_grid_text(&g, 0, 1, "\xc0\xaf" "\xed\xa0\x80", 0, 0), 5);
	assert_string_equal(cell(&g, 0, 0), "?");
	for (int i = 0; i < 5; i++)
		assert_string_equal(cell(&g, i, 1), "?");

	assert_int_equal(vsx_utf8_cols("a\xc3\xa9\xe2\x94\x80"), 3);
	assert_int_equal(vsx_utf8_cols("\xe2\x94"), 1);
	assert_int_equal(vsx_utf8_cols(""), 0);
	assert_int_equal(vsx_utf8_cols(NULL), 0);
	vsx_grid_free(&g);

	/* empty and bad grids */
	assert_int_equal(vsx_grid_alloc(&g, -1, 3), -1);
	assert_null(g.cells);
	assert_int_equal(vsx_grid_alloc(&g, 0, 3), 0);
	assert_int_equal(vsx_grid_text(&g, 0, 0, "x", 0, 0), 0);
	vsx_grid_clear(&g);
	vsx_grid_free(&g);
}

/* what vsx_grid_print writes, as a string */
static char *print(const vsx_grid *g, int color)
{
	FILE *fp = tmpfile();
	assert_non_null(fp);
	assert_int_equal(vsx_grid_print(g, fp, color), 0);
	long n = ftell(fp);
	rewind(fp);
	char *s = calloc((size_t)n + 1, 1);
	assert_int_equal(fread(s, 1, (size_t)n, fp), (size_t)n);
	fclose(fp);
	return s;
}

static void test_grid_print(void **state)
{
	(void)state;
	vsx_grid g;
	assert_int_equal(vsx_grid_alloc(&g, 8, 3), 0);
	vsx_grid_text(&g, 1, 0, "ab  ", 0, 0);
	vsx_grid_text(&g, 0, 2, "x", VSX_COL_RED, 0);
	vsx_grid_text(&g, 2, 2, "\xe2\x94\x80 ", VSX_COL_RED, VSX_ATTR_BOLD);
	char *s = print(&g, 0);
	assert_string_equal(s, " ab\n\nx \xe2\x94\x80\n"); /* trimmed, blanks as spaces */
	assert_null(strchr(s, '\033'));
	free(s);

	s = print(&g, 1);
	/* one escape per change of look, a reset before each line end */
	assert_string_equal(s, " ab\n\n\033[0;31mx \033[0;1;31m\xe2\x94\x80\033[0m\n");
	free(s);

	/* a reversed blank shows, so it is not trimmed with colour */
	vsx_grid_clear(&g);
	vsx_grid_text(&g, 0, 0, "a  ", 0, VSX_ATTR_REVERSE);
	s = print(&g, 1);
	assert_string_equal(s, "\033[0;7ma  \033[0m\n\n\n");
	free(s);
	s = print(&g, 0);
	assert_string_equal(s, "a\n\n\n");
	free(s);
	vsx_grid_free(&g);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sizes),	     cmocka_unit_test(test_braille_lines),
		cmocka_unit_test(test_ascii_lines),  cmocka_unit_test(test_dots_or),
		cmocka_unit_test(test_out_of_range), cmocka_unit_test(test_render_clip),
		cmocka_unit_test(test_grid_text),    cmocka_unit_test(test_grid_print),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
