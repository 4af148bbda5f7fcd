/* The explorer's main screen: topology row, sliders, plot panes,
 * readout and status line; its keys, through each module's handler
 * in turn. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tui.h"
#include "vsx/laws.h"
#include "vsx/num.h"

static void fmt_val(char *buf, size_t len, double v, const char *unit)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else {
		char n[32];
		readout_value(n, sizeof n, v);
		snprintf(buf, len, "%s%s%s", n, unit[0] ? " " : "", unit);
	}
}

static void draw_header(const app *a, const layout *l)
{
	char right[96];
	blit_text(a, 0, 0, a->cols, " vsx ", VSX_COL_DEFAULT, VSX_ATTR_REVERSE | VSX_ATTR_BOLD);
	int end = 6;
	for (int t = 0; t < VSX_NTOPOLOGY; t++) {
		char name[16];
		int cur = (int)a->s.p.topology == t;
		snprintf(name, sizeof name, cur ? "[%s]" : " %s ", vsx_topology_names[t]);
		unsigned at = cur ? VSX_ATTR_BOLD : 0;
		if (a->sel < 0 && cur)
			at |= VSX_ATTR_REVERSE;
		blit_text(a, 0, l->topo[t].col, a->cols - l->topo[t].col, name, cur ? VSX_COL_CYAN : 0, at);
		end = l->topo[t].col + l->topo[t].width;
	}
	snprintf(right, sizeof right, " gravity %s  inertia %s  ? help ",
		 a->s.p.gravity ? "on" : "off", a->s.p.input_inertia ? "on" : "off");
	int rc = a->cols - (int)strlen(right);
	if (rc > end + 1)
		blit_text(a, 0, rc, (int)strlen(right), right, 0, 0);
}

static void draw_slider(const app *a, const layout *l, int i)
{
	const vsx_slider *s = &a->sliders[i];
	char val[64], line[128];
	double v = app_get(a, i);
	int sel = a->sel == i, row = l->slider_row[i], width = LEFT_W - 1;
	fmt_val(val, sizeof val, v, s->pi->unit);
	snprintf(line, sizeof line, "%s%-8s %*s", sel ? "> " : "  ", s->pi->name, width - 11,
		 val);
	blit_text(a, row, 0, width, line, sel ? VSX_COL_YELLOW : 0, sel ? VSX_ATTR_BOLD : 0);
	const hit_box *b = &l->bar[i];
	if (!b->width)
		return;
	char lo[16], hi[16], bar[256];
	layout_ends(s, lo, hi);
	int pos = (int)lround(vsx_slider_fraction(s, v) * (b->width - 1));
	for (int k = 0; k < b->width; k++)
		bar[k] = k < pos ? '=' : k == pos ? '|' : '-';
	if (v < s->lo || v > s->hi) /* a typed value off the bar: an arrow at its end */
		bar[v < s->lo ? 0 : b->width - 1] = v < s->lo ? '<' : '>';
	bar[b->width] = '\0';
	blit_text(a, b->row, 2, (int)strlen(lo), lo, 0, 0);
	blit_text(a, b->row, b->col - 1, 1, "[", 0, 0);
	blit_text(a, b->row, b->col, b->width, bar, sel ? VSX_COL_YELLOW : VSX_COL_BLUE, 0);
	blit_text(a, b->row, b->col + b->width, 1, "]", 0, 0);
	blit_text(a, b->row, b->col + b->width + 2, (int)strlen(hi), hi, 0, 0);
}

static void draw_left(const app *a, const layout *l)
{
	vsx_grid g;
	if (!vsx_grid_alloc(&g, LEFT_W, 4)) {
		diagram_draw(&g, 1, 0, a->s.p.topology, a->braille);
		blit_grid(a, &g, 2, 0);
		vsx_grid_free(&g);
	}
	for (int i = 0; i < a->nsliders; i++)
		if (l->slider_row[i] >= 0)
			draw_slider(a, l, i);
	if (l->switches_row >= 0) {
		char sw[64];
		snprintf(sw, sizeof sw, "  g gravity %-3s  i inertia %s",
			 a->s.p.gravity ? "on" : "off", a->s.p.input_inertia ? "on" : "off");
		blit_text(a, l->switches_row, 0, LEFT_W - 1, sw, 0, 0);
	}
	for (int r = l->divider_row; r < l->tour_row; r++)
		blit_text(a, r, LEFT_W, 1, a->braille ? "\xe2\x94\x82" : "|", 0, 0);
}

static void draw_tabs(const app *a, const layout *l)
{
	int col = l->tabs_col;
	for (int i = 0; i < NPANES; i++) {
		char t[32];
		int cur = layout_tab(a, l, i, l->tabs_pad, t, sizeof t);
		blit_text(a, 1, col, a->cols - col, t, cur ? VSX_COL_CYAN : 0,
			  cur ? VSX_ATTR_REVERSE | VSX_ATTR_BOLD : 0);
		col += (int)strlen(t) + 1;
	}
}

