/* vsx map's table. Where the trajectory keys come first (or are not
 * varied), the map is streamed: each thread computes a piece of
 * consecutive points, turns it into rows in a slot of a ring and, when
 * the piece is the next one to go out, writes it and every ready one
 * after it, so that the computing, the formatting and the writing
 * overlap and the memory is a few pieces whatever the grid. Otherwise
 * (each trajectory prepared once for a block of points) a block is
 * computed at once, then formatter threads turn chunks of its rows into
 * text while the calling thread writes the finished chunks in order;
 * .npy rows, mere copies, are made by the calling thread between its
 * writes. */
#include <math.h>
#include <pthread.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "vsx/mem.h"
#include "vsx/num.h"

#define CHUNK 8192 /* rows */
#define BLOCK ((size_t)1 << 19) /* points computed at once */
#define PIECE 4096 /* points a streamed piece */
#define MAX_THREADS 64
#define RING (2 * MAX_THREADS) /* chunks formatted ahead of the writer */

/* the values of one axis and their text with the separator after it,
 * each computed once */
typedef struct {
	char (*s)[VSX_NUM_BUF];
	unsigned char *len;
	double *v;
} axis_text;

typedef struct {
	char *buf; /* room for CHUNK rows, reused from chunk to chunk */
	size_t len;
	size_t ready; /* 1 + the chunk whose text buf holds, 0: free */
} slot;

typedef struct {
	const vsx_map *m;
	const axis_text *at;
	char sep;
	int npy; /* rows of little-endian doubles, not text */
	size_t nchunks, next, written;
	int nslots;
	slot s[RING];
	pthread_mutex_t mu;
	pthread_cond_t cv;
} pipeline;

static int axis_text_init(axis_text *at, const vsx_axis *a, char sep)
{
	at->s = calloc((size_t)a->n, sizeof at->s[0]); /* copied whole */
	at->len = malloc((size_t)a->n);
	at->v = malloc(sizeof at->v[0] * (size_t)a->n);
	if (!at->s || !at->len || !at->v)
		return -1;
	for (int i = 0; i < a->n; i++) {
		at->v[i] = vsx_axis_value(a, i);
		int n = vsx_fmt_double(at->s[i], at->v[i]);
		at->s[i][n] = sep;
		at->len[i] = (unsigned char)(n + 1);
	}
	return 0;
}

/* a block's rows from g0 on: what each takes, copied out of the map
 * and the axis texts (the compiler cannot know that the stores through
 * the output's char pointer leave those alone) */
typedef struct {
	int na, nv, n[VSX_MAP_MAX_AXES], idx[VSX_MAP_MAX_AXES];
	const double *v[VSX_MAP_MAX_AXES], *val[VSX_MAP_MAX_VALUES];
	const char (*s[VSX_MAP_MAX_AXES])[VSX_NUM_BUF];
	const unsigned char *len[VSX_MAP_MAX_AXES];
} row_src;

static void row_src_init(row_src *rs, const vsx_map *m, const axis_text *at, size_t g0)
{
	rs->na = m->naxes;
	rs->nv = m->nvalues;
	size_t rest = m->first + g0; /* the grid indexes, the last axis fastest */
	for (int a = rs->na - 1; a >= 0; a--) {
		rs->n[a] = m->axis[a].n;
		rs->idx[a] = (int)(rest % (size_t)rs->n[a]);
		rest /= (size_t)rs->n[a];
		rs->v[a] = at[a].v;
		rs->s[a] = (const char(*)[VSX_NUM_BUF])at[a].s;
		rs->len[a] = at[a].len;
	}
	for (int v = 0; v < rs->nv; v++)
		rs->val[v] = m->val[v];
}

static void row_src_next(row_src *rs)
{
	for (int a = rs->na - 1; a >= 0 && ++rs->idx[a] == rs->n[a]; a--)
		rs->idx[a] = 0;
}

/* rows g0 .. g1 - 1 as host doubles at o (npy_to_le makes them the
 * file's little-endian) */
