/* The commands, their options and the plot kinds: one table each, for
 * dispatch, "did you mean" and shell completion. */
#include <string.h>

#include "cli.h"
#include "vsx/suggest.h"
#include "vsx/views.h"

const cli_command cli_commands[] = {
	{ "report", cmd_report, OPT_SET | OPT_FORMAT },
	{ "bode", cmd_bode, OPT_SET | OPT_FORMAT | OPT_RANGE },
	{ "map", cmd_map, OPT_SET | OPT_FORMAT | OPT_AXES | OPT_THREADS | OPT_METRIC },
	{ "laws", cmd_laws, OPT_SET | OPT_FORMAT | OPT_RANGE },
	{ "batch", cmd_batch, OPT_OUTDIR | OPT_FORMAT | OPT_MANY },
	{ "plot", cmd_plot, OPT_SET | OPT_PLOT | OPT_FORMAT },
	{ "optimize", cmd_optimize, OPT_SET | OPT_FORMAT | OPT_METRIC | OPT_OPTIM },
};
const size_t cli_ncommands = sizeof cli_commands / sizeof cli_commands[0];

/* what cli_parse accepts, by the flag that enables it (0: always) */
const cli_option cli_options[] = {
	{ 0, "--help" }, { 0, "-h" },
	{ OPT_SET, "-s" }, { OPT_SET, "--set" },
	{ OPT_FORMAT, "--format" },
	{ OPT_RANGE, "--from" }, { OPT_RANGE, "--to" }, { OPT_RANGE, "--points" },
	{ OPT_AXES, "--x" }, { OPT_AXES, "--y" }, { OPT_AXES, "--z" },
	{ OPT_AXES, "--axis" }, { OPT_AXES, "--shard" },
	{ OPT_THREADS, "--threads" }, { OPT_METRIC, "--metric" },
	{ OPT_OUTDIR, "-o" }, { OPT_OUTDIR, "--output" },
	{ OPT_PLOT, "--width" }, { OPT_PLOT, "--height" }, { OPT_PLOT, "--ascii" },
	{ OPT_PLOT, "--color" }, { OPT_PLOT, "--no-color" }, { OPT_PLOT, "--key" },
	{ OPT_PLOT, "--svg" }, { OPT_PLOT, "--metric" }, { OPT_PLOT, "--pin" },
	{ OPT_OPTIM, "--vary" }, { OPT_OPTIM, "--robust" }, { OPT_OPTIM, "--over" },
};
const size_t cli_noptions = sizeof cli_options / sizeof cli_options[0];

/* the options of vsx itself, before a command */
const char *const cli_global_options[] = { "--help", "-h", "--version", "--tour", "--theme",
					    "--no-mouse" };
const size_t cli_nglobal_options = sizeof cli_global_options / sizeof cli_global_options[0];

const char *const cli_plot_kinds[] = { "bode", "modes", "power", "map", "laws", "drive",
				       "spectrum", "time" };
const size_t cli_nplot_kinds = sizeof cli_plot_kinds / sizeof cli_plot_kinds[0];

const char *cli_axis_option(int k)
{
	static const char *const names[3] = { "--x", "--y", "--z" };
	return k < 3 ? names[k] : "--axis";
}

const char *const cli_formats[3] = { "tsv", "csv", "npy" };
const char *const cli_themes[CLI_NTHEMES] = { "auto", "dark", "light", "mono" };
const char *const cli_stiffness_keys[4] = { "k_s", "k_pi", "k_po", "k_p" };

int cli_plot_metrics(const char *names[], int cap)
{
	int n = 0;
	for (int k = 0; k < VSX_NMET && n < cap; k++)
		if (vsx_view_metric_ok((vsx_metric)k))
			names[n++] = vsx_metric_table[k].key;
	return n;
}

const cli_command *cli_command_find(const char *name)
{
	for (size_t i = 0; i < cli_ncommands; i++)
		if (!strcmp(cli_commands[i].name, name))
			return &cli_commands[i];
	return NULL;
}

void cli_command_offer(vsx_suggest *s)
{
	for (size_t i = 0; i < cli_ncommands; i++)
		vsx_suggest_add(s, cli_commands[i].name);
}

const char *cli_command_suggest(const char *word, char *buf, size_t len)
{
	vsx_suggest s;
	vsx_suggest_init(&s, word);
	cli_command_offer(&s);
	return vsx_suggest_text(&s, buf, len);
}

/* options are compared without their dashes (so that -q is not one
 * letter away from -h), and --name=VALUE by its name */
static void option_init(vsx_suggest *s, const char *arg)
{
	char opt[VSX_SUGGEST_LEN];
	arg += strspn(arg, "-");
	snprintf(opt, sizeof opt, "%.*s", (int)strcspn(arg, "="), arg);
	vsx_suggest_init(s, opt);
}

static void option_offer(vsx_suggest *s, const char *name)
{
	vsx_suggest_add_shown(s, name + strspn(name, "-"), name);
}

const char *cli_option_suggest(unsigned allowed, const char *arg, char *buf, size_t len)
{
	vsx_suggest s;
	option_init(&s, arg);
	for (size_t i = 0; i < cli_noptions; i++)
		if (!cli_options[i].flag || (allowed & cli_options[i].flag))
			option_offer(&s, cli_options[i].name);
	return vsx_suggest_text(&s, buf, len);
}

const char *cli_global_suggest(const char *arg, char *buf, size_t len)
{
	vsx_suggest s;
	option_init(&s, arg);
	for (size_t i = 0; i < cli_nglobal_options; i++)
		option_offer(&s, cli_global_options[i]);
	return vsx_suggest_text(&s, buf, len);
}
