#include <locale.h>
#include <stdarg.h>
#include <string.h>

#include "cli.h"
#include "vsx/num.h"
#include "vsx/sweep.h"
#include "vsx/places.h"
#include "vsx/text.h"
#include "vsx/views.h"

int cli_utf8(void)
{
	static int set;
	if (!set) {
		setlocale(LC_CTYPE, "");
		set = 1;
	}
	return vsx_text_utf8_locale();
}

static void say(const char *what, const char *fmt, va_list ap)
{
	char msg[2048];
	vsnprintf(msg, sizeof msg, fmt, ap);
	/* input quoted in a message must not drive the terminal */
	vsx_text_sanitize(msg, sizeof msg, msg, cli_utf8());
	fprintf(stderr, "vsx: %s%s\n", what, msg);
}

int cli_error(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	say("", fmt, ap);
	va_end(ap);
	return CLI_USAGE;
}

void cli_note(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	say("note: ", fmt, ap);
	va_end(ap);
}

void cli_warning(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	say("warning: ", fmt, ap);
	va_end(ap);
}

/* "--name VALUE" or "--name=VALUE" */
static const char *opt_value(int argc, char **argv, int *i, const char *name)
{
	const char *arg = argv[*i];
	size_t n = strlen(name);
	if (strncmp(arg, name, n))
		return NULL;
	if (arg[n] == '=')
		return arg + n + 1;
	if (arg[n] != '\0')
		return NULL;
	if (*i + 1 >= argc)
		return "";
	return argv[++*i];
}

static int need(const char *opt, const char *v)
{
	if (!v || !*v)
		return cli_error("%s needs a value", opt);
	return 0;
}

/* a repeatable option given n times before, at most max: its value
 * there and room for one more */
static int one_more(const char *opt, const char *v, int n, int max, const char *what)
{
	if (need(opt, v))
		return CLI_USAGE;
	if (n == max)
		return cli_error("%s: at most %d %s", opt, max, what);
	return 0;
}

static int unknown_option(const char *command, unsigned allowed, const char *arg)
{
	char hint[VSX_SUGGEST_BUF], see[80];
	snprintf(see, sizeof see, " (see vsx %s --help)", command);
	cli_option_suggest(allowed, arg, hint, sizeof hint);
	return cli_error("%s: unknown option '%s'%s", command, arg, hint[0] ? hint : see);
}

/* -s KEY = VALUE, -s KEY= VALUE, -s KEY =VALUE, -s KEY VALUE: the shell
 * split what -s takes as one word; v is -s's value, next the words after */
static int set_split(const char *v, int nnext, char **next)
{
	const char *eq = strchr(v, '=');
	const char *n1 = nnext > 0 ? next[0] : NULL;
	double d;
	/* a word that is a value, not an option or a preset path */
	int value = n1 && (n1[0] != '-' || !vsx_parse_double(n1, &d)) && !strchr(n1, '/');
	char joined[160];
	if (!eq && n1 && n1[0] == '=')
		snprintf(joined, sizeof joined, "%.60s%.60s%.60s", v, n1,
			 n1[1] ? "" : nnext > 1 ? next[1] : "VALUE");
	else if ((!eq && value) || (eq && !eq[1] && value))
		snprintf(joined, sizeof joined, "%.60s%s%.60s", v, eq ? "" : "=", n1);
	else
		return 0;
	return cli_error("-s takes KEY=VALUE as one word, without spaces: -s %s", joined);
}

/* plot --metric KEY: a report key the power and map pictures draw */
static int parse_metric(const char *v, cli_args *a)
{
	const char *names[VSX_NMET];
	char list[VSX_NMET * 16], hint[VSX_SUGGEST_BUF];
	int n = cli_plot_metrics(names, VSX_NMET), k = vsx_metric_find(v);
	if (k >= 0 && vsx_view_metric_ok((vsx_metric)k)) {
		a->metric = k;
		return 0;
	}
	list[0] = '\0';
	for (int i = 0; i < n; i++)
		snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "",
			 names[i]);
	return cli_error("--metric must be one of %s, got '%s'%s", list, v,
			 vsx_suggest_list(v, names, (size_t)n, hint, sizeof hint));
}

/* optimize's --vary, --over, --robust at argv[*i]: 0 taken, -1 not
 * one of them, else the error's status */