static size_t binary_rows(const vsx_map *m, const axis_text *at, size_t g0, size_t g1, char *o)
{
	row_src rs;
	row_src_init(&rs, m, at, g0);
	char *start = o;
	for (size_t g = g0; g < g1; g++, row_src_next(&rs)) {
		for (int a = 0; a < rs.na; a++, o += 8)
			memcpy(o, &rs.v[a][rs.idx[a]], 8);
		for (int v = 0; v < rs.nv; v++, o += 8)
			memcpy(o, &rs.val[v][g], 8);
	}
	npy_to_le(start, (size_t)(g1 - g0) * (size_t)(rs.na + rs.nv));
	return (size_t)(o - start);
}

/* the texts of the axes before the last one, one after the other at
 * pre: their length */
static size_t prefix_text(const row_src *rs, char *pre)
{
	size_t n = 0;
	for (int a = 0; a + 1 < rs->na; a++) {
		memcpy(pre + n, rs->s[a][rs->idx[a]], VSX_NUM_BUF);
		n += rs->len[a][rs->idx[a]];
	}
	return n;
}

/* Texts are copied VSX_NUM_BUF bytes at a time (a fixed-size copy is a
 * few moves, not a call): the chunk's buffer has room past each row.
 * The axes before the last change only when the last one wraps: their
 * texts are put together then, and copied whole. */
static size_t text_rows(const vsx_map *m, const axis_text *at, char sep, size_t g0, size_t g1,
			char *o)
{
	row_src rs;
	row_src_init(&rs, m, at, g0);
	/* a value like the direct drive's repeats row after row: its text
	 * is kept */
	char *start = o, last_s[VSX_MAP_MAX_VALUES][VSX_NUM_BUF];
	char pre[VSX_MAP_MAX_AXES * VSX_NUM_BUF];
	double last[VSX_MAP_MAX_VALUES];
	int last_len[VSX_MAP_MAX_VALUES];
	memset(last_s, 0, sizeof last_s);
	memset(pre, 0, sizeof pre);
	for (int v = 0; v < rs.nv; v++)
		last[v] = NAN, last_len[v] = 0;
	int z = rs.na - 1, zi = rs.idx[z], zn = rs.n[z];
	const char(*zs)[VSX_NUM_BUF] = rs.s[z];
	const unsigned char *zl = rs.len[z];
	size_t plen = prefix_text(&rs, pre);
	for (size_t g = g0; g < g1; g++) {
		if (plen <= VSX_NUM_BUF)
			memcpy(o, pre, VSX_NUM_BUF);
		else
			memcpy(o, pre, plen);
		o += plen;
		memcpy(o, zs[zi], VSX_NUM_BUF);
		o += zl[zi];
		o += vsx_fmt_double(o, rs.val[0][g]);
		for (int v = 1; v < rs.nv; v++) {
			double x = rs.val[v][g];
			if (!(x == last[v])) {
				last[v] = x;
				last_len[v] = vsx_fmt_double(last_s[v], x);
			}
			*o++ = sep;
			memcpy(o, last_s[v], VSX_NUM_BUF);
			o += last_len[v];
		}
		*o++ = '\n';
		if (++zi == zn) { /* the last axis wraps: the next of the others */
			zi = 0;
			for (int a = z - 1; a >= 0 && ++rs.idx[a] == rs.n[a]; a--)
				rs.idx[a] = 0;
			plen = prefix_text(&rs, pre);
		}
	}
	return (size_t)(o - start);
}

/* rows g0 .. g1 - 1 of m at o: .npy's or text */
static size_t rows_of(const vsx_map *m, const axis_text *at, int npy, char sep, size_t g0,
		      size_t g1, char *o)
{
	return npy ? binary_rows(m, at, g0, g1, o) : text_rows(m, at, sep, g0, g1, o);
}

static size_t format_rows(const pipeline *p, size_t g0, size_t g1, char *o)
{
	return rows_of(p->m, p->at, p->npy, p->sep, g0, g1, o);
}

/* the room rows_of needs for n rows of m: the longest text row and a
 * copy's VSX_NUM_BUF bytes past it */
