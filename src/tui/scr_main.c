/* The explorer's main screen: topology row, sliders, plot panes,
 * readout and status line. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tui.h"
#include "vsx/laws.h"
#include "vsx/num.h"

#define LEFT_W 34

typedef struct {
	int left;            /* slider panel shown */
	int pane_row, pane_col, pane_h, pane_w;
	int npanes_x, npanes_y;
	int readout_row, nreadout;
	int tour_row, tour_rows;
} layout;

static void compute_layout(const app *a, layout *l)
{
	l->left = a->cols >= 80 && a->rows >= 24;
	l->nreadout = a->rows >= 12 ? 2 : 1;
	l->readout_row = a->rows - 1 - l->nreadout;
	l->tour_rows = 0;
	if (a->tour >= 0) {
		int room = a->rows - 16;
		l->tour_rows = tour_rows(a);
		if (l->tour_rows > room)
			l->tour_rows = room > 2 ? room : 0;
	}
	l->tour_row = l->readout_row - l->tour_rows;
	l->pane_row = 2;
	l->pane_col = l->left ? LEFT_W + 1 : 0;
	l->pane_w = a->cols - l->pane_col;
	l->pane_h = l->tour_row - l->pane_row;
	l->npanes_x = l->pane_w >= 116 ? 2 : 1;
	l->npanes_y = l->npanes_x == 2 && l->pane_h >= 44 ? 2 : 1;
}

static void fmt_val(char *buf, size_t len, double v, const char *unit)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else
		snprintf(buf, len, "%.6g%s%s", v, unit[0] ? " " : "", unit);
}

/* four significant digits: the readout must fit 80 columns */
static void short_val(char *buf, size_t len, double v, const char *unit)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else
		snprintf(buf, len, "%.4g%s%s", v, unit[0] ? " " : "", unit);
}

static void draw_header(app *a)
{
	char right[96];
	blit_text(a, 0, 0, a->cols, " vsx ", VSX_COL_DEFAULT, VSX_ATTR_REVERSE | VSX_ATTR_BOLD);
	int col = 6;
	a->topo_row = 0;
	for (int t = 0; t < VSX_NTOPOLOGY; t++) {
		char name[16];
		int cur = (int)a->p.topology == t;
		snprintf(name, sizeof name, cur ? "[%s]" : " %s ", vsx_topology_names[t]);
		unsigned at = cur ? VSX_ATTR_BOLD : 0;
		if (a->sel < 0 && cur)
			at |= VSX_ATTR_REVERSE;
		a->topo_col[t] = col;
		a->topo_w[t] = (int)strlen(name);
		blit_text(a, 0, col, a->cols - col, name, cur ? VSX_COL_CYAN : 0, at);
		col += (int)strlen(name);
	}
	snprintf(right, sizeof right, " gravity %s  inertia %s  ? help ",
		 a->p.gravity ? "on" : "off", a->p.input_inertia ? "on" : "off");
	int rc = a->cols - (int)strlen(right);
	if (rc > col + 1)
		blit_text(a, 0, rc, (int)strlen(right), right, 0, VSX_ATTR_DIM);
}

static void draw_slider(app *a, int i, int row, int width)
{
	const vsx_slider *s = &a->sliders[i];
	char val[64], line[128];
	double v = app_get(a, i);
	int sel = a->sel == i;
	fmt_val(val, sizeof val, v, s->pi->unit);
	snprintf(line, sizeof line, "%s%-8s %*s", sel ? "> " : "  ", s->pi->name, width - 11,
		 val);
	blit_text(a, row, 0, width, line, sel ? VSX_COL_YELLOW : 0, sel ? VSX_ATTR_BOLD : 0);
	/* the bar, between the ends of the slider's range */
	char lo[16], hi[16];
	snprintf(lo, sizeof lo, "%4g", s->lo);
	snprintf(hi, sizeof hi, "%-4g", s->hi);
	int col = 2 + (int)strlen(lo) + 2;
	int bw = width - col - 2 - (int)strlen(hi) - 1;
	if (bw < 4)
		return;
	char bar[256];
	int pos = (int)lround(vsx_slider_fraction(s, v) * (bw - 1));
	for (int k = 0; k < bw; k++)
		bar[k] = k < pos ? '=' : k == pos ? '|' : '-';
	bar[bw] = '\0';
	blit_text(a, row + 1, 2, (int)strlen(lo), lo, 0, VSX_ATTR_DIM);
	blit_text(a, row + 1, col - 1, 1, "[", 0, 0);
	blit_text(a, row + 1, col, bw, bar, sel ? VSX_COL_YELLOW : VSX_COL_BLUE, 0);
	blit_text(a, row + 1, col + bw, 1, "]", 0, 0);
	blit_text(a, row + 1, col + bw + 2, (int)strlen(hi), hi, 0, VSX_ATTR_DIM);
	a->bar[i].row = row + 1;
	a->bar[i].col = col;
	a->bar[i].width = bw;
}

