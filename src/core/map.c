#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "vsx/drive.h"
#include "vsx/map.h"
#include "vsx/mem.h"
#include "vsx/num.h"
#include "vsx/suggest.h"
#include "vsx/power.h"
#include "vsx/traj.h"

#define MAX_THREADS 64

int vsx_axis_fields(const char *spec, char *buf, size_t len, char **f, int max)
{
	int nf = 0;
	if (strlen(spec) >= len)
		return -1;
	strcpy(buf, spec);
	for (char *s = buf; nf <= max;) {
		f[nf++] = s;
		char *c = strchr(s, ':');
		if (!c)
			break;
		*c = '\0';
		s = c + 1;
	}
	return nf;
}

int vsx_axis_key(const char *name, const char *who, const vsx_param_info **pi, vsx_err *e)
{
	char hint[VSX_SUGGEST_BUF], list[256];
	size_t n = 0;
	if (!(*pi = vsx_param_find(name)))
		return vsx_err_set(e, VSX_EUNKNOWN, "%sunknown key '%s'%s", who, name,
				   vsx_param_suggest(name, VSX_PF_MAPPABLE, hint, sizeof hint));
	if ((*pi)->flags & VSX_PF_MAPPABLE)
		return VSX_OK;
	list[0] = '\0';
	for (size_t i = 0; i < vsx_param_count && n < sizeof list; i++)
		if (vsx_param_table[i].flags & VSX_PF_MAPPABLE)
			n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", n ? ", " : "",
					      vsx_param_table[i].name);
	return vsx_err_set(e, VSX_EINVAL, "%s%s cannot be varied (%s can)", who, name, list);
}

int vsx_axis_parse(const char *spec, vsx_axis *a, vsx_err *e)
{
	char buf[256], *f[5];
	int nf = vsx_axis_fields(spec, buf, sizeof buf, f, 4), st;
	if (nf < 0)
		return vsx_err_set(e, VSX_EINVAL, "grid spec too long: '%.40s...'", spec);
	if (nf != 4)
		return vsx_err_set(e, VSX_EINVAL, "grid must be KEY:FROM:TO:N, got '%s'", spec);
	if ((st = vsx_axis_key(f[0], "grid: ", &a->key, e)))
		return st;
	long n;
	if (vsx_parse_double(f[1], &a->from) || vsx_parse_double(f[2], &a->to))
		return vsx_err_set(e, VSX_EINVAL, "grid %s: FROM and TO must be finite numbers, got '%s'",
				   f[0], spec);
	if (vsx_parse_int(f[3], &n) || n < 1)
		return vsx_err_set(e, VSX_EINVAL, "grid %s: N must be a whole number >= 1, got '%s'",
				   f[0], f[3]);
	if (n > VSX_AXIS_MAX_N)
		return vsx_err_set(e, VSX_ELIMIT, "grid %s: N = %ld exceeds the limit of %d points per axis",
				   f[0], n, VSX_AXIS_MAX_N);
	if (n == 1 && a->from != a->to)
		return vsx_err_set(e, VSX_EINVAL, "grid %s: N = 1 needs FROM = TO", f[0]);
	a->n = (int)n;
	return VSX_OK;
}

/* decimal places of x if it is a decimal of at most 12 significant
 * digits, else -1 */
static int decimals(double x)
{
	for (int d = 0; d <= 12; d++) {
		double s = x * pow(10, d);
		if (fabs(s) >= 1e12)
			break;
		if (fabs(s - round(s)) <= 1e-6)
			return d;
	}
	return -1;
}

double vsx_axis_value(const vsx_axis *a, int i)
{
	if (a->n <= 1 || i == 0)
		return a->from;
	if (i == a->n - 1)
		return a->to;
	double step = (a->to - a->from) / (a->n - 1);
	double v = a->from + (a->to - a->from) * i / (a->n - 1);
	/* a grid of short decimals (0.1 to 3.5 by 0.1) gives them exactly,
	 * not 0.8999999999999999 */
	int d1 = decimals(a->from), d2 = decimals(step);
	if (d1 >= 0 && d2 >= 0) {
		double p = pow(10, d1 > d2 ? d1 : d2), r = round(v * p) / p;
		/* never outside FROM..TO (FROM = TO: every point is FROM) */
		if (fabs(r - v) <= 1e-12 * fmax(fabs(v), fabs(step)) &&
		    r >= fmin(a->from, a->to) && r <= fmax(a->from, a->to))
			v = r;
	}
	return v;
}

