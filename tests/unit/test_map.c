/* Unit tests of src/core/map.c: grid specs, checks, and power maps
 * over one to three keys. Every map point must be what
 * vsx_power_compute gives for the same parameters (tested on its own
 * against closed forms and brute force); threads must not change a bit. */
#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "vsx/map.h"
#include "vsx/power.h"

static void expect_contains(const char *msg, const char *part)
{
	if (!strstr(msg, part))
		fail_msg("message \"%s\" lacks \"%s\"", msg, part);
}

static vsx_axis axis(const char *spec)
{
	vsx_axis a;
	vsx_err e;
	if (vsx_axis_parse(spec, &a, &e))
		fail_msg("axis '%s': %s", spec, e.msg);
	return a;
}

/* Linear grids with both ends included: from + (to - from) i/(n - 1),
 * the ends exact. */
static void test_axis_values(void **state)
{
	(void)state;
	vsx_axis a = axis("k_s:10:750:5");
	assert_string_equal(a.key->name, "k_s");
	assert_true(a.from == 10 && a.to == 750);
	assert_int_equal(a.n, 5);
	double want[5] = { 10, 195, 380, 565, 750 }; /* step 740/4 = 185, exact */
	for (int i = 0; i < 5; i++)
		assert_true(vsx_axis_value(&a, i) == want[i]);
	/* ends exact even where the step is not representable */
	a = axis("freq_hz:0.1:3.5:35");
	assert_true(vsx_axis_value(&a, 0) == 0.1);
	assert_true(vsx_axis_value(&a, 34) == 3.5);
	for (int i = 0; i < 35; i++) {
		double v = vsx_axis_value(&a, i), w = 0.1 + 0.1 * i;
		if (!(fabs(v - w) <= 1e-15 * 4))
			fail_msg("freq point %d: %.17g, want %.17g", i, v, w);
		if (i)
			assert_true(v > vsx_axis_value(&a, i - 1)); /* strictly increasing */
	}
	/* descending grids are allowed */
	a = axis("k_p:750:10:3");
	assert_true(vsx_axis_value(&a, 0) == 750 && vsx_axis_value(&a, 1) == 380 &&
		    vsx_axis_value(&a, 2) == 10);
	/* N = 1 needs FROM = TO and gives that value */
	a = axis("amp_deg:20:20:1");
	assert_int_equal(a.n, 1);
	assert_true(vsx_axis_value(&a, 0) == 20);
}

static void test_axis_errors(void **state)
{
	(void)state;
	struct { const char *spec; int st; const char *msg; } bad[] = {
		{ "k_x:1:2:3", VSX_EUNKNOWN, "unknown key 'k_x'" },
		{ "d_s:0:1:3", VSX_EINVAL, "d_s cannot be varied" },
		{ "m_o:1:2:3", VSX_EINVAL, "m_o cannot be varied" },
		{ "k_s:1:2", VSX_EINVAL, "KEY:FROM:TO:N" },
		{ "k_s:1:2:3:4", VSX_EINVAL, "KEY:FROM:TO:N" },
		{ "k_s", VSX_EINVAL, "KEY:FROM:TO:N" },
		{ "k_s:a:2:3", VSX_EINVAL, "finite numbers" },
		{ "k_s:1:nan:3", VSX_EINVAL, "finite numbers" },
		{ "k_s:1:inf:3", VSX_EINVAL, "finite numbers" },
		{ "k_s:1:2:0", VSX_EINVAL, "N must be a whole number >= 1" },
		{ "k_s:1:2:-5", VSX_EINVAL, "N must be" },
		{ "k_s:1:2:2.5", VSX_EINVAL, "N must be" },
		{ "k_s:1:2:1", VSX_EINVAL, "N = 1 needs FROM = TO" },
		{ "k_s:1:2:100001", VSX_ELIMIT, "100000" },
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		vsx_axis a;
		vsx_err e;
		memset(&e, 0, sizeof e);
		int st = vsx_axis_parse(bad[i].spec, &a, &e);
		if (st != bad[i].st)
			fail_msg("'%s': status %d, want %d (%s)", bad[i].spec, st, bad[i].st, e.msg);
		expect_contains(e.msg, bad[i].msg);
	}
	/* the per-axis limit itself is fine */
	vsx_axis a = axis("k_s:1:2:100000");
	assert_int_equal(a.n, VSX_AXIS_MAX_N);
}

