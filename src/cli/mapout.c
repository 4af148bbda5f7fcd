/* vsx map's table: the rows are formatted in parallel, a chunk per
 * thread, and written in order. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "vsx/num.h"

#define CHUNK 16384 /* rows */
#define MAX_THREADS 64

/* formatted values of one axis, each computed once */
typedef struct {
	char (*s)[VSX_NUM_BUF];
	unsigned char *len;
} axis_text;

typedef struct {
	const vsx_map *m;
	const axis_text *at;
	char sep;
	size_t g0, g1;
	char *buf;
	size_t len;
} chunk;

static int axis_text_init(axis_text *at, const vsx_axis *a)
{
	at->s = malloc(sizeof at->s[0] * (size_t)a->n);
	at->len = malloc((size_t)a->n);
	if (!at->s || !at->len)
		return -1;
	for (int i = 0; i < a->n; i++)
		at->len[i] = (unsigned char)vsx_fmt_double(at->s[i], vsx_axis_value(a, i));
	return 0;
}

static void *format_chunk(void *arg)
{
	chunk *c = arg;
	const vsx_map *m = c->m;
	int na = m->naxes, idx[VSX_MAP_MAX_AXES];
	size_t row_max = (size_t)(na + 2) * (VSX_NUM_BUF + 1) + 1;
	c->buf = malloc(row_max * (c->g1 - c->g0));
	c->len = 0;
	if (!c->buf)
		return NULL;
	char *o = c->buf, dd[VSX_NUM_BUF];
	double last_dd = NAN;
	int dd_len = 0;
	for (size_t g = c->g0; g < c->g1; g++) {
		size_t rest = g;
		for (int a = na - 1; a >= 0; a--) {
			idx[a] = (int)(rest % (size_t)m->axis[a].n);
			rest /= (size_t)m->axis[a].n;
		}
		for (int a = 0; a < na; a++) {
			memcpy(o, c->at[a].s[idx[a]], c->at[a].len[idx[a]]);
			o += c->at[a].len[idx[a]];
			*o++ = c->sep;
		}
		o += vsx_fmt_double(o, m->p_avg[g]);
		*o++ = c->sep;
		if (!(m->p_dd[g] == last_dd)) {
			last_dd = m->p_dd[g];
			dd_len = vsx_fmt_double(dd, last_dd);
		}
		memcpy(o, dd, (size_t)dd_len);
		o += dd_len;
		*o++ = '\n';
	}
	c->len = (size_t)(o - c->buf);
	return NULL;
}

static int write_rows(table *t, const vsx_map *m, const axis_text *at, int threads)
{
	chunk c[MAX_THREADS];
	pthread_t tid[MAX_THREADS];
	int st = CLI_OK;
	for (size_t g = 0; g < m->npoints && st == CLI_OK;) {
		int n = 0;
		for (; n < threads && g < m->npoints; n++, g += CHUNK) {
			c[n] = (chunk){ m, at, t->csv ? ',' : '\t', g,
					g + CHUNK < m->npoints ? g + CHUNK : m->npoints, NULL, 0 };
		}
		int started[MAX_THREADS] = { 0 };
		for (int k = 1; k < n; k++)
			started[k] = pthread_create(&tid[k], NULL, format_chunk, &c[k]) == 0;
		format_chunk(&c[0]);
		for (int k = 1; k < n; k++) {
			if (started[k])
				pthread_join(tid[k], NULL);
			else
				format_chunk(&c[k]);
		}
		for (int k = 0; k < n; k++) {
			if (!c[k].buf)
				st = cli_error("map: out of memory");
			else if (st == CLI_OK)
				table_write(t, c[k].buf, c[k].len);
			free(c[k].buf);
		}
	}
	return st;
}

int write_map(table *t, const vsx_params *p, const vsx_axis *axes, int naxes, int threads)
{
	vsx_map m;
	vsx_err e;
	if (vsx_map_run(&m, p, axes, naxes, threads, NULL, NULL, &e))
		return cli_error("map: %s", e.msg);
	if (threads <= 0) {
		long cpus = sysconf(_SC_NPROCESSORS_ONLN);
		threads = cpus > 0 ? (int)cpus : 1;
	}
	if (threads > MAX_THREADS)
		threads = MAX_THREADS;
	axis_text at[VSX_MAP_MAX_AXES] = { { 0 } };
	int st = CLI_OK;
	for (int a = 0; a < naxes; a++)
		if (axis_text_init(&at[a], &axes[a])) {
			st = cli_error("map: out of memory");
			goto out;
		}
	for (int a = 0; a < naxes; a++)
		table_str(t, axes[a].key->name);
	table_str(t, "p_avg_w");
	table_str(t, "p_dd_w");
	table_end_row(t);
	st = write_rows(t, &m, at, threads);
out:
	for (int a = 0; a < naxes; a++) {
		free(at[a].s);
		free(at[a].len);
	}
	vsx_map_free(&m);
	return st;
}
