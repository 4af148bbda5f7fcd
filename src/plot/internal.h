/* Shared between the files of src/plot; not part of the public API. */
#ifndef VSX_PLOT_INTERNAL_H
#define VSX_PLOT_INTERNAL_H

#include <stddef.h>

#include "vsx/canvas.h"
#include "vsx/plot.h"
#include "vsx/text.h" /* vsx_utf8_next */


/* arr (capacity *cap, n used) with room for one more element of size:
 * arr itself, or a larger copy (capacity doubled, first the least);
 * NULL without memory (arr is kept) */
void *pl_grow(void *arr, int *cap, int n, size_t size, int first);

/* One character (len bytes of UTF-8, < 8) at (col, row); clipped. */
void vsx_grid_put(vsx_grid *g, int col, int row, const char *ch, size_t len, int fg,
		  unsigned attr);

/* Clips a segment to [0, w] x [0, h]; 0 when nothing is left. */
int vsx_clip_segment(double *x0, double *y0, double *x1, double *y1, double w, double h);

/* The dot bits of a canvas cell (0 outside); *color its colour. */
int vsx_canvas_cell(const vsx_canvas *c, int col, int row, int *color);

/* Linear ticks at multiples of step in [lo, hi], labelled with the
 * decimals the step needs. */
int vsx_ticks_step(double lo, double hi, double step, vsx_tick *t, int cap);
/* The 1-2-5 step for at most maxn ticks in [lo, hi] (outward: after
 * rounding the range outward to it). */
double vsx_ticks_nice_step(double lo, double hi, int maxn, int outward);
/* vsx_ticks_log; sci: every decade but 0.1 1 10 in the 1e5 form */
int vsx_ticks_log_as(double lo, double hi, int maxn, int sci, vsx_tick *t, int cap);
/* vsx_ticks_round_out, returning the linear step (0 for log) */
double vsx_ticks_round_out_step(double *lo, double *hi, int maxn, int log);

/* ---- the plot's content (plot.c) and its layout (layout.c) ---- */

enum { PL_SERIES, PL_VLINE, PL_HLINE, PL_KEY };

typedef struct {
	int kind;
	int n;         /* series points */
	double *x, *y; /* series */
	double v;      /* the x of a vline, the y of an hline */
	int color;
	int style;     /* series: VSX_LINE_* */
	char glyph[8]; /* PL_KEY: the marks' glyph */
	char *label;   /* NULL: not in the legend */
} pl_item;

typedef struct {
	double x, y;
	char glyph[8];
	int color;
} pl_mark;

struct vsx_plot {
	int cols, rows;
	char *title, *xlabel, *ylabel;
	double xmin, xmax, ymin, ymax; /* as specified, NAN: from the data */
	int xlog, ylog, mode, color;
	int ylabel_cols;
	int no_legend, log_sci, tag0;
	pl_item *items; /* in the order added */
	int nitems, capitems;
	pl_mark *marks;
	int nmarks, capmarks;
	double *heat; /* hny rows x hnx, row 0 at ymin */
	int hnx, hny, hzlog;
	double hzmin, hzmax;
};

/* x and y as fractions of the axis (0 at min, 1 at max): +-inf (and 0
 * on a log axis) give +-INFINITY, NAN (negative on a log axis) NAN */
double pl_frac(double v, double lo, double hi, int log);

/* the data ranges; the y range rounded outward for at most maxn ticks */
void pl_resolve_x(const vsx_plot *p, double *x0, double *x1);
void pl_resolve_y(const vsx_plot *p, double x0, double x1, int maxn, double *y0, double *y1,
		  double *step);

#define PL_MAXTICKS 256

typedef struct {
	int frame; /* 0: too small, the data fill the whole plot */
	int in_col, in_row, in_cols, in_rows; /* the data area */
	int title_row, ylabel_row, xtick_row, xlabel_row; /* -1: none */
	int legend_row, legend_rows;
	int ylab_w; /* width of the y tick labels, 0: none */
	double x0, x1, y0, y1;
	int nxt, nyt;
	vsx_tick xt[PL_MAXTICKS], yt[PL_MAXTICKS];
} pl_layout;

