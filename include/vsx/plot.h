/* A framed x-y plot on a vsx_canvas: axes with ticks and labels (log
 * ticks on a log axis), lines, markers, a heat map and a legend,
 * rendered into a vsx_grid. */
#ifndef VSX_PLOT_H
#define VSX_PLOT_H

#include "vsx/canvas.h"

typedef struct {
	const char *title;   /* NULL: none */
	const char *xlabel;  /* with unit, e.g. "f [Hz]" */
	const char *ylabel;
	double xmin, xmax;   /* NAN: from the data */
	double ymin, ymax;   /* NAN: from the data, rounded outward to ticks */
	int xlog, ylog;
	int mode;            /* VSX_CANVAS_ASCII or VSX_CANVAS_BRAILLE */
	int color;           /* 0: monochrome (series told apart by glyph/legend) */
	int ylabel_cols;     /* at least this wide a y tick label column (aligns
				stacked plots); 0: as the labels need */
	int no_legend;       /* 1: labelled series keep their glyphs, but the
				legend is left to a plot stacked above */
	int log_sci;         /* 1: a log axis labels its decades but 0.1 1 10
				as 1e5 whatever the range (stacked plots alike) */
	int tag0;            /* the first marker line's tag: 0 A, 1 B, ... (so
				that stacked plots do not give one letter two
				meanings) */
} vsx_plot_spec;

typedef struct vsx_plot vsx_plot;

/* The plot fills cols x rows cells including frame, labels, legend. */
vsx_plot *vsx_plot_alloc(int cols, int rows, const vsx_plot_spec *spec);
void vsx_plot_free(vsx_plot *p);

/* A polyline; NAN breaks it, +-inf is drawn to the frame's edge. */
void vsx_plot_series(vsx_plot *p, int n, const double *x, const double *y, int color,
		     const char *label);
/* Vertical/horizontal marker lines (cursor, f_n, f_a, a level). A
 * labelled line gets a capital tag, in the order added; at NAN it is
 * neither drawn nor in the legend but keeps its tag, so that the other
 * lines' tags do not change when one comes and goes. */
void vsx_plot_vline(vsx_plot *p, double x, int color, const char *label);
void vsx_plot_hline(vsx_plot *p, double y, int color, const char *label);
/* A marker character at a data point (e.g. "+" or "o"). */
void vsx_plot_mark(vsx_plot *p, double x, double y, const char *glyph, int color);
/* A legend entry for marks: the glyph, then the label. */
void vsx_plot_key(vsx_plot *p, const char *glyph, int color, const char *label);

/* The style of the series added last: solid (the default), dashed (a
 * reference line; legend ┄o┄, ASCII ' o '), or stems: a vertical line
 * from the frame's bottom to each point, the series' glyph on top. */
enum { VSX_LINE_SOLID, VSX_LINE_DASHED, VSX_LINE_STEMS, VSX_LINE_DOTTED };
void vsx_plot_style(vsx_plot *p, int style);
/* Heat map of z (ny rows x nx columns, row 0 at ymin) spanning the
 * x/y ranges, shaded from zmin (blank) to zmax (the densest glyph); zlog
 * for a log scale; NAN cells left blank. Drawn under lines and markers,
 * which get their glyphs (ASCII: every cell of a line is its glyph).
 * (Added: zmin or zmax NAN takes the finite z's extreme; the z columns
 * and rows are spaced evenly on screen, i.e. in log10 on a log axis;
 * z is copied, a second call replaces the first.) */
void vsx_plot_heat(vsx_plot *p, int nx, int ny, const double *z, double zmin, double zmax,
		   int zlog);
/* The heat map's glyphs for a canvas mode, blank first: " ░▒▓█"
 * (braille) or " .:-=+*#%@" (ASCII); returns their count n. A value at
 * the fraction t of the range (of log10 on a log scale) takes glyph
 * floor(t n), the last from t = (n - 1) / n on. */
int vsx_plot_shades(int mode, const char *const **glyphs);

/* Data range after autoscaling (valid once a series was added or the
 * spec fixed the range). */
void vsx_plot_range(const vsx_plot *p, double *xmin, double *xmax, double *ymin, double *ymax);

void vsx_plot_render(vsx_plot *p, vsx_grid *g, int col0, int row0);

/* ---- added to the original interface ---- */

/* The data area inside the frame, in cells relative to the plot's
 * top-left corner, as vsx_plot_render lays it out for the current
 * content (the legend and the y tick labels take room, so add data
 * first). Returns 1, or 0 when the plot is too small for a frame (then
 * the data fill the whole plot, which is also what the outputs say). */
int vsx_plot_area(const vsx_plot *p, int *col, int *row, int *cols, int *rows);

/* Axis ticks as the plot draws them, in increasing order. */
typedef struct {
	double v;
	int major;      /* 1: a major tick (1-2-5 step, decade), 0: a minor one */
	char label[16]; /* "" for an unlabelled tick */
} vsx_tick;

/* Ticks at the multiples of the smallest 1-2-5 step that puts at most
 * maxn of them in [lo, hi], all major and labelled with the decimals
 * the step needs ("0.0" "0.5" "1.0"; 1.5e6 style from 1e6 up or for
 * steps below 1e-4). Returns the count written (<= cap). */
int vsx_ticks_linear(double lo, double hi, int maxn, vsx_tick *t, int cap);
/* Log ticks in [lo, hi] (lo > 0): the decades major and labelled
 * ("0.1" "1" "10"; where a label would fall outside 0.001..10000 all
 * but 0.1 1 10 take the 1e5 form), every 2nd, 3rd, 5th... decade
 * labelled when more than maxn would be; 2..9 times each decade as
 * minor ticks while the range spans at most 12 decades. A range
 * of less than two decades labels 2 and 5 as well, and one too
 * narrow for that gets linear ticks. Returns the count (<= cap). */
int vsx_ticks_log(double lo, double hi, int maxn, vsx_tick *t, int cap);
/* v to digits significant digits: plain from 0.001 to below 1e5
 * ("0.0045", "130"), else with a compact exponent ("2e5", "1.5e-7");
 * the text's length. */
int vsx_plot_fmt(char *buf, size_t n, double v, int digits);

/* Rounds [*lo, *hi] outward to ticks: linear to the multiples of the
 * 1-2-5 step leaving at most maxn ticks (at least 3 when the range
 * spans zero), log to decades. An empty range (lo == hi) is widened
 * first: 0 to [-1, 1], v to v -+ |v|/10 (log: the enclosing decades,
 * v / 10 to v * 10 for a power of ten). Non-finite input is left. */
void vsx_ticks_round_out(double *lo, double *hi, int maxn, int log);

#endif
