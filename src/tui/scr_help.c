/* The help screen: every key. */
#include <curses.h>
#include <stdio.h>

#include "tui.h"

static const char *const lines[] = {
	"vsx explorer: keys (any key returns)",
	"  Up/Down k/j       select a slider; above the first: the topology row",
	"  Left/Right h/l    fine step      Shift+Left/Right H/L PgUp/PgDn  coarse step",
	"  = or Enter        type an exact value (Esc cancels)",
	"  Tab               topology row and back; Left/Right there choose",
	"  a                 snap the slider to the nearest law (freq_hz: f_n1 f_n2 f_a)",
	"  O                 the stiffness sliders to the optimum of the metric (u undoes)",
	"  g / i             gravity / input inertia on and off",
	"  1 2 3 4 5 6 7     pane: Bode, Modes, Power, Map, Laws, Drive, Time",
	"  m                 metric of Power, Map, readout: P_avg P_pos P_elec P_joule",
	"  P / x / X         pin the state (ghost curves) / swap live and pin / unpin",
	"  , / .             cursor left / right   < / >  to a peak or notch",
	"  c                 cursor on and off     z      zoom the pane to the screen",
	"  w                 sweep the slider (or freq_hz) to and fro; any key stops it",
	"  t                 theme: auto dark light mono   M   mouse capture on and off",
	"  space             pause the mode animation",
	"  T                 the tour: n next, p back, f folds the text, T or Esc ends",
	"  u                 undo the last change (also P x X)",
	"  s / o             save a preset / open one from a list",
	"  mouse             click or drag a slider bar, click a topology",
	"  ^L                redraw          ?  this help          q  quit",
};

/* below the keys where the screen has room for it */
static const char *const readout[] = {
	"Readout: f_n natural frequencies, f_a antiresonance of q_i/tau_i, u output",
	"amplitude of modes 1 and 2 (input = 1), k_s,a k_s,n the stiffness laws;",
	"the metric, dd the direct drive's value of it, x their ratio, tau_rms the",
	"drive's RMS torque, I_peak its peak current, drive ok / over limit.",
};

static void help_draw(const app *a)
{
	int n = (int)(sizeof lines / sizeof lines[0]), nr = (int)(sizeof readout / sizeof readout[0]);
	for (int i = 0; i < n && i < a->rows; i++)
		blit_text(a, i, 1, a->cols - 1, lines[i], i == 0 ? VSX_COL_CYAN : 0,
			  i == 0 ? VSX_ATTR_BOLD : 0);
	if (n + nr + 3 <= a->rows) {
		for (int i = 0; i < nr; i++)
			blit_text(a, n + 1 + i, 1, a->cols - 1, readout[i], 0, 0);
		n += nr + 1;
	}
	/* the metric now, and what it is */
	if (n + 1 < a->rows) {
		const vsx_metric_info *mi = &vsx_metric_table[a->metric];
		char now[256];
		snprintf(now, sizeof now, "Metric now: %s, %s (%s)", mi->label, mi->what, mi->unit);
		blit_text(a, n + 1, 1, a->cols - 1, now, VSX_COL_CYAN, 0);
	}
}

static int help_key(app *a, int ch)
{
	if (ch == KEY_MOUSE) {
		MEVENT ev;
		getmouse(&ev);
	}
	a->scr = &screen_main;
	return TUI_HANDLED;
}

const screen screen_help = { "help", help_draw, help_key };
