/* Power over a grid of one to six varied keys (Figs. 6-8), or over a
 * block of its points. Work that depends only on the trajectory is done
 * once per frequency and amplitude; the points are spread over
 * threads. */
#ifndef VSX_MAP_H
#define VSX_MAP_H

#include <stddef.h>

#include "vsx/metric.h"
#include "vsx/params.h"

#define VSX_MAP_MAX_AXES 6
#define VSX_MAP_MAX_VALUES VSX_METRIC_LIST_MAX
#define VSX_AXIS_MAX_N 100000
/* points held at once (one run's block) and points of a whole grid */
#define VSX_MAP_MAX_POINTS 4000000
#define VSX_MAP_MAX_TOTAL 1e15

typedef struct {
	const vsx_param_info *key;
	double from, to;
	int n;
} vsx_axis;

/* spec split at ':' into buf (len bytes) and f: the number of fields,
 * at most max + 1 (more than max: too many); -1 when spec is too long */
int vsx_axis_fields(const char *spec, char *buf, size_t len, char **f, int max);
/* *pi the key called name, which a grid or range may vary; the messages
 * start with who ("grid: ") */
int vsx_axis_key(const char *name, const char *who, const vsx_param_info **pi, vsx_err *e);

/* "KEY:FROM:TO:N", a linear grid with both ends included. */
int vsx_axis_parse(const char *spec, vsx_axis *a, vsx_err *e);
double vsx_axis_value(const vsx_axis *a, int i);

/* a figure a map holds at every point: a metric, or (direct) the
 * direct drive's value of it */
typedef struct {
	vsx_metric metric;
	int direct;
} vsx_map_value;

typedef struct {
	int naxes;
	vsx_axis axis[VSX_MAP_MAX_AXES];
	size_t total;   /* the grid's points */
	size_t first;   /* the grid index of val[v][0] */
	size_t npoints; /* the points held: first .. first + npoints - 1 */
	int nvalues;
	vsx_map_value value[VSX_MAP_MAX_VALUES];
	double *val[VSX_MAP_MAX_VALUES]; /* npoints each, axis 0 varies slowest */
	double *p_avg; /* val[0] */
	double *p_dd;  /* val[1] */
} vsx_map;

/* Called on the calling thread between pieces of work; return non-zero
 * to cancel (vsx_map_run then returns VSX_EINVAL with "cancelled"). */
typedef int (*vsx_map_progress)(void *ctx, size_t done, size_t total);

/* Checks the axes against the parameter set (keys mappable, used by
 * the topology, distinct, values in range, the grid within
 * VSX_MAP_MAX_TOTAL points). vsx_map_total: the grid's points. */
int vsx_map_check(const vsx_params *base, const vsx_axis *axes, int naxes, vsx_err *e);
size_t vsx_map_total(const vsx_axis *axes, int naxes);

/* nthreads <= 0: one per online processor. m->val[] are allocated
 * here; release with vsx_map_free. vsx_map_run: p_avg and p_dd;
 * vsx_map_run_metric: the metric and the direct drive's value of it in
 * p_avg and p_dd; vsx_map_run_values: the values asked for. */
int vsx_map_run(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		int nthreads, vsx_map_progress progress, void *ctx, vsx_err *e);
int vsx_map_run_metric(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		       vsx_metric metric, int nthreads, vsx_map_progress progress, void *ctx,
		       vsx_err *e);
int vsx_map_run_values(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		       const vsx_map_value *values, int nvalues, int nthreads,
		       vsx_map_progress progress, void *ctx, vsx_err *e);
/* The points first .. first + count - 1 of the grid (count at most
 * VSX_MAP_MAX_POINTS): m->val[v][k] is grid point first + k; the same
 * bits as a whole run's. vsx_map_run_values: the whole grid, within
 * VSX_MAP_MAX_POINTS. */
int vsx_map_run_block(vsx_map *m, const vsx_params *base, const vsx_axis *axes, int naxes,
		      const vsx_map_value *values, int nvalues, size_t first, size_t count,
		      int nthreads, vsx_map_progress progress, void *ctx, vsx_err *e);
void vsx_map_free(vsx_map *m);

/* Given a piece of a streamed map on the thread that computed it
 * (thread 0 to nthreads - 1, 0 the calling one): piece->first and
 * piece->npoints say which points, piece->val[] hold them until the
 * call returns. Non-zero stops the stream. */
typedef int (*vsx_map_sink)(void *ctx, const vsx_map *piece, int thread);
/* The points first .. first + count - 1 of the grid (any number of
 * them: the memory is a piece of chunk points a thread) in consecutive
 * pieces of chunk points (the last one shorter): piece k holds the
 * points first + k chunk ..., each piece handed to sink once, on
 * nthreads threads (<= 0: one per online processor) that take the
 * pieces in increasing order, so that piece k is handed over after
 * pieces 0 .. k - 1 have been begun; the same bits as
 * vsx_map_run_block's. The work that depends only on the trajectory is
 * done once a piece for each trajectory combination it meets, once in
 * all when the trajectory keys are the first axes
 * (vsx_map_traj_first). VSX_EINVAL "stopped" when sink stopped it. */
int vsx_map_stream(const vsx_params *base, const vsx_axis *axes, int naxes,
		   const vsx_map_value *values, int nvalues, size_t first, size_t count,
		   size_t chunk, int nthreads, vsx_map_sink sink, void *ctx, vsx_err *e);
/* 1 when no trajectory key (freq_hz, amp_deg) follows another key */
int vsx_map_traj_first(const vsx_axis *axes, int naxes);

/* Grid index of point (i0, i1, ...), axis 0 slowest; minus m->first,
 * its place in m->val[]. */
size_t vsx_map_index(const vsx_map *m, const int *idx);

#endif