static size_t rows_room(const vsx_map *m, size_t n)
{
	size_t row_max = (size_t)(m->naxes + m->nvalues) * (VSX_NUM_BUF + 1) + 1;
	return row_max * n + VSX_NUM_BUF;
}

/* a formatter: takes the next chunk, waits for its slot to be written
 * out, fills it */
static void *formatter(void *arg)
{
	pipeline *p = arg;
	pthread_mutex_lock(&p->mu);
	while (p->next < p->nchunks) {
		size_t k = p->next++;
		slot *sl = &p->s[k % (size_t)p->nslots];
		while (k >= p->written + (size_t)p->nslots)
			pthread_cond_wait(&p->cv, &p->mu);
		pthread_mutex_unlock(&p->mu);
		size_t g0 = k * CHUNK, g1 = g0 + CHUNK < p->m->npoints ? g0 + CHUNK : p->m->npoints;
		size_t len = format_rows(p, g0, g1, sl->buf);
		pthread_mutex_lock(&p->mu);
		sl->len = len;
		sl->ready = k + 1;
		pthread_cond_broadcast(&p->cv);
	}
	pthread_mutex_unlock(&p->mu);
	return NULL;
}

static int write_rows(table *t, const vsx_map *m, const axis_text *at, int threads)
{
	pipeline p;
	memset(&p, 0, sizeof p);
	p.m = m;
	p.at = at;
	p.sep = t->csv ? ',' : '\t';
	p.npy = t->npy;
	p.nchunks = (m->npoints + CHUNK - 1) / CHUNK;
	if (p.npy) /* binary rows are copies, quicker made here than handed over */
		threads = 0;
	p.nslots = threads ? 2 * threads : 1;
	if ((size_t)p.nslots > p.nchunks)
		p.nslots = (int)p.nchunks;
	pthread_mutex_init(&p.mu, NULL);
	pthread_cond_init(&p.cv, NULL);
	int st = CLI_OK, nbuf = p.nslots;
	for (int k = 0; k < nbuf; k++)
		if (!(p.s[k].buf = malloc(rows_room(m, CHUNK)))) {
			st = cli_error("map: out of memory");
			goto out;
		}
	pthread_t tid[MAX_THREADS];
	int started = 0;
	for (; started < threads; started++)
		if (pthread_create(&tid[started], NULL, formatter, &p))
			break;
	if (!started) /* no thread: format here, one chunk at a time */
		p.nslots = 1;
	for (size_t k = 0; k < p.nchunks; k++) {
		slot *sl = &p.s[k % (size_t)p.nslots];
		if (!started) {
			size_t g0 = k * CHUNK, g1 = g0 + CHUNK < m->npoints ? g0 + CHUNK : m->npoints;
			sl->len = format_rows(&p, g0, g1, sl->buf);
			p.next = k + 1;
		} else {
			pthread_mutex_lock(&p.mu);
			while (sl->ready != k + 1)
				pthread_cond_wait(&p.cv, &p.mu);
			pthread_mutex_unlock(&p.mu);
		}
		table_write(t, sl->buf, sl->len);
		pthread_mutex_lock(&p.mu);
		sl->ready = 0;
		p.written = k + 1;
		pthread_cond_broadcast(&p.cv);
		pthread_mutex_unlock(&p.mu);
	}
	for (int k = 0; k < started; k++)
		pthread_join(tid[k], NULL);
out:
	for (int k = 0; k < nbuf; k++)
		free(p.s[k].buf);
	pthread_mutex_destroy(&p.mu);
	pthread_cond_destroy(&p.cv);
	return st;
}

/* the streamed table (see the top): piece k of the rows goes to slot
 * k % nslots once piece k - nslots has been written */
typedef struct {
	table *t;
	const axis_text *at;
	char sep;
	int npy;
	int fd; /* the table's file descriptor, -1: written through its stream */
	size_t first, npieces;
	size_t written; /* pieces written */
	int writing;    /* a thread is writing */
	int failed;     /* a write failed: the rest is not written */
	int nslots;
	slot s[RING];
	pthread_mutex_t mu;
	pthread_cond_t cv;
} stream;

