/* vsx_grid and text to the ncurses screen */
#include <curses.h>
#include <string.h>

#include "tui.h"
#include "vsx/text.h"

void blit_grid(const app *a, const vsx_grid *g, int row0, int col0)
{
	for (int r = 0; r < g->rows; r++) {
		int y = row0 + r;
		if (y < 0 || y >= a->rows)
			continue;
		for (int c = 0; c < g->cols; c++) {
			int x = col0 + c;
			if (x < 0 || x >= a->cols)
				continue;
			const vsx_cell *cell = &g->cells[r * g->cols + c];
			if (!cell->text[0])
				continue;
			attr_t at = (attr_t)theme_attr(a, cell->fg, cell->attr);
			attron(at);
			mvaddstr(y, x, cell->text);
			attroff(at);
		}
	}
}

/* Text from anywhere, through the one filter (vsx_text_sanitize): no
 * byte of it drives the terminal. A code point takes one column. */
void blit_text(const app *a, int row, int col, int width, const char *s, int fg, unsigned attr)
{
	if (row < 0 || row >= a->rows || col >= a->cols || width <= 0)
		return;
	if (col + width > a->cols)
		width = a->cols - col;
	char clean[4096];
	vsx_text_sanitize(clean, sizeof clean, s, a->utf8);
	const char *end = clean;
	for (int used = 0; *end && used < width; used++) {
		size_t len;
		vsx_utf8_next(end, &len);
		end += len;
	}
	attr_t at = (attr_t)theme_attr(a, fg, attr);
	attron(at);
	mvaddnstr(row, col, clean, (int)(end - clean));
	attroff(at);
}
