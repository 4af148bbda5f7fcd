/* The map of the Map pane, of the metric m selects, computed on a
 * worker thread so the keyboard never waits; a newer request cancels an
 * older one. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "tui.h"

void mapjob_init(mapjob *j)
{
	memset(j, 0, sizeof *j);
	pthread_mutex_init(&j->lock, NULL);
}

static int progress(void *ctx, size_t done, size_t total)
{
	mapjob *j = ctx;
	pthread_mutex_lock(&j->lock);
	j->done = done;
	j->total = total;
	pthread_mutex_unlock(&j->lock);
	return j->cancel != 0;
}

static void *run(void *arg)
{
	mapjob *j = arg;
	vsx_map m;
	vsx_err e;
	long cpus = sysconf(_SC_NPROCESSORS_ONLN);
	int threads = cpus > 2 ? (int)cpus - 1 : 1; /* leave a core to the keyboard */
	int st = vsx_map_run_metric(&m, &j->p, j->axes, 2, j->metric, threads, progress, j, &e);
	pthread_mutex_lock(&j->lock);
	if (st == VSX_OK && !j->cancel) {
		j->map = m;
		j->ready = 1;
		j->failed = 0;
	} else {
		if (st == VSX_OK)
			vsx_map_free(&m);
		else if (!j->cancel) {
			j->failed = 1;
			snprintf(j->err, sizeof j->err, "%.200s", e.msg);
		}
	}
	j->running = 0;
	pthread_mutex_unlock(&j->lock);
	return NULL;
}

static int started;

static void join_finished(mapjob *j)
{
	if (started && !j->running) {
		pthread_join(j->thread, NULL);
		started = 0;
	}
}

void mapjob_stop(mapjob *j)
{
	if (started) {
		j->cancel = 1;
		pthread_join(j->thread, NULL);
		started = 0;
	}
	vsx_map_free(&j->map);
	j->ready = 0;
}

/* field by field: memcmp would read the padding, which nothing sets */
static int same(const mapjob *j, const vsx_params *p, const vsx_axis axes[2], vsx_metric k)
{
	if (j->metric != k)
		return 0;
	for (int i = 0; i < 2; i++)
		if (j->axes[i].key != axes[i].key || j->axes[i].from != axes[i].from ||
		    j->axes[i].to != axes[i].to || j->axes[i].n != axes[i].n)
			return 0;
	return vsx_params_equal(&j->p, p);
}

int mapjob_want(mapjob *j, const vsx_params *p, const vsx_axis axes[2], vsx_metric k)
{
	pthread_mutex_lock(&j->lock);
	int running = j->running;
	pthread_mutex_unlock(&j->lock);
	if (!running)
		join_finished(j);
	if (same(j, p, axes, k)) {
		if (j->ready || j->failed || running)
			return j->ready;
	}
	if (running) {
		j->cancel = 1;
		pthread_join(j->thread, NULL);
		started = 0;
	}
	vsx_map_free(&j->map);
	j->ready = j->failed = 0;
	j->p = *p;
	j->metric = k;
	memcpy(j->axes, axes, sizeof j->axes);
	j->cancel = 0;
	j->done = 0;
	j->total = 1;
	j->running = 1;
	if (tui_thread_start(&j->thread, run, j)) {
		j->running = 0;
		j->failed = 1;
		strcpy(j->err, "cannot start a worker thread");
		return 0;
	}
	started = 1;
	return 0;
}

/* the lock is not part of the result: a const job still takes it */
static pthread_mutex_t *lock_of(const mapjob *j)
{
	return (pthread_mutex_t *)&j->lock;
}

const vsx_map *mapjob_result(const mapjob *j, const vsx_params *p, const vsx_axis axes[2],
			     vsx_metric k)
{
	pthread_mutex_lock(lock_of(j));
	int ok = j->ready && same(j, p, axes, k);
	pthread_mutex_unlock(lock_of(j));
	return ok ? &j->map : NULL;
}

double mapjob_progress(const mapjob *j)
{
	pthread_mutex_lock(lock_of(j));
	double f = j->total ? (double)j->done / (double)j->total : 0;
	pthread_mutex_unlock(lock_of(j));
	return f;
}

int mapjob_failed(const mapjob *j, char *err, size_t len)
{
	pthread_mutex_lock(lock_of(j));
	int failed = j->failed;
	if (failed && err)
		snprintf(err, len, "%s", j->err);
	pthread_mutex_unlock(lock_of(j));
	return failed;
}