static int put(const stream *s, const char *b, size_t n)
{
	if (s->fd < 0)
		return n && fwrite(b, 1, n, s->t->fp) != n ? -1 : 0;
	while (n) {
		ssize_t w = write(s->fd, b, n);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return -1;
		b += w;
		n -= (size_t)w;
	}
	return 0;
}

/* with mu held: the ready pieces in order, unless another thread is
 * writing (it writes them then) */
static void drain(stream *s)
{
	while (!s->writing && !s->failed && s->written < s->npieces) {
		slot *sl = &s->s[s->written % (size_t)s->nslots];
		if (sl->ready != s->written + 1)
			break;
		s->writing = 1;
		pthread_mutex_unlock(&s->mu);
		int bad = put(s, sl->buf, sl->len);
		pthread_mutex_lock(&s->mu);
		sl->ready = 0;
		s->written++;
		s->writing = 0;
		s->failed |= bad;
		pthread_cond_broadcast(&s->cv);
	}
}

/* a piece from the thread that computed it: its rows into its slot,
 * then out if it is the next one */
static int stream_sink(void *ctx, const vsx_map *piece, int thread)
{
	(void)thread;
	stream *s = ctx;
	size_t k = (piece->first - s->first) / PIECE;
	slot *sl = &s->s[k % (size_t)s->nslots];
	pthread_mutex_lock(&s->mu);
	while (k >= s->written + (size_t)s->nslots && !s->failed) {
		drain(s);
		if (k >= s->written + (size_t)s->nslots && !s->failed)
			pthread_cond_wait(&s->cv, &s->mu);
	}
	int failed = s->failed;
	pthread_mutex_unlock(&s->mu);
	if (failed)
		return 1;
	sl->len = rows_of(piece, s->at, s->npy, s->sep, 0, piece->npoints, sl->buf);
	pthread_mutex_lock(&s->mu);
	sl->ready = k + 1;
	drain(s);
	failed = s->failed;
	pthread_mutex_unlock(&s->mu);
	return failed;
}

/* the grid's points g0 .. g1 - 1 streamed to t */
static int stream_rows(table *t, const vsx_params *p, const vsx_axis *axes, int naxes,
		       const vsx_map_value *vals, int nv, size_t g0, size_t g1, const axis_text *at,
		       int threads)
{
	if (g1 <= g0) /* an empty shard */
		return CLI_OK;
	stream s;
	memset(&s, 0, sizeof s);
	s.t = t;
	s.at = at;
	s.sep = t->csv ? ',' : '\t';
	s.npy = t->npy;
	s.first = g0;
	s.npieces = (g1 - g0 + PIECE - 1) / PIECE;
	s.nslots = 2 * threads;
	if ((size_t)s.nslots > s.npieces)
		s.nslots = (int)s.npieces;
	/* what the table holds goes first; the rows then by write(2) */
	table_write(t, "", 0);
	if (fflush(t->fp))
		t->failed = 1;
	s.fd = fileno(t->fp);
	if (t->failed)
		return CLI_OK;
	vsx_map shape = { .naxes = naxes, .nvalues = nv };
	size_t room = rows_room(&shape, PIECE);
	char *bufs = malloc(room * (size_t)s.nslots); /* the slots' rows, one block */
	if (!bufs)
		return cli_error("map: out of memory");
	for (int k = 0; k < s.nslots; k++)
		s.s[k].buf = bufs + room * (size_t)k;
	int st = CLI_OK;
	pthread_mutex_init(&s.mu, NULL);
	pthread_cond_init(&s.cv, NULL);
	vsx_err e;
	if (vsx_map_stream(p, axes, naxes, vals, nv, g0, g1 - g0, PIECE, threads, stream_sink, &s,
			   &e) &&
	    !s.failed)
		st = cli_error("map: %s", e.msg);
	if (s.failed)
		t->failed = 1;
	free(bufs);
	pthread_mutex_destroy(&s.mu);
	pthread_cond_destroy(&s.cv);
	return st;
}