static void test_map_check(void **state)
{
	(void)state;
	vsx_params p;
	vsx_err e;
	vsx_params_default(&p);
	vsx_axis ax[7];
	ax[0] = axis("k_pi:10:750:3");
	assert_int_equal(vsx_map_check(&p, ax, 1, &e), VSX_EINVAL);
	expect_contains(e.msg, "k_pi has no effect on topology sea");
	ax[0] = axis("k_s:10:750:3");
	ax[1] = axis("k_s:1:2:3");
	assert_int_equal(vsx_map_check(&p, ax, 2, &e), VSX_EINVAL);
	expect_contains(e.msg, "k_s given twice");
	ax[0] = axis("k_s:0:750:3"); /* k_s > 0 */
	assert_int_equal(vsx_map_check(&p, ax, 1, &e), VSX_ERANGE);
	expect_contains(e.msg, "k_s must be > 0");
	ax[0] = axis("freq_hz:0.1:1001:3");
	assert_int_equal(vsx_map_check(&p, ax, 1, &e), VSX_ERANGE);
	assert_int_equal(vsx_map_check(&p, ax, 0, &e), VSX_EINVAL);
	assert_int_equal(vsx_map_check(&p, ax, 7, &e), VSX_EINVAL);
	expect_contains(e.msg, "one to 6 axes");
	/* the grid limit: 100000^3 = 1e15 is allowed, twice that is not */
	p.topology = VSX_SIOPEA;
	ax[0] = axis("k_s:10:750:100000");
	ax[1] = axis("k_pi:10:750:100000");
	ax[2] = axis("k_po:10:750:100000");
	ax[3] = axis("freq_hz:0.1:3.5:2");
	assert_int_equal(vsx_map_check(&p, ax, 3, &e), VSX_OK);
	assert_int_equal(vsx_map_check(&p, ax, 4, &e), VSX_ELIMIT);
	expect_contains(e.msg, "grid of 2000000000000000 points exceeds the limit of 1000000000000000");
	/* a whole grid held in memory: 2000 x 2000 = 4e6 points, no more */
	vsx_params_default(&p);
	ax[0] = axis("k_s:10:750:2001");
	ax[1] = axis("freq_hz:0.1:3.5:2000");
	vsx_map m;
	assert_int_equal(vsx_map_run(&m, &p, ax, 2, 1, NULL, NULL, &e), VSX_ELIMIT);
	expect_contains(e.msg, "grid of 4002000 points exceeds the limit of 4000000 points");
	assert_null(m.p_avg);
	/* amp_deg only for the sine */
	p.trajectory = VSX_TRAJ_HARMONICS;
	ax[0] = axis("amp_deg:1:10:3");
	assert_int_equal(vsx_map_check(&p, ax, 1, &e), VSX_EINVAL);
	expect_contains(e.msg, "amp_deg");
	/* the PEA: k_p yes, k_s no */
	vsx_params_default(&p);
	p.topology = VSX_PEA;
	ax[0] = axis("k_p:10:750:3");
	assert_int_equal(vsx_map_check(&p, ax, 1, &e), VSX_OK);
	ax[0] = axis("k_s:10:750:3");
	assert_int_equal(vsx_map_check(&p, ax, 1, &e), VSX_EINVAL);
}

static vsx_map run(const vsx_params *p, const vsx_axis *ax, int n, int threads)
{
	vsx_map m;
	vsx_err e;
	if (vsx_map_run(&m, p, ax, n, threads, NULL, NULL, &e))
		fail_msg("map: %s", e.msg);
	return m;
}

static void set_key(vsx_params *p, const vsx_param_info *pi, double v)
{
	vsx_err e;
	if (vsx_param_set_double(p, pi, v, &e))
		fail_msg("%s", e.msg);
}