size_t vsx_map_total(const vsx_axis *axes, int naxes)
{
	size_t total = 1;
	for (int i = 0; i < naxes; i++)
		total *= (size_t)axes[i].n;
	return total;
}

int vsx_map_check(const vsx_params *base, const vsx_axis *axes, int naxes, vsx_err *e)
{
	if (naxes < 1 || naxes > VSX_MAP_MAX_AXES)
		return vsx_err_set(e, VSX_EINVAL, "a map needs one to %d axes", VSX_MAP_MAX_AXES);
	double total = 1;
	for (int i = 0; i < naxes; i++) {
		const vsx_param_info *pi = axes[i].key;
		for (int j = 0; j < i; j++)
			if (axes[j].key == pi)
				return vsx_err_set(e, VSX_EINVAL, "grid: %s given twice", pi->name);
		char why[64];
		if (vsx_param_unused_why(base, pi, why, sizeof why))
			return vsx_err_set(e, VSX_EINVAL, "grid: %s has no effect %s", pi->name, why);
		vsx_params tmp = *base;
		vsx_err ve;
		if (vsx_param_set_double(&tmp, pi, axes[i].from, &ve) ||
		    vsx_param_set_double(&tmp, pi, axes[i].to, &ve))
			return vsx_err_set(e, VSX_ERANGE, "grid: %s", ve.msg);
		total *= axes[i].n;
	}
	if (total > VSX_MAP_MAX_TOTAL)
		return vsx_err_set(e, VSX_ELIMIT, "grid of %.0f points exceeds the limit of %.0f points",
				   total, VSX_MAP_MAX_TOTAL);
	return VSX_OK;
}

size_t vsx_map_index(const vsx_map *m, const int *idx)
{
	size_t k = 0;
	for (int a = 0; a < m->naxes; a++)
		k = k * (size_t)m->axis[a].n + (size_t)idx[a];
	return k;
}

static int is_traj_key(const vsx_param_info *pi)
{
	return !strcmp(pi->name, "freq_hz") || !strcmp(pi->name, "amp_deg");
}

/* a run: the points of the block that differ only in the axes after
 * the last trajectory axis (all stiffness), at prefix index o */
typedef struct {
	size_t combo, o; /* its trajectory combination, its index over axes 0 .. last */
	size_t s0, s1;   /* its points: o * suffix + s0 .. o * suffix + s1 - 1 */
} map_run;

typedef struct {
	vsx_map *m; /* the block; streamed: the grid's axes and values, no points */
	const vsx_params *base;
	vsx_traj *shape;            /* the largest amplitude's trajectory */
	const vsx_traj *fixed_traj; /* non-sine trajectories: shared */
	int tax[VSX_MAP_MAX_AXES], ntax; /* trajectory axes */
	int last;      /* the last trajectory axis, -1: none */
	size_t suffix; /* the points of axes last + 1 ... */
	map_run *runs; /* the block's, by trajectory combination */
	size_t *start; /* start[r]: the points of the runs before r */
	size_t nruns, chunk, ntasks;
	double *values[VSX_MAP_MAX_AXES]; /* vsx_axis_value of every index */
	atomic_size_t next, done;
	atomic_int cancel;
	int single[VSX_MAP_MAX_VALUES], nsingle; /* the values not batched */
	int need_drive;     /* a value of the drive at each point */
	int need_dd_drive;  /* a drive value of the direct drive */
	int dd_per_point;   /* the direct drive varies with a stiffness axis (gear_ratio) */
	int peaks;          /* a peak is asked for */
	int drive_many;     /* the springs' drive means by the batch */
	vsx_drive drive;    /* without dd_per_point, every point's */
	vsx_map_sink sink;  /* streamed: where the pieces go */
	void *ctx;
} job;

