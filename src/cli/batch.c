/* batch: run each preset's [output] section into a directory */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "vsx/places.h"

/* a preset's map axes: map_x, map_y, map_z */
#define PRESET_AXES 3

static void stem(const char *path, char *out, size_t len)
{
	const char *b = strrchr(path, '/');
	b = b ? b + 1 : path;
	snprintf(out, len, "%s", b);
	char *dot = strrchr(out, '.');
	if (dot && dot != out)
		*dot = '\0';
}

static int count_lines(const char *path)
{
	FILE *fp = fopen(path, "r");
	int n = 0, c;
	if (!fp)
		return -1;
	while ((c = getc(fp)) != EOF)
		n += c == '\n';
	fclose(fp);
	return n;
}

static const struct { unsigned bit; const char *kind; } kinds[] = {
	{ VSX_OUT_REPORT, "report" }, { VSX_OUT_BODE, "bode" },
	{ VSX_OUT_MAP, "map" }, { VSX_OUT_LAWS, "laws" },
};
enum { NKINDS = sizeof kinds / sizeof kinds[0] };

static unsigned wanted(const vsx_output *o)
{
	return o->kinds ? o->kinds : VSX_OUT_REPORT;
}

static int out_path(char *path, size_t len, const char *dir, const char *preset, const char *kind,
		    int csv)
{
	char name[256];
	stem(preset, name, sizeof name);
	int n = snprintf(path, len, "%s/%s-%s.%s", dir, name, kind, csv ? "csv" : "tsv");
	if (n < 0 || (size_t)n >= len)
		return cli_error("batch: output path too long: %s/%s-%s", dir, name, kind);
	return CLI_OK;
}

/* every file the batch writes, before any is: two presets must not
 * write one file (the second would replace the first) */
static int check_clashes(const cli_args *a, const vsx_output *os, const char *dir)
{
	for (int i = 0; i < a->npresets; i++)
		for (int j = 0; j < i; j++) {
			if (!strcmp(a->presets[i], a->presets[j]))
				return cli_error("batch: %s is given twice", a->presets[i]);
			for (size_t k = 0; k < NKINDS; k++) {
				if (!(wanted(&os[i]) & wanted(&os[j]) & kinds[k].bit))
					continue;
				char pi[VSX_PATH_MAX + 64], pj[VSX_PATH_MAX + 64];
				int ci = a->have_format ? a->csv : os[i].csv;
				int cj = a->have_format ? a->csv : os[j].csv;
				if (out_path(pi, sizeof pi, dir, a->presets[i], kinds[k].kind, ci) ||
				    out_path(pj, sizeof pj, dir, a->presets[j], kinds[k].kind, cj))
					return CLI_USAGE;
				if (!strcmp(pi, pj))
					return cli_error("batch: %s and %s would both write %s; give presets "
							 "of different names or run them into different folders",
							 a->presets[j], a->presets[i], pi);
			}
		}
	return CLI_OK;
}

/* one output file, written to a temporary and renamed into place */
static int run_one(const char *dir, const char *preset, const char *kind, const vsx_params *p,
		   const vsx_output *o, int csv)
{
	char path[VSX_PATH_MAX + 64];
	if (out_path(path, sizeof path, dir, preset, kind, csv))
		return CLI_USAGE;
	out_file f;
	if (out_file_open(&f, "batch", path))
		return CLI_FAIL;
	table t;
	if (table_open(&t, f.fp, csv)) {
		cli_error("batch: out of memory");
		return out_file_commit(&f, "batch", CLI_FAIL);
	}
	int st;
	if (!strcmp(kind, "report")) {
		st = write_report(&t, p);
	} else if (!strcmp(kind, "bode")) {
		st = write_bode(&t, p, o->bode_from, o->bode_to, o->bode_points);
	} else if (!strcmp(kind, "laws")) {
		st = write_laws(&t, p, o->laws_from, o->laws_to, o->laws_points);
	} else {
		vsx_axis axes[VSX_MAP_MAX_AXES];
		int n = 0;
		vsx_err e;
		st = CLI_OK;
		for (int k = 0; k < PRESET_AXES && o->map_axis[k][0]; k++)
			if (vsx_axis_parse(o->map_axis[k], &axes[n++], &e))
				st = cli_error("batch: %s: map_%c: %s", preset, "xyz"[k], e.msg);
		if (st == CLI_OK && n == 0)
			st = cli_error("batch: %s: outputs = map needs map_x in [output]", preset);
		if (st == CLI_OK)
			st = write_map(&t, p, axes, n, o->map_metric, o->map_nmetrics, 0, NULL);
	}
	if (table_close(&t) && st == CLI_OK)
		st = (cli_error("batch: write error on %s", path), CLI_FAIL);
	if ((st = out_file_commit(&f, "batch", st)) != CLI_OK)
		return st;
	printf("wrote %s (%d lines)\n", path, count_lines(path));
	return CLI_OK;
}

