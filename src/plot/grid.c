/* The character grid: cells of UTF-8 text with a colour and attributes,
 * clipped text output and printing with optional ANSI colours. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/canvas.h"
#include "internal.h"

#define GRID_MAX 65536 /* cells per side */

int vsx_grid_alloc(vsx_grid *g, int cols, int rows)
{
	if (!g)
		return -1;
	g->cols = g->rows = 0;
	g->cells = NULL;
	g->vec = NULL;
	if (cols < 0 || rows < 0 || cols > GRID_MAX || rows > GRID_MAX)
		return -1;
	if (cols && rows) {
		g->cells = calloc((size_t)cols * (size_t)rows, sizeof *g->cells);
		if (!g->cells)
			return -1;
	}
	g->cols = cols;
	g->rows = rows;
	return 0;
}

void vsx_grid_free(vsx_grid *g)
{
	if (!g)
		return;
	free(g->cells);
	vec_free(g->vec);
	g->cells = NULL;
	g->vec = NULL;
	g->cols = g->rows = 0;
}

void vsx_grid_clear(vsx_grid *g)
{
	if (g && g->cells)
		memset(g->cells, 0, (size_t)g->cols * (size_t)g->rows * sizeof *g->cells);
}

int vsx_utf8_cols(const char *utf8)
{
	int n = 0;
	if (!utf8)
		return 0;
	while (*utf8) {
		size_t len;
		vsx_utf8_next(utf8, &len);
		utf8 += len;
		n++;
	}
	return n;
}

static unsigned char sane_color(int fg)
{
	return fg > 0 && fg < VSX_NCOLORS ? (unsigned char)fg : 0;
}

void vsx_grid_put(vsx_grid *g, int col, int row, const char *ch, size_t len, int fg,
		  unsigned attr)
{
	if (!g || !g->cells || col < 0 || row < 0 || col >= g->cols || row >= g->rows)
		return;
	vsx_cell *c = &g->cells[(size_t)row * (size_t)g->cols + (size_t)col];
	if (len >= sizeof c->text)
		len = 0;
	memcpy(c->text, ch, len);
	c->text[len] = '\0';
	c->fg = sane_color(fg);
	c->attr = (unsigned char)(attr & 0xFF);
}

int vsx_grid_text(vsx_grid *g, int col, int row, const char *utf8, int fg, unsigned attr)
{
	int written = 0;
	if (!g || !g->cells || !utf8 || row < 0 || row >= g->rows)
		return 0;
	while (*utf8 && col < g->cols) {
		size_t len;
		int cp = vsx_utf8_next(utf8, &len);
		if (col >= 0) {
			if (cp < 0)
				vsx_grid_put(g, col, row, "?", 1, fg, attr);
			else
				vsx_grid_put(g, col, row, utf8, len, fg, attr);
			written++;
		}
		utf8 += len;
		col++;
	}
	return written;
}

static int cell_blank(const vsx_cell *c, int color)
{
	int empty = c->text[0] == '\0' || (c->text[0] == ' ' && c->text[1] == '\0');
	return empty && !(color && (c->attr & VSX_ATTR_REVERSE));
}

/* SGR for a cell's look; "" for the terminal's default */
static void sgr(char *buf, int fg, unsigned attr)
{
	char *p = buf;
	*p = '\0';
	if (!fg && !attr)
		return;
	p += sprintf(p, "\033[0");
	if (attr & VSX_ATTR_BOLD)
		p += sprintf(p, ";1");
	if (attr & VSX_ATTR_DIM)
		p += sprintf(p, ";2");
	if (attr & VSX_ATTR_REVERSE)
		p += sprintf(p, ";7");
	if (fg)
		p += sprintf(p, ";%d", 30 + fg);
	sprintf(p, "m");
}

int vsx_grid_print(const vsx_grid *g, FILE *fp, int color)
{
	if (!g || !fp)
		return -1;
	for (int r = 0; r < g->rows && g->cells; r++) {
		const vsx_cell *row = &g->cells[(size_t)r * (size_t)g->cols];
		int end = g->cols;
		while (end > 0 && cell_blank(&row[end - 1], color))
			end--;
		int cur_fg = 0;
		unsigned cur_attr = 0;
		for (int c = 0; c < end; c++) {
			const vsx_cell *cell = &row[c];
			const char *t = memchr(cell->text, '\0', sizeof cell->text) ? cell->text : "";
			/* a plain blank looks the same in any colour, unless reversed */
			if (color && (!cell_blank(cell, color) || (cur_attr & VSX_ATTR_REVERSE))) {
				int fg = sane_color(cell->fg);
				unsigned attr = cell->attr & (VSX_ATTR_BOLD | VSX_ATTR_DIM |
							     VSX_ATTR_REVERSE);
				if (fg != cur_fg || attr != cur_attr) {
					char b[32];
					sgr(b, fg, attr);
					fputs(*b ? b : "\033[0m", fp);
					cur_fg = fg;
					cur_attr = attr;
				}
			}
			fputs(*t ? t : " ", fp);
		}
		if (cur_fg || cur_attr)
			fputs("\033[0m", fp);
		fputc('\n', fp);
	}
	return ferror(fp) ? -1 : 0;
}
