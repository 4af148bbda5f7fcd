#include <math.h>

#include "vsx/slider.h"

double vsx_nice_step(double x)
{
	if (!(x > 0) || !isfinite(x))
		return 1;
	double p = pow(10, floor(log10(x)));
	if (p > x) /* log10 rounded up just below a power of ten */
		p /= 10;
	double m = x / p;
	return (m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
}

void vsx_slider_init(vsx_slider *s, const vsx_param_info *pi)
{
	s->pi = pi;
	s->lo = pi->lo;
	s->hi = pi->hi;
	s->fine = vsx_nice_step((s->hi - s->lo) / 100);
	s->coarse = vsx_nice_step((s->hi - s->lo) / 10);
}

static double clamp(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

double vsx_slider_step(const vsx_slider *s, double v, int dir, int coarse)
{
	double st = coarse ? s->coarse : s->fine;
	double k = v / st, r = round(k);
	/* onto the grid: a value already on it moves one whole step */
	double n;
	if (fabs(k - r) < 1e-9)
		n = (r + (dir > 0 ? 1 : -1)) * st;
	else
		n = (dir > 0 ? ceil(k) : floor(k)) * st;
	/* clean 0.1 + 0.2 artefacts: round to the step's decimals */
	double dec = pow(10, fmax(0, -floor(log10(st)) + 1));
	n = round(n * dec) / dec;
	n = clamp(n, s->lo, s->hi);
	double min = s->pi->min;
	if ((s->pi->flags & VSX_PF_MIN_OPEN) && n <= min)
		n = fmax(s->lo, st);
	return clamp(n, min, s->pi->max);
}

double vsx_slider_fraction(const vsx_slider *s, double v)
{
	if (!(s->hi > s->lo))
		return 0;
	return clamp((v - s->lo) / (s->hi - s->lo), 0, 1);
}

double vsx_slider_at(const vsx_slider *s, double f)
{
	double v = s->lo + clamp(f, 0, 1) * (s->hi - s->lo);
	v = round(v / s->fine) * s->fine;
	double dec = pow(10, fmax(0, -floor(log10(s->fine)) + 1));
	return clamp(round(v * dec) / dec, s->lo, s->hi);
}