void pl_layout_compute(const vsx_plot *p, pl_layout *L);
int pl_dots_per_col(const vsx_plot *p);
int pl_dots_per_row(const vsx_plot *p);
/* the data-area column / row of an x / y, clamped to the area */
int pl_x_cell(const vsx_plot *p, const pl_layout *L, double v);
int pl_y_cell(const vsx_plot *p, const pl_layout *L, double v);
/* where an x / y is drawn, in cells from the data area's corner (a dot
 * at d sits at (d + 0.5) / dots per cell), clamped to the area */
double pl_x_at(const vsx_plot *p, const pl_layout *L, double v);
double pl_y_at(const vsx_plot *p, const pl_layout *L, double v);
/* whether series carry glyphs along them (two or more, or a heat map),
 * and whether a line over a heat map is drawn as its glyph (ASCII) */
int pl_glyph_lines(const vsx_plot *p);
/* the legend's glyph of item i ("" for none); markers on series? */
const char *pl_item_glyph(const vsx_plot *p, int i);
int pl_series_markers(const vsx_plot *p);
/* legend sample of item i for the mode, and its width */
const char *pl_item_sample(const vsx_plot *p, int i, char *buf, size_t n);
/* legend rows needed at width cols starting at column start */
/* labelled, and for a marker line placed (a NAN line keeps its tag) */
int pl_in_legend(const vsx_plot *p, int i);
int pl_legend_rows(const vsx_plot *p, int start, int cols);

/* ---- drawing (render.c, decor.c) ---- */

/* a plot's rectangle in a grid: nothing is drawn outside it */
typedef struct {
	vsx_grid *g;
	long long col0, row0;
	int cols, rows; /* the plot's rectangle: nothing is drawn outside */
	int color;
	int rec;        /* the grid records vectors (g->vec) */
} pl_ctx;

/* one character at plot-relative (col, row), fg only with colour */
void pl_put(const pl_ctx *c, int col, int row, const char *ch, int fg, unsigned attr);
/* marks a plot-relative cell as shown by the vectors (when recording) */
void pl_flag(const pl_ctx *c, int col, int row);
/* the heat map's level (0..255) under the cell, whatever is drawn on it */
void pl_shade(const pl_ctx *c, int col, int row, int level);
/* UTF-8 text from col, cut at column maxcol; returns the end column */
int pl_text(const pl_ctx *c, int col, int row, const char *s, int maxcol, int fg,
	    unsigned attr);
void pl_draw_frame(const pl_ctx *c, const vsx_plot *p, const pl_layout *L);
void pl_draw_texts(const pl_ctx *c, const vsx_plot *p, const pl_layout *L);
void pl_draw_legend(const pl_ctx *c, const vsx_plot *p, const pl_layout *L);

/* ---- the recorded drawing (vec.c), in cells from the grid's corner ---- */

enum { VEC_PATH, VEC_TEXT };
/* path styles */
#define VEC_SOLID 0
#define VEC_DASHED 1 /* a reference series */
#define VEC_DOTTED 2 /* a marker line */
#define VEC_THIN 4   /* frame and ticks */
#define VEC_CASED 8  /* over a heat map: a light casing under it */
#define VEC_STEMS 16 /* stems: no joins between the points */

typedef struct {
	int kind, color, style;
	int n;       /* path: points, NAN breaks a path */
	double *xy;  /* path: x0 y0 x1 y1 ... */
	double x, y; /* text: the anchor; y is the middle of the text */
	int anchor;  /* text: -1 ends at x, 0 centred on it, 1 starts there */
	unsigned attr;
	char text[48];
} vec_item;

struct vsx_vec {
	vec_item *it;
	int n, cap;
};

/* a path being built; a move starts a new piece */
typedef struct {
	double *xy;
	int n, cap;
	int pen; /* the last point ends a piece that a line continues */
} vec_pb;

void vec_move(vec_pb *b, double x, double y);
void vec_line(vec_pb *b, double x, double y); /* from the last point (a move if none) */
/* hands b's points to g's recording (b is emptied) */
void vec_path(vsx_grid *g, vec_pb *b, int color, int style);
/* style VEC_CASED: a light halo around the text (over a heat map) */
void vec_text(vsx_grid *g, double x, double y, int anchor, const char *s, int color,
	      unsigned attr, int style);
void vec_free(vsx_vec *v);

#endif