static void draw_left(app *a, const layout *l)
{
	int row = 2;
	vsx_grid g;
	if (!vsx_grid_alloc(&g, LEFT_W, 4)) {
		diagram_draw(&g, 1, 0, a->p.topology, a->braille);
		blit_grid(a, &g, row, 0);
		vsx_grid_free(&g);
	}
	row += 5;
	for (int i = 0; i < a->nsliders && row + 1 < l->tour_row; i++, row += 3)
		draw_slider(a, i, row, LEFT_W - 1);
	if (row < l->tour_row) {
		char sw[64];
		snprintf(sw, sizeof sw, "  g gravity %-3s  i inertia %s", a->p.gravity ? "on" : "off",
			 a->p.input_inertia ? "on" : "off");
		blit_text(a, row, 0, LEFT_W - 1, sw, 0, VSX_ATTR_DIM);
	}
	for (int r = 1; r < l->tour_row; r++)
		blit_text(a, r, LEFT_W, 1, a->braille ? "\xe2\x94\x82" : "|", 0, VSX_ATTR_DIM);
}

/* " 1 Bode   2 Modes ...", or where that is too wide "1 Bode 2 Modes ..."
 * with only the shown tabs padded */
static void draw_tabs(app *a, const layout *l)
{
	int shown = l->npanes_x * l->npanes_y, need = 0;
	for (int i = 0; i < NPANES; i++)
		need += (int)strlen(pane_names[i]) + 5; /* " 1 Bode " and a blank */
	int pad = l->pane_col + need <= a->cols, col = l->pane_col + pad;
	for (int i = 0; i < NPANES; i++) {
		char t[32];
		int cur = (i - a->pane + NPANES) % NPANES < shown;
		snprintf(t, sizeof t, pad || cur ? " %d %s " : "%d %s", i + 1, pane_names[i]);
		blit_text(a, 1, col, a->cols - col, t, cur ? VSX_COL_CYAN : 0,
			  cur ? VSX_ATTR_REVERSE | VSX_ATTR_BOLD : VSX_ATTR_DIM);
		col += (int)strlen(t) + 1;
	}
}

/* side by side with a blank column between them */
static void draw_panes(app *a, const layout *l)
{
	int n = l->npanes_x * l->npanes_y;
	int w = (l->pane_w - (l->npanes_x - 1)) / l->npanes_x, h = l->pane_h / l->npanes_y;
	if (w < 1 || h < 1)
		return;
	for (int k = 0; k < n; k++) {
		vsx_grid g;
		if (vsx_grid_alloc(&g, w, h))
			return;
		pane_draw(a, (a->pane + k) % NPANES, &g);
		blit_grid(a, &g, l->pane_row + (k / l->npanes_x) * h,
			  l->pane_col + (k % l->npanes_x) * (w + 1));
		vsx_grid_free(&g);
	}
}

/* items joined by two blanks, or one where that is too wide; the items
 * that do not fit whole are left out, never cut. Returns the gap, 0
 * when items were left out. */
static int fit(char *out, size_t len, int width, char it[][64], int n)
{
	for (int gap = 2; gap >= 1; gap--) {
		size_t used = 0;
		out[0] = '\0';
		int k;
		for (k = 0; k < n; k++) {
			size_t need = strlen(it[k]) + (k ? (size_t)gap : 0);
			if (used + need > (size_t)width || used + need >= len)
				break;
			used += (size_t)snprintf(out + used, len - used, "%s%s", k ? (gap == 2 ? "  " : " ") : "",
						 it[k]);
		}
		if (k == n)
			return gap;
	}
	return 0;
}

