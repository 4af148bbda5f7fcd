/* The modes view: mode shapes. For each mode the relative amplitudes of the
 * two inertias as bars and an animation of them swinging in it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vsx/views.h"

/* a bar from the centre column: right for positive, left for negative */
static void bar(vsx_grid *g, int row, int col, int half, double v, int fg, int utf8)
{
	int len = (int)lround(fabs(v) * half);
	if (len > half)
		len = half;
	vsx_grid_text(g, col + half, row, "|", 0, VSX_ATTR_DIM);
	for (int k = 1; k <= len; k++)
		vsx_grid_text(g, col + half + (v < 0 ? -k : k), row, utf8 ? "\xe2\x96\x88" : "#", fg, 0);
}

/* an inertia block at its displacement x in [-1, 1] */
static void block(vsx_grid *g, int row, int col, int half, double x, const char *name, int fg)
{
	int at = col + half + (int)lround(x * (half - 3)) - 2;
	vsx_grid_text(g, at, row, name, fg, VSX_ATTR_BOLD);
}

static void one_mode(const vsx_view *a, vsx_grid *g, int row, int k, double f, double u)
{
	char s[200];
	int half = (g->cols - 12) / 2;
	if (half < 4)
		half = 4;
	double big = fmax(fabs(u), 1);
	snprintf(s, sizeof s, "mode %d %.4g Hz u%d=[%.4g,1] %s", k, f, k, u,
		 u > 0 ? "in phase" : "antiphase");
	vsx_grid_text(g, 1, row, s, k == 1 ? VSX_COL_CYAN : VSX_COL_YELLOW, VSX_ATTR_BOLD);
	vsx_grid_text(g, 1, row + 1, "output", 0, 0);
	bar(g, row + 1, 10, half, u / big, VSX_COL_CYAN, a->braille);
	vsx_grid_text(g, 1, row + 2, "input", 0, 0);
	bar(g, row + 2, 10, half, 1 / big, VSX_COL_YELLOW, a->braille);
	if (row + 4 >= g->rows)
		return;
	/* the two inertias at phase w t; the higher mode swings faster */
	double ph = a->phase * (k == 2 && f > 0 ? 2 : 1);
	double sw = sin(ph);
	vsx_grid_text(g, 1, row + 3, "I_o", 0, VSX_ATTR_DIM);
	block(g, row + 3, 10, half, sw * u / big, "[I_o]", VSX_COL_CYAN);
	vsx_grid_text(g, 1, row + 4, "I_i", 0, VSX_ATTR_DIM);
	block(g, row + 4, 10, half, sw / big, "[I_i]", VSX_COL_YELLOW);
}

/* the pinned state's modes, a line above the footer */
static void pin_line(const vsx_view *a, vsx_grid *g, int row)
{
	const vsx_modes *m = &a->pin_r->modes;
	char s[200];
	if (isnan(m->f_n2))
		snprintf(s, sizeof s, "pin %s: one mode, f_n1 %.4g Hz",
			 vsx_topology_names[a->pin_p->topology], m->f_n1);
	else
		snprintf(s, sizeof s, "pin %s: f_n %.4g %.4g Hz, u %.4g %.4g",
			 vsx_topology_names[a->pin_p->topology], m->f_n1, m->f_n2, m->u1, m->u2);
	vsx_grid_text(g, 1, row, s, VSX_COL_MAGENTA, 0);
}

void vsx_view_modes(const vsx_view *a, vsx_grid *g)
{
	if (a->pin_p && g->rows >= 9)
		pin_line(a, g, g->rows - (g->rows >= 15 ? 2 : 3));
	const vsx_modes *m = &a->r->modes;
	const char *foot = a->paused < 0 ? "" : a->paused ? "animation paused (space runs it)" :
							 "space pauses the animation";
	if (a->r->model.kind != VSX_MODEL_TWO_INERTIA) {
		char s[160];
		snprintf(s, sizeof s, "one mode, f_n1 %.4g Hz: %s", m->f_n1,
			 a->r->model.kind == VSX_MODEL_SINGLE ? "rigid coupling (pea)" :
								"position source input");
		vsx_grid_text(g, 1, 1, s, VSX_COL_CYAN, VSX_ATTR_BOLD);
		int half = (g->cols - 12) / 2;
		if (half >= 4 && g->rows > 3)
			block(g, 3, 10, half, sin(a->phase), "[I]", VSX_COL_CYAN);
		vsx_grid_text(g, 1, g->rows - 1, foot, 0, VSX_ATTR_DIM);
		return;
	}
	one_mode(a, g, 1, 1, m->f_n1, m->u1);
	if (g->rows >= 14)
		one_mode(a, g, 7, 2, m->f_n2, m->u2);
	else if (g->rows >= 9)
		vsx_grid_text(g, 1, g->rows - 2, "(mode 2 needs a taller pane)", 0, VSX_ATTR_DIM);
	vsx_grid_text(g, 1, g->rows - 1, foot, 0, VSX_ATTR_DIM);
}
