/* The modes view: mode shapes. For each mode the amplitudes of the two
 * inertias as bars on one scale, and the chain of the topology's diagram
 * (ground, springs, inertias) at rest and swinging in that mode; a still
 * picture shows each mode at its largest swing. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vsx/plot.h"
#include "vsx/views.h"

#define BAR_COL 10 /* the bars and the chain start here; names before */
#define MAX_SHIFT 6

typedef struct {
	int cols, half, centre; /* the bars: centre column, cells for the scale */
	double scale;           /* the amplitude a half bar stands for */
	int utf8;
} geom;

/* a bar from the centre column: right for positive, left for negative */
static void bar(vsx_grid *g, const geom *m, int row, double v, int fg)
{
	int len = (int)lround(fabs(v) / m->scale * m->half);
	len = len > m->half ? m->half : len;
	vsx_grid_text(g, m->centre, row, m->utf8 ? "\xe2\x94\x82" : "|", 0, VSX_ATTR_DIM);
	for (int k = 1; k <= len; k++)
		vsx_grid_text(g, m->centre + (v < 0 ? -k : k), row, m->utf8 ? "\xe2\x96\x88" : "#", fg,
			      0);
}

/* the scale of the bars: labelled ticks at their columns */
static void scale_row(vsx_grid *g, const geom *m, int row)
{
	vsx_tick t[16];
	int n = vsx_ticks_linear(-m->scale, m->scale, m->half / 3 < 2 ? 2 : m->half / 3, t, 16);
	vsx_grid_text(g, 1, row, "scale", 0, VSX_ATTR_DIM);
	for (int pass = 0; pass < 2; pass++) { /* as many as fit apart: all, then every other */
		int end = BAR_COL - 2, ok = 1;
		for (int i = 0; i < n && ok; i += 1 + pass) {
			int len = (int)strlen(t[i].label);
			int at = m->centre + (int)lround(t[i].v / m->scale * m->half) - (len - 1) / 2;
			ok = at > end + 1 && at + len <= g->cols;
			end = at + len - 1;
		}
		if (!ok && pass == 0)
			continue;
		for (int i = 0; i < n; i += 1 + pass) {
			int len = (int)strlen(t[i].label);
			int at = m->centre + (int)lround(t[i].v / m->scale * m->half) - (len - 1) / 2;
			if (ok || (at > BAR_COL - 1 && at + len <= g->cols))
				vsx_grid_text(g, at, row, t[i].label, 0, VSX_ATTR_DIM);
		}
		return;
	}
}

/* The chain as in the diagram: [ground, spring,] block, spring, block
 * [, spring, ground] for the two-inertia topologies, ground, spring,
 * block for the pea; the blocks shifted by d[] cells from rest, the
 * springs between them as long as the gaps. */
typedef struct {
	int ground_in, ground_out; /* a ground spring at the input / output */
	int nblocks;
	const char *name[2];
} chain;

static chain chain_of(const vsx_view *a)
{
	vsx_topology t = a->p->topology;
	chain c = { 0, 0, 2, { "[I_i]", "[I_o]" } };
	if (t == VSX_PEA) {
		c.ground_in = 1;
		c.nblocks = 1;
		c.name[0] = "[I_i+I_o]";
		return c;
	}
	c.ground_in = t == VSX_SIPEA || t == VSX_SIOPEA;
	c.ground_out = t == VSX_SOPEA || t == VSX_SIOPEA;
	return c;
}

static void spring(vsx_grid *g, int row, int from, int to, int fg, unsigned attr)
{
	for (int k = from; k < to; k++) {
		int j = k - from, n = to - from;
		const char *ch = j == 0 || j == n - 1 ? "-" : (j % 2 ? "/" : "\\");
		vsx_grid_text(g, k, row, ch, fg, attr);
	}
}

/* the chain at rest positions with shifts d (cells); fg per block */
static void draw_chain(vsx_grid *g, int row, const chain *c, int x0, int ls, const int *d,
		       const int *fg, unsigned attr)
{
	int x = x0, left = x0; /* the end of what is drawn so far */
	if (c->ground_in) {
		vsx_grid_text(g, x, row, "|", 0, attr);
		left = x + 1;
		x += 1 + ls;
	}
	for (int b = 0; b < c->nblocks; b++) {
		int at = x + d[b], w = (int)strlen(c->name[b]);
		if (b > 0 || c->ground_in)
			spring(g, row, left, at, 0, attr);
		/* coloured, not bold: a bold run costs the explorer a reset of
		 * every attribute each time an inertia moves */
		vsx_grid_text(g, at, row, c->name[b], fg[b], attr);
		left = at + w;
		x += w + ls;
	}
	if (c->ground_out) {
		spring(g, row, left, x, 0, attr);
		vsx_grid_text(g, x, row, "|", 0, attr);
	}
}

/* the rest spring length that fits, the largest shift it allows and
 * the column that centres the chain at rest in width */
static int rest_spring(const chain *c, int width, int *shift, int *x0)
{
	int fixed = c->ground_in + c->ground_out, nsp = c->ground_in + c->ground_out;
	for (int b = 0; b < c->nblocks; b++)
		fixed += (int)strlen(c->name[b]);
	nsp += c->nblocks - 1;
	int ls = nsp ? (width - fixed - 2 * MAX_SHIFT) / nsp : 0;
	ls = ls > 14 ? 14 : ls;
	if (ls < 4)
		ls = nsp ? (width - fixed) / nsp : 0;
	ls = ls < 2 ? 2 : ls;
	*shift = ls >= 4 ? (ls - 2) / 2 : 0;
	*shift = *shift > MAX_SHIFT ? MAX_SHIFT : *shift;
	int len = fixed + nsp * ls;
	*x0 = BAR_COL + (width > len ? (width - len) / 2 : 0);
	return ls;
}

