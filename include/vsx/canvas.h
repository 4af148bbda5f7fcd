/* A character grid and a dot canvas that renders into it: braille
 * (2 x 4 dots per cell, U+2800 block) or ASCII (1 x 2 dots per cell).
 * Knows nothing of terminals: the explorer and `vsx plot` both print
 * grids. */
#ifndef VSX_CANVAS_H
#define VSX_CANVAS_H

#include <stddef.h>
#include <stdio.h>

/* colours: 0 is the terminal's default */
enum {
	VSX_COL_DEFAULT, VSX_COL_RED, VSX_COL_GREEN, VSX_COL_YELLOW, VSX_COL_BLUE,
	VSX_COL_MAGENTA, VSX_COL_CYAN, VSX_COL_WHITE, VSX_NCOLORS
};

typedef struct {
	char text[8];       /* UTF-8 of the cell's character, NUL-terminated; "" = blank */
	unsigned char fg;   /* VSX_COL_* */
	unsigned char attr; /* VSX_ATTR_* bits */
	unsigned char shade; /* a heat map's value under the character: 0 none,
				else 1 + 254 t for the fraction t of its
				range; not printed, drawn by vsx_grid_svg on a
				colour scale */
} vsx_cell;

#define VSX_ATTR_BOLD 1u
#define VSX_ATTR_REVERSE 2u
#define VSX_ATTR_DIM 4u
#define VSX_ATTR_VEC 8u /* not printed: the cell shows part of a drawing the
			   grid's vectors hold, which vsx_grid_svg draws
			   instead of the cell */

typedef struct vsx_vec vsx_vec;

typedef struct {
	int cols, rows;
	vsx_cell *cells; /* rows * cols, row-major */
	vsx_vec *vec;    /* NULL, or the plots' drawing (vsx_grid_record) */
} vsx_grid;

int vsx_grid_alloc(vsx_grid *g, int cols, int rows); /* 0 on success */
void vsx_grid_free(vsx_grid *g);
/* From now on the plots rendered into g keep their lines, frames,
 * ticks, tick labels and glyphs also as drawing from the data (in cell
 * units), for vsx_grid_svg; the cells are the same. 0 on success. */
int vsx_grid_record(vsx_grid *g);
void vsx_grid_clear(vsx_grid *g);
/* UTF-8 text from (col, row), clipped to the grid; returns the columns
 * written. Each code point takes one column. */
int vsx_grid_text(vsx_grid *g, int col, int row, const char *utf8, int fg, unsigned attr);
/* Prints rows as lines, trailing blanks trimmed; ANSI colours when
 * color is non-zero. */
int vsx_grid_print(const vsx_grid *g, FILE *fp, int color);
/* The grid as an SVG picture on white, 8 x 16 px a cell: the recorded
 * drawing (vsx_grid_record) as paths and placed text, the other braille
 * cells as their dots, box drawing as lines, heat-map shades on the
 * viridis scale (greys without colour), shade blocks as filled cells,
 * other text in a monospace font; colours unless color is zero. */
int vsx_grid_svg(const vsx_grid *g, FILE *fp, int color);
/* (Added.) The columns vsx_grid_text takes for utf8: one per code
 * point, one per invalid sequence (written as '?', as are control
 * characters). */
int vsx_utf8_cols(const char *utf8);

enum { VSX_CANVAS_ASCII, VSX_CANVAS_BRAILLE };

typedef struct vsx_canvas vsx_canvas;

/* cols x rows character cells; NULL on bad size or no memory */
vsx_canvas *vsx_canvas_alloc(int cols, int rows, int mode);
void vsx_canvas_free(vsx_canvas *c);
void vsx_canvas_clear(vsx_canvas *c);
int vsx_canvas_dots_x(const vsx_canvas *c); /* cols * 2 (braille) or cols */
int vsx_canvas_dots_y(const vsx_canvas *c); /* rows * 4 (braille) or rows * 2 */
/* dot (x, y), y = 0 the top row; out of range ignored. A cell takes
 * the colour of the last dot set in it. */
void vsx_canvas_dot(vsx_canvas *c, int x, int y, int color);
void vsx_canvas_line(vsx_canvas *c, int x0, int y0, int x1, int y1, int color);
/* Maps the dot bits to characters into g at (col0, row0); blank cells
 * leave g untouched. Braille: U+2800 + the dot bits; ASCII: ' ' '\''
 * '.' ':' for the upper/lower dot of a cell. */
void vsx_canvas_render(const vsx_canvas *c, vsx_grid *g, int col0, int row0);

#endif
