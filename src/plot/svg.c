/* A character grid as an SVG picture, the same picture as on the
 * terminal but drawn, not typeset where it can be: the plots' recorded
 * drawing (vsx_grid_record) as paths from the data and placed text, heat
 * map values as cells on the viridis scale; of the other cells braille
 * becomes its dots, box-drawing characters lines, shade blocks filled
 * cells; the rest is text in a monospace font, each run stretched to its
 * cells so that the columns line up whatever the font. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vsx/canvas.h"
#include "internal.h"

#define CW 8.0  /* cell width, px */
#define CH 16.0 /* cell height, px */

/* on white paper: yellow and white darkened to stay readable */
static const char *const ink[VSX_NCOLORS] = {
	"#1a1a1a", "#c0392b", "#1e8449", "#b7950b", "#2058b0", "#9b2d9b", "#138d90", "#5d6d7e",
};

static const char *cell_ink(const vsx_cell *c, int color)
{
	return ink[color && c->fg < VSX_NCOLORS ? c->fg : 0];
}

static const char *ink_of(int fg, int color)
{
	return ink[color && fg > 0 && fg < VSX_NCOLORS ? fg : 0];
}

/* viridis at t = 0, 0.1, ..., 1 (matplotlib's), linear between */
static const unsigned char viridis[11][3] = {
	{ 0x44, 0x01, 0x54 }, { 0x48, 0x24, 0x75 }, { 0x41, 0x44, 0x87 }, { 0x35, 0x5f, 0x8d },
	{ 0x2a, 0x78, 0x8e }, { 0x21, 0x91, 0x8c }, { 0x22, 0xa8, 0x84 }, { 0x44, 0xbf, 0x70 },
	{ 0x7a, 0xd1, 0x51 }, { 0xbd, 0xdf, 0x26 }, { 0xfd, 0xe7, 0x25 },
};

/* the colour of a heat value t in [0, 1]: viridis, or without colour a
 * grey from light (low) to dark (high) */
