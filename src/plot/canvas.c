/* The dot canvas: a bit grid, one byte of dots per cell (braille 2 x 4
 * or ASCII 1 x 2), lines by Bresenham, rendered into a grid. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/canvas.h"
#include "internal.h"

#define CANVAS_MAX 32768 /* cells per side: dot coordinates stay far from INT_MAX */

struct vsx_canvas {
	int cols, rows, mode;
	unsigned char *bits; /* rows * cols */
	unsigned char *fg;
};

/* braille dot bits by [y % 4][x % 2] */
static const unsigned char braille_bit[4][2] = {
	{ 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 }
};

vsx_canvas *vsx_canvas_alloc(int cols, int rows, int mode)
{
	if (cols < 1 || rows < 1 || cols > CANVAS_MAX || rows > CANVAS_MAX ||
	    (mode != VSX_CANVAS_ASCII && mode != VSX_CANVAS_BRAILLE))
		return NULL;
	vsx_canvas *c = calloc(1, sizeof *c);
	if (!c)
		return NULL;
	size_t n = (size_t)cols * (size_t)rows;
	c->bits = calloc(n, 1);
	c->fg = calloc(n, 1);
	if (!c->bits || !c->fg) {
		vsx_canvas_free(c);
		return NULL;
	}
	c->cols = cols;
	c->rows = rows;
	c->mode = mode;
	return c;
}

void vsx_canvas_free(vsx_canvas *c)
{
	if (!c)
		return;
	free(c->bits);
	free(c->fg);
	free(c);
}

void vsx_canvas_clear(vsx_canvas *c)
{
	if (!c)
		return;
	size_t n = (size_t)c->cols * (size_t)c->rows;
	memset(c->bits, 0, n);
	memset(c->fg, 0, n);
}

int vsx_canvas_dots_x(const vsx_canvas *c)
{
	if (!c)
		return 0;
	return c->mode == VSX_CANVAS_BRAILLE ? c->cols * 2 : c->cols;
}

int vsx_canvas_dots_y(const vsx_canvas *c)
{
	if (!c)
		return 0;
	return c->mode == VSX_CANVAS_BRAILLE ? c->rows * 4 : c->rows * 2;
}

void vsx_canvas_dot(vsx_canvas *c, int x, int y, int color)
{
	if (!c || x < 0 || y < 0 || x >= vsx_canvas_dots_x(c) || y >= vsx_canvas_dots_y(c))
		return;
	size_t i;
	unsigned char bit;
	if (c->mode == VSX_CANVAS_BRAILLE) {
		i = (size_t)(y / 4) * (size_t)c->cols + (size_t)(x / 2);
		bit = braille_bit[y % 4][x % 2];
	} else {
		i = (size_t)(y / 2) * (size_t)c->cols + (size_t)x;
		bit = y % 2 ? 2 : 1;
	}
	c->bits[i] |= bit;
	c->fg[i] = color > 0 && color < VSX_NCOLORS ? (unsigned char)color : 0;
}

/* Liang-Barsky: clips (x0,y0)-(x1,y1) to [0,w] x [0,h]; 0 when nothing is left */
int vsx_clip_segment(double *x0, double *y0, double *x1, double *y1, double w, double h)
{
	double t0 = 0, t1 = 1;
	double dx = *x1 - *x0, dy = *y1 - *y0;
	double p[4] = { -dx, dx, -dy, dy };
	double q[4] = { *x0, w - *x0, *y0, h - *y0 };
	for (int i = 0; i < 4; i++) {
		if (p[i] == 0) {
			if (q[i] < 0)
				return 0;
			continue;
		}
		double t = q[i] / p[i];
		if (p[i] < 0) {
			if (t > t1)
				return 0;
			if (t > t0)
				t0 = t;
		} else {
			if (t < t0)
				return 0;
			if (t < t1)
				t1 = t;
		}
	}
	double ax = *x0, ay = *y0;
	*x0 = ax + t0 * dx;
	*y0 = ay + t0 * dy;
	*x1 = ax + t1 * dx;
	*y1 = ay + t1 * dy;
	return 1;
}

static int far_out(long long v, long long n)
{
	return v < -n || v > 2 * n;
}

void vsx_canvas_line(vsx_canvas *c, int x0, int y0, int x1, int y1, int color)
{
	if (!c)
		return;
	long long w = vsx_canvas_dots_x(c), h = vsx_canvas_dots_y(c);
	long long ax = x0, ay = y0, bx = x1, by = y1;
	/* Exact Bresenham for anything near the canvas; a line reaching
	 * far out is first clipped, so the loop stays short. */
	if (far_out(ax, w) || far_out(bx, w) || far_out(ay, h) || far_out(by, h)) {
		double fx0 = x0, fy0 = y0, fx1 = x1, fy1 = y1;
		if (!vsx_clip_segment(&fx0, &fy0, &fx1, &fy1, (double)(w - 1), (double)(h - 1)))
			return;
		ax = llround(fx0);
		ay = llround(fy0);
		bx = llround(fx1);
		by = llround(fy1);
	}
	long long dx = llabs(bx - ax), dy = -llabs(by - ay);
	int sx = ax < bx ? 1 : -1, sy = ay < by ? 1 : -1;
	long long err = dx + dy;
	for (;;) {
		vsx_canvas_dot(c, (int)ax, (int)ay, color);
		if (ax == bx && ay == by)
			break;
		long long e2 = 2 * err;
		if (e2 >= dy) {
			err += dy;
			ax += sx;
		}
		if (e2 <= dx) {
			err += dx;
			ay += sy;
		}
	}
}

int vsx_canvas_cell(const vsx_canvas *c, int col, int row, int *color)
{
	if (!c || col < 0 || row < 0 || col >= c->cols || row >= c->rows)
		return 0;
	size_t i = (size_t)row * (size_t)c->cols + (size_t)col;
	if (color)
		*color = c->fg[i];
	return c->bits[i];
}

void vsx_canvas_render(const vsx_canvas *c, vsx_grid *g, int col0, int row0)
{
	if (!c || !g || !g->cells)
		return;
	for (int r = 0; r < c->rows; r++) {
		long long gr = (long long)row0 + r;
		if (gr < 0)
			continue;
		if (gr >= g->rows)
			break;
		for (int k = 0; k < c->cols; k++) {
			long long gc = (long long)col0 + k;
			if (gc < 0)
				continue;
			if (gc >= g->cols)
				break;
			size_t i = (size_t)r * (size_t)c->cols + (size_t)k;
			unsigned b = c->bits[i];
			if (!b)
				continue;
			char t[4];
			size_t len;
			if (c->mode == VSX_CANVAS_BRAILLE) {
				t[0] = (char)0xE2;
				t[1] = (char)(0xA0 | b >> 6);
				t[2] = (char)(0x80 | (b & 0x3F));
				len = 3;
			} else {
				static const char ascii[4] = { ' ', '\'', '.', ':' };
				t[0] = ascii[b & 3];
				len = 1;
			}
			vsx_grid_put(g, (int)gc, (int)gr, t, len, c->fg[i], 0);
		}
	}
}