/* Every point of a map against vsx_power_compute of the same
 * parameters, to 1e-12 (the same kernel: only the sampling may differ,
 * and both are converged far below that); axis 0 varies slowest. */
static void check_against_compute(const vsx_params *base, const vsx_axis *ax, int naxes,
				  double rtol)
{
	vsx_map m = run(base, ax, naxes, 2);
	size_t want_n = 1;
	for (int a = 0; a < naxes; a++)
		want_n *= (size_t)ax[a].n;
	assert_int_equal(m.npoints, want_n);
	assert_int_equal(m.naxes, naxes);
	int idx[3] = { 0, 0, 0 }, n[3] = { 1, 1, 1 };
	for (int a = 0; a < naxes; a++)
		n[a] = ax[a].n;
	for (idx[0] = 0; idx[0] < n[0]; idx[0]++)
		for (idx[1] = 0; idx[1] < n[1]; idx[1]++)
			for (idx[2] = 0; idx[2] < n[2]; idx[2]++) {
				size_t k = ((size_t)idx[0] * (size_t)n[1] + (size_t)idx[1]) * (size_t)n[2] +
					   (size_t)idx[2];
				assert_int_equal(vsx_map_index(&m, idx), k);
				vsx_params p = *base;
				for (int a = 0; a < naxes; a++)
					set_key(&p, ax[a].key, vsx_axis_value(&ax[a], idx[a]));
				vsx_power_result r;
				vsx_err e;
				assert_int_equal(vsx_power_compute(&p, &r, &e), 0);
				if (!(fabs(m.p_avg[k] - r.p_avg) <= rtol * r.p_avg))
					fail_msg("point (%d,%d,%d): p_avg %.17g, compute %.17g", idx[0],
						 idx[1], idx[2], m.p_avg[k], r.p_avg);
				if (!(fabs(m.p_dd[k] - r.p_dd) <= rtol * r.p_dd))
					fail_msg("point (%d,%d,%d): p_dd %.17g, compute %.17g", idx[0],
						 idx[1], idx[2], m.p_dd[k], r.p_dd);
			}
	vsx_map_free(&m);
	assert_null(m.p_avg);
	assert_null(m.p_dd);
}

static void test_map_points_equal_compute(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	vsx_axis ax[3];
	/* SEA over k_s (Fig. 6a's stiffness axis) */
	ax[0] = axis("k_s:10:750:7");
	check_against_compute(&p, ax, 1, 1e-12);
	/* SEA over frequency x stiffness */
	ax[0] = axis("freq_hz:0.1:3.5:4");
	ax[1] = axis("k_s:10:750:5");
	check_against_compute(&p, ax, 2, 1e-12);
	/* SioPEA cube at 2.5 Hz (Fig. 8), axes in a different order */
	p.topology = VSX_SIOPEA;
	ax[0] = axis("k_po:10:750:3");
	ax[1] = axis("k_s:10:750:4");
	ax[2] = axis("k_pi:10:750:3");
	check_against_compute(&p, ax, 3, 1e-12);
	/* PEA over k_p and amplitude */
	vsx_params_default(&p);
	p.topology = VSX_PEA;
	ax[0] = axis("k_p:10:750:4");
	ax[1] = axis("amp_deg:5:80:4");
	check_against_compute(&p, ax, 2, 1e-12);
	/* a harmonics trajectory, shared by every point */
	vsx_params_default(&p);
	p.topology = VSX_SOPEA;
	p.trajectory = VSX_TRAJ_HARMONICS;
	p.n_harm = 2;
	p.harm_amp[1] = 3;
	p.harm_phase[1] = 40;
	ax[0] = axis("k_s:10:750:3");
	ax[1] = axis("freq_hz:0.5:3:3");
	check_against_compute(&p, ax, 2, 1e-12);
	/* N = 1 axes */
	vsx_params_default(&p);
	ax[0] = axis("k_s:50:50:1");
	ax[1] = axis("freq_hz:2.5:2.5:1");
	check_against_compute(&p, ax, 2, 1e-12);
}

/* The reference values (docs/model.md#reference-values) through a map:
 * SEA at k_s = 50 and 750. */