/* "f_n 0.4957 1.689 Hz": a second value only where there is one */
static void pair(char *out, size_t len, const char *name, double v1, double v2, const char *unit)
{
	char a1[24], a2[24];
	int any = !(isnan(v1) && isnan(v2));
	short_val(a1, sizeof a1, v1, "");
	short_val(a2, sizeof a2, v2, "");
	snprintf(out, len, "%s %s%s%s%s%s", name, a1, isnan(v2) ? "" : " ", isnan(v2) ? "" : a2,
		 unit[0] && any ? " " : "", any ? unit : "");
}

/* the model's line: frequencies, mode shapes, laws; the unit of the
 * laws goes before a law does */
static void readout_model(const app *a, char *out, size_t len)
{
	const vsx_report *r = &a->rep;
	char it[5][64], v1[32], v2[32];
	pair(it[0], sizeof it[0], "f_n", r->modes.f_n1, r->modes.f_n2, "Hz");
	short_val(v1, sizeof v1, r->modes.f_a, "Hz");
	snprintf(it[1], sizeof it[1], "f_a %s", v1);
	pair(it[2], sizeof it[2], "u", r->modes.u1, r->modes.u2, "");
	if (a->p.topology == VSX_PEA) {
		short_val(v1, sizeof v1, r->laws.k_p_natural, "Nm/rad");
		snprintf(it[3], sizeof it[3], "law k_p %s", v1);
		fit(out, len, a->cols, it, 4);
		return;
	}
	short_val(v1, sizeof v1, r->laws.k_s_antiresonance, "");
	short_val(v2, sizeof v2, r->laws.k_s_natural, "Nm/rad");
	snprintf(it[3], sizeof it[3], "k_s,a %s", v1);
	snprintf(it[4], sizeof it[4], "k_s,n %s", v2);
	char with[256];
	int gap = fit(with, sizeof with, a->cols, it, 5);
	if (gap < 2) { /* two blanks without the unit, before one blank with it */
		short_val(v2, sizeof v2, r->laws.k_s_natural, "");
		snprintf(it[4], sizeof it[4], "k_s,n %s", v2);
		if (fit(out, len, a->cols, it, 5) == 2 || !gap)
			return;
	}
	snprintf(out, len, "%s", with);
}

/* the motion's line: the metric, the direct drive's value of it and
 * their ratio, the drive's RMS torque, peak current and limits */
static void readout_drive(const app *a, char *out, size_t len)
{
	const vsx_report *r = &a->rep;
	const vsx_metric_info *mi = &vsx_metric_table[a->metric];
	double v = vsx_metric_get(a->metric, &r->power, &r->drive);
	char it[6][64], v1[32];
	int n = 0;
	short_val(v1, sizeof v1, v, mi->unit);
	snprintf(it[n++], sizeof it[0], "%s %s", mi->label, v1);
	short_val(v1, sizeof v1, a->metric_dd, mi->unit);
	snprintf(it[n++], sizeof it[0], "dd %s", v1);
	if (isfinite(v / a->metric_dd))
		snprintf(it[n++], sizeof it[0], "x%.4g", v / a->metric_dd);
	short_val(v1, sizeof v1, r->drive.tau_rms, "Nm");
	snprintf(it[n++], sizeof it[0], "tau_rms %s", v1);
	short_val(v1, sizeof v1, r->drive.i_peak, "A");
	snprintf(it[n++], sizeof it[0], "I_peak %s", v1);
	if (!isnan(r->drive.ok))
		snprintf(it[n++], sizeof it[0], "%s", r->drive.ok > 0 ? "drive ok" : "over limit");
	fit(out, len, a->cols, it, n);
}

