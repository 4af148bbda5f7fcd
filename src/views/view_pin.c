/* What every view draws the same way: the pinned state's curves
 * (ghosts) and the x-axis cursor. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vsx/views.h"

void vsx_view_ghost(vsx_plot *pl, int n, const double *x, const double *y, int color,
		    const char *label)
{
	char l[96];
	snprintf(l, sizeof l, "pin %s", label);
	vsx_plot_series(pl, n, x, y, color, l);
	vsx_plot_style(pl, VSX_LINE_DOTTED);
}

void vsx_view_cursor(const vsx_view *v, vsx_plot *pl)
{
	if (v->cursor_on)
		vsx_plot_vline(pl, v->cursor, VSX_COL_DEFAULT, NULL);
}