static void test_map_reference_values(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	vsx_axis ax = axis("k_s:50:750:2");
	vsx_map m = run(&p, &ax, 1, 1);
	assert_true(fabs(m.p_avg[0] - 323.04) <= 0.005);
	assert_true(fabs(m.p_avg[1] - 45.49) <= 0.005);
	assert_true(fabs(m.p_dd[0] - 31.398) <= 0.0005 && m.p_dd[1] == m.p_dd[0]);
	vsx_map_free(&m);
}

/* One thread or two (or the default, one per processor): identical
 * bits. Enough stiffness points (> 256 per chunk) that the work is
 * split, and several frequencies so that threads prepare their own. */
static void test_threads_identical(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_SIPEA;
	vsx_axis ax[3] = { axis("freq_hz:0.5:3.5:3"), axis("k_s:10:750:40"),
			   axis("k_pi:10:750:25") };
	vsx_map a = run(&p, ax, 3, 1), b = run(&p, ax, 3, 2), c = run(&p, ax, 3, 0),
		d = run(&p, ax, 3, 5);
	assert_int_equal(a.npoints, 3 * 40 * 25);
	assert_memory_equal(a.p_avg, b.p_avg, sizeof(double) * a.npoints);
	assert_memory_equal(a.p_dd, b.p_dd, sizeof(double) * a.npoints);
	assert_memory_equal(a.p_avg, c.p_avg, sizeof(double) * a.npoints);
	assert_memory_equal(a.p_avg, d.p_avg, sizeof(double) * a.npoints);
	/* p_dd depends only on the frequency */
	for (int f = 0; f < 3; f++)
		for (int k = 0; k < 1000; k++)
			assert_true(a.p_dd[f * 1000 + k] == a.p_dd[f * 1000]);
	vsx_map_free(&a);
	vsx_map_free(&b);
	vsx_map_free(&c);
	vsx_map_free(&d);
}

/* grids of six axes with the trajectory keys slowest, between and
 * fastest, and their values (p_avg, the drive's p_elec, the direct
 * drive's), for the block and stream tests */
static const char *const grids[3][6] = {
	{ "freq_hz:0.5:3:3", "amp_deg:5:20:2", "k_s:10:750:4", "k_pi:10:750:3", "k_po:10:750:2",
	  "gear_ratio:50:100:2" },
	{ "k_s:10:750:4", "freq_hz:0.5:3:3", "k_pi:10:750:3", "amp_deg:5:20:2", "k_po:10:750:2",
	  "gear_ratio:50:100:2" },
	{ "k_s:10:750:4", "k_pi:10:750:3", "k_po:10:750:2", "gear_ratio:50:100:2",
	  "amp_deg:5:20:2", "freq_hz:0.5:3:3" },
};
static const vsx_map_value grid_values[3] = { { VSX_MET_P_AVG, 0 },
					      { VSX_MET_P_ELEC, 0 },
					      { VSX_MET_P_ELEC, 1 } };

/* Blocks of a grid (vsx_map_run_block) hold the same bits as the whole
 * run's slices, on grids of six axes with the trajectory keys in every
 * place (slowest, between, fastest), and each point equals
 * vsx_power_compute of its parameters; blocks that are out of the grid
 * are refused. */
