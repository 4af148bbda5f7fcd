/* The preset list: the user's presets and the shipped ones. */
#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui.h"
#include "vsx/canvas.h"
#include "vsx/places.h"
#include "vsx/preset.h"
#include "vsx/text.h"
#include "vsx/traj.h"

typedef struct {
	char path[1024];     /* "": too long to open */
	char name[272];      /* a file name without .preset, after its folder's tag */
	char desc[600];
} preset_entry;

static int cmp(const void *x, const void *y)
{
	const preset_entry *a = x, *b = y;
	return strcmp(a->name, b->name);
}

/* the list's own state */
static struct {
	preset_entry *e;
	int n, cap, sel, top;
} list;

typedef struct {
	const char *tag;
} scan;

static int add(const char *name, const char *path, void *user)
{
	scan *sc = user;
	if (list.n == list.cap) {
		int nc = list.cap ? 2 * list.cap : 32;
		preset_entry *np = realloc(list.e, sizeof *np * (size_t)nc);
		if (!np)
			return -1;
		list.e = np;
		list.cap = nc;
	}
	preset_entry *e = &list.e[list.n];
	snprintf(e->name, sizeof e->name, "%.20s%.100s", sc->tag, name);
	vsx_preset_info info;
	vsx_err err;
	/* the description only: a preset is read whole when it is opened */
	if ((size_t)snprintf(e->path, sizeof e->path, "%s", path) >= sizeof e->path) {
		e->path[0] = '\0';
		snprintf(e->desc, sizeof e->desc, "(cannot be opened: a path over %zu bytes)",
			 sizeof e->path - 1);
	} else if (vsx_preset_describe(e->path, &info, &err)) {
		snprintf(e->desc, sizeof e->desc, "(unreadable: %.140s)", err.msg);
	} else {
		snprintf(e->desc, sizeof e->desc, "%.150s", info.description);
	}
	list.n++;
	return 0;
}

static void scan_dir(const char *dir, const char *tag)
{
	scan sc = { tag };
	vsx_places_scan(dir, add, &sc);
}

void open_free(void)
{
	free(list.e);
	memset(&list, 0, sizeof list);
}

int open_scan(app *a)
{
	int i = 0;
	vsx_places pl;
	vsx_places_init(&pl, VSX_PLACES_ALL);
	open_free();
	if (pl.user)
		scan_dir(pl.dir[i++], "");
	/* the first shipped folder that has any; presets/ of the source
	 * tree tagged so */
	int user = list.n;
	for (; i < pl.n && list.n == user; i++)
		scan_dir(pl.dir[i], pl.dir[i][0] == '/' ? "" : "presets/");
	if (list.n == 0) {
		char where[VSX_PLACES_MAX * VSX_PATH_MAX];
		app_status(a, "no presets in %s", vsx_places_describe(&pl, where, sizeof where));
		return 0;
	}
	qsort(list.e, (size_t)list.n, sizeof list.e[0], cmp);
	return list.n;
}

/* line cut to width columns, with an ellipsis where it was cut */
static void fit_line(char *line, int width, int utf8)
{
	if (width < 4 || vsx_utf8_cols(line) <= width)
		return;
	const char *dots = utf8 ? "\xe2\x80\xa6" : "...";
	int keep = width - (utf8 ? 1 : 3);
	char *p = line;
	for (int n = 0; *p && n < keep; n++) { /* as vsx_utf8_cols counts */
		size_t len;
		vsx_utf8_next(p, &len);
		p += len;
	}
	strcpy(p, dots);
}

/* the first entry shown: the last one kept while the selection is in view */
static int top_for(int rows)
{
	int top = list.top;
	if (list.sel < top)
		top = list.sel;
	if (list.sel >= top + rows)
		top = list.sel - rows + 1;
	return top;
}

static void open_draw(const app *a)
{
	blit_text(a, 0, 1, a->cols - 1, "Open a preset (Enter opens, Esc returns)", VSX_COL_CYAN,
		  VSX_ATTR_BOLD);
	int rows = a->rows - 3;
	if (rows < 1)
		return;
	int top = top_for(rows);
	for (int i = 0; i < rows && top + i < list.n; i++) {
		const preset_entry *e = &list.e[top + i];
		char line[sizeof e->name + sizeof e->desc + 8];
		int sel = top + i == list.sel;
		snprintf(line, sizeof line, "%s%-24s %s", sel ? "> " : "  ", e->name, e->desc);
		fit_line(line, a->cols - 1, a->braille);
		blit_text(a, 2 + i, 1, a->cols - 1, line, sel ? VSX_COL_YELLOW : 0,
			  sel ? VSX_ATTR_REVERSE : 0);
	}
}

static int go(const app *a, int to)
{
	list.sel = to < 0 ? 0 : to >= list.n ? list.n - 1 : to;
	list.top = top_for(a->rows - 3 > 0 ? a->rows - 3 : 1);
	return TUI_HANDLED;
}

static int open_key(app *a, int ch)
{
	switch (ch) {
	case KEY_UP:
	case 'k':
		return go(a, list.sel - 1);
	case KEY_DOWN:
	case 'j':
		return go(a, list.sel + 1);
	case KEY_PPAGE:
		return go(a, list.sel - 10);
	case KEY_NPAGE:
		return go(a, list.sel + 10);
	case '\n':
	case '\r':
	case KEY_ENTER: {
		vsx_params p;
		vsx_err e;
		const preset_entry *pe = &list.e[list.sel];
		vsx_params_default(&p);
		a->scr = &screen_main;
		if (!pe->path[0]) {
			app_status(a, "%s %s", pe->name, pe->desc);
			return TUI_HANDLED;
		}
		char note[256];
		if (vsx_preset_read(pe->path, &p, NULL, NULL, &e) ||
		    vsx_traj_check(&p, 1, note, sizeof note, &e)) {
			app_status(a, "NOT OPENED: %s", e.msg);
			return TUI_HANDLED;
		}
		app_commit_params(a, &p, COMMIT_UNDO);
		if (note[0])
			app_status(a, "opened %s: %s; %s", pe->name, pe->desc, note);
		else
			app_status(a, "opened %s: %s", pe->name, pe->desc);
		return TUI_HANDLED;
	}
	case 'q':
	case 27:
		a->scr = &screen_main;
		return TUI_HANDLED;
	default:
		return TUI_HANDLED; /* the list takes every key */
	}
}

const screen screen_open = { "open", open_draw, open_key };