/* points whose p_avg is computed together (vsx_power_avg_many) */
#define BATCH 64

typedef struct {
	job *j;
	int index;           /* 0: the calling thread */
	vsx_map *m;          /* the points it fills: the block, or its piece */
	const map_run *runs; /* m's runs, start and nruns as in job */
	const size_t *start;
	size_t nruns;
	vsx_map piece;       /* streamed: its points, runs and start its own */
	map_run *own_runs;
	size_t *own_start;
	vsx_power *w;
	double *scratch;
	vsx_power_model pm[BATCH]; /* of the points waiting for their p_avg */
	vsx_drive dr[BATCH];       /* their drives, with drive_many and dd_per_point */
	vsx_drive_result r[BATCH]; /* flush's */
	size_t pk;                 /* the first one's index in val */
	int npm;
	vsx_traj *traj;
	size_t current;    /* the combination prepared; SIZE_MAX: none */
	double pdd;        /* of the current combination */
	vsx_drive_result dd; /* of the current combination */
} worker;

/* idx[a0 .. a1 - 1] of flat, the index over those axes (the last fastest) */
static void index_of(const vsx_map *m, int a0, int a1, size_t flat, int *idx)
{
	for (int a = a1 - 1; a >= a0; a--) {
		idx[a] = (int)(flat % (size_t)m->axis[a].n);
		flat /= (size_t)m->axis[a].n;
	}
}

static size_t combo_of(const job *j, const int *idx)
{
	size_t c = 0;
	for (int k = 0; k < j->ntax; k++)
		c = c * (size_t)j->m->axis[j->tax[k]].n + (size_t)idx[j->tax[k]];
	return c;
}

static int by_combo(const void *a, const void *b)
{
	const map_run *x = a, *y = b;
	if (x->combo != y->combo)
		return x->combo < y->combo ? -1 : 1;
	return (x->o > y->o) - (x->o < y->o);
}

/* the most runs count points from anywhere in the grid make */
static size_t runs_max(const job *j, size_t count)
{
	return (count - 1) / j->suffix + 2;
}

/* m's runs in the order of their trajectory combinations, so that each
 * combination is prepared once a task; runs and start (one more) have
 * room for runs_max(m->npoints) */
static size_t make_runs(const job *j, const vsx_map *m, map_run *runs, size_t *start)
{
	size_t g1 = m->first + m->npoints - 1, o0 = m->first / j->suffix, o1 = g1 / j->suffix;
	size_t nruns = o1 - o0 + 1;
	int idx[VSX_MAP_MAX_AXES];
	for (size_t o = o0; o <= o1; o++) {
		index_of(m, 0, j->last + 1, o, idx);
		runs[o - o0] = (map_run){ combo_of(j, idx), o, o == o0 ? m->first % j->suffix : 0,
					  o == o1 ? g1 % j->suffix + 1 : j->suffix };
	}
	if (j->ntax)
		qsort(runs, nruns, sizeof runs[0], by_combo);
	start[0] = 0;
	for (size_t r = 0; r < nruns; r++)
		start[r + 1] = start[r] + runs[r].s1 - runs[r].s0;
	return nruns;
}

/* how a batch of points has a value: p_avg computed for all at once,
 * the direct drive's power the trajectory's; 0: point by point */
enum { BATCH_AVG = 1, BATCH_DD };

static int batched(const vsx_map_value *v)
{
	vsx_metric k = v->metric;
	if (vsx_metric_table[k].drive)
		return 0;
	if (k == VSX_MET_P_AVG)
		return v->direct ? BATCH_DD : BATCH_AVG;
	return k == VSX_MET_P_DD ? BATCH_DD : 0;
}

/* a value of the springs' drive, from their vsx_drive_result */
static int springs_drive(const vsx_map_value *v)
{
	vsx_metric k = v->metric;
	return vsx_metric_table[k].drive && !v->direct && vsx_metric_table[k].stiff;
}