static void test_blocks_equal_whole(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_SIOPEA;
	for (int g = 0; g < 3; g++) {
		vsx_axis ax[6];
		for (int a = 0; a < 6; a++)
			ax[a] = axis(grids[g][a]);
		vsx_map whole, b;
		vsx_err e;
		assert_int_equal(vsx_map_run_values(&whole, &p, ax, 6, grid_values, 3, 2, NULL, NULL, &e), 0);
		assert_int_equal(whole.npoints, 4 * 3 * 3 * 2 * 2 * 2);
		assert_int_equal(whole.total, whole.npoints);
		size_t cuts[] = { 0, 1, 100, 101, 287, 288 };
		for (int c = 0; c + 1 < 6; c++) {
			size_t n = cuts[c + 1] - cuts[c];
			assert_int_equal(vsx_map_run_block(&b, &p, ax, 6, grid_values, 3, cuts[c], n, 2, NULL, NULL, &e), 0);
			assert_int_equal(b.first, cuts[c]);
			assert_int_equal(b.npoints, n);
			for (int k = 0; k < 3; k++)
				assert_memory_equal(b.val[k], whole.val[k] + cuts[c], sizeof(double) * n);
			vsx_map_free(&b);
		}
		/* every point: its parameters through vsx_power_compute */
		for (size_t k = 0; k < whole.npoints; k += 7) {
			int idx[6];
			size_t r = k;
			vsx_params q = p;
			for (int a = 5; a >= 0; a--) {
				idx[a] = (int)(r % (size_t)ax[a].n);
				r /= (size_t)ax[a].n;
			}
			assert_int_equal(vsx_map_index(&whole, idx), k);
			for (int a = 0; a < 6; a++)
				set_key(&q, ax[a].key, vsx_axis_value(&ax[a], idx[a]));
			vsx_power_result pr;
			assert_int_equal(vsx_power_compute(&q, &pr, &e), 0);
			if (!(fabs(whole.p_avg[k] - pr.p_avg) <= 1e-12 * pr.p_avg))
				fail_msg("grid %d point %zu: p_avg %.17g, compute %.17g", g, k,
					 whole.p_avg[k], pr.p_avg);
		}
		assert_int_equal(vsx_map_run_block(&b, &p, ax, 6, grid_values, 3, 288, 1, 1, NULL, NULL, &e),
				 VSX_EINVAL);
		assert_int_equal(vsx_map_run_block(&b, &p, ax, 6, grid_values, 3, 200, 89, 1, NULL, NULL, &e),
				 VSX_EINVAL);
		assert_int_equal(vsx_map_run_block(&b, &p, ax, 6, grid_values, 3, 0, 0, 1, NULL, NULL, &e),
				 VSX_EINVAL);
		vsx_map_free(&whole);
	}
}

/* what a test sink got: every piece's values at their places */
typedef struct {
	pthread_mutex_t mu;
	size_t first, count, chunk, npieces;
	int nthreads, bad, stop_at;
	unsigned char seen[400];
	double val[3][400];
} collected;

static int collect(void *ctx, const vsx_map *piece, int thread)
{
	collected *c = ctx;
	pthread_mutex_lock(&c->mu);
	size_t off = piece->first - c->first, k = off / c->chunk;
	size_t want = c->count - off < c->chunk ? c->count - off : c->chunk;
	if (piece->first < c->first || off % c->chunk || piece->npoints != want || c->seen[k] ||
	    thread < 0 || thread >= c->nthreads || piece->nvalues != 3)
		c->bad = 1;
	else
		for (int v = 0; v < 3; v++)
			memcpy(c->val[v] + off, piece->val[v], sizeof(double) * want);
	c->seen[k] = 1;
	int stop = c->stop_at && (int)++c->npieces >= c->stop_at;
	pthread_mutex_unlock(&c->mu);
	return stop;
}

/* A streamed map (vsx_map_stream) hands over every piece once, of the
 * size asked, with the bits of the whole run, whatever the piece size,
 * the threads and the trajectory keys' places; a sink stops it; pieces
 * out of the grid are refused. */
