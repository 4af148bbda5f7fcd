/* The guided tour: the paper's figures in order, each a preset, a pane,
 * the slider to watch and a few sentences for a student who has read
 * nothing. n next, p previous, f folds the text, T or Esc leaves. */
#include <stdio.h>
#include <string.h>

#include "tui.h"
#include "vsx/places.h"
#include "vsx/preset.h"

typedef struct {
	const char *preset;  /* in presets/ */
	const char *set;     /* extra KEY=VALUE, ";"-separated, or NULL */
	int pane;            /* 0..NPANES-1 */
	const char *slider;  /* key of the slider to select, or NULL */
	const char *title;
	const char *text;
} step;

static const step steps[] = {
	{ "fig2a-sea", NULL, 0, "k_s", "A series elastic actuator (SEA)",
	  "A motor (inertia I_i) turns a pendulum link (I_o) through a spring k_s. The Bode "
	  "plot shows how far the link (q_o) and the motor (q_i) swing per unit of motor torque "
	  "at each frequency. The two peaks are the natural frequencies f_n1 and f_n2; the "
	  "notch of q_i/tau_i is the antiresonance f_a, where the motor stands still while the "
	  "link swings." },
	{ "fig2a-sea", "gravity=off", 0, "k_s", "Without gravity: a rigid-body mode",
	  "Gravity is off now (key g switches it). Nothing pulls the link back, so the first "
	  "mode drops to 0 Hz: at low frequency motor and link turn together as one rigid body, "
	  "and the magnitude falls by 40 dB per decade. Gravity acts like an extra spring on "
	  "the link." },
	{ "fig2a-sea", "input_inertia=off", 0, "k_s", "Without input inertia",
	  "The motor is an ideal position source now (key i): its inertia is left out, as many "
	  "designs assume. Only one natural frequency remains, and it sits exactly where the "
	  "antiresonance was. Leaving out I_i hides the second mode." },
	{ "fig2b-pea", NULL, 0, "k_p", "A parallel elastic actuator (PEA)",
	  "Here the spring k_p joins the link to the frame, and motor and link are rigidly "
	  "coupled: one inertia I_i + I_o, one natural frequency, no antiresonance. Move k_p "
	  "with Left/Right and watch the peak follow." },
	{ "fig3-sopea", NULL, 0, "k_po", "SoPEA: serial and output parallel springs",
	  "A serial spring plus a spring from the link to the frame. The curves look like the "
	  "SEA's, but the natural frequencies are pushed closer together." },
	{ "fig4-sipea", NULL, 0, "k_pi", "SiPEA: serial and input parallel springs",
	  "The parallel spring sits on the motor side. The frequencies are compacted even more "
	  "than in the SoPEA, and the two natural frequencies and the antiresonance are spread "
	  "most evenly." },
	{ "fig5-siopea", NULL, 0, "k_po", "SioPEA: all three springs",
	  "Serial, input and output parallel springs together. The frequencies are compacted "
	  "further, and the antiresonance comes close to the second natural frequency." },
	{ "fig2a-sea", NULL, 1, "k_s", "Mode shapes",
	  "How the two inertias move at each natural frequency. In mode 1 they swing in phase "
	  "(u1 > 0); in mode 2 in antiphase (u2 < 0). The chains swing as in each mode, under "
	  "their rest positions." },
	{ "fig6a-sea", NULL, 3, "k_s", "SEA power over frequency and stiffness (Fig. 6a)",
	  "Average motor power for a 10 deg sine: the denser the shade, the more power (the bar "
	  "under the map gives the values). The valleys follow the adjustment "
	  "laws drawn over the map: tune k_s so that the antiresonance or the second natural "
	  "frequency matches the motion. Dots mark where the SEA needs as much power as a "
	  "direct drive." },
	{ "fig6a-sea", NULL, 2, "k_s", "Tuning the stiffness",
	  "Power at 2.5 Hz over k_s (lower plot) has two dips: the antiresonance and the natural "
	  "frequency laws. Press a to snap k_s to the nearest law and watch P_avg in the readout "
	  "fall far below the direct drive's (dd)." },
	{ "fig6b-pea", NULL, 3, "k_p", "PEA power (Fig. 6b)",
	  "The PEA has a single valley, its natural frequency. With the heavier coupled inertia "
	  "it needs stiffer springs: up to k_p = 750 Nm/rad it only reaches about 3 Hz." },
	{ "fig7a-sipea", NULL, 3, "k_pi", "SiPEA power at 2.5 Hz (Fig. 7a)",
	  "Power over k_s and k_pi. For small k_pi the valleys are the SEA's; a new low-power "
	  "area appears for larger, balanced k_s and k_pi." },
	{ "fig7b-sopea", NULL, 3, "k_po", "SoPEA power at 2.5 Hz (Fig. 7b)",
	  "Power over k_s and k_po: it grows with the output parallel stiffness k_po, so this "
	  "spring does not pay off at this frequency (only narrow valleys remain)." },
	{ "fig8-siopea", NULL, 3, "k_po", "SioPEA power (Fig. 8)",
	  "A slice of the three-stiffness space at the current k_po: move k_po with Left/Right "
	  "and watch the low-power area shrink as k_po grows." },
	{ "fig9a-sea", NULL, 4, "k_s", "Adjustment laws of the SEA (Fig. 9a)",
	  "The characteristic frequencies over k_s; the horizontal line is the trajectory "
	  "frequency, the stars where a frequency meets it: the stiffness a law gives. Move the "
	  "frequency (select it with Down) and watch the stars move." },
	{ "fig9b-pea", NULL, 4, "k_p", "The PEA's law (Fig. 9b)",
	  "One natural frequency, k_p = (I_i + I_o) w^2 - m_o g l. It rises slowly with k_p: "
	  "covering high frequencies takes a wide stiffness range. That is the end of the tour: "
	  "p goes back, T or Esc leaves it." },
};