/* one value at one point but the batch's: the drive's from r (the
 * springs) or wk->dd (the direct drive), the peak from the power module */
static double value_at(const worker *wk, const vsx_map_value *v, const vsx_power_model *pm,
		       const vsx_drive_result *r)
{
	vsx_metric k = v->metric;
	if (vsx_metric_table[k].drive) {
		if (v->direct || !vsx_metric_table[k].stiff)
			return vsx_metric_get(k == VSX_MET_P_DD_ELEC ? VSX_MET_P_ELEC : k, NULL, &wk->dd);
		return vsx_metric_get(k, NULL, r);
	}
	if (v->direct)
		return NAN; /* the direct drive's peak power: not kept */
	vsx_power_result pr;
	vsx_power_eval(wk->w, pm, wk->scratch, &pr);
	return pr.p_peak;
}

/* the work that depends only on the trajectory of p */
static void prepare(worker *wk, const vsx_params *p, size_t combo)
{
	const vsx_traj *tr = wk->j->fixed_traj;
	if (!tr) {
		vsx_traj_init(wk->traj, p, NULL); /* sine: cannot fail */
		tr = wk->traj;
	}
	double G = p->gravity ? p->m_o * p->g * p->l : 0;
	vsx_power_prepare(wk->w, tr, p->freq_hz, p->I_o, G);
	wk->pdd = vsx_power_dd(wk->w);
	wk->current = combo;
}

/* the drive means of the points waiting, each run of one drive
 * together */
static void flush_drive(worker *wk)
{
	vsx_map *m = wk->m;
	if (!wk->j->dd_per_point)
		vsx_drive_eval_means_many(wk->w, wk->pm, wk->npm, &wk->j->drive, wk->scratch,
					  wk->r);
	else
		for (int i0 = 0, i1; i0 < wk->npm; i0 = i1) {
			for (i1 = i0 + 1;
			     i1 < wk->npm && !memcmp(&wk->dr[i1], &wk->dr[i0], sizeof wk->dr[0]);
			     i1++)
				;
			vsx_drive_eval_means_many(wk->w, wk->pm + i0, i1 - i0, &wk->dr[i0],
						  wk->scratch, wk->r + i0);
		}
	for (int v = 0; v < m->nvalues; v++)
		if (springs_drive(&m->value[v]))
			for (int i = 0; i < wk->npm; i++)
				m->val[v][wk->pk + (size_t)i] =
					vsx_metric_get(m->value[v].metric, NULL, &wk->r[i]);
}

/* the batch's values of the points waiting into their columns */
static void flush(worker *wk)
{
	vsx_map *m = wk->m;
	double *first = NULL;
	if (wk->j->drive_many && wk->npm)
		flush_drive(wk);
	for (int v = 0; v < m->nvalues && wk->npm; v++) {
		double *col = m->val[v] + wk->pk;
		int b = batched(&m->value[v]);
		if (b == BATCH_DD)
			for (int i = 0; i < wk->npm; i++)
				col[i] = wk->pdd;
		else if (b && first)
			memcpy(col, first, sizeof(double) * (size_t)wk->npm);
		else if (b)
			vsx_power_avg_many(wk->w, wk->pm, wk->npm, wk->scratch, first = col);
	}
	wk->npm = 0;
}

/* grid point idx into val[][k], its p_avg by the batch; p holds the
 * point's values already in the axes before from; fresh: the direct
 * drive is computed anew */
