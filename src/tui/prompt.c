/* One-line editor in the status row: exact slider value, preset name. */
#include <ctype.h>
#include <curses.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tui.h"
#include "vsx/num.h"
#include "vsx/preset.h"

/* the editor's own state */
static struct {
	int kind;           /* PROMPT_* */
	int confirm_replace; /* save: the name exists, Enter again replaces */
	char input[128];
	int len;
	int over;            /* characters typed past input's end */
	int refused;         /* save: the name was refused, the status says why */
} ed;

int prompt_active(void)
{
	return ed.kind != PROMPT_NONE;
}

void prompt_start(app *a, int kind, const char *initial)
{
	(void)a;
	ed.kind = kind;
	ed.confirm_replace = 0;
	ed.refused = 0;
	snprintf(ed.input, sizeof ed.input, "%s", initial);
	ed.len = (int)strlen(ed.input);
	ed.over = 0;
}

static int valid_name(const char *s)
{
	if (!s[0] || s[0] == '.')
		return 0;
	for (; *s; s++)
		if (!(isalnum((unsigned char)*s) || *s == '-' || *s == '_' || *s == '.'))
			return 0;
	return 1;
}

/* Enter on s NAME: the checks, the question before replacing, the write */
static int save(app *a)
{
	char dir[VSX_PATH_MAX], path[VSX_PATH_MAX], target[VSX_PATH_MAX], name[160];
	int typed = ed.len + ed.over;
	snprintf(name, sizeof name, "%s", ed.input);
	size_t n = strlen(name);
	if (n > 7 && !strcmp(name + n - 7, ".preset"))
		name[n - 7] = '\0', typed -= 7;
	if (typed > PRESET_NAME_MAX || !valid_name(name)) { /* the prompt stays, with the name */
		if (typed > PRESET_NAME_MAX)
			app_status(a, "not saved: a name of at most %d characters please, got %d",
				   PRESET_NAME_MAX, typed);
		else
			app_status(a, "not saved: a name of letters, digits, - _ . please");
		ed.kind = PROMPT_SAVE;
		ed.refused = 1;
		return TUI_HANDLED;
	}
	vsx_err e;
	char desc[320], label[64]; /* name (PRESET_NAME_MAX), label and the words */
	readout_state(&a->s.p, label, sizeof label);
	snprintf(desc, sizeof desc, "%s: %s, saved from the vsx explorer", name, label);
	if (vsx_preset_check(&a->s.p, desc, &e)) {
		app_status(a, "NOT SAVED: %s", e.msg);
		return TUI_HANDLED;
	}
	if (app_preset_dir(dir, sizeof dir)) {
		app_status(a, "not saved: cannot create the preset folder (XDG_CONFIG_HOME or HOME)");
		return TUI_HANDLED;
	}
	int len = snprintf(path, sizeof path, "%s/%s.preset", dir, name);
	if (len < 0 || (size_t)len >= sizeof path) {
		app_status(a, "not saved: the preset folder's path is too long");
		return TUI_HANDLED;
	}
	if (vsx_preset_target(path, target, sizeof target, &e)) {
		app_status(a, "NOT SAVED: %s", e.msg);
		return TUI_HANDLED;
	}
	/* a link counts as there, dangling or not: the file it leads to is
	 * what a save replaces or creates */
	struct stat st;
	int linked = strcmp(path, target) != 0;
	if (!ed.confirm_replace && lstat(path, &st) == 0) {
		ed.confirm_replace = 1;
		ed.kind = PROMPT_SAVE;
		int there = access(target, F_OK) == 0;
		if (!linked)
			app_status(a, "%s.preset exists: Enter replaces it, Esc cancels", name);
		else
			app_status(a, "%s.preset exists, a link to %s%s: Enter %s, Esc cancels", name,
				   target, there ? "" : " (not there)",
				   there ? "replaces that file" : "writes it there");
		return TUI_HANDLED;
	}
	ed.confirm_replace = 0;
	if (vsx_preset_write(path, &a->s.p, desc, &e))
		app_status(a, "NOT SAVED: %s", e.msg);
	else if (linked)
		app_status(a, "saved %s (linked from %s)", target, path);
	else
		app_status(a, "saved %s", path);
	return TUI_HANDLED;
}

/* Enter on = VALUE: checked as -s checks it; never cut to fit */
static int set_value(app *a)
{
	const vsx_param_info *pi = a->sliders[a->sel].pi;
	double v;
	if (ed.over) {
		app_status(a, "%s: not set: a value of at most %d characters please, got %d",
			   pi->name, (int)sizeof ed.input - 1, ed.len + ed.over);
		return TUI_HANDLED;
	}
	if (vsx_parse_double(ed.input, &v)) {
		app_status(a, "%s: not a number: '%s'", pi->name, ed.input);
		return TUI_HANDLED;
	}
	if (app_set(a, pi, v, COMMIT_UNDO) < 0)
		return TUI_HANDLED;
	app_status(a, "%s = %s", pi->name, ed.input);
	return TUI_HANDLED;
}

static int finish(app *a)
{
	int kind = ed.kind;
	ed.kind = PROMPT_NONE;
	return kind == PROMPT_SAVE ? save(a) : set_value(a);
}

int prompt_key(app *a, int ch)
{
	switch (ch) {
	case 27: /* Esc */
	case 7:  /* ^G */
		ed.kind = PROMPT_NONE;
		app_status(a, "cancelled");
		return TUI_HANDLED;
	case '\n':
	case '\r':
	case KEY_ENTER:
		return finish(a);
	case KEY_BACKSPACE:
	case 127:
	case 8:
		ed.refused = 0;
		if (ed.over > 0)
			ed.over--;
		else if (ed.len > 0)
			ed.input[--ed.len] = '\0';
		return TUI_HANDLED;
	case 21: /* ^U */
		ed.refused = 0;
		ed.len = ed.over = 0;
		ed.input[0] = '\0';
		return TUI_HANDLED;
	default:
		ed.confirm_replace = 0;
		ed.refused = 0;
		if (ch < 32 || ch >= 127)
			return TUI_HANDLED;
		/* past the buffer: counted, so that Enter refuses rather than
		 * take what was cut */
		if (ed.len < (int)sizeof ed.input - 1) {
			ed.input[ed.len++] = (char)ch;
			ed.input[ed.len] = '\0';
		} else {
			ed.over++;
		}
		return TUI_HANDLED;
	}
}

void prompt_draw(const app *a, int row)
{
	char s[sizeof a->status + 256];
	if (ed.confirm_replace) { /* the question */
		blit_text(a, row, 0, a->cols, a->status, VSX_COL_YELLOW, VSX_ATTR_BOLD);
		return;
	}
	char over[32] = "";
	if (ed.over)
		snprintf(over, sizeof over, "... (%d more)", ed.over);
	if (ed.kind == PROMPT_VALUE)
		snprintf(s, sizeof s, "%s [%s] = %s%s_   (Enter sets, Esc cancels)",
			 a->sliders[a->sel].pi->name, a->sliders[a->sel].pi->unit, ed.input, over);
	else
		snprintf(s, sizeof s, "save preset as: %s%s_   (%s)", ed.input, over,
			 ed.refused ? a->status : "Enter saves, Esc cancels");
	blit_text(a, row, 0, a->cols, s, VSX_COL_YELLOW, VSX_ATTR_BOLD);
}