/* rows: the chain at rest (dim) and swinging, amplitudes x[] in
 * [-1, 1] times sw */
static void chains(vsx_grid *g, int row, const chain *c, const double *x, double sw,
		   int rest, const int *fg)
{
	int shift, x0, ls = rest_spring(c, g->cols - BAR_COL - 1, &shift, &x0);
	int zero[2] = { 0, 0 }, d[2];
	for (int b = 0; b < c->nblocks; b++)
		d[b] = (int)lround(x[b] * sw * shift);
	if (rest) {
		vsx_grid_text(g, 1, row, "rest", 0, VSX_ATTR_DIM);
		draw_chain(g, row, c, x0, ls, zero, (const int[]){ 0, 0 }, VSX_ATTR_DIM);
		row++;
	}
	vsx_grid_text(g, 1, row, "swing", 0, 0);
	draw_chain(g, row, c, x0, ls, d, fg, 0);
}

static void one_mode(const vsx_view *a, vsx_grid *g, const geom *m, int row, int k, double f,
		     double u, int rest)
{
	char s[200];
	snprintf(s, sizeof s, "mode %d %.4g Hz u%d=[%.4g,1] %s", k, f, k, u,
		 u > 0 ? "in phase" : "antiphase");
	vsx_grid_text(g, 1, row, s, k == 1 ? VSX_COL_CYAN : VSX_COL_YELLOW, VSX_ATTR_BOLD);
	vsx_grid_text(g, 1, row + 1, "output", 0, 0);
	bar(g, m, row + 1, u, VSX_COL_CYAN);
	vsx_grid_text(g, 1, row + 2, "input", 0, 0);
	bar(g, m, row + 2, 1, VSX_COL_YELLOW);
	/* the two inertias at phase w t (the higher mode twice as fast); a
	 * still at the largest swing */
	double sw = a->paused < 0 ? 1 : sin(a->phase * (k == 2 && f > 0 ? 2 : 1));
	chain c = chain_of(a);
	double x[2] = { 1 / m->scale, u / m->scale };
	chains(g, row + 3, &c, x, sw, rest, (const int[]){ VSX_COL_YELLOW, VSX_COL_CYAN });
}

static void title(vsx_grid *g, const char *t)
{
	int w = vsx_utf8_cols(t);
	vsx_grid_text(g, (g->cols - w) / 2 > 0 ? (g->cols - w) / 2 : 0, 0, t, 0, VSX_ATTR_BOLD);
}

/* the pea and the position-source input: one mode. The pea's one
 * inertia on its spring; with the input a position source the input
 * stands still in the free mode and the output swings on its springs. */
static void single_mode(const vsx_view *a, vsx_grid *g, const char *foot)
{
	const vsx_modes *m = &a->r->modes;
	int pea = a->r->model.kind == VSX_MODEL_SINGLE;
	char s[160];
	snprintf(s, sizeof s, "one mode %.4g Hz, %s", m->f_n1,
		 pea ? "rigid coupling (pea)" : "input a position source");
	vsx_grid_text(g, 1, 2, s, VSX_COL_CYAN, VSX_ATTR_BOLD);
	chain c = chain_of(a);
	double x[2] = { pea ? 1 : 0, 1 };
	double sw = a->paused < 0 ? 1 : sin(a->phase);
	if (g->rows > 5 && g->cols > BAR_COL + 8)
		chains(g, 3, &c, x, sw, g->rows > 6, (const int[]){ pea ? VSX_COL_CYAN : 0, VSX_COL_CYAN });
	vsx_grid_text(g, 1, g->rows - 1, foot, 0, VSX_ATTR_DIM);
}

/* the pinned state's modes, a line above the footer */
static void pin_line(const vsx_view *a, vsx_grid *g, int row)
{
	const vsx_modes *m = &a->pin_r->modes;
	char s[200];
	if (isnan(m->f_n2))
		snprintf(s, sizeof s, "pin %s: one mode, f_n %.4g Hz",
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
	title(g, "mode shapes");
	if (a->r->model.kind != VSX_MODEL_TWO_INERTIA) {
		single_mode(a, g, foot);
		return;
	}
	int two = g->rows >= 13, rest = g->rows >= 16;
	geom q = { g->cols, (g->cols - BAR_COL - 2) / 2, 0, 1, a->braille };
	q.half = q.half < 4 ? 4 : q.half;
	q.centre = BAR_COL + q.half;
	q.scale = fmax(1, fmax(fabs(m->u1), two ? fabs(m->u2) : 0));
	int per = rest ? 6 : 5;
	one_mode(a, g, &q, 2, 1, m->f_n1, m->u1, rest);
	if (two)
		one_mode(a, g, &q, 2 + per, 2, m->f_n2, m->u2, rest);
	int below = 1 + (two ? 2 : 1) * per; /* the row under the last mode */
	if (below < g->rows - 1)
		scale_row(g, &q, below);
	if (!two && below + 1 < g->rows - 1)
		vsx_grid_text(g, 1, below + 1, "(mode 2 needs a taller pane)", 0, VSX_ATTR_DIM);
	vsx_grid_text(g, 1, g->rows - 1, foot, 0, VSX_ATTR_DIM);
}
