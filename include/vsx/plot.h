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
} vsx_plot_spec;

typedef struct vsx_plot vsx_plot;

/* The plot fills cols x rows cells including frame, labels, legend. */
vsx_plot *vsx_plot_alloc(int cols, int rows, const vsx_plot_spec *spec);
void vsx_plot_free(vsx_plot *p);

/* A polyline; NAN breaks it, +-inf is drawn to the frame's edge. */
void vsx_plot_series(vsx_plot *p, int n, const double *x, const double *y, int color,
		     const char *label);
/* Vertical/horizontal marker lines (cursor, f_n, f_a, a level). */
void vsx_plot_vline(vsx_plot *p, double x, int color, const char *label);
void vsx_plot_hline(vsx_plot *p, double y, int color, const char *label);
/* A marker character at a data point (e.g. "+" or "o"). */
void vsx_plot_mark(vsx_plot *p, double x, double y, const char *glyph, int color);
/* Heat map of z (ny rows x nx columns, row 0 at ymin) spanning the
 * x/y ranges, shaded from zmin (light) to zmax (dark); zlog for a log
 * scale; NAN cells left blank. Drawn under lines and markers. */
void vsx_plot_heat(vsx_plot *p, int nx, int ny, const double *z, double zmin, double zmax,
		   int zlog);

/* Data range after autoscaling (valid once a series was added or the
 * spec fixed the range). */
void vsx_plot_range(const vsx_plot *p, double *xmin, double *xmax, double *ymin, double *ymax);

void vsx_plot_render(vsx_plot *p, vsx_grid *g, int col0, int row0);

#endif
