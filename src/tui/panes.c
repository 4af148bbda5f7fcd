/* The plot panes: which is which, and the frame every pane shares. */
#include <stdio.h>

#include "tui.h"

const char *const pane_names[NPANES] = { "Bode", "Modes", "Power", "Map", "Laws" };

void pane_draw(app *a, int which, vsx_grid *g)
{
	if (!a->rep_ok) {
		vsx_grid_text(g, 1, 1, "no result for these parameters:", VSX_COL_RED, VSX_ATTR_BOLD);
		vsx_grid_text(g, 1, 2, a->rep_err, VSX_COL_RED, 0);
		return;
	}
	switch (which) {
	case 0: pane_bode(a, g); break;
	case 1: pane_modes(a, g); break;
	case 2: pane_power(a, g); break;
	case 3: pane_map(a, g); break;
	default: pane_laws(a, g); break;
	}
}
