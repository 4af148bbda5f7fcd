/* The explorer: shared declarations of src/tui.
 *
 * One path for every change of state: the parameters and the pin (what
 * u undoes) change only through app_commit, which pushes the undo,
 * rebuilds the sliders and marks what follows from them stale;
 * app_settle recomputes that before anything reads it (a handler
 * through app_derive, the loop before each frame). Drawing is a pure
 * function of the state and the frame's layout (const app); the loop
 * in app.c decides about timers and background work. One module per
 * screen, each with its own state, a draw() and a key() that returns
 * TUI_IGNORED for a key that is not its. */
#ifndef VSX_TUI_H
#define VSX_TUI_H

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>

#include "vsx/canvas.h"
#include "vsx/map.h"
#include "vsx/optim.h"
#include "vsx/params.h"
#include "vsx/report.h"
#include "vsx/slider.h"
#include "vsx/views.h"

/* what a key handler did */
enum { TUI_HANDLED = 0, TUI_QUIT = 1, TUI_IGNORED = 2 };

typedef struct app app;

typedef struct {
	const char *name;
	void (*draw)(const app *a);
	int (*key)(app *a, int ch);
} screen;

extern const screen screen_main, screen_help, screen_open;

#define UNDO_MAX 256
#define MAX_SLIDERS 6
#define NPANES 7
#define MAX_SHOWN 4 /* panes on the screen at once */

/* What u undoes: the parameters and the pinned state. */
typedef struct {
	vsx_params p;
	int pinned;
	vsx_params pin;
} tui_state;

/* What follows from one parameter set: the readout's and the panes' */
typedef struct {
	int ok;
	char err[256];
	vsx_report rep;
	double metric, metric_dd; /* the metric m chose, the direct drive's value of it */
} derived;

enum { STALE_LIVE = 1, STALE_PIN = 2 };

/* app_commit's how */
enum { COMMIT_UNDO = 1 }; /* push the state before the change on the undo stack */

/* a power map computed off the input path */
typedef struct {
	pthread_t thread;
	pthread_mutex_t lock;
	atomic_int running;   /* thread alive */
	atomic_int cancel;
	size_t done, total;   /* progress, under lock */
	int ready;            /* result valid for key */
	vsx_map map;          /* result (owned) */
	vsx_axis axes[2];
	vsx_metric metric;
	int failed;
	char err[256];
	vsx_params p;         /* job inputs */
} mapjob;

/* what an optimum is asked for: vsx_optim_once over ax, or (over.n > 0)
 * one per value of over (vsx_view_laws_optimum) */
typedef struct {
	vsx_params p;
	vsx_optim_axis ax[VSX_OPTIM_MAX_KEYS];
	int nax;
	vsx_metric metric;
	vsx_axis over;
} optreq;

/* an optimum computed off the input path (optjob.c) */
typedef struct {
	pthread_t thread;
	pthread_mutex_t lock;
	int started;          /* a thread to join */
	atomic_int running, cancel;
	int have;             /* req set */
	optreq req;
	int ready, failed;    /* under lock */
	char err[256];
	vsx_optim_result *r;  /* over.n (or 1) of them, valid when ready */
} optjob;

/* a place on the screen that takes a click */
typedef struct {
	int row, col, width; /* width 0: not on the screen */
} hit_box;

/* The main screen's frame: computed from the state (layout_main), then
 * drawn; the mouse reads the last frame's. */
typedef struct {
	int left;                 /* the slider panel shown */
	int header;               /* header and tabs shown (not zoomed) */
	int tabs_col, tabs_pad;   /* every tab padded */
	int divider_row;          /* first row of the panel's divider */
	int npanes;
	struct {
		int which, row, col, w, h;
	} pane[MAX_SHOWN];
	int tour_row, tour_rows;
	int readout_row, nreadout; /* the model's and the motion's lines */
	int pin_row, cursor_row;   /* -1: not shown */
	int slider_row[MAX_SLIDERS]; /* -1: not shown */
	int switches_row;            /* "g gravity on  i inertia on", -1: not shown */
	hit_box bar[MAX_SLIDERS];
	hit_box topo[VSX_NTOPOLOGY];
} layout;

/* in the order of their names, cli_themes */
enum { THEME_AUTO, THEME_DARK, THEME_LIGHT, THEME_MONO, NTHEMES };

