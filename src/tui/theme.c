/* Themes: what the views' colours become on the terminal. ANSI colours
 * 0-15 only; no dim text (it vanishes on a projector) and no yellow on
 * a light background. auto keeps the terminal's own background and
 * foreground, which may be either, so it has no yellow either. */
#include <curses.h>
#include <string.h>

#include "../cli/cli.h" /* cli_themes: the names, one list for --theme and its completion */
#include "tui.h"

_Static_assert(NTHEMES == CLI_NTHEMES, "a name for each theme");

/* VSX_COL_* (default, red, green, yellow, blue, magenta, cyan, white)
 * to ANSI colours; -1: the terminal's own foreground */
static const short palette[NTHEMES][VSX_NCOLORS] = {
	{ -1, 1, 2, 12, 4, 5, 6, -1 },       /* auto: yellow as bright blue */
	{ 15, 9, 10, 11, 12, 13, 14, 15 },   /* dark: the bright colours on black */
	{ 0, 1, 2, 5, 4, 5, 4, 0 },          /* light: dark colours on white */
	{ -1, -1, -1, -1, -1, -1, -1, -1 },  /* mono */
};
static const short background[NTHEMES] = { -1, 0, 15, -1 };

int theme_find(const char *name)
{
	for (int t = 0; t < NTHEMES; t++)
		if (!strcmp(name, cli_themes[t]))
			return t;
	return -1;
}

/* a colour the terminal has: without 16 colours the bright ones are
 * their dark halves (made bold by theme_attr) */
static short ansi(short c)
{
	return c >= 8 && COLORS < 16 ? (short)(c - 8) : c;
}

void theme_apply(app *a)
{
	static int started;
	a->color = a->has_colors && a->theme != THEME_MONO;
	if (!a->has_colors)
		return;
	if (!started) {
		start_color();
		use_default_colors();
		started = 1;
	}
	const short *pal = palette[a->theme];
	short bg = ansi(background[a->theme]);
	assume_default_colors(ansi(pal[0]), bg);
	for (int c = 1; c < VSX_NCOLORS && c < COLOR_PAIRS; c++)
		init_pair((short)c, ansi(pal[c] < 0 ? pal[0] : pal[c]), bg);
}

unsigned long theme_attr(const app *a, int fg, unsigned attr)
{
	attr_t at = A_NORMAL;
	if (a->color && fg > 0 && fg < VSX_NCOLORS) {
		at |= COLOR_PAIR(fg);
		if (palette[a->theme][fg] >= 8 && COLORS < 16)
			at |= A_BOLD;
	}
	if (attr & VSX_ATTR_BOLD)
		at |= A_BOLD;
	if (attr & VSX_ATTR_REVERSE)
		at |= A_REVERSE;
	return at;
}