#define NSTEPS ((int)(sizeof steps / sizeof steps[0]))

static int cur = -1; /* the step shown, -1: no tour */
static int folded;   /* f: the text folded to its title row, for the panes' room */

int tour_steps(void)
{
	return NSTEPS;
}

int tour_step(void)
{
	return cur;
}

static int load(app *a, const step *s)
{
	char path[VSX_PATH_MAX], where[VSX_PLACES_MAX * VSX_PATH_MAX];
	vsx_params p;
	vsx_err e;
	vsx_places pl;
	vsx_params_default(&p);
	vsx_places_init(&pl, VSX_PLACES_SHIPPED);
	if (vsx_places_find(&pl, s->preset, path, sizeof path)) {
		app_status(a, "tour: no %s.preset in %s", s->preset,
			   vsx_places_describe(&pl, where, sizeof where));
		return -1;
	}
	if (vsx_preset_read(path, &p, NULL, NULL, &e)) {
		app_status(a, "tour: %s", e.msg);
		return -1;
	}
	if (s->set) {
		char buf[200];
		snprintf(buf, sizeof buf, "%s", s->set);
		char *save = NULL;
		for (char *t = strtok_r(buf, ";", &save); t; t = strtok_r(NULL, ";", &save))
			vsx_param_assign(&p, t, NULL);
	}
	app_commit_params(a, &p, COMMIT_UNDO);
	a->pane = s->pane;
	app_set_metric(a, VSX_MET_P_AVG); /* the paper's, which the steps explain */
	a->sel = 0;
	for (int i = 0; i < a->nsliders; i++)
		if (s->slider && !strcmp(a->sliders[i].pi->name, s->slider))
			a->sel = i;
	return 0;
}

int tour_go(app *a, int k)
{
	if (k < 0 || k >= NSTEPS)
		return TUI_HANDLED;
	cur = k;
	if (load(a, &steps[k])) {
		cur = -1;
		return TUI_HANDLED;
	}
	app_status(a, "tour %d/%d: n next, p previous, f folds the text, T or Esc leaves", k + 1,
		   NSTEPS);
	return TUI_HANDLED;
}

int tour_key(app *a, int ch)
{
	if (cur < 0)
		return TUI_IGNORED;
	switch (ch) {
	case 'n':
		if (cur + 1 < NSTEPS)
			return tour_go(a, cur + 1);
		app_status(a, "end of the tour: p goes back, T or Esc leaves");
		return TUI_HANDLED;
	case 'p':
		return cur > 0 ? tour_go(a, cur - 1) : TUI_HANDLED;
	case 'f':
		folded = !folded;
		app_status(a, folded ? "tour text folded: f shows it" : "tour text shown: f folds it");
		return TUI_HANDLED;
	case 'T':
	case 27:
		cur = -1;
		app_status(a, "tour left; T starts it again");
		return TUI_HANDLED;
	default:
		return TUI_IGNORED; /* the usual key */
	}
}

/* whether the blank at t[n] sits between a number and its unit ("0 Hz",
 * "40 dB per decade"), which stay on one line */
static int unit_follows(const char *t, int n)
{
	static const char *const units[] = { "Hz", "dB", "deg", "Nm", "W", "rad", "s" };
	if (n < 1 || t[n - 1] < '0' || t[n - 1] > '9')
		return 0;
	for (size_t k = 0; k < sizeof units / sizeof *units; k++) {
		size_t len = strlen(units[k]);
		if (!strncmp(t + n + 1, units[k], len) && strchr(" /.,;:)", t[n + 1 + len]))
			return 1;
	}
	return 0;
}

/* the next line of t wrapped at width; returns its length */
static int wrap(const char *t, int width)
{
	int n = (int)strlen(t);
	if (n <= width)
		return n;
	n = width;
	while (n > 0 && (t[n] != ' ' || unit_follows(t, n)))
		n--;
	return n ? n : width;
}

static const char *skip(const char *t, int n)
{
	t += n;
	while (*t == ' ')
		t++;
	return t;
}

int tour_rows(const app *a)
{
	int width = a->cols - 2, rows = 1;
	if (width <= 10 || folded)
		return 1;
	for (const char *t = steps[cur].text; *t; rows++)
		t = skip(t, wrap(t, width));
	return rows;
}

/* the text box: title, then the sentences wrapped to the width */
int tour_draw(const app *a, int row, int rows)
{
	const step *s = &steps[cur];
	char line[512];
	snprintf(line, sizeof line, " Tour %d/%d: %s %s", cur + 1, NSTEPS, s->title,
		 folded ? "(f shows the text) " : "");
	blit_text(a, row, 0, a->cols, line, VSX_COL_CYAN, VSX_ATTR_REVERSE | VSX_ATTR_BOLD);
	const char *t = s->text;
	int width = a->cols - 2, used = 1;
	while (*t && used < rows && width > 10) {
		int n = wrap(t, width);
		snprintf(line, sizeof line, "%.*s", n, t);
		blit_text(a, row + used, 1, width, line, 0, 0);
		used++;
		t = skip(t, n);
	}
	return used;
}
