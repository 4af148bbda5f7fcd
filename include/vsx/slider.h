/* Slider arithmetic for the explorer: a parameter, its typical range
 * from the parameter table and nice fine/coarse steps. */
#ifndef VSX_SLIDER_H
#define VSX_SLIDER_H

#include "vsx/params.h"

typedef struct {
	const vsx_param_info *pi;
	double lo, hi;        /* the bar's range */
	double fine, coarse;  /* steps: 1-2-5 numbers */
} vsx_slider;

/* 1, 2 or 5 times a power of ten, nearest to x > 0 from below */
double vsx_nice_step(double x);

void vsx_slider_init(vsx_slider *s, const vsx_param_info *pi);

/* One step up (dir > 0) or down from v onto the step grid, clamped to
 * [lo, hi] and to the key's valid range. */
double vsx_slider_step(const vsx_slider *s, double v, int dir, int coarse);

/* v's position on the bar, 0..1 (clamped) */
double vsx_slider_fraction(const vsx_slider *s, double v);

/* The value at bar position f (0..1), on the fine grid. */
double vsx_slider_at(const vsx_slider *s, double f);

#endif
