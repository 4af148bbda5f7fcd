/* What every view draws the same way: the pinned state's curves
 * (ghosts) and the x-axis cursor. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vsx/views.h"

void vsx_view_ghost(vsx_plot *pl, int n, const double *x, const double *y, int color,
		    const char *label)
{
	double *d = n > 0 ? malloc(sizeof *d * (size_t)n) : NULL;
	if (!d)
		return;
	for (int i = 0; i < n; i++)
		d[i] = i % 4 == 3 ? NAN : y[i];
	char l[96];
	snprintf(l, sizeof l, "pin %s", label);
	vsx_plot_series(pl, n, x, d, color, l);
	free(d);
}

void vsx_view_cursor(const vsx_view *v, vsx_plot *pl)
{
	if (v->cursor_on)
		vsx_plot_vline(pl, v->cursor, VSX_COL_DEFAULT, NULL);
}
