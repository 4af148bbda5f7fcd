/* vsx --complete WHAT: the words the shell completions offer, one a
 * line, from the tables the program itself uses (so they never go
 * stale). Not in --help: for completions/vsx.bash and completions/_vsx. */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "vsx/places.h"

static void list(FILE *fp, const char *const *names, size_t n)
{
	for (size_t i = 0; i < n; i++)
		fprintf(fp, "%s\n", names[i]);
}

static int cmp(const void *x, const void *y)
{
	return strcmp(*(const char *const *)x, *(const char *const *)y);
}

typedef struct {
	char **names;
	size_t n, cap;
} name_list;

static int collect(const char *name, const char *path, void *user)
{
	name_list *l = user;
	(void)path;
	if (l->n == l->cap) {
		size_t nc = l->cap ? 2 * l->cap : 64;
		char **nn = realloc(l->names, sizeof *nn * nc);
		if (!nn)
			return -1;
		l->names = nn;
		l->cap = nc;
	}
	if (!(l->names[l->n] = strdup(name)))
		return -1;
	l->n++;
	return 0;
}

/* the preset names on the search path, each once, sorted */
static int presets(FILE *fp)
{
	vsx_places pl;
	name_list l = { NULL, 0, 0 };
	int st = CLI_OK;
	vsx_places_init(&pl, VSX_PLACES_ALL);
	for (int i = 0; i < pl.n && st == CLI_OK; i++)
		if (vsx_places_scan(pl.dir[i], collect, &l))
			st = cli_error("out of memory");
	if (l.n)
		qsort(l.names, l.n, sizeof *l.names, cmp);
	for (size_t i = 0; st == CLI_OK && i < l.n; i++)
		if (i == 0 || strcmp(l.names[i], l.names[i - 1]))
			fprintf(fp, "%s\n", l.names[i]);
	for (size_t i = 0; i < l.n; i++)
		free(l.names[i]);
	free(l.names);
	return st;
}

static int values(FILE *fp, const char *key)
{
	const vsx_param_info *pi = vsx_param_find(key);
	if (!pi)
		return CLI_OK;
	if (pi->type == VSX_PT_TOPOLOGY)
		list(fp, vsx_topology_names, VSX_NTOPOLOGY);
	else if (pi->type == VSX_PT_TRAJ)
		list(fp, vsx_traj_names, VSX_NTRAJ);
	else if (pi->type == VSX_PT_BOOL)
		fputs("on\noff\n", fp);
	return CLI_OK;
}

int cli_complete(int argc, char **argv, FILE *fp)
{
	const char *what = argc > 0 ? argv[0] : "";
	const char *arg = argc > 1 ? argv[1] : NULL;
	int st = CLI_OK;
	if (!strcmp(what, "commands")) {
		for (size_t i = 0; i < cli_ncommands; i++)
			fprintf(fp, "%s\n", cli_commands[i].name);
	} else if (!strcmp(what, "options")) {
		const cli_command *c = arg ? cli_command_find(arg) : NULL;
		if (!c)
			list(fp, cli_global_options, cli_nglobal_options);
		for (size_t i = 0; c && i < cli_noptions; i++)
			if (!cli_options[i].flag || (c->opts & cli_options[i].flag))
				fprintf(fp, "%s\n", cli_options[i].name);
	} else if (!strcmp(what, "keys")) {
		/* keys map: those a grid may vary */
		unsigned need = arg && !strcmp(arg, "map") ? VSX_PF_MAPPABLE : 0;
		for (size_t i = 0; i < vsx_param_count; i++)
			if ((vsx_param_table[i].flags & need) == need)
				fprintf(fp, "%s\n", vsx_param_table[i].name);
	} else if (!strcmp(what, "stiffness")) {
		list(fp, cli_stiffness_keys, 4);
	} else if (!strcmp(what, "values")) {
		st = values(fp, arg ? arg : "");
	} else if (!strcmp(what, "kinds")) {
		list(fp, cli_plot_kinds, cli_nplot_kinds);
	} else if (!strcmp(what, "metrics")) {
		/* metrics plot: those the pictures draw; else every one (map) */
		const char *names[VSX_NMET];
		if (arg && !strcmp(arg, "plot"))
			list(fp, names, (size_t)cli_plot_metrics(names, VSX_NMET));
		else
			for (int k = 0; k < VSX_NMET; k++)
				fprintf(fp, "%s\n", vsx_metric_table[k].key);
	} else if (!strcmp(what, "formats")) {
		/* formats map: npy too */
		list(fp, cli_formats, arg && !strcmp(arg, "map") ? 3 : 2);
	} else if (!strcmp(what, "themes")) {
		list(fp, cli_themes, CLI_NTHEMES);
	} else if (!strcmp(what, "presets")) {
		st = presets(fp);
	} else {
		return cli_error("--complete: commands, options [COMMAND], keys [map], stiffness, "
				 "values KEY, kinds, metrics, formats [map], themes or presets, got '%s'", what);
	}
	if (fflush(fp) || ferror(fp))
		return cli_error("write error on standard output"), CLI_FAIL;
	return st;
}