int map_shard_parse(const char *v, map_shard *sh)
{
	char *slash = strchr(v, '/');
	long k, n;
	char kbuf[32];
	if (!slash || (size_t)(slash - v) >= sizeof kbuf)
		return cli_error("map: --shard must be K/N (shard K of N, 1 <= K <= N), got '%s'", v);
	memcpy(kbuf, v, (size_t)(slash - v));
	kbuf[slash - v] = '\0';
	if (vsx_parse_int(kbuf, &k) || vsx_parse_int(slash + 1, &n) || n < 1 || n > MAP_SHARDS_MAX ||
	    k < 1 || k > n)
		return cli_error("map: --shard must be K/N with 1 <= K <= N <= %d, got '%s'",
				 MAP_SHARDS_MAX, v);
	sh->k = k;
	sh->n = n;
	return CLI_OK;
}

void map_shard_rows(const map_shard *sh, size_t total, size_t *first, size_t *end)
{
	/* floor(i total / n) without overflow: total = q n + r, r < n */
	size_t n = (size_t)sh->n, q = total / n, r = total % n;
	size_t i0 = (size_t)sh->k - 1, i1 = (size_t)sh->k;
	*first = i0 * q + i0 * r / n;
	*end = i1 * q + i1 * r / n;
}

int write_map(table *t, const vsx_params *p, const vsx_axis *axes, int naxes,
	      const vsx_metric *metrics, int nmetrics, int threads, const map_shard *sh)
{
	vsx_err e;
	vsx_map_value vals[VSX_MAP_MAX_VALUES] = { { VSX_MET_P_AVG, 0 }, { VSX_MET_P_DD, 0 } };
	int nv = 2;
	if (nmetrics > 0) {
		nv = nmetrics;
		for (int k = 0; k < nv; k++)
			vals[k] = (vsx_map_value){ metrics[k], 0 };
	}
	if (vsx_map_check(p, axes, naxes, &e))
		return cli_error("map: %s", e.msg);
	map_shard whole = { 1, 1 };
	size_t g0, g1;
	map_shard_rows(sh ? sh : &whole, vsx_map_total(axes, naxes), &g0, &g1);
	if (threads <= 0) {
		long cpus = sysconf(_SC_NPROCESSORS_ONLN);
		threads = cpus > 0 ? (int)cpus : 1;
	}
	if (threads > MAX_THREADS)
		threads = MAX_THREADS;
	axis_text at[VSX_MAP_MAX_AXES] = { { 0 } };
	int st = CLI_OK;
	for (int a = 0; a < naxes; a++)
		if (axis_text_init(&at[a], &axes[a], t->csv ? ',' : '\t')) {
			st = cli_error("map: out of memory");
			goto out;
		}
	const char *names[VSX_MAP_MAX_AXES + VSX_MAP_MAX_VALUES];
	for (int a = 0; a < naxes; a++)
		names[a] = axes[a].key->name;
	for (int v = 0; v < nv; v++)
		names[naxes + v] = vsx_metric_table[vals[v].metric].key;
	if (t->npy) { /* every shard a .npy file of its rows */
		char head[NPY_HEADER_MAX];
		size_t n = npy_header(head, sizeof head, names, naxes + nv, g1 - g0);
		if (!n) {
			st = cli_error("map: the .npy header is too long");
			goto out;
		}
		table_write(t, head, n);
	} else if (!sh || sh->k == 1) {
		table_header(t, names, naxes + nv);
	}
	if (vsx_map_traj_first(axes, naxes)) {
		st = stream_rows(t, p, axes, naxes, vals, nv, g0, g1, at, threads);
		goto out;
	}
	for (size_t b = g0; b < g1 && st == CLI_OK && !t->failed; b += BLOCK) {
		vsx_map m;
		size_t n = g1 - b < BLOCK ? g1 - b : BLOCK;
		if (vsx_map_run_block(&m, p, axes, naxes, vals, nv, b, n, threads, NULL, NULL, &e)) {
			st = cli_error("map: %s", e.msg);
			break;
		}
		st = write_rows(t, &m, at, threads);
		vsx_map_free(&m);
	}
out:
	for (int a = 0; a < naxes; a++) {
		free(at[a].s);
		free(at[a].len);
		free(at[a].v);
	}
	return st;
}