static void run_point(worker *wk, vsx_params *p, const int *idx, int from, size_t k, int fresh)
{
	job *j = wk->j;
	vsx_map *m = wk->m;
	for (int a = from; a < m->naxes; a++)
		vsx_param_put_double(p, m->axis[a].key, j->values[a][idx[a]]);
	size_t combo = from <= j->last || wk->current == SIZE_MAX ? combo_of(j, idx) : wk->current;
	if (combo != wk->current || wk->npm == BATCH || (wk->npm && wk->pk + (size_t)wk->npm != k))
		flush(wk);
	if (combo != wk->current) {
		prepare(wk, p, combo);
		fresh = 1;
	}
	if (!wk->npm)
		wk->pk = k;
	vsx_power_model *pm = &wk->pm[wk->npm++];
	vsx_power_model_from_params(p, pm);
	vsx_drive dr;
	vsx_drive_result r;
	if ((j->need_drive && !j->drive_many) || j->need_dd_drive || j->dd_per_point)
		vsx_drive_from_params(p, &dr);
	void (*eval)(const vsx_power *, const vsx_power_model *, const vsx_drive *, double *,
		     vsx_drive_result *) = j->peaks ? vsx_drive_eval_model : vsx_drive_eval_means;
	if (j->drive_many) {
		if (j->dd_per_point)
			wk->dr[wk->npm - 1] = dr;
	} else if (j->need_drive)
		eval(wk->w, pm, &dr, wk->scratch, &r);
	if (j->need_dd_drive && (fresh || j->dd_per_point)) {
		vsx_power_model dm;
		vsx_drive_direct(pm, &dm);
		eval(wk->w, &dm, &dr, wk->scratch, &wk->dd);
		wk->dd.p_dd_elec = wk->dd.p_elec;
	}
	for (int i = 0; i < j->nsingle; i++) {
		int v = j->single[i];
		if (!(j->drive_many && springs_drive(&m->value[v])))
			m->val[v][k] = value_at(wk, &m->value[v], pm, &r);
	}
}

/* the points p0 .. p1 - 1 of wk->m's runs in their order */
static void run_range(worker *wk, size_t p0, size_t p1)
{
	job *j = wk->j;
	vsx_map *m = wk->m;
	size_t lo = 0, hi = wk->nruns; /* the run of p0: start[lo] <= p0 < start[lo + 1] */
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		*(wk->start[mid] <= p0 ? &lo : &hi) = mid;
	}
	int idx[VSX_MAP_MAX_AXES];
	vsx_params p = *j->base;
	for (size_t r = lo, pos = p0; pos < p1; r++) {
		const map_run *ru = &wk->runs[r];
		size_t s = ru->s0 + (pos - wk->start[r]);
		size_t s1 = ru->s0 + ((p1 < wk->start[r + 1] ? p1 : wk->start[r + 1]) - wk->start[r]);
		index_of(m, 0, j->last + 1, ru->o, idx);
		index_of(m, j->last + 1, m->naxes, s, idx);
		for (size_t s_at = s; s < s1; s++, pos++) {
			int a = 0;
			if (s > s_at) /* the next point: an odometer, the last axis fastest */
				for (a = m->naxes - 1; a > j->last && ++idx[a] == m->axis[a].n; a--)
					idx[a] = 0;
			run_point(wk, &p, idx, a, ru->o * j->suffix + s - m->first, pos == p0);
		}
	}
	flush(wk);
}

/* a block's task: its points task * chunk ... in the runs' order */
static void run_task(worker *wk, size_t task)
{
	size_t p0 = task * wk->j->chunk, n = wk->m->npoints;
	run_range(wk, p0, p0 + wk->j->chunk < n ? p0 + wk->j->chunk : n);
}

/* a streamed task: the grid's points first + task * chunk ... into the
 * worker's piece, handed to the sink; non-zero: the sink's stop */
static int stream_task(worker *wk, size_t task)
{
	job *j = wk->j;
	vsx_map *pc = &wk->piece;
	size_t rest = j->m->npoints - task * j->chunk;
	pc->first = j->m->first + task * j->chunk;
	pc->npoints = rest < j->chunk ? rest : j->chunk;
	wk->nruns = make_runs(j, pc, wk->own_runs, wk->own_start);
	run_range(wk, 0, pc->npoints);
	return j->sink(j->ctx, pc, wk->index);
}

/* a thread's share of the tasks; progress: the calling thread's report */
static void work_loop(worker *wk, vsx_map_progress progress, void *ctx)
{
	job *j = wk->j;
	for (;;) {
		if (atomic_load(&j->cancel))
			break;
		size_t t = atomic_fetch_add(&j->next, 1);
		if (t >= j->ntasks)
			break;
		if (j->sink) {
			if (stream_task(wk, t))
				atomic_store(&j->cancel, 1);
			continue;
		}
		run_task(wk, t);
		atomic_fetch_add(&j->done, 1);
		if (progress && progress(ctx, atomic_load(&j->done) * j->m->npoints / j->ntasks,
					 j->m->npoints))
			atomic_store(&j->cancel, 1);
	}
}