static void draw_panes(const app *a, const layout *l)
{
	for (int k = 0; k < l->npanes; k++) {
		vsx_grid g;
		if (l->pane[k].w < 1 || l->pane[k].h < 1 || vsx_grid_alloc(&g, l->pane[k].w, l->pane[k].h))
			return;
		pane_draw(a, l->pane[k].which, &g);
		blit_grid(a, &g, l->pane[k].row, l->pane[k].col);
		vsx_grid_free(&g);
	}
}

static void draw_readout(const app *a, const layout *l)
{
	char r1[256], r2[256];
	if (!a->live.ok) {
		blit_text(a, l->readout_row, 0, a->cols, a->live.err, VSX_COL_RED, VSX_ATTR_BOLD);
	} else {
		readout_model(a, r1, sizeof r1);
		readout_drive(a, r2, sizeof r2);
		int row = l->readout_row;
		if (l->nreadout == 2)
			blit_text(a, row++, 0, a->cols, r1, 0, 0);
		blit_text(a, row, 0, a->cols, r2, VSX_COL_GREEN, VSX_ATTR_BOLD);
		const char *over = strstr(r2, "over limit");
		if (over)
			blit_text(a, row, (int)(over - r2), 10, over, VSX_COL_RED, VSX_ATTR_BOLD);
	}
	if (l->pin_row >= 0) {
		readout_pin(a, r1, sizeof r1);
		blit_text(a, l->pin_row, 0, a->cols, r1, VSX_COL_MAGENTA, VSX_ATTR_BOLD);
	}
	if (l->cursor_row >= 0) {
		cursor_line(a, r1, sizeof r1);
		blit_text(a, l->cursor_row, 0, a->cols, r1, VSX_COL_CYAN, 0);
	}
}

/* join: appends " | " and part to s, as far as cols allows; nothing
 * where fewer than 4 of part's characters would show (no bare "|") */
static void join(char *s, size_t len, int cols, const char *part)
{
	size_t n = strlen(s), sep = n ? 3 : 0;
	if (!part[0] || n + sep + 4 > (size_t)cols)
		return;
	snprintf(s + n, len - n, "%s%s", sep ? " | " : "", part);
}

/* below 80x24: the slider, the longest note on what is hidden that
 * fits whole, then what the last key did */
static void small_hint(char *s, size_t len, int cols, const char *val, const char *status)
{
	static const char *const hint[] = {
		"small terminal: sliders and diagram hidden (80x24 shows them)",
		"small terminal: sliders and diagram hidden", "small terminal: sliders hidden", "" };
	size_t i = 0, sep = val[0] ? 3 : 0, after = status[0] ? strlen(status) + 3 : 0;
	while (hint[i][0] && strlen(val) + sep + strlen(hint[i]) + after > (size_t)cols)
		i++;
	if (!hint[i][0]) /* the status does not fit beside any: it comes last, cut */
		for (i = 0; hint[i][0] && strlen(val) + sep + strlen(hint[i]) > (size_t)cols;)
			i++;
	snprintf(s, len, "%s", val);
	join(s, len, cols, hint[i]);
	join(s, len, cols, status);
}

static void draw_status(const app *a, const layout *l)
{
	int row = a->rows - 1;
	if (prompt_active()) {
		prompt_draw(a, row);
		return;
	}
	char s[sizeof a->status + 200];
	/* the selected slider where the panel is not shown */
	char val[96] = "", v[64];
	if (a->nsliders > 0 && a->sel >= 0) {
		fmt_val(v, sizeof v, app_get(a, a->sel), a->sliders[a->sel].pi->unit);
		snprintf(val, sizeof val, "%s = %s", a->sliders[a->sel].pi->name, v);
	}
	s[0] = '\0';
	if (a->zoom) { /* first, so that a narrow screen still says it */
		snprintf(s, sizeof s, "zoom (z returns)");
		join(s, sizeof s, a->cols, val);
		join(s, sizeof s, a->cols, a->status);
	} else if (!l->left && val[0]) {
		small_hint(s, sizeof s, a->cols, val, a->status);
	} else {
		snprintf(s, sizeof s, "%s", a->status);
	}
	blit_text(a, row, 0, a->cols, s, 0, 0);
}

static void main_draw(const app *a)
{
	const layout *l = &a->lay;
	if (l->header) {
		draw_header(a, l);
		draw_tabs(a, l);
	}
	if (l->left)
		draw_left(a, l);
	draw_panes(a, l);
	if (l->tour_rows)
		tour_draw(a, l->tour_row, l->tour_rows);
	draw_readout(a, l);
	draw_status(a, l);
}

