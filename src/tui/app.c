/* The explorer's entry, terminal set-up and the one dispatcher. */
#include <curses.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "../cli/cli.h" /* cli_error: the one way a message reaches stderr */
#include "tui.h"
#include "vsx/preset.h"
#include "vsx/text.h"
#include "vsx/traj.h"

int vsx_tui_main(const char *preset, int tour, const char *theme, int mouse);

static volatile sig_atomic_t stop_flag, tstp_flag, cont_flag;

static void on_signal(int sig)
{
	stop_flag = sig;
}

static void on_tstp(int sig)
{
	(void)sig;
	tstp_flag = 1;
}

static void on_cont(int sig)
{
	(void)sig;
	cont_flag = 1;
}

static int term_is(const char *t, const char *const *names)
{
	for (; *names; names++)
		if (!strncmp(t, *names, strlen(*names)))
			return 1;
	return 0;
}

/* KEY_RESIZE is handled here, everything else by the prompt or the screen */
static int dispatch(app *a, int ch)
{
	if (ch == KEY_RESIZE) {
		getmaxyx(stdscr, a->rows, a->cols);
		return TUI_HANDLED;
	}
	if (prompt_active())
		return prompt_key(a, ch);
	return a->scr->key(a, ch);
}

/* ^Z: the terminal as the shell had it, stopped; after fg (or any
 * SIGCONT, also after a SIGSTOP from outside) the explorer's modes and
 * the whole screen again */
static void suspend_resume(const app *a)
{
	if (tstp_flag) {
		struct sigaction dfl, ours;
		memset(&dfl, 0, sizeof dfl);
		dfl.sa_handler = SIG_DFL;
		sigemptyset(&dfl.sa_mask);
		tstp_flag = 0;
		mouse_release(a);
		endwin();
		/* stopped as ^Z stops a program, so the shell says Stopped */
		sigaction(SIGTSTP, &dfl, &ours);
		kill(getpid(), SIGTSTP);
		sigaction(SIGTSTP, &ours, NULL);
	}
	cont_flag = 0;
	endwin(); /* and refresh: every mode ncurses sets, set again */
	refresh();
	clearok(curscr, TRUE);
	mouse_apply(a);
}

/* The mode animation: a frame every ANIM_MS, the phase ANIM_RATE rad a
 * second of the time it runs (also while keys or a job bring frames
 * sooner). Only the Modes pane's swinging rows change between its
 * frames, and ncurses sends only what changed. */
#define ANIM_MS 125
#define ANIM_RATE 4.0

static double now_s(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + t.tv_nsec * 1e-9;
}

/* the last frame showed the Modes pane, running */
static int animating(const app *a)
{
	if (a->scr != &screen_main || a->paused)
		return 0;
	for (int k = 0; k < a->lay.npanes; k++)
		if (a->lay.pane[k].which == 1)
			return 1;
	return 0;
}

/* a frame: what is stale recomputed, the layout, the maps it needs
 * started; 1 when a map or an optimum still computes */
static int frame(app *a)
{
	int pending = optimum_poll(a);
	app_settle(a);
	if (a->scr == &screen_main) {
		layout_main(a, &a->lay);
		pending |= panes_prepare(a, &a->lay);
	} else {
		a->lay.npanes = 0;
	}
	erase();
	a->scr->draw(a);
	refresh();
	return pending;
}