static void *work(void *arg)
{
	work_loop(arg, NULL, NULL);
	return NULL;
}

void vsx_map_free(vsx_map *m)
{
	for (int v = 0; v < m->nvalues; v++) {
		vsx_mem_free_large(m->val[v]);
		m->val[v] = NULL;
	}
	m->p_avg = m->p_dd = NULL;
}

int vsx_map_run(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		int nthreads, vsx_map_progress progress, void *ctx, vsx_err *e)
{
	return vsx_map_run_metric(m, base, axes, naxes, VSX_MET_P_AVG, nthreads, progress, ctx, e);
}

int vsx_map_run_metric(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		       vsx_metric metric, int nthreads, vsx_map_progress progress, void *ctx,
		       vsx_err *e)
{
	vsx_map_value v[2] = { { metric, 0 }, { metric, 1 } };
	return vsx_map_run_values(m, base, axes, naxes, v, 2, nthreads, progress, ctx, e);
}

int vsx_map_run_values(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		       const vsx_map_value *values, int nvalues, int nthreads,
		       vsx_map_progress progress, void *ctx, vsx_err *e)
{
	int st = vsx_map_check(base, axes, naxes, e);
	if (st)
		return st;
	return vsx_map_run_block(m, base, axes, naxes, values, nvalues, 0, vsx_map_total(axes, naxes),
				 nthreads, progress, ctx, e);
}

/* m's header for the points first .. first + count - 1, no values yet */
static int map_head(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		    const vsx_map_value *values, int nvalues, size_t first, size_t count,
		    vsx_err *e)
{
	memset(m, 0, sizeof *m);
	int st = vsx_map_check(base, axes, naxes, e);
	if (st)
		return st;
	if (nvalues < 1 || nvalues > VSX_MAP_MAX_VALUES)
		return vsx_err_set(e, VSX_EINVAL, "a map holds 1 to %d values", VSX_MAP_MAX_VALUES);
	size_t total = vsx_map_total(axes, naxes);
	if (count < 1 || first > total || count > total - first)
		return vsx_err_set(e, VSX_EINVAL, "points %zu to %zu are not in a grid of %zu", first,
				   first + count, total);
	m->nvalues = nvalues;
	memcpy(m->value, values, sizeof values[0] * (size_t)nvalues);
	m->naxes = naxes;
	m->total = total;
	m->first = first;
	m->npoints = count;
	for (int i = 0; i < naxes; i++)
		m->axis[i] = axes[i];
	return VSX_OK;
}

static int threads_of(int nthreads)
{
	if (nthreads <= 0) {
		long c = sysconf(_SC_NPROCESSORS_ONLN);
		nthreads = c > 0 ? (int)c : 1;
	}
	return nthreads > MAX_THREADS ? MAX_THREADS : nthreads;
}

static void job_free(job *j, worker *wk, int nthreads)
{
	if (wk)
		for (int t = 0; t < nthreads; t++) {
			vsx_power_free(wk[t].w);
			free(wk[t].scratch);
			free(wk[t].traj);
			free(wk[t].own_runs);
			free(wk[t].own_start);
			for (int v = 0; v < wk[t].piece.nvalues; v++)
				free(wk[t].piece.val[v]);
		}
	free(wk);
	free(j->shape);
	free(j->runs);
	free(j->start);
	for (int i = 0; i < VSX_MAP_MAX_AXES; i++)
		free(j->values[i]);
}

/* everything but the points: what the values need, the axes' values,
 * the trajectory and its sampling, a workspace a thread (streamed: and
 * a piece of chunk points with its runs) */