/* ---- keys ---- */

static int topology_step(app *a, int dir)
{
	vsx_params next = a->s.p;
	int t = ((int)next.topology + dir + VSX_NTOPOLOGY) % VSX_NTOPOLOGY;
	next.topology = (vsx_topology)t;
	app_commit_params(a, &next, COMMIT_UNDO);
	app_status(a, "topology %s", vsx_topology_names[t]);
	return TUI_HANDLED;
}

static int move_slider(app *a, int dir, int coarse)
{
	if (a->sel < 0)
		return topology_step(a, dir);
	const vsx_slider *s = &a->sliders[a->sel];
	double cur = app_get(a, a->sel);
	if ((dir > 0 && cur >= s->hi) || (dir < 0 && cur <= s->lo)) {
		app_status(a, "%s is at the %s end of its bar; = types any valid value", s->pi->name,
			   dir > 0 ? "upper" : "lower");
		return TUI_HANDLED;
	}
	double v = vsx_slider_step(s, cur, dir, coarse);
	if (app_set(a, s->pi, v, COMMIT_UNDO) >= 0)
		app_status(a, "%s %s", s->pi->name, dir > 0 ? "up" : "down");
	return TUI_HANDLED;
}

/* the candidate nearest the current value */
static double nearest(double v, const double *c, int n)
{
	double best = NAN;
	for (int i = 0; i < n; i++)
		if (isfinite(c[i]) && c[i] > 0 && (isnan(best) || fabs(c[i] - v) < fabs(best - v)))
			best = c[i];
	return best;
}

static int snap(app *a)
{
	if (a->sel < 0) {
		app_status(a, "a snaps a slider: select one with Down first");
		return TUI_HANDLED;
	}
	const derived *d = app_derive(a); /* of the state as it is now */
	if (!d->ok) {
		app_status(a, "no result to snap to: %s", d->err);
		return TUI_HANDLED;
	}
	const vsx_param_info *pi = a->sliders[a->sel].pi;
	double v = app_get(a, a->sel), c[3];
	int n;
	const char *what;
	if (!strcmp(pi->name, "freq_hz")) {
		c[0] = d->rep.modes.f_n1;
		c[1] = d->rep.modes.f_n2;
		c[2] = d->rep.modes.f_a;
		n = 3;
		what = "characteristic frequency";
	} else {
		n = vsx_laws_candidates(&d->rep.model, pi->name, a->s.p.freq_hz, c, 3);
		what = "adjustment law";
	}
	double t = nearest(v, c, n);
	if (isnan(t)) {
		app_status(a, "no %s for %s at %.4g Hz", what, pi->name, a->s.p.freq_hz);
		return TUI_HANDLED;
	}
	int st = app_set(a, pi, t, COMMIT_UNDO);
	if (st == 0)
		app_status(a, "%s snapped to the %s: %.6g", pi->name, what, t);
	else if (st == 1)
		app_status(a, "%s is at the %s already: %.6g", pi->name, what, t);
	return TUI_HANDLED;
}

static int switch_key(app *a, int gravity)
{
	vsx_params next = a->s.p;
	if (gravity)
		next.gravity = !next.gravity;
	else
		next.input_inertia = !next.input_inertia;
	app_commit_params(a, &next, COMMIT_UNDO);
	if (gravity)
		app_status(a, "gravity %s", next.gravity ? "on" : "off (a rigid-body mode appears)");
	else
		app_status(a, "input inertia %s", next.input_inertia ? "on" :
			   "off: ideal position source, Bode shows q_o/q_i");
	return TUI_HANDLED;
}

static int mouse(app *a)
{
	MEVENT ev;
	if (getmouse(&ev) != OK)
		return TUI_HANDLED;
	const layout *l = &a->lay; /* what the click was on */
	for (int t = 0; t < VSX_NTOPOLOGY; t++)
		if (ev.y == l->topo[t].row && ev.x >= l->topo[t].col &&
		    ev.x < l->topo[t].col + l->topo[t].width) {
			if (t != (int)a->s.p.topology)
				topology_step(a, t - (int)a->s.p.topology);
			return TUI_HANDLED;
		}
	for (int i = 0; i < a->nsliders; i++) {
		const hit_box *b = &l->bar[i];
		if (b->width < 2 || ev.y != b->row || ev.x < b->col - 1 || ev.x > b->col + b->width)
			continue;
		a->sel = i;
		double f = (double)(ev.x - b->col) / (b->width - 1);
		double v = vsx_slider_at(&a->sliders[i], f);
		if (app_set(a, a->sliders[i].pi, v, COMMIT_UNDO) >= 0)
			app_status(a, "%s = %.6g %s", a->sliders[i].pi->name, v, a->sliders[i].pi->unit);
		return TUI_HANDLED;
	}
	return TUI_HANDLED;
}