int vsx_tui_main(const char *preset, int tour, const char *theme, int mouse)
{
	vsx_params p;
	vsx_err e;
	vsx_params_default(&p);
	char note[256];
	int th = theme ? theme_find(theme) : THEME_AUTO;
	if (th < 0)
		return cli_error("--theme must be auto, dark, light or mono, got '%s'", theme);
	if (preset && vsx_preset_read(preset, &p, NULL, NULL, &e))
		return cli_error("%s", e.msg);
	if (vsx_traj_check(&p, 1, note, sizeof note, &e))
		return cli_error("%s", e.msg);
	const char *term = getenv("TERM");
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
		return cli_error("the explorer needs a terminal; for scripts use vsx report, "
				 "vsx bode, vsx map (see vsx --help)");
	if (!term || !term[0] || !strcmp(term, "dumb"))
		return cli_error("this terminal (TERM=%s) cannot run the explorer; use vsx "
				 "report or vsx bode instead, or set TERM (e.g. xterm)",
				 term ? term : "");
	static app a; /* large: undo ring */
	app_init(&a, &p);
	a.preset_path = preset;
	a.prepared = vsx_view_prepared_alloc();
	const char *nc = getenv("NO_COLOR");
	a.theme = !theme && nc && nc[0] ? THEME_MONO : th; /* a theme asked for wins */
	a.mouse = mouse;
	static const char *const ascii_terms[] = { "vt", "linux", "ansi", "cons", NULL };
	a.utf8 = vsx_text_utf8_locale();
	a.braille = a.utf8 && !term_is(term, ascii_terms);
	if (preset && note[0])
		app_status(&a, "loaded %s; %s; ? lists the keys", preset, note);
	else if (preset)
		app_status(&a, "loaded %s; ? lists the keys", preset);
	else
		app_status(&a, "paper default: SEA, 50 Nm/rad, 2.5 Hz; ? lists the keys");

	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	sigaction(SIGQUIT, &sa, NULL);
	/* ^Z: the main loop hands the terminal back before it stops (unless
	 * whoever started vsx ignores the signal) */
	struct sigaction old;
	if (sigaction(SIGTSTP, NULL, &old) == 0 && old.sa_handler == SIG_DFL) {
		sa.sa_handler = on_tstp;
		sigaction(SIGTSTP, &sa, NULL);
	}
	sa.sa_handler = on_cont;
	sigaction(SIGCONT, &sa, NULL);

	if (!newterm(NULL, stdout, stdin))
		return cli_error("cannot initialise the terminal (TERM=%s)", term);
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	/* no line-breakout: an update that input interrupts would stay half
	 * drawn when that input changes nothing */
	typeahead(-1);
	/* where the cursor is hidden, it is not moved back after each update */
	if (curs_set(0) != ERR)
		leaveok(stdscr, TRUE);
	set_escdelay(25);
	a.has_colors = has_colors();
	theme_apply(&a);
	mouseinterval(0);
	/* xterm-like terminals report motion with a button held only in
	 * mode 1002: that is what makes a slider draggable */
	static const char *const drag_terms[] = { "xterm", "screen", "tmux", "rxvt", "alacritty",
						  "foot", "kitty", NULL };
	a.drag = term_is(term, drag_terms);
	/* ncurses (6.4) writes after each cursor move until its first
	 * return from endwin: from here on a frame leaves in one write */
	endwin();
	refresh();
	mouse_apply(&a);
	getmaxyx(stdscr, a.rows, a.cols);
	if (tour)
		tour_go(&a, 0);

	int redraw = 1, pending = 0, anim = 0;
	double t_last = now_s();
	while (!stop_flag) {
		if (tstp_flag || cont_flag) {
			suspend_resume(&a);
			redraw = 1;
		}
		double t = now_s();
		if (anim) /* since the last frame that showed it running */
			a.anim_phase = fmod(a.anim_phase + ANIM_RATE * (t - t_last), 2 * M_PI);
		t_last = t;
		if (redraw)
			pending = frame(&a);
		redraw = 0;
		/* a frame that showed a map computing needs one more; the
		 * 250 ms of an idle wait draw nothing */
		anim = animating(&a);
		int busy = a.job.running || optimum_busy(&a) || pending;
		timeout(a.sweep.on ? SWEEP_MS : busy ? 60 : anim ? ANIM_MS : 250);
		int ch = getch();
		if (ch == ERR) {
			if (a.sweep.on)
				sweep_tick(&a);
			redraw = busy || anim || a.sweep.on;
			continue;
		}
		/* keys that came faster than the work: handled one after the
		 * other, each on the state the one before left, drawn once */
		int mask = dispatch(&a, ch);
		timeout(0);
		while (!(mask & TUI_QUIT) && (ch = getch()) != ERR)
			mask |= dispatch(&a, ch);
		if (mask & TUI_QUIT)
			break;
		redraw = 1;
	}
	mapjob_stop(&a.job);
	optjob_stop(&a.opt_key);
	optjob_stop(&a.opt_map);
	optjob_stop(&a.opt_laws);
	mouse_release(&a);
	endwin();
	open_free();
	vsx_view_prepared_free(a.prepared);
	return stop_flag ? 128 + stop_flag : 0;
}