static int job_init(job *j, vsx_map *m, const vsx_params *base, int nthreads, size_t chunk,
		    vsx_map_sink sink, void *ctx, worker **wkp, vsx_err *e)
{
	memset(j, 0, sizeof *j);
	j->m = m;
	j->sink = sink;
	j->ctx = ctx;
	j->base = base;
	j->chunk = chunk;
	for (int v = 0; v < m->nvalues; v++) {
		const vsx_metric_info *mi = &vsx_metric_table[m->value[v].metric];
		if (mi->drive && mi->stiff && !m->value[v].direct)
			j->need_drive = 1;
		if (mi->drive && (m->value[v].direct || !mi->stiff))
			j->need_dd_drive = 1;
		if (mi->drive && vsx_metric_peak(m->value[v].metric))
			j->peaks = 1;
		if (!batched(&m->value[v]))
			j->single[j->nsingle++] = v;
	}
	/* without peaks the springs' drive waits for the batch too */
	j->drive_many = j->need_drive && !j->peaks;
	j->last = -1;
	j->suffix = 1;
	for (int i = 0; i < m->naxes; i++) {
		if (!strcmp(m->axis[i].key->name, "gear_ratio"))
			j->dd_per_point = 1;
		if (is_traj_key(m->axis[i].key)) {
			j->tax[j->ntax++] = i;
			j->last = i;
		}
	}
	for (int i = j->last + 1; i < m->naxes; i++)
		j->suffix *= (size_t)m->axis[i].n;
	vsx_drive_from_params(base, &j->drive);
	j->ntasks = (m->npoints + chunk - 1) / chunk;
	worker *wk = *wkp = calloc((size_t)nthreads, sizeof *wk);
	if (!(j->shape = malloc(sizeof *j->shape)) || !wk)
		return vsx_err_set(e, VSX_ENOMEM, "out of memory for a grid of %zu points", m->npoints);
	for (int i = 0; i < m->naxes; i++) {
		if (!(j->values[i] = malloc(sizeof(double) * (size_t)m->axis[i].n)))
			return vsx_err_set(e, VSX_ENOMEM, "out of memory");
		for (int k = 0; k < m->axis[i].n; k++)
			j->values[i][k] = vsx_axis_value(&m->axis[i], k);
	}
	/* the trajectory and the sampling it needs: for sine the largest
	 * amplitude of the grid needs the most samples */
	vsx_params big = *base;
	for (int i = 0; i < m->naxes; i++)
		if (!strcmp(m->axis[i].key->name, "amp_deg"))
			big.amp_deg = fmax(m->axis[i].from, m->axis[i].to);
	int st = vsx_traj_init(j->shape, &big, e);
	if (st)
		return st;
	if (base->trajectory != VSX_TRAJ_SINE)
		j->fixed_traj = j->shape;
	int n = vsx_power_size(j->shape);
	for (int t = 0; t < nthreads; t++) {
		worker *w = &wk[t];
		w->j = j;
		w->index = t;
		w->m = m;
		w->current = SIZE_MAX;
		w->w = vsx_power_alloc(n); /* FFTW plans: made before the threads run */
		w->scratch = w->w ? malloc(sizeof(double) * (size_t)vsx_metric_scratch_len(w->w)) : NULL;
		w->traj = malloc(sizeof(vsx_traj));
		if (!w->w || !w->scratch || !w->traj)
			return vsx_err_set(e, VSX_ENOMEM, "out of memory");
		if (!j->sink)
			continue;
		size_t nr = runs_max(j, chunk);
		w->piece = *m;
		w->m = &w->piece;
		w->runs = w->own_runs = malloc(sizeof w->own_runs[0] * nr);
		w->start = w->own_start = malloc(sizeof w->own_start[0] * (nr + 1));
		int got = w->own_runs && w->own_start;
		for (int v = 0; v < m->nvalues; v++)
			got &= (w->piece.val[v] = malloc(sizeof(double) * chunk)) != NULL;
		if (!got)
			return vsx_err_set(e, VSX_ENOMEM, "out of memory");
		w->piece.p_avg = w->piece.val[0];
		w->piece.p_dd = m->nvalues > 1 ? w->piece.val[1] : NULL;
	}
	return VSX_OK;
}

