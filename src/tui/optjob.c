/* Optima computed on a worker thread, so that the keyboard never waits:
 * the one O asks for, the Map pane's plane and the Laws pane's optimal
 * curve, a job each. A newer request cancels an older one
 * (vsx_optim_cancel_on: the run stops within an evaluation) and starts
 * once it has ended. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/syscall.h>
#endif

#include "tui.h"
#include "vsx/views.h"

int tui_thread_start(pthread_t *t, void *(*fn)(void *), void *arg)
{
	sigset_t all, old;
	sigfillset(&all);
	pthread_sigmask(SIG_BLOCK, &all, &old);
	int st = pthread_create(t, NULL, fn, arg);
	pthread_sigmask(SIG_SETMASK, &old, NULL);
	return st;
}

void optjob_init(optjob *j)
{
	memset(j, 0, sizeof *j);
	pthread_mutex_init(&j->lock, NULL);
}

/* below the keyboard's thread: an optimum may take a second of both cores */
static void lower_priority(void)
{
#ifdef __linux__
	/* a thread's nice value is its own on Linux (elsewhere the process's) */
	setpriority(PRIO_PROCESS, (id_t)syscall(SYS_gettid), 10);
#endif
}

static void *run(void *arg)
{
	optjob *j = arg;
	lower_priority();
	const optreq *q = &j->req;
	vsx_err e;
	int st = q->over.n ? vsx_view_laws_optimum(&q->p, q->ax, &q->over, q->metric, &j->cancel,
						    j->r, &e)
			   : vsx_optim_once(&q->p, q->ax, q->nax, q->metric, &j->cancel, j->r, &e);
	pthread_mutex_lock(&j->lock);
	if (!j->cancel) {
		j->ready = st == VSX_OK;
		j->failed = st != VSX_OK;
		if (st)
			snprintf(j->err, sizeof j->err, "%.200s", e.msg);
	}
	j->running = 0;
	pthread_mutex_unlock(&j->lock);
	return NULL;
}

/* field by field: memcmp would read the padding */
static int same(const optreq *a, const optreq *b)
{
	if (a->nax != b->nax || a->metric != b->metric || a->over.key != b->over.key ||
	    a->over.from != b->over.from || a->over.to != b->over.to || a->over.n != b->over.n)
		return 0;
	for (int k = 0; k < a->nax; k++)
		if (a->ax[k].key != b->ax[k].key || a->ax[k].lo != b->ax[k].lo ||
		    a->ax[k].hi != b->ax[k].hi)
			return 0;
	return vsx_params_equal(&a->p, &b->p);
}

static void join(optjob *j, int cancel)
{
	if (!j->started)
		return;
	if (cancel)
		j->cancel = 1;
	pthread_join(j->thread, NULL);
	j->started = 0;
}

int optjob_want(optjob *j, const optreq *q)
{
	if (j->started && !j->running)
		join(j, 0);
	int same_req = j->have && same(&j->req, q);
	/* the keyboard does not wait for an older run: cancelled, it ends
	 * within an evaluation, and a later frame starts this one */
	if (j->running) {
		if (!same_req)
			j->cancel = 1;
		return 0;
	}
	if (same_req && (j->ready || j->failed))
		return j->ready;
	join(j, 0);
	free(j->r);
	j->req = *q;
	j->have = 1;
	j->ready = j->failed = 0;
	j->cancel = 0;
	j->r = calloc(q->over.n ? (size_t)q->over.n : 1, sizeof *j->r);
	if (!j->r) {
		j->failed = 1;
		snprintf(j->err, sizeof j->err, "out of memory");
		return 0;
	}
	j->running = 1;
	if (tui_thread_start(&j->thread, run, j)) {
		j->running = 0;
		j->failed = 1;
		snprintf(j->err, sizeof j->err, "cannot start a worker thread");
		return 0;
	}
	j->started = 1;
	return 0;
}

/* the lock is not part of the result: a const job still takes it */
static int state_of(const optjob *j, const optreq *q, char *err, size_t len)
{
	pthread_mutex_t *lock = (pthread_mutex_t *)&j->lock;
	pthread_mutex_lock(lock);
	int st = !j->have || !same(&j->req, q) ? 0 : j->ready ? 1 : j->failed ? -1 : 0;
	if (st < 0 && err)
		snprintf(err, len, "%s", j->err);
	pthread_mutex_unlock(lock);
	return st;
}

const vsx_optim_result *optjob_result(const optjob *j, const optreq *q)
{
	return state_of(j, q, NULL, 0) > 0 ? j->r : NULL;
}

int optjob_failed(const optjob *j, const optreq *q, char *err, size_t len)
{
	return state_of(j, q, err, len) < 0;
}

void optjob_stop(optjob *j)
{
	join(j, 1);
	free(j->r);
	j->r = NULL;
	j->have = j->ready = j->failed = 0;
}