struct app {
	tui_state s;          /* only through app_commit */
	tui_state undo[UNDO_MAX];
	int nundo;
	vsx_metric metric;    /* of the Power and Map panes and the readout (m) */
	derived live, pinned; /* of s.p and s.pin: app_settle */
	int stale;            /* STALE_* bits: to recompute */

	vsx_slider sliders[MAX_SLIDERS];
	int nsliders;
	int sel;              /* selected slider; -1: the topology row */
	const vsx_param_info *tab_back; /* the slider Tab left for the topology row */
	int pane;             /* 0 .. NPANES-1 */
	int paused;
	double anim_phase;    /* rad */
	int zoom;             /* the pane has the whole screen */
	int cursor_on;
	double cursor;        /* the cursor's place on the pane's x axis, 0..1 */
	struct {
		int on, dir, first;
		const vsx_param_info *pi;
		double f;     /* place on the slider's bar, 0..1 */
	} sweep;
	int theme;
	int mouse, drag;      /* mouse capture on; the terminal takes mode 1002 */

	const screen *scr;
	char status[1536];

	int utf8;             /* the locale's character set is UTF-8 */
	int braille, color;   /* color: colour pairs in use (the theme has colours) */
	int has_colors;       /* the terminal has them (and NO_COLOR is not set) */
	int rows, cols;
	layout lay;           /* of the last frame */

	mapjob job;
	optjob opt_key, opt_map, opt_laws; /* O's, the Map pane's, the Laws pane's */
	int opt_pending;      /* O waits for opt_key to compute opt_req */
	optreq opt_req;
	const char *preset_path;
	vsx_view_prepared *prepared; /* the Power pane's trajectory work (may be NULL) */
};

/* state.c: the one path of every change */
void app_init(app *a, const vsx_params *p);
/* Makes next the state: 1 and nothing done when it equals the state,
 * else 0 (the undo pushed with COMMIT_UNDO, the sliders rebuilt, the
 * selection kept on its key, derived state stale). */
int app_commit(app *a, const tui_state *next, unsigned how);
/* the parameters changed, the pin kept */
int app_commit_params(app *a, const vsx_params *p, unsigned how);
int app_undo(app *a);
/* Recomputes what is stale; app_derive: settled, for a handler */
void app_settle(app *a);
const derived *app_derive(app *a);
/* A slider's key set to v, validated (the status says why not): -1
 * refused, 1 unchanged, 0 set */
