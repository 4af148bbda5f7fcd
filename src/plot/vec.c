/* The drawing a grid records for SVG (vsx_grid_record): paths and
 * placed text in cell units, from the plots' data rather than from the
 * cells that show them on a terminal. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vsx/canvas.h"
#include "internal.h"

#define VEC_MAX 1000000 /* items per grid, points per path */

int vsx_grid_record(vsx_grid *g)
{
	if (!g)
		return -1;
	if (!g->vec)
		g->vec = calloc(1, sizeof *g->vec);
	return g->vec ? 0 : -1;
}

void vec_free(vsx_vec *v)
{
	if (!v)
		return;
	for (int i = 0; i < v->n; i++)
		free(v->it[i].xy);
	free(v->it);
	free(v);
}

static vec_item *new_item(vsx_grid *g, int kind)
{
	vsx_vec *v = g ? g->vec : NULL;
	if (!v || v->n >= VEC_MAX)
		return NULL;
	vec_item *items = pl_grow(v->it, &v->cap, v->n, sizeof *items, 64);
	if (!items)
		return NULL;
	v->it = items;
	vec_item *it = &v->it[v->n++];
	memset(it, 0, sizeof *it);
	it->kind = kind;
	return it;
}

static void push(vec_pb *b, double x, double y)
{
	if (b->n >= VEC_MAX)
		return;
	double *xy = pl_grow(b->xy, &b->cap, b->n, 2 * sizeof *xy, 64); /* points of 2 */
	if (!xy)
		return;
	b->xy = xy;
	b->xy[2 * b->n] = x;
	b->xy[2 * b->n + 1] = y;
	b->n++;
}

void vec_move(vec_pb *b, double x, double y)
{
	if (b->n > 0)
		push(b, NAN, NAN);
	push(b, x, y);
	b->pen = 1;
}

void vec_line(vec_pb *b, double x, double y)
{
	if (!b->pen) {
		vec_move(b, x, y);
		return;
	}
	const double *last = &b->xy[2 * (b->n - 1)];
	if (last[0] != x || last[1] != y)
		push(b, x, y);
}

void vec_path(vsx_grid *g, vec_pb *b, int color, int style)
{
	vec_item *it = b->n > 0 ? new_item(g, VEC_PATH) : NULL;
	if (it) {
		it->xy = b->xy;
		it->n = b->n;
		it->color = color;
		it->style = style;
	} else {
		free(b->xy);
	}
	memset(b, 0, sizeof *b);
}

void vec_text(vsx_grid *g, double x, double y, int anchor, const char *s, int color,
	      unsigned attr, int style)
{
	vec_item *it = s && *s ? new_item(g, VEC_TEXT) : NULL;
	if (!it)
		return;
	it->x = x;
	it->y = y;
	it->anchor = anchor;
	it->color = color;
	it->attr = attr;
	it->style = style;
	size_t n = strlen(s);
	if (n >= sizeof it->text)
		n = sizeof it->text - 1;
	memcpy(it->text, s, n);
	it->text[n] = '\0';
}