static void draw_readout(app *a, const layout *l)
{
	char r1[256], r2[256];
	if (!a->rep_ok) {
		blit_text(a, l->readout_row, 0, a->cols, a->rep_err, VSX_COL_RED, VSX_ATTR_BOLD);
		return;
	}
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

static void draw_status(app *a, const layout *l)
{
	int row = a->rows - 1;
	if (a->prompt != PROMPT_NONE) {
		prompt_draw(a, row);
		return;
	}
	char s[sizeof a->status + 200];
	if (!l->left && a->nsliders > 0 && a->sel >= 0) {
		char val[64];
		fmt_val(val, sizeof val, app_get(a, a->sel), a->sliders[a->sel].pi->unit);
		snprintf(s, sizeof s, "%s = %s | small terminal: sliders and diagram hidden (80x24 shows them) | %s",
			 a->sliders[a->sel].pi->name, val, a->status);
	} else {
		snprintf(s, sizeof s, "%s", a->status);
	}
	blit_text(a, row, 0, a->cols, s, 0, VSX_ATTR_DIM);
}

static void main_draw(app *a)
{
	layout l;
	compute_layout(a, &l);
	memset(a->bar, 0, sizeof a->bar); /* only the bars drawn now take clicks */
	draw_header(a);
	if (l.left)
		draw_left(a, &l);
	draw_tabs(a, &l);
	draw_panes(a, &l);
	if (l.tour_rows)
		tour_draw(a, l.tour_row, l.tour_rows);
	draw_readout(a, &l);
	draw_status(a, &l);
}

/* ---- keys ---- */

static int move_slider(app *a, int dir, int coarse)
{
	if (a->sel < 0) {
		int t = ((int)a->p.topology + dir + VSX_NTOPOLOGY) % VSX_NTOPOLOGY;
		app_push_undo(a);
		a->p.topology = (vsx_topology)t;
		app_sliders(a);
		app_status(a, "topology %s", vsx_topology_names[t]);
		return TUI_RECOMPUTE;
	}
	const vsx_slider *s = &a->sliders[a->sel];
	double cur = app_get(a, a->sel);
	if ((dir > 0 && cur >= s->hi) || (dir < 0 && cur <= s->lo)) {
		app_status(a, "%s is at the %s end of its bar; = types any valid value", s->pi->name,
			   dir > 0 ? "upper" : "lower");
		return TUI_REDRAW;
	}
	double v = vsx_slider_step(s, cur, dir, coarse);
	if (app_set(a, s->pi, v) == 0) {
		app_status(a, "%s %s", s->pi->name, dir > 0 ? "up" : "down");
		return TUI_RECOMPUTE;
	}
	return TUI_REDRAW;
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
		return TUI_REDRAW;
	}
	if (!a->rep_ok)
		return TUI_NONE;
	const vsx_param_info *pi = a->sliders[a->sel].pi;
	double v = app_get(a, a->sel), c[3];
	int n;
	const char *what;
	if (!strcmp(pi->name, "freq_hz")) {
		c[0] = a->rep.modes.f_n1;
		c[1] = a->rep.modes.f_n2;
		c[2] = a->rep.modes.f_a;
		n = 3;
		what = "characteristic frequency";
	} else {
		n = vsx_laws_candidates(&a->rep.model, pi->name, a->p.freq_hz, c, 3);
		what = "adjustment law";
	}
	double t = nearest(v, c, n);
	if (isnan(t)) {
		app_status(a, "no %s for %s at %.4g Hz", what, pi->name, a->p.freq_hz);
		return TUI_REDRAW;
	}
	if (app_set(a, pi, t) < 0)
		return TUI_REDRAW;
	app_status(a, "%s snapped to the %s: %.6g", pi->name, what, t);
	return TUI_RECOMPUTE;
}

static int mouse(app *a)
{
	MEVENT ev;
	if (getmouse(&ev) != OK)
		return TUI_NONE;
	if (ev.y == a->topo_row) {
		for (int t = 0; t < VSX_NTOPOLOGY; t++)
			if (ev.x >= a->topo_col[t] && ev.x < a->topo_col[t] + a->topo_w[t] &&
			    t != (int)a->p.topology) {
				app_push_undo(a);
				a->p.topology = (vsx_topology)t;
				app_sliders(a);
				app_status(a, "topology %s", vsx_topology_names[t]);
				return TUI_RECOMPUTE;
			}
		return TUI_NONE;
	}
	for (int i = 0; i < a->nsliders; i++) {
		if (ev.y != a->bar[i].row || a->bar[i].width < 2 || ev.x < a->bar[i].col - 1 ||
		    ev.x > a->bar[i].col + a->bar[i].width)
			continue;
		a->sel = i;
		double f = (double)(ev.x - a->bar[i].col) / (a->bar[i].width - 1);
		double v = vsx_slider_at(&a->sliders[i], f);
		if (app_set(a, a->sliders[i].pi, v))
			return TUI_REDRAW;
		app_status(a, "%s = %.6g %s", a->sliders[i].pi->name, v, a->sliders[i].pi->unit);
		return TUI_RECOMPUTE;
	}
	return TUI_NONE;
}

