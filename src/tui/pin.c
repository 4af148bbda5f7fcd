/* The pin: a state kept on the screen to compare with, its curves as
 * ghosts on every pane and its values on the readout's pin line. P
 * pins the live state, x swaps live and pinned, X unpins; each goes
 * through app_commit, so u undoes it. */
#include <stdio.h>

#include "tui.h"

static void describe(const vsx_params *p, char *buf, size_t len)
{
	snprintf(buf, len, "%s at %.4g Hz", vsx_topology_names[p->topology], p->freq_hz);
}

int pin_key(app *a, int ch)
{
	tui_state next = a->s;
	char live[64], pin[64];
	if (ch != 'P' && ch != 'x' && ch != 'X')
		return TUI_IGNORED;
	if (ch != 'P' && !a->s.pinned) {
		app_status(a, "nothing pinned: P pins the state");
		return TUI_HANDLED;
	}
	if (ch == 'P') {
		next.pinned = 1;
		next.pin = a->s.p;
	} else if (ch == 'x') {
		next.p = a->s.pin;
		next.pin = a->s.p;
	} else {
		next.pinned = 0;
	}
	int same = app_commit(a, &next, COMMIT_UNDO);
	describe(&a->s.p, live, sizeof live);
	describe(&a->s.pin, pin, sizeof pin);
	if (ch == 'P' && same)
		app_status(a, "pinned already: the pin is the live state");
	else if (ch == 'P')
		app_status(a, "pinned %s: its curves stay, dotted (pin ...); x swaps, X unpins", live);
	else if (ch == 'x')
		app_status(a, "swapped: live %s, pinned %s", live, pin);
	else
		app_status(a, "unpinned");
	return TUI_HANDLED;
}
