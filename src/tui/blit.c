/* vsx_grid and text to the ncurses screen */
#include <curses.h>
#include <string.h>
#include <wchar.h>

#include "tui.h"
#include "vsx/text.h"

/* each row's runs of cells of one look, as wide characters: one call a
 * run, and no multibyte decoding in ncurses (a third of a key's time) */
void blit_grid(const app *a, const vsx_grid *g, int row0, int col0)
{
	wchar_t run[512];
	for (int r = 0; r < g->rows; r++) {
		int y = row0 + r;
		if (y < 0 || y >= a->rows)
			continue;
		const vsx_cell *row = &g->cells[r * g->cols];
		for (int c = 0; c < g->cols;) {
			int x = col0 + c;
			if (!row[c].text[0] || x < 0 || x >= a->cols) {
				c++;
				continue;
			}
			attr_t at = (attr_t)theme_attr(a, row[c].fg, row[c].attr);
			int n = 0;
			for (; c < g->cols && col0 + c < a->cols && row[c].text[0] &&
			       n < (int)(sizeof run / sizeof run[0]) - 1 &&
			       (attr_t)theme_attr(a, row[c].fg, row[c].attr) == at;
			     c++) {
				size_t len;
				int cp = vsx_utf8_next(row[c].text, &len);
				run[n++] = cp < 0 ? L'?' : (wchar_t)cp;
			}
			run[n] = L'\0';
			attron(at);
			mvaddnwstr(y, x, run, n);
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