static int tour_key(app *a, int ch)
{
	switch (ch) {
	case 'n':
		if (a->tour + 1 < tour_steps())
			return tour_go(a, a->tour + 1);
		app_status(a, "end of the tour: p goes back, T or Esc leaves");
		return TUI_REDRAW;
	case 'p':
		return a->tour > 0 ? tour_go(a, a->tour - 1) : TUI_REDRAW;
	case 'T':
	case 27:
		a->tour = -1;
		app_status(a, "tour left; T starts it again");
		return TUI_REDRAW;
	default:
		return -1; /* the usual key */
	}
}

static int main_key(app *a, int ch)
{
	if (a->tour >= 0) {
		int m = tour_key(a, ch);
		if (m >= 0)
			return m;
	}
	switch (ch) {
	case 'T':
		return tour_go(a, 0);
	case 'q':
	case 'Q':
		return TUI_QUIT;
	case '?':
	case KEY_F(1):
		a->scr = &screen_help;
		return TUI_REDRAW;
	case KEY_UP:
	case 'k':
		if (a->sel > 0 || (a->sel == 0))
			a->sel--;
		if (a->sel < -1)
			a->sel = -1;
		return TUI_REDRAW;
	case KEY_DOWN:
	case 'j':
		if (a->sel < a->nsliders - 1)
			a->sel++;
		return TUI_REDRAW;
	case '\t':
		a->sel = a->sel < 0 ? 0 : -1;
		app_status(a, a->sel < 0 ? "topology row: left/right choose, Tab returns" : "sliders");
		return TUI_REDRAW;
	case KEY_LEFT:
	case 'h':
		return move_slider(a, -1, 0);
	case KEY_RIGHT:
	case 'l':
		return move_slider(a, 1, 0);
	case KEY_SLEFT:
	case 'H':
	case KEY_NPAGE:
		return move_slider(a, -1, 1);
	case KEY_SRIGHT:
	case 'L':
	case KEY_PPAGE:
		return move_slider(a, 1, 1);
	case '=':
	case '\n':
	case '\r':
	case KEY_ENTER:
		if (a->sel < 0) {
			a->sel = 0;
			return TUI_REDRAW;
		}
		{
			char cur[VSX_NUM_BUF];
			vsx_fmt_double(cur, app_get(a, a->sel));
			prompt_start(a, PROMPT_VALUE, cur);
		}
		return TUI_REDRAW;
	case 'g':
		app_push_undo(a);
		a->p.gravity = !a->p.gravity;
		app_status(a, "gravity %s", a->p.gravity ? "on" : "off (a rigid-body mode appears)");
		return TUI_RECOMPUTE;
	case 'i':
		app_push_undo(a);
		a->p.input_inertia = !a->p.input_inertia;
		app_status(a, "input inertia %s", a->p.input_inertia ? "on" :
			   "off: ideal position source, Bode shows q_o/q_i");
		return TUI_RECOMPUTE;
	case 'a':
		return snap(a);
	case 'u':
		if (app_undo(a)) {
			app_status(a, "undone (%d more)", a->nundo);
			return TUI_RECOMPUTE;
		}
		app_status(a, "nothing to undo");
		return TUI_REDRAW;
	case 's':
		prompt_start(a, PROMPT_SAVE, "");
		return TUI_REDRAW;
	case 'o':
		if (open_scan(a) > 0) /* else the status says where it looked */
			a->scr = &screen_open;
		return TUI_REDRAW;
	case ' ':
		a->paused = !a->paused;
		app_status(a, a->paused ? "animation paused" : "animation running");
		return TUI_REDRAW;
	case '1': case '2': case '3': case '4': case '5': case '6':
		a->pane = ch - '1';
		return TUI_REDRAW;
	case 'm':
		app_next_metric(a);
		return TUI_REDRAW;
	case KEY_MOUSE:
		return mouse(a);
	case 12: /* ^L */
		clearok(curscr, TRUE);
		return TUI_REDRAW;
	default:
		return TUI_NONE;
	}
}

const screen screen_main = { "main", main_draw, main_key };
