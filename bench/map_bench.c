/* Benchmark (not a test), run by bench/map_vs_numpy.sh: the Fig. 8
 * cube's computation in-process (vsx_map_run, best of RUNS, on THREADS
 * threads), and vsx_fmt_double over its values (ns a number, best of
 * RUNS).
 *
 * usage: map_bench [--threads N] [--runs N] [--n POINTS_PER_AXIS]
 *                  [--simd LEVEL]  (vsx_power_simd: -1 none, 0 SSE2, 1 AVX2,
 *                                  2 AVX-512; default the widest)
 *                  [--metric KEY]  (the map's value, both columns; default
 *                                  p_avg_w, the default columns)
 * cpu_ms: the processor time of the fastest run, all threads. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vsx/map.h"
#include "vsx/metric.h"
#include "vsx/num.h"
#include "vsx/power.h"

static double clock_s(clockid_t id)
{
	struct timespec ts;
	clock_gettime(id, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double now(void)
{
	return clock_s(CLOCK_MONOTONIC);
}

static int cube(vsx_map *m, int threads, int n, vsx_metric metric)
{
	static const char *key[3] = { "k_s", "k_pi", "k_po" };
	char spec[3][64];
	vsx_params p;
	vsx_axis ax[3];
	vsx_err e;
	vsx_params_default(&p);
	if (vsx_param_assign(&p, "topology=siopea", &e))
		return fprintf(stderr, "map_bench: %s\n", e.msg), -1;
	for (int k = 0; k < 3; k++)
		snprintf(spec[k], sizeof spec[k], "%s:10:750:%d", key[k], n);
	for (int k = 0; k < 3; k++)
		if (vsx_axis_parse(spec[k], &ax[k], &e))
			return fprintf(stderr, "map_bench: %s\n", e.msg), -1;
	if (vsx_map_run_metric(m, &p, ax, 3, metric, threads, NULL, NULL, &e))
		return fprintf(stderr, "map_bench: %s\n", e.msg), -1;
	return 0;
}

int main(int argc, char **argv)
{
	int threads = 2, runs = 7, n = 75, simd = VSX_SIMD_BEST;
	vsx_metric metric = VSX_MET_P_AVG;
	for (int i = 1; i + 1 < argc; i += 2) {
		if (!strcmp(argv[i], "--threads"))
			threads = atoi(argv[i + 1]);
		else if (!strcmp(argv[i], "--runs"))
			runs = atoi(argv[i + 1]);
		else if (!strcmp(argv[i], "--n"))
			n = atoi(argv[i + 1]);
		else if (!strcmp(argv[i], "--simd"))
			simd = atoi(argv[i + 1]);
		else if (!strcmp(argv[i], "--metric")) {
			int k = vsx_metric_find(argv[i + 1]);
			if (k < 0) {
				fprintf(stderr, "map_bench: unknown metric %s\n", argv[i + 1]);
				return 2;
			}
			metric = (vsx_metric)k;
		}
	}
	simd = vsx_power_simd(simd);
	vsx_map m;
	double best = 1e9, cpu = 0;
	for (int r = 0; r < runs; r++) {
		double t0 = now(), c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
		if (cube(&m, threads, n, metric))
			return 2;
		double t = now() - t0;
		if (t < best)
			best = t, cpu = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
		if (r + 1 < runs)
			vsx_map_free(&m);
	}
	char *buf = malloc(m.npoints * VSX_NUM_BUF);
	if (!buf)
		return 2;
	double fbest = 1e9;
	size_t bytes = 0;
	for (int r = 0; r < runs; r++) {
		double t0 = now();
		char *o = buf;
		for (size_t g = 0; g < m.npoints; g++)
			o += vsx_fmt_double(o, m.p_avg[g]);
		double t = now() - t0;
		fbest = t < fbest ? t : fbest;
		bytes = (size_t)(o - buf);
	}
	printf("compute_ms=%.2f cpu_ms=%.2f threads=%d simd=%d points=%zu ns_per_point=%.1f "
	       "fmt_ns=%.1f fmt_bytes=%zu\n",
	       1e3 * best, 1e3 * cpu, threads, simd, m.npoints, 1e9 * best / (double)m.npoints,
	       1e9 * fbest / (double)m.npoints, bytes);
	free(buf);
	vsx_map_free(&m);
	return 0;
}