static int optim_option(int argc, char **argv, int *i, cli_args *a)
{
	const char *v;
	vsx_err e;
	double pct;
	if ((v = opt_value(argc, argv, i, "--vary"))) {
		if (one_more("--vary", v, a->nvary, VSX_OPTIM_MAX_KEYS, "keys can be varied"))
			return CLI_USAGE;
		if (vsx_optim_axis_parse(v, &a->vary[a->nvary], &e))
			return cli_error("--vary: %s", e.msg);
		a->nvary++;
		return 0;
	}
	if ((v = opt_value(argc, argv, i, "--over"))) {
		if (need("--over", v))
			return CLI_USAGE;
		if (vsx_axis_parse(v, &a->over, &e))
			return cli_error("--over: %s", e.msg);
		a->have_over = 1;
		return 0;
	}
	if ((v = opt_value(argc, argv, i, "--robust"))) {
		if (need("--robust", v))
			return CLI_USAGE;
		if (vsx_parse_double(v, &pct) || !(pct > 0))
			return cli_error("--robust must be a positive number (a percentage), got '%s'", v);
		a->robust = pct;
		return 0;
	}
	return -1;
}

int cli_parse(int argc, char **argv, unsigned allowed, cli_args *a)
{
	const char *sets[512];
	int nsets = 0;
	const char *v;
	const char *command = a->command, *kind = a->kind;
	char hint[VSX_SUGGEST_BUF];
	memset(a, 0, sizeof *a);
	a->command = command;
	a->kind = kind;
	a->color = -1;
	a->metric = -1;
	vsx_params_default(&a->p);
	vsx_output_default(&a->out);
	for (int i = 0; i < argc; i++) {
		const char *arg = argv[i];
		if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
			a->help = 1;
			return CLI_OK;
		}
		if ((allowed & OPT_SET) && (!strcmp(arg, "-s") || !strncmp(arg, "-s", 2) ||
					    !strncmp(arg, "--set", 5))) {
			if (!strcmp(arg, "-s") || !strcmp(arg, "--set"))
				v = i + 1 < argc ? argv[++i] : "";
			else if (!strncmp(arg, "--set=", 6))
				v = arg + 6;
			else if (!strncmp(arg, "-s=", 3)) /* as --set= */
				v = arg + 3;
			else if (arg[1] == 's' && arg[2])
				v = arg + 2;
			else
				return unknown_option(command, allowed, arg);
			if (need("-s", v) || set_split(v, argc - i - 1, argv + i + 1))
				return CLI_USAGE;
			if (nsets == 512)
				return cli_error("too many -s options (at most 512)");
			sets[nsets++] = v;
			continue;
		}
		if ((allowed & OPT_FORMAT) && (v = opt_value(argc, argv, &i, "--format"))) {
			a->have_format = 1;
			int npy_ok = !strcmp(command, "map");
			a->npy = !strcmp(v, "npy");
			if (!strcmp(v, "csv"))
				a->csv = 1;
			else if (!strcmp(v, "tsv"))
				a->csv = 0;
			else if (a->npy && !npy_ok)
				return cli_error("%s: --format npy is for map's table alone; give tsv or csv",
						 command);
			else if (!a->npy)
				return cli_error("--format must be tsv%s csv%s, got '%s'%s", npy_ok ? "," : " or",
						 npy_ok ? " or npy" : "", v,
						 vsx_suggest_list(v, cli_formats, npy_ok ? 3 : 2, hint,
								  sizeof hint));
			continue;
		}
		if (allowed & OPT_RANGE) {
			const char *names[3] = { "--from", "--to", "--points" };
			int hit = -1;
			for (int k = 0; k < 3 && hit < 0; k++)
				if ((v = opt_value(argc, argv, &i, names[k])))
					hit = k;
			if (hit >= 0) {
				if (need(names[hit], v))
					return CLI_USAGE;
				vsx_err e;
				int st = hit == 2 ? vsx_sweep_parse_points("--points", v, &a->points, &e)
						  : vsx_sweep_parse_freq(names[hit], v, hit ? &a->to : &a->from, &e);
				if (st)
					return cli_error("%s", e.msg);
				*(hit == 2 ? &a->have_points : hit ? &a->have_to : &a->have_from) = 1;
				continue;
			}
		}
		if (allowed & OPT_AXES) {
			const char *names[3] = { "--x", "--y", "--z" };
			int hit = -1;
			for (int k = 0; k < 3 && hit < 0; k++)
				if ((v = opt_value(argc, argv, &i, names[k])))
					hit = k;
			if (hit >= 0) {
				vsx_err e;
				if (need(names[hit], v))
					return CLI_USAGE;
				if (vsx_axis_parse(v, &a->axis[hit], &e))
					return cli_error("%s: %s", names[hit], e.msg);
				a->have_axis[hit] = 1;
				continue;
			}
			if ((v = opt_value(argc, argv, &i, "--axis"))) {
				vsx_err e;
				if (one_more("--axis", v, a->nmore, VSX_MAP_MAX_AXES, "axes in a map"))
					return CLI_USAGE;
				if (vsx_axis_parse(v, &a->more[a->nmore], &e))
					return cli_error("--axis: %s", e.msg);
				a->nmore++;
				continue;
			}
			if ((v = opt_value(argc, argv, &i, "--shard"))) {
				if (need("--shard", v) || map_shard_parse(v, &a->shard))
					return CLI_USAGE;
				continue;
			}
		}
		if ((allowed & OPT_METRIC) && (v = opt_value(argc, argv, &i, "--metric"))) {
			vsx_err e;
			if (need("--metric", v))
				return CLI_USAGE;
			if (!(a->nmetrics = vsx_metric_parse_list(v, a->metrics, &e)))
				return cli_error("--metric: %s", e.msg);
			continue;
		}
		if (allowed & OPT_OPTIM) {
			int st = optim_option(argc, argv, &i, a);
			if (st > 0)
				return st;
			if (st == 0)
				continue;
		}
		if ((allowed & OPT_THREADS) && (v = opt_value(argc, argv, &i, "--threads"))) {
			long n;
			if (vsx_parse_int(v, &n) || n < 1 || n > 64)
				return cli_error("--threads must be a whole number from 1 to 64, got '%s'", v);
			a->threads = (int)n;
			continue;
		}
		if ((allowed & OPT_OUTDIR) && (!strcmp(arg, "-o") || (v = opt_value(argc, argv, &i, "--output")))) {
			if (!strcmp(arg, "-o"))
				v = i + 1 < argc ? argv[++i] : "";
			if (need("-o", v))
				return CLI_USAGE;
			a->outdir = v;
			continue;
		}
		if (allowed & OPT_PLOT) {
			long n;
			if (!strcmp(arg, "--ascii")) {
				a->ascii = 1;
				continue;
			}
			if (!strcmp(arg, "--color")) {
				a->color = 1;
				continue;
			}
			if (!strcmp(arg, "--no-color")) {
				a->color = 0;
				continue;
			}
			if ((v = opt_value(argc, argv, &i, "--width")) || (v = opt_value(argc, argv, &i, "--height"))) {
				int is_w = !strncmp(arg, "--width", 7);
				if (vsx_parse_int(v, &n) || n < 1 || n > 2000)
					return cli_error("%s must be a whole number from 1 to 2000, got '%s'",
							 is_w ? "--width" : "--height", v);
				if (is_w)
					a->width = (int)n;
				else
					a->height = (int)n;
				continue;
			}
			if ((v = opt_value(argc, argv, &i, "--svg"))) {
				if (need("--svg", v))
					return CLI_USAGE;
				a->svg = v;
				continue;
			}
			if ((v = opt_value(argc, argv, &i, "--pin"))) {
				if (need("--pin", v))
					return CLI_USAGE;
				a->pin = v;
				continue;
			}
			if ((v = opt_value(argc, argv, &i, "--metric"))) {
				if (need("--metric", v) || parse_metric(v, a))
					return CLI_USAGE;
				continue;
			}
			if ((v = opt_value(argc, argv, &i, "--key"))) {
				const vsx_param_info *pi = vsx_param_find(v);
				if (!pi || !(pi->flags & VSX_PF_MAPPABLE) || pi->name[0] != 'k')
					return cli_error("--key must be k_s, k_pi, k_po or k_p, got '%s'%s", v,
							 vsx_suggest_list(v, cli_stiffness_keys, 4, hint,
									  sizeof hint));
				a->key = pi;
				continue;
			}
		}
		if (arg[0] == '-' && arg[1] != '\0')
			return unknown_option(command, allowed, arg);
		if (allowed & OPT_MANY) {
			if (a->npresets == 256)
				return cli_error("too many presets (at most 256)");
			a->presets[a->npresets++] = arg;
			continue;
		}
		if (a->preset)
			return cli_error("%s: one preset only, got '%s' and '%s'", command, a->preset, arg);
		a->preset = arg;
	}
	vsx_err e;
	if (a->preset && vsx_places_resolve(a->preset, a->preset_path, sizeof a->preset_path, NULL, &e))
		return cli_error("%s", e.msg);
	if (a->preset && vsx_preset_read(a->preset_path, &a->p, &a->out, NULL, &e))
		return cli_error("%s", e.msg);
	for (int i = 0; i < nsets; i++)
		if (vsx_param_assign(&a->p, sets[i], &e))
			return cli_error("-s %s: %s", sets[i], e.msg);
	if (vsx_params_check(&a->p, &e))
		return cli_error("%s", e.msg);
	cli_warn_unused(a, sets, nsets);
	return CLI_OK;
}