int app_set(app *a, const vsx_param_info *pi, double v, unsigned how);
double app_get(const app *a, int slider);
void app_status(app *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* m: the next of the metrics the explorer cycles through, said in the
 * status line; app_set_metric: that one */
void app_next_metric(app *a);
void app_set_metric(app *a, vsx_metric k);
extern const vsx_metric app_metrics[];
extern const int app_nmetrics;

/* layout.c */
#define LEFT_W 34     /* the slider panel's columns, with its divider */
#define SLIDER_TOP 7  /* the first slider's row, under the diagram */
void layout_main(const app *a, layout *l);
/* a slider's range ends as its bar shows them */
void layout_ends(const vsx_slider *s, char lo[16], char hi[16]);
/* tab i's text; 1 when its pane is shown */
int layout_tab(const app *a, const layout *l, int i, int padded, char *buf, size_t len);

/* places.c */
int app_preset_dir(char *buf, size_t len);   /* the user's, created */

/* theme.c: colour pairs for the theme, and what a cell's colour and
 * attributes become in it */
int theme_find(const char *name);            /* -1: none of theme_names */
void theme_apply(app *a);
unsigned long theme_attr(const app *a, int fg, unsigned attr);

/* blit.c */
void blit_grid(const app *a, const vsx_grid *g, int row0, int col0);
void blit_text(const app *a, int row, int col, int width, const char *s, int fg, unsigned attr);

/* panes.c: the views of src/views, each into a grid of the pane's size */
extern const char *const pane_names[NPANES];
void pane_draw(const app *a, int which, vsx_grid *g);
/* before a frame: starts the maps the shown panes need; 1 when one is
 * still computing (the loop draws again) */
int panes_prepare(app *a, const layout *l);
/* the stiffness the Power and Laws panes vary */
const vsx_param_info *pane_stiffness(const app *a);

/* diagram.c: the topology as springs and inertias, a few rows */
int diagram_draw(vsx_grid *g, int col, int row, vsx_topology t, int utf8);

/* mapjob.c */
void mapjob_init(mapjob *j);
/* Starts (or keeps) the map of metric k for the parameters and axes;
 * returns 1 when a result for them is ready. */
int mapjob_want(mapjob *j, const vsx_params *p, const vsx_axis axes[2], vsx_metric k);
/* the ready result for them, or NULL */
const vsx_map *mapjob_result(const mapjob *j, const vsx_params *p, const vsx_axis axes[2],
			     vsx_metric k);
void mapjob_stop(mapjob *j);
double mapjob_progress(const mapjob *j);
int mapjob_failed(const mapjob *j, char *err, size_t len); /* its message into err */

/* optjob.c */
/* pthread_create with every signal blocked in the thread (and the
 * threads it starts): SIGWINCH, SIGINT, ... reach the main thread, whose
 * getch they wake */
int tui_thread_start(pthread_t *t, void *(*fn)(void *), void *arg);
void optjob_init(optjob *j);
/* Starts (or keeps) the request; 1 when its result is ready. An older
 * request still running is cancelled, and this one starts on a later
 * call once it has ended: call it again before each frame. */
int optjob_want(optjob *j, const optreq *q);
/* the ready result for q, or NULL */
const vsx_optim_result *optjob_result(const optjob *j, const optreq *q);
int optjob_failed(const optjob *j, const optreq *q, char *err, size_t len);
void optjob_stop(optjob *j);

/* optimum.c: O, the stiffness sliders to the optimum of the metric */
int optimum_key(app *a, int ch);
/* before a frame: applies the optimum O asked for once it is ready; 1
 * while it computes (the loop draws again) */
int optimum_poll(app *a);
/* an optimiser job runs */
int optimum_busy(const app *a);

/* prompt.c: the one-line editor in the status row */
enum { PROMPT_NONE, PROMPT_VALUE, PROMPT_SAVE };
#define PRESET_NAME_MAX 64 /* characters of a name s saves under */
void prompt_start(app *a, int kind, const char *initial);
int prompt_active(void);
int prompt_key(app *a, int ch);
void prompt_draw(const app *a, int row);

/* tour.c */
int tour_steps(void);
int tour_step(void);                     /* -1: no tour */
int tour_go(app *a, int step);
int tour_key(app *a, int ch);            /* n, p, T, Esc in the tour */
int tour_draw(const app *a, int row, int rows); /* rows used */
int tour_rows(const app *a);             /* rows the step needs */

/* open.c */
int open_scan(app *a); /* the count; none: the status says where it looked */
void open_free(void);

/* readout.c: the lines under the pane */
void readout_model(const app *a, char *out, size_t len);
void readout_drive(const app *a, char *out, size_t len);
void readout_pin(const app *a, char *out, size_t len);
void readout_num(char *buf, size_t len, double v);                  /* 4 digits, 67.00 */
void readout_value(char *buf, size_t len, double v);                /* a slider's */
void readout_state(const vsx_params *p, char *out, size_t len);     /* sea k_s=50 2.5 Hz */
/* items joined by two blanks, or one where that is too wide; the items
 * that do not fit whole are left out. Returns the gap, 0 when items
 * were left out. */
int readout_fit(char *out, size_t len, int width, char it[][64], int n);

/* the main screen's keys, each module's own: TUI_IGNORED if not */
int pin_key(app *a, int ch);       /* pin.c */
int cursor_key(app *a, int ch);    /* cursor.c */
int present_key(app *a, int ch);   /* present.c: zoom, theme, sweep, mouse */
int sweep_stop_key(app *a, int ch);

/* cursor.c: the cursor's x in the units of pane which's axis; 0 when
 * the pane has none */
int cursor_x(const app *a, int which, double *x);
void cursor_line(const app *a, char *out, size_t len);

/* present.c */
#define SWEEP_MS 100 /* between two steps of a sweep */
void sweep_tick(app *a);
void mouse_apply(const app *a);   /* the mouse modes a->mouse says */
void mouse_release(const app *a); /* before the terminal is handed back */

#endif
