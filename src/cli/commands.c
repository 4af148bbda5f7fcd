/* report, bode, laws, map: parse, compute, print to stdout */
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "vsx/sweep.h"

int cli_finish(table *t, int st)
{
	if (table_close(t) && st == CLI_OK) {
		cli_error("write error on standard output");
		return CLI_FAIL;
	}
	return st;
}

int cli_start(int argc, char **argv, const char *name, cli_args *a, table *t)
{
	a->command = name;
	a->kind = NULL;
	int st = cli_parse(argc, argv, cli_command_find(name)->opts, a);
	if (st)
		return st;
	if (a->help) {
		help_command(name, stdout);
		return -1;
	}
	if (table_open(t, stdout, a->csv))
		return cli_error("out of memory");
	return CLI_OK;
}

static int range_check(const cli_args *a, double from, double to)
{
	vsx_err e;
	if (vsx_sweep_check("--from", "--to", "--points", from, to, a->points, &e))
		return cli_error("%s: %s", a->command, e.msg);
	return CLI_OK;
}

int cmd_report(int argc, char **argv)
{
	cli_args a;
	table t;
	int st = cli_start(argc, argv, "report", &a, &t);
	if (st)
		return st < 0 ? CLI_OK : st;
	if ((st = cli_trajectory(&a.p))) {
		table_close(&t);
		return st;
	}
	return cli_finish(&t, write_report(&t, &a.p));
}

static int sweep(int argc, char **argv, const char *name, double dfrom, double dto, int dn,
		 int (*write)(table *, const vsx_params *, double, double, int))
{
	cli_args a;
	table t;
	int st = cli_start(argc, argv, name, &a, &t);
	if (st)
		return st < 0 ? CLI_OK : st;
	double from = a.have_from ? a.from : dfrom, to = a.have_to ? a.to : dto;
	if (!a.have_points)
		a.points = dn;
	if ((st = range_check(&a, from, to))) {
		table_close(&t);
		return st;
	}
	return cli_finish(&t, write(&t, &a.p, from, to, a.points));
}

int cmd_bode(int argc, char **argv)
{
	return sweep(argc, argv, "bode", 0.1, 10, 400, write_bode);
}

int cmd_laws(int argc, char **argv)
{
	return sweep(argc, argv, "laws", 0.1, 3.5, 400, write_laws);
}

/* map's axes: --x --y --z, then each --axis */
static int map_axes(const cli_args *a, vsx_axis *axes, int *n)
{
	*n = 0;
	if (!a->have_axis[0] && !a->nmore)
		return cli_error("map: --x KEY:FROM:TO:N is required");
	for (int k = 0; k < 3; k++) {
		if (!a->have_axis[k])
			continue;
		if (k > *n)
			return cli_error(k == 1 ? "map: --y needs --x" : "map: --z needs --y");
		axes[(*n)++] = a->axis[k];
	}
	if (*n + a->nmore > VSX_MAP_MAX_AXES)
		return cli_error("map: at most %d axes (--x, --y, --z and --axis), got %d",
				 VSX_MAP_MAX_AXES, *n + a->nmore);
	for (int k = 0; k < a->nmore; k++)
		axes[(*n)++] = a->more[k];
	return CLI_OK;
}

int cmd_map(int argc, char **argv)
{
	cli_args a;
	table t;
	int st = cli_start(argc, argv, "map", &a, &t);
	if (st)
		return st < 0 ? CLI_OK : st;
	vsx_axis axes[VSX_MAP_MAX_AXES];
	map_shard sh = a.shard.n ? a.shard : (map_shard){ 1, 1 };
	int n = 0;
	if ((st = map_axes(&a, axes, &n))) {
		table_close(&t);
		return st;
	}
	int drive = 0;
	for (int k = 0; k < a.nmetrics; k++)
		drive |= vsx_metric_table[a.metrics[k]].drive;
	for (int k = 0; k < n; k++)
		if (!strcmp(axes[k].key->section, "drive") && !drive)
			cli_warning("%s %s changes none of the columns (p_avg_w, p_dd_w); give a "
				    "--metric of the drive", cli_axis_option(k), axes[k].key->name);
	if (a.npy && isatty(STDOUT_FILENO)) {
		table_close(&t);
		return cli_error("map: --format npy writes binary, not to a terminal: redirect standard "
				 "output to a file (> map.npy)");
	}
	t.npy = a.npy;
	if ((st = cli_trajectory(&a.p))) {
		table_close(&t);
		return st;
	}
	return cli_finish(&t, write_map(&t, &a.p, axes, n, a.metrics, a.nmetrics, a.threads, &sh));
}
