/* The plot panes: the views of src/views, fed with the explorer's state;
 * the map's background work, started by the loop before a frame. */
#include <stdio.h>

#include "tui.h"
#include "vsx/views.h"

const char *const pane_names[NPANES] = { "Bode", "Modes", "Power", "Map", "Laws", "Drive",
					  "Time" };

enum { PANE_MAP = 3 };

/* the power and laws panes vary the selected stiffness slider, if any */
const vsx_param_info *pane_stiffness(const app *a)
{
	if (a->sel >= 0 && a->sel < a->nsliders && a->sliders[a->sel].pi->name[0] == 'k')
		return a->sliders[a->sel].pi;
	return vsx_view_default_stiffness(&a->s.p);
}

static vsx_view view_of(const app *a, int which)
{
	vsx_view v = { .p = &a->s.p, .r = &a->live.rep, .braille = a->braille, .color = a->color,
		       .stiffness = pane_stiffness(a), .phase = a->anim_phase, .paused = a->paused,
		       .metric = a->metric };
	if (a->s.pinned && a->pinned.ok) {
		v.pin_p = &a->s.pin;
		v.pin_r = &a->pinned.rep;
	}
	/* on the chosen pane only, which the cursor line reads */
	v.cursor_on = a->cursor_on && which == a->pane && cursor_x(a, which, &v.cursor);
	return v;
}

int panes_prepare(app *a, const layout *l)
{
	int pending = 0;
	for (int k = 0; k < l->npanes; k++) {
		if (l->pane[k].which != PANE_MAP || !a->live.ok)
			continue;
		vsx_view v = view_of(a, PANE_MAP);
		vsx_axis ax[2];
		vsx_params base;
		vsx_view_map_grid(&v, l->pane[k].w, l->pane[k].h, ax, &base);
		pending |= !mapjob_want(&a->job, &base, ax, a->metric) && !mapjob_failed(&a->job, NULL, 0);
	}
	return pending;
}

static void pane_map(const app *a, const vsx_view *v, vsx_grid *g)
{
	vsx_axis ax[2];
	vsx_params base;
	vsx_view_map_grid(v, g->cols, g->rows, ax, &base);
	const vsx_map *m = mapjob_result(&a->job, &base, ax, a->metric);
	if (m) {
		vsx_view_map(v, m, NULL, g);
		return;
	}
	char s[400], err[256];
	if (mapjob_failed(&a->job, err, sizeof err))
		snprintf(s, sizeof s, "map failed: %.250s", err);
	else
		snprintf(s, sizeof s, "computing the map %3.0f%%", 100 * mapjob_progress(&a->job));
	vsx_view_map(v, NULL, s, g);
}

void pane_draw(const app *a, int which, vsx_grid *g)
{
	if (!a->live.ok) {
		vsx_grid_text(g, 1, 1, "no result for these parameters:", VSX_COL_RED, VSX_ATTR_BOLD);
		vsx_grid_text(g, 1, 2, a->live.err, VSX_COL_RED, 0);
		return;
	}
	vsx_view v = view_of(a, which);
	switch (which) {
	case 0: vsx_view_bode(&v, g); break;
	case 1: vsx_view_modes(&v, g); break;
	case 2: vsx_view_power(&v, g); break;
	case PANE_MAP: pane_map(a, &v, g); break;
	case 4: vsx_view_laws(&v, g); break;
	case 5: vsx_view_drive(&v, g); break;
	default: vsx_view_time(&v, g); break;
	}
}