static void scale_colour(char *buf, size_t n, double t, int color)
{
	t = t < 0 ? 0 : t > 1 ? 1 : t;
	if (!color) {
		int v = (int)lround(0xf0 - t * (0xf0 - 0x30));
		snprintf(buf, n, "#%02x%02x%02x", v, v, v);
		return;
	}
	int i = t >= 1 ? 9 : (int)(t * 10);
	double u = t * 10 - i;
	int rgb[3];
	for (int k = 0; k < 3; k++)
		rgb[k] = (int)lround(viridis[i][k] + u * (viridis[i + 1][k] - viridis[i][k]));
	snprintf(buf, n, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
}

/* the code point of a cell, -1 for blank or invalid */
static int cell_cp(const vsx_cell *c)
{
	if (!memchr(c->text, '\0', sizeof c->text) || !c->text[0])
		return -1;
	size_t len;
	int cp = vsx_utf8_next(c->text, &len);
	return c->text[len] ? -1 : cp;
}

/* box drawing: arms from the centre, bits 1 left, 2 right, 4 up, 8 down;
 * 16 dashed */
static int box_arms(int cp)
{
	switch (cp) {
	case 0x2500: return 1 | 2;
	case 0x2502: return 4 | 8;
	case 0x250C: return 2 | 8;
	case 0x2510: return 1 | 8;
	case 0x2514: return 2 | 4;
	case 0x2518: return 1 | 4;
	case 0x251C: return 2 | 4 | 8;
	case 0x2524: return 1 | 4 | 8;
	case 0x252C: return 1 | 2 | 8;
	case 0x2534: return 1 | 2 | 4;
	case 0x253C: return 1 | 2 | 4 | 8;
	case 0x2504: return 16 | 1 | 2;
	case 0x2506: return 16 | 4 | 8;
	default: return 0;
	}
}

/* shade blocks of the heat map: opacity in quarters, 0 if none */
static int shade_quarters(int cp)
{
	switch (cp) {
	case 0x2591: return 1;
	case 0x2592: return 2;
	case 0x2593: return 3;
	case 0x2588: return 4;
	default: return 0;
	}
}

static int is_drawn(int cp)
{
	return (cp >= 0x2800 && cp <= 0x28FF) || box_arms(cp) || shade_quarters(cp);
}

static void put_escaped(FILE *fp, const char *s, size_t n)
{
	for (size_t i = 0; i < n; i++)
		switch (s[i]) {
		case '<': fputs("&lt;", fp); break;
		case '>': fputs("&gt;", fp); break;
		case '&': fputs("&amp;", fp); break;
		case '"': fputs("&quot;", fp); break;
		default: fputc(s[i], fp);
		}
}

/* a coordinate in px, to 3 decimals without trailing zeros */
static void put_px(FILE *fp, double v)
{
	char b[40];
	snprintf(b, sizeof b, "%.3f", v);
	char *e = b + strlen(b);
	while (e[-1] == '0')
		*--e = '\0';
	if (e[-1] == '.')
		e[-1] = '\0';
	fputs(strcmp(b, "-0") ? b : "0", fp);
}

static void draw_braille(FILE *fp, int cp, int col, int row, const char *fill)
{
	/* dot bits 0-7: (0,0) (0,1) (0,2) (1,0) (1,1) (1,2) (0,3) (1,3) */
	static const int dx[8] = { 0, 0, 0, 1, 1, 1, 0, 1 }, dy[8] = { 0, 1, 2, 0, 1, 2, 3, 3 };
	for (int b = 0; b < 8; b++)
		if ((cp - 0x2800) >> b & 1)
			fprintf(fp, "<circle cx=\"%g\" cy=\"%g\" r=\"1.3\" fill=\"%s\"/>\n",
				col * CW + (dx[b] + 0.5) * CW / 2, row * CH + (dy[b] + 0.5) * CH / 4, fill);
}

static void draw_box(FILE *fp, int arms, int col, int row, const char *stroke)
{
	double x = col * CW + CW / 2, y = row * CH + CH / 2;
	const char *dash = arms & 16 ? " stroke-dasharray=\"2 2\"" : "";
	if (arms & 3)
		fprintf(fp, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"%s\"%s/>\n",
			arms & 1 ? col * CW : x, y, arms & 2 ? (col + 1) * CW : x, y, stroke, dash);
	if (arms & 12)
		fprintf(fp, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"%s\"%s/>\n", x,
			arms & 4 ? row * CH : y, x, arms & 8 ? (row + 1) * CH : y, stroke, dash);
}

/* a cell the grid's text shows (not blank, not drawn, not the vectors') */
static int text_cell(const vsx_cell *c)
{
	int cp = cell_cp(c);
	return cp >= 0 && !is_drawn(cp) && !(c->attr & VSX_ATTR_VEC);
}

/* a run of text cells from col on row with the same ink and attributes */
static int text_run(FILE *fp, const vsx_grid *g, int row, int col, int color)
{
	const vsx_cell *c0 = &g->cells[(size_t)row * (size_t)g->cols + (size_t)col];
	int end = col;
	char buf[8 * 512];
	size_t len = 0;
	while (end < g->cols && end - col < 512) {
		const vsx_cell *c = &g->cells[(size_t)row * (size_t)g->cols + (size_t)end];
		if (!text_cell(c) || cell_ink(c, color) != cell_ink(c0, color) || c->attr != c0->attr)
			break;
		size_t n = strlen(c->text);
		memcpy(buf + len, c->text, n);
		len += n;
		end++;
	}
	if (end == col)
		return col + 1;
	/* blank cells inside a run are spaces: keep them, the run is stretched */
	const char *fill = cell_ink(c0, color);
	if (c0->attr & VSX_ATTR_REVERSE) {
		fprintf(fp, "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"%s\"/>\n",
			col * CW, row * CH, (end - col) * CW, CH, fill);
		fill = "#ffffff";
	}
	fprintf(fp, "<text x=\"%g\" y=\"%g\" textLength=\"%g\" lengthAdjust=\"spacingAndGlyphs\" fill=\"%s\"%s%s>",
		col * CW, row * CH + CH * 0.75, (end - col) * CW, fill,
		c0->attr & VSX_ATTR_BOLD ? " font-weight=\"bold\"" : "",
		c0->attr & VSX_ATTR_DIM ? " opacity=\"0.6\"" : "");
	put_escaped(fp, buf, len);
	fputs("</text>\n", fp);
	return end;
}

/* the heat map's values and shade blocks, under everything drawn on them */
static void draw_shades(FILE *fp, const vsx_grid *g, int color)
{
	for (int r = 0; r < g->rows; r++)
		for (int c = 0; c < g->cols; c++) {
			const vsx_cell *cell = &g->cells[(size_t)r * (size_t)g->cols + (size_t)c];
			char fill[16];
			double op = 1;
			if (cell->shade) {
				scale_colour(fill, sizeof fill, (cell->shade - 1) / 254.0, color);
			} else {
				int q = shade_quarters(cell_cp(cell));
				if (!q || (cell->attr & VSX_ATTR_VEC))
					continue;
				snprintf(fill, sizeof fill, "%s", cell_ink(cell, color));
				op = q / 4.0;
			}
			fprintf(fp, "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"%s\"", c * CW,
				r * CH, CW, CH, fill);
			if (op < 1)
				fprintf(fp, " fill-opacity=\"%.3g\"", op);
			fputs("/>\n", fp);
		}
}

static void draw_cells(FILE *fp, const vsx_grid *g, int color)
{
	for (int r = 0; r < g->rows; r++)
		for (int c = 0; c < g->cols;) {
			const vsx_cell *cell = &g->cells[(size_t)r * (size_t)g->cols + (size_t)c];
			int cp = cell_cp(cell);
			const char *col = cell_ink(cell, color);
			if (cp < 0 || cp == ' ' || (cell->attr & VSX_ATTR_VEC) || shade_quarters(cp))
				c++; /* blank, the vectors' or drawn with the shades */
			else if (cp >= 0x2800 && cp <= 0x28FF)
				draw_braille(fp, cp, c++, r, col);
			else if (box_arms(cp))
				draw_box(fp, box_arms(cp), c++, r, col);
			else
				c = text_run(fp, g, r, c, color);
		}
}

/* a path's points: one polyline, or a path of pieces where it breaks */
static void put_points(FILE *fp, const vec_item *it)
{
	int broken = 0;
	for (int k = 0; k < it->n; k++)
		broken |= isnan(it->xy[2 * k]);
	fputs(broken ? "<path d=\"" : "<polyline points=\"", fp);
	int pen = 0;
	for (int k = 0; k < it->n; k++) {
		double x = it->xy[2 * k], y = it->xy[2 * k + 1];
		if (isnan(x)) {
			pen = 0;
			continue;
		}
		if (broken)
			fputs(pen ? " L" : (k ? " M" : "M"), fp);
		else if (k)
			fputc(' ', fp);
		put_px(fp, x * CW);
		fputc(broken ? ' ' : ',', fp);
		put_px(fp, y * CH);
		pen = 1;
	}
	fputc('"', fp);
}

static void draw_path(FILE *fp, const vec_item *it, int color)
{
	double w = it->style & VEC_THIN ? 1 : it->style & VEC_DOTTED ? 1 : it->style & VEC_STEMS ? 2
											       : 1.6;
	const char *dash = it->style & VEC_DOTTED ? " stroke-dasharray=\"2 3\""
			   : it->style & VEC_DASHED ? " stroke-dasharray=\"6 4\"" : "";
	for (int pass = !(it->style & VEC_CASED); pass < 2; pass++) {
		put_points(fp, it);
		fprintf(fp, " fill=\"none\" stroke=\"%s\" stroke-width=\"%g\" stroke-linejoin=\"round\"%s/>\n",
			pass ? ink_of(it->color, color) : "#ffffff", pass ? w : w + 2.5,
			pass ? dash : "");
	}
}

static void draw_text(FILE *fp, const vec_item *it, int color)
{
	static const char *const anchor[3] = { "end", "middle", "start" };
	fputs("<text x=\"", fp);
	put_px(fp, it->x * CW);
	fputs("\" y=\"", fp);
	put_px(fp, it->y * CH + CH / 4);
	fprintf(fp, "\" text-anchor=\"%s\" textLength=\"%g\" lengthAdjust=\"spacingAndGlyphs\" fill=\"%s\"%s",
		anchor[it->anchor + 1], vsx_utf8_cols(it->text) * CW, ink_of(it->color, color),
		it->attr & VSX_ATTR_BOLD ? " font-weight=\"bold\"" : "");
	if (it->style & VEC_CASED)
		fputs(" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"", fp);
	fputc('>', fp);
	put_escaped(fp, it->text, strlen(it->text));
	fputs("</text>\n", fp);
}

int vsx_grid_svg(const vsx_grid *g, FILE *fp, int color)
{
	if (!g || !fp)
		return -1;
	fprintf(fp,
		"<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
		"<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" "
		"viewBox=\"0 0 %g %g\">\n"
		"<rect width=\"100%%\" height=\"100%%\" fill=\"#ffffff\"/>\n"
		"<g font-family=\"'DejaVu Sans Mono', 'Liberation Mono', Menlo, Consolas, monospace\" "
		"font-size=\"13\" xml:space=\"preserve\" stroke-width=\"1\">\n",
		g->cols * CW, g->rows * CH, g->cols * CW, g->rows * CH);
	if (g->cells) {
		draw_shades(fp, g, color);
		draw_cells(fp, g, color);
	}
	/* the recorded drawing on top: lines, then the glyphs on them */
	for (int pass = 0; g->vec && pass < 2; pass++)
		for (int i = 0; i < g->vec->n; i++) {
			const vec_item *it = &g->vec->it[i];
			if (it->kind == VEC_PATH && !pass)
				draw_path(fp, it, color);
			else if (it->kind == VEC_TEXT && pass)
				draw_text(fp, it, color);
		}
	fputs("</g>\n</svg>\n", fp);
	return ferror(fp) ? -1 : 0;
}
