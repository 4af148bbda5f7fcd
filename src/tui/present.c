/* Keys for a class: the pane zoomed to the whole screen, the theme, a
 * slow sweep of a slider, the mouse capture on and off. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../cli/cli.h"
#include "tui.h"

#define SWEEP_STEP 0.01 /* of the bar per tick: a hundred ticks end to end */

/* mode 1002 (motion with a button held): ncurses does not know of it */
static void drag_mode(int on)
{
	fputs(on ? "\033[?1002h" : "\033[?1002l", stdout);
	fflush(stdout);
}

void mouse_apply(const app *a)
{
	mousemask(a->mouse ? BUTTON1_PRESSED | BUTTON1_RELEASED | BUTTON1_CLICKED |
			     REPORT_MOUSE_POSITION : 0, NULL);
	if (a->drag)
		drag_mode(a->mouse);
}

void mouse_release(const app *a)
{
	if (a->drag && a->mouse)
		drag_mode(0);
}

static const vsx_slider *slider_of(const app *a, const vsx_param_info *pi)
{
	for (int i = 0; i < a->nsliders; i++)
		if (a->sliders[i].pi == pi)
			return &a->sliders[i];
	return NULL;
}

static int sweep_start(app *a)
{
	const vsx_param_info *pi = a->sel >= 0 ? a->sliders[a->sel].pi : vsx_param_find("freq_hz");
	const vsx_slider *s = slider_of(a, pi);
	if (!s)
		return TUI_HANDLED;
	double f = vsx_slider_fraction(s, vsx_param_get_double(&a->s.p, pi));
	a->sweep.on = 1;
	a->sweep.pi = pi;
	a->sweep.f = f;
	a->sweep.dir = f >= 1 ? -1 : 1;
	a->sweep.first = 1;
	app_status(a, "sweeping %s from %g to %g %s and back; any key stops it", pi->name, s->lo,
		   s->hi, pi->unit);
	return TUI_HANDLED;
}

void sweep_tick(app *a)
{
	const vsx_slider *s = a->sweep.on ? slider_of(a, a->sweep.pi) : NULL;
	if (!s) {
		a->sweep.on = 0;
		return;
	}
	a->sweep.f += a->sweep.dir * SWEEP_STEP;
	if (a->sweep.f >= 1 || a->sweep.f <= 0) {
		a->sweep.f = a->sweep.f >= 1 ? 1 : 0;
		a->sweep.dir = -a->sweep.dir;
	}
	/* one undo for the whole sweep: the value it started from */
	app_set(a, a->sweep.pi, vsx_slider_at(s, a->sweep.f), a->sweep.first ? COMMIT_UNDO : 0);
	a->sweep.first = 0;
}

int sweep_stop_key(app *a, int ch)
{
	(void)ch;
	if (!a->sweep.on)
		return TUI_IGNORED;
	a->sweep.on = 0;
	char v[64];
	snprintf(v, sizeof v, "%.6g", vsx_param_get_double(&a->s.p, a->sweep.pi));
	app_status(a, "sweep stopped at %s = %s %s (u goes back to where it started)",
		   a->sweep.pi->name, v, a->sweep.pi->unit);
	return TUI_HANDLED;
}

int present_key(app *a, int ch)
{
	switch (ch) {
	case 'z':
		a->zoom = !a->zoom;
		app_status(a, a->zoom ? "zoom on" : "zoom off");
		return TUI_HANDLED;
	case 't':
		a->theme = (a->theme + 1) % NTHEMES;
		theme_apply(a);
		clearok(curscr, TRUE);
		app_status(a, "theme %s%s", cli_themes[a->theme],
			   a->has_colors ? "" : " (this terminal shows no colours)");
		return TUI_HANDLED;
	case 'w':
		return sweep_start(a);
	case 'M':
		a->mouse = !a->mouse;
		mouse_apply(a);
		app_status(a, a->mouse ? "mouse on: clicks and drags set the sliders"
				       : "mouse off: the terminal selects text again; M turns it on");
		return TUI_HANDLED;
	default:
		return TUI_IGNORED;
	}
}