int cmd_batch(int argc, char **argv)
{
	cli_args a;
	a.command = "batch";
	a.kind = NULL;
	int st = cli_parse(argc, argv, cli_command_find("batch")->opts, &a);
	if (st)
		return st;
	if (a.help) {
		help_command("batch", stdout);
		return CLI_OK;
	}
	if (a.npresets == 0)
		return cli_error("batch: name at least one preset");
	char dir[VSX_PATH_MAX];
	snprintf(dir, sizeof dir, "%s", a.outdir ? a.outdir : ".");
	for (size_t n = strlen(dir); n > 1 && dir[n - 1] == '/'; n--)
		dir[n - 1] = '\0';
	int csv_forced = a.csv;
	/* read every preset first: a bad one stops the batch before any output */
	static vsx_params ps[256];
	static vsx_output os[256];
	static char paths[256][VSX_PATH_MAX];
	for (int i = 0; i < a.npresets; i++) {
		vsx_err e;
		vsx_params_default(&ps[i]);
		vsx_output_default(&os[i]);
		if (vsx_places_resolve(a.presets[i], paths[i], sizeof paths[i], NULL, &e) ||
		    vsx_preset_read(paths[i], &ps[i], &os[i], NULL, &e))
			return cli_error("%s", e.msg);
		if ((!os[i].kinds || (os[i].kinds & (VSX_OUT_REPORT | VSX_OUT_MAP))) &&
		    (st = cli_trajectory(&ps[i])))
			return st;
		if ((os[i].kinds & VSX_OUT_MAP) && !os[i].map_axis[0][0])
			return cli_error("%s: outputs = map needs map_x in [output]", a.presets[i]);
		if (os[i].kinds & VSX_OUT_MAP) {
			vsx_axis axes[VSX_MAP_MAX_AXES];
			int n = 0;
			for (int k = 0; k < PRESET_AXES && os[i].map_axis[k][0]; k++, n++)
				if (vsx_axis_parse(os[i].map_axis[k], &axes[n], &e))
					return cli_error("%s:%d: map_%c: %s", a.presets[i], os[i].map_line[k],
							 "xyz"[k], e.msg);
			for (int k = 0; k < n; k++)
				if (vsx_map_check(&ps[i], &axes[k], 1, &e))
					return cli_error("%s:%d: map_%c: %s", a.presets[i], os[i].map_line[k],
							 "xyz"[k], e.msg);
			if (vsx_map_check(&ps[i], axes, n, &e))
				return cli_error("%s:%d: [output] map grid: %s", a.presets[i],
						 os[i].map_line[0], e.msg);
		}
	}
	if ((st = check_clashes(&a, os, dir)))
		return st;
	struct stat sb;
	if (stat(dir, &sb)) {
		if (mkdir(dir, 0777))
			return cli_error("batch: cannot create %s: %s", dir, strerror(errno)), CLI_FAIL;
	} else if (!S_ISDIR(sb.st_mode)) {
		return cli_error("batch: %s is not a directory", dir);
	}
	for (int i = 0; i < a.npresets; i++) {
		for (size_t k = 0; k < NKINDS; k++) {
			if (!(wanted(&os[i]) & kinds[k].bit))
				continue;
			st = run_one(dir, a.presets[i], kinds[k].kind, &ps[i], &os[i],
				     a.have_format ? csv_forced : os[i].csv);
			if (st)
				return st;
		}
	}
	return CLI_OK;
}
