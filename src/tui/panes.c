/* The plot panes: the views of src/views, fed with the explorer's state;
 * the map's background work, started by the loop before a frame. */
#include <stdio.h>
#include <string.h>

#include "tui.h"
#include "vsx/views.h"

const char *const pane_names[NPANES] = { "Bode", "Modes", "Power", "Map", "Laws", "Drive",
					  "Time" };

enum { PANE_MAP = 3, PANE_LAWS = 4 };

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
		       .metric = a->metric, .prepared = a->prepared };
	if (a->s.pinned && a->pinned.ok) {
		v.pin_p = &a->s.pin;
		v.pin_r = &a->pinned.rep;
	}
	/* on the chosen pane only, which the cursor line reads */
	v.cursor_on = a->cursor_on && which == a->pane && cursor_x(a, which, &v.cursor);
	return v;
}

/* the map of a pane of that size, and the optimum of its plane */
static void map_of(const app *a, const vsx_view *v, int w, int h, vsx_axis ax[2],
		   vsx_params *base, optreq *q)
{
	vsx_view_map_grid(v, w, h, ax, base);
	memset(q, 0, sizeof *q);
	q->nax = vsx_view_map_optimum_request(v->p, base, ax, &q->p, q->ax);
	q->metric = a->metric;
}

/* the Laws pane's optimal curve: the same for every value of the keys
 * it varies */
static void laws_of(const app *a, const vsx_view *v, optreq *q)
{
	memset(q, 0, sizeof *q);
	q->p = a->s.p;
	q->nax = 1;
	q->metric = a->metric;
	vsx_view_laws_optimum_of(v->stiffness, &q->ax[0], &q->over);
	vsx_param_put_double(&q->p, q->ax[0].key, q->ax[0].lo);
	vsx_param_put_double(&q->p, q->over.key, q->over.from);
}

int panes_prepare(app *a, const layout *l)
{
	int pending = 0;
	for (int k = 0; k < l->npanes && a->live.ok; k++) {
		int which = l->pane[k].which;
		vsx_view v = view_of(a, which);
		optreq q;
		if (which == PANE_MAP) {
			vsx_axis ax[2];
			vsx_params base;
			map_of(a, &v, l->pane[k].w, l->pane[k].h, ax, &base, &q);
			int ready = mapjob_want(&a->job, &base, ax, a->metric);
			pending |= !ready && !mapjob_failed(&a->job, NULL, 0);
			/* after the map: the two would share the cores */
			if (ready)
				pending |= !optjob_want(&a->opt_map, &q) &&
					   !optjob_failed(&a->opt_map, &q, NULL, 0);
		} else if (which == PANE_LAWS) {
			laws_of(a, &v, &q);
			pending |= !optjob_want(&a->opt_laws, &q) &&
				   !optjob_failed(&a->opt_laws, &q, NULL, 0);
		}
	}
	return pending;
}

/* "optimum: computing", or why there is none */
static const char *opt_note(const optjob *j, const optreq *q, const char *what, char *buf,
			    size_t len)
{
	char err[256];
	if (optjob_failed(j, q, err, sizeof err))
		snprintf(buf, len, "%s: %.200s", what, err);
	else
		snprintf(buf, len, "%s: computing", what);
	return buf;
}

static void pane_map(const app *a, const vsx_view *v, vsx_grid *g)
{
	vsx_axis ax[2];
	vsx_params base;
	optreq q;
	char note[300];
	map_of(a, v, g->cols, g->rows, ax, &base, &q);
	const vsx_map *m = mapjob_result(&a->job, &base, ax, a->metric);
	if (m) {
		const vsx_optim_result *r = optjob_result(&a->opt_map, &q);
		vsx_optim_result on_plane;
		if (r)
			vsx_view_map_optimum_place(&q.p, ax, r, &on_plane);
		vsx_view_map(v, m, r ? &on_plane : NULL,
			     r ? NULL : opt_note(&a->opt_map, &q, "optimum", note, sizeof note), g);
		return;
	}
	char s[400], err[256];
	if (mapjob_failed(&a->job, err, sizeof err))
		snprintf(s, sizeof s, "map failed: %.250s", err);
	else
		snprintf(s, sizeof s, "computing the map %3.0f%%", 100 * mapjob_progress(&a->job));
	vsx_view_map(v, NULL, NULL, s, g);
}

static void pane_laws(const app *a, const vsx_view *v, vsx_grid *g)
{
	optreq q;
	char note[300], what[64];
	laws_of(a, v, &q);
	const vsx_optim_result *r = optjob_result(&a->opt_laws, &q);
	snprintf(what, sizeof what, "optimal %s", v->stiffness->name);
	vsx_view_laws(v, &q.over, r, r ? NULL : opt_note(&a->opt_laws, &q, what, note, sizeof note),
		      g);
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
	case PANE_LAWS: pane_laws(a, &v, g); break;
	case 5: vsx_view_drive(&v, g); break;
	default: vsx_view_time(&v, g); break;
	}
}