/* the tasks on nthreads threads, the calling thread one of them */
static int job_run(job *j, worker *wk, int nthreads, vsx_map_progress progress, void *ctx)
{
	pthread_t tid[MAX_THREADS];
	int started = 0;
	for (int t = 1; t < nthreads; t++) {
		if (pthread_create(&tid[t], NULL, work, &wk[t]))
			break;
		started = t;
	}
	work_loop(&wk[0], progress, ctx);
	for (int t = 1; t <= started; t++)
		pthread_join(tid[t], NULL);
	return atomic_load(&j->cancel) ? -1 : 0;
}

int vsx_map_run_block(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		      const vsx_map_value *values, int nvalues, size_t first, size_t count,
		      int nthreads, vsx_map_progress progress, void *ctx, vsx_err *e)
{
	int st = map_head(m, base, axes, naxes, values, nvalues, first, count, e);
	if (st)
		return st;
	if (count > VSX_MAP_MAX_POINTS) {
		memset(m, 0, sizeof *m);
		return vsx_err_set(e, VSX_ELIMIT, "grid of %zu points exceeds the limit of %d points",
				   count, VSX_MAP_MAX_POINTS);
	}
	nthreads = threads_of(nthreads);
	job j;
	worker *wk = NULL;
	size_t chunk = count / (size_t)(8 * nthreads) + 1;
	if ((st = job_init(&j, m, base, nthreads, chunk < 256 ? 256 : chunk, NULL, NULL, &wk, e)))
		goto out;
	int got = 1;
	for (int v = 0; v < nvalues; v++)
		got &= (m->val[v] = vsx_mem_alloc_large(sizeof(double) * count)) != NULL;
	m->p_avg = m->val[0];
	m->p_dd = nvalues > 1 ? m->val[1] : NULL;
	size_t nr = runs_max(&j, count);
	if (!got || !(j.runs = malloc(sizeof j.runs[0] * nr)) ||
	    !(j.start = malloc(sizeof j.start[0] * (nr + 1)))) {
		st = vsx_err_set(e, VSX_ENOMEM, "out of memory for a grid of %zu points", count);
		goto out;
	}
	j.nruns = make_runs(&j, m, j.runs, j.start);
	for (int t = 0; t < nthreads; t++) {
		wk[t].runs = j.runs;
		wk[t].start = j.start;
		wk[t].nruns = j.nruns;
	}
	if (job_run(&j, wk, nthreads, progress, ctx))
		st = vsx_err_set(e, VSX_EINVAL, "cancelled");
out:
	job_free(&j, wk, nthreads);
	if (st)
		vsx_map_free(m);
	return st;
}

int vsx_map_stream(const vsx_params *base, const vsx_axis *axes, int naxes,
		   const vsx_map_value *values, int nvalues, size_t first, size_t count,
		   size_t chunk, int nthreads, vsx_map_sink sink, void *ctx, vsx_err *e)
{
	vsx_map m;
	int st = map_head(&m, base, axes, naxes, values, nvalues, first, count, e);
	if (st)
		return st;
	if (chunk < 1 || chunk > VSX_MAP_MAX_POINTS)
		return vsx_err_set(e, VSX_EINVAL, "pieces of 1 to %d points", VSX_MAP_MAX_POINTS);
	nthreads = threads_of(nthreads);
	size_t ntasks = (count + chunk - 1) / chunk;
	if ((size_t)nthreads > ntasks)
		nthreads = (int)ntasks;
	job j;
	worker *wk = NULL;
	st = job_init(&j, &m, base, nthreads, chunk, sink, ctx, &wk, e);
	if (!st && job_run(&j, wk, nthreads, NULL, NULL))
		st = vsx_err_set(e, VSX_EINVAL, "stopped");
	job_free(&j, wk, nthreads);
	return st;
}

int vsx_map_traj_first(const vsx_axis *axes, int naxes)
{
	for (int i = 1; i < naxes; i++)
		if (is_traj_key(axes[i].key) && !is_traj_key(axes[i - 1].key))
			return 0;
	return 1;
}