static void test_stream_equal_whole(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_SIOPEA;
	for (int g = 0; g < 3; g++) {
		vsx_axis ax[6];
		for (int a = 0; a < 6; a++)
			ax[a] = axis(grids[g][a]);
		assert_int_equal(vsx_map_traj_first(ax, 6), g == 0);
		vsx_map whole;
		vsx_err e;
		assert_int_equal(vsx_map_run_values(&whole, &p, ax, 6, grid_values, 3, 1, NULL, NULL, &e), 0);
		const size_t spans[2][2] = { { 0, 288 }, { 101, 187 } };
		const size_t chunks[] = { 1, 7, 100, 288, 1000 };
		for (int sp = 0; sp < 2; sp++)
			for (int ch = 0; ch < 5; ch++)
				for (int nt = 1; nt <= 3; nt++) {
					collected c;
					memset(&c, 0, sizeof c);
					pthread_mutex_init(&c.mu, NULL);
					c.first = spans[sp][0];
					c.count = spans[sp][1];
					c.chunk = chunks[ch];
					c.nthreads = nt;
					assert_int_equal(vsx_map_stream(&p, ax, 6, grid_values, 3, c.first, c.count,
									c.chunk, nt, collect, &c, &e), 0);
					pthread_mutex_destroy(&c.mu);
					assert_false(c.bad);
					for (size_t k = 0; k < (c.count + c.chunk - 1) / c.chunk; k++)
						assert_true(c.seen[k]);
					for (int k = 0; k < 3; k++)
						assert_memory_equal(c.val[k], whole.val[k] + c.first,
								    sizeof(double) * c.count);
				}
		vsx_map_free(&whole);
		collected c;
		memset(&c, 0, sizeof c);
		pthread_mutex_init(&c.mu, NULL);
		c.count = 288;
		c.chunk = 10;
		c.nthreads = 2;
		c.stop_at = 3;
		assert_int_equal(vsx_map_stream(&p, ax, 6, grid_values, 3, 0, 288, 10, 2, collect, &c, &e),
				 VSX_EINVAL);
		expect_contains(e.msg, "stopped");
		assert_true(c.npieces >= 3 && c.npieces <= 4); /* the other thread's piece too */
		assert_int_equal(vsx_map_stream(&p, ax, 6, grid_values, 3, 200, 89, 10, 1, collect, &c, &e),
				 VSX_EINVAL);
		assert_int_equal(vsx_map_stream(&p, ax, 6, grid_values, 3, 0, 0, 10, 1, collect, &c, &e),
				 VSX_EINVAL);
		assert_int_equal(vsx_map_stream(&p, ax, 6, grid_values, 3, 0, 10, 0, 1, collect, &c, &e),
				 VSX_EINVAL);
		pthread_mutex_destroy(&c.mu);
	}
}

typedef struct {
	size_t calls, last, total, cancel_after;
	int monotone;
} progress_state;

static int progress(void *ctx, size_t done, size_t total)
{
	progress_state *s = ctx;
	if (done < s->last || done > total)
		s->monotone = 0;
	s->last = done;
	s->total = total;
	s->calls++;
	return s->cancel_after && s->calls >= s->cancel_after;
}

static void test_progress_and_cancel(void **state)
{
	(void)state;
	vsx_params p;
	vsx_params_default(&p);
	vsx_axis ax[2] = { axis("freq_hz:0.5:3.5:4"), axis("k_s:10:750:600") };
	vsx_map m;
	vsx_err e;
	progress_state s = { 0, 0, 0, 0, 1 };
	assert_int_equal(vsx_map_run(&m, &p, ax, 2, 1, progress, &s, &e), 0);
	assert_true(s.calls >= 2);
	assert_true(s.monotone);
	assert_int_equal(s.total, 2400);
	assert_int_equal(s.last, 2400);
	vsx_map_free(&m);
	progress_state c = { 0, 0, 0, 1, 1 };
	assert_int_equal(vsx_map_run(&m, &p, ax, 2, 1, progress, &c, &e), VSX_EINVAL);
	expect_contains(e.msg, "cancelled");
	assert_null(m.p_avg);
	assert_null(m.p_dd);
	/* a failing check leaves nothing to free either */
	vsx_axis bad = axis("k_pi:1:2:2");
	assert_int_not_equal(vsx_map_run(&m, &p, &bad, 1, 1, NULL, NULL, &e), 0);
	expect_contains(e.msg, "k_pi");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_axis_values),
		cmocka_unit_test(test_axis_errors),
		cmocka_unit_test(test_map_check),
		cmocka_unit_test(test_blocks_equal_whole),
		cmocka_unit_test(test_stream_equal_whole),
		cmocka_unit_test(test_map_points_equal_compute),
		cmocka_unit_test(test_map_reference_values),
		cmocka_unit_test(test_threads_identical),
		cmocka_unit_test(test_progress_and_cancel),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