static int select_key(app *a, int dir)
{
	a->sel += dir;
	if (a->sel < -1)
		a->sel = -1;
	if (a->sel >= a->nsliders)
		a->sel = a->nsliders - 1;
	if (a->sel < 0)
		app_status(a, "topology row: left/right choose");
	else
		app_status(a, "%s selected", a->sliders[a->sel].pi->name);
	return TUI_HANDLED;
}

/* Tab: to the topology row, and back to the slider it left (k_s where
 * the topology has no such slider now) */
static int tab_key(app *a)
{
	if (a->sel >= 0) {
		a->tab_back = a->sliders[a->sel].pi;
		a->sel = -1;
		app_status(a, "topology row: left/right choose, Tab returns");
		return TUI_HANDLED;
	}
	a->sel = 0;
	for (int i = 0; i < a->nsliders; i++)
		if (a->sliders[i].pi == a->tab_back)
			a->sel = i;
	if (a->sliders[a->sel].pi != a->tab_back)
		for (int i = 0; i < a->nsliders; i++)
			if (!strcmp(a->sliders[i].pi->name, "k_s"))
				a->sel = i;
	app_status(a, "%s selected", a->sliders[a->sel].pi->name);
	return TUI_HANDLED;
}

static int value_prompt(app *a)
{
	if (a->sel < 0) {
		a->sel = 0;
		return TUI_HANDLED;
	}
	char cur[VSX_NUM_BUF];
	vsx_fmt_double(cur, app_get(a, a->sel));
	prompt_start(a, PROMPT_VALUE, cur);
	return TUI_HANDLED;
}

static int base_key(app *a, int ch)
{
	switch (ch) {
	case 'T': return tour_go(a, 0);
	case 'q': case 'Q': return TUI_QUIT;
	case '?': case KEY_F(1): a->scr = &screen_help; return TUI_HANDLED;
	case KEY_UP: case 'k': return select_key(a, -1);
	case KEY_DOWN: case 'j': return select_key(a, 1);
	case '\t': return tab_key(a);
	case KEY_LEFT: case 'h': return move_slider(a, -1, 0);
	case KEY_RIGHT: case 'l': return move_slider(a, 1, 0);
	case KEY_SLEFT: case 'H': case KEY_NPAGE: return move_slider(a, -1, 1);
	case KEY_SRIGHT: case 'L': case KEY_PPAGE: return move_slider(a, 1, 1);
	case '=': case '\n': case '\r': case KEY_ENTER: return value_prompt(a);
	case 'g': return switch_key(a, 1);
	case 'i': return switch_key(a, 0);
	case 'a': return snap(a);
	case 'u':
		if (app_undo(a))
			app_status(a, "undone (%d more)", a->nundo);
		else
			app_status(a, "nothing to undo");
		return TUI_HANDLED;
	case 's': prompt_start(a, PROMPT_SAVE, ""); return TUI_HANDLED;
	case 'o':
		if (open_scan(a) > 0) /* else the status says where it looked */
			a->scr = &screen_open;
		return TUI_HANDLED;
	case ' ':
		a->paused = !a->paused;
		app_status(a, a->paused ? "animation paused" : "animation running");
		return TUI_HANDLED;
	case '1': case '2': case '3': case '4': case '5': case '6': case '7':
		a->pane = ch - '1';
		app_status(a, "pane %d: %s", ch - '0', pane_names[a->pane]);
		return TUI_HANDLED;
	case 'm': app_next_metric(a); return TUI_HANDLED;
	case KEY_MOUSE: return mouse(a);
	case 12: /* ^L */ clearok(curscr, TRUE); return TUI_HANDLED;
	default: return TUI_IGNORED;
	}
}

/* a key's name for the status line */
static void key_label(int ch, char *buf, size_t len)
{
	const char *k = ch >= 0 ? keyname(ch) : NULL;
	if (ch > 32 && ch < 127)
		snprintf(buf, len, "'%c'", ch);
	else
		snprintf(buf, len, "%s", k ? k : "?");
}

static int main_key(app *a, int ch)
{
	static int (*const chain[])(app *, int) = { sweep_stop_key, tour_key, pin_key,
						     cursor_key, present_key, optimum_key, base_key };
	for (size_t i = 0; i < sizeof chain / sizeof chain[0]; i++) {
		int r = chain[i](a, ch);
		if (r != TUI_IGNORED)
			return r;
	}
	char k[32];
	key_label(ch, k, sizeof k);
	app_status(a, "%s: no such key here; ? lists the keys", k);
	return TUI_HANDLED;
}

const screen screen_main = { "main", main_draw, main_key };
