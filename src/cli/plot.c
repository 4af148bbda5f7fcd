/* vsx plot KIND: the explorer's pictures on standard output, for
 * handouts, slides and scripts. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "cli.h"
#include "vsx/num.h"
#include "vsx/power.h"
#include "vsx/places.h"
#include "vsx/suggest.h"
#include "vsx/text.h"
#include "vsx/traj.h"
#include "vsx/views.h"


static void term_size(int *w, int *h)
{
	struct winsize ws;
	*w = 80;
	*h = 24;
	if (isatty(STDOUT_FILENO) && !ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) && ws.ws_col > 0) {
		*w = ws.ws_col;
		*h = ws.ws_row > 1 ? ws.ws_row - 1 : ws.ws_row;
		return;
	}
	const char *c = getenv("COLUMNS"), *l = getenv("LINES");
	long v;
	if (c && !vsx_parse_int(c, &v) && v > 0 && v < 10000)
		*w = (int)v;
	if (l && !vsx_parse_int(l, &v) && v > 0 && v < 10000)
		*h = (int)v;
}

static int write_text(const vsx_grid *g, int color)
{
	if (vsx_grid_print(g, stdout, color) || fflush(stdout))
		return cli_error("write error on standard output"), CLI_FAIL;
	return CLI_OK;
}

/* the spectrum picture's numbers: harmonic, frequency, amplitudes */
static int write_spectrum(const vsx_params *p, int csv)
{
	double q[VSX_SPECTRUM_NH], to[VSX_SPECTRUM_NH], ti[VSX_SPECTRUM_NH];
	vsx_err e;
	int n = vsx_power_spectrum(p, VSX_SPECTRUM_NH, q, to, ti, &e);
	if (n < 0)
		return cli_error("%s", e.msg);
	static const char *const head[] = { "harmonic", "f_hz", "q_o_deg", "tau_o_nm", "tau_i_nm" };
	table t;
	if (table_open(&t, stdout, csv))
		return cli_error("plot: out of memory");
	table_header(&t, head, 5);
	for (int k = 0; k < n; k++) {
		table_num(&t, k);
		table_num(&t, k * p->freq_hz);
		table_num(&t, q[k]);
		table_num(&t, to[k]);
		table_num(&t, ti[k]);
		table_end_row(&t);
	}
	if (table_close(&t))
		return cli_error("write error on standard output"), CLI_FAIL;
	return CLI_OK;
}

static int write_svg(const char *path, const vsx_grid *g, int color)
{
	if (!strcmp(path, "-")) {
		if (vsx_grid_svg(g, stdout, color) || fflush(stdout))
			return cli_error("write error on standard output"), CLI_FAIL;
		return CLI_OK;
	}
	out_file f;
	if (out_file_open(&f, "plot", path))
		return CLI_FAIL;
	int st = CLI_OK;
	if (vsx_grid_svg(g, f.fp, color))
		st = (cli_error("plot: write error on %s", path), CLI_FAIL);
	return out_file_commit(&f, "plot", st);
}

/* --pin PRESET: the state to compare with, read over the default (a
 * picture without the motion draws it at a sine) */
static int load_pin(const char *name, int moves, vsx_params *pin, vsx_report *r)
{
	char path[VSX_PATH_MAX], note[256];
	vsx_err e;
	vsx_params_default(pin);
	if (vsx_places_resolve(name, path, sizeof path, NULL, &e) ||
	    vsx_preset_read(path, pin, NULL, NULL, &e) || vsx_params_check(pin, &e) ||
	    (moves && vsx_traj_check(pin, 1, note, sizeof note, &e)))
		return cli_error("--pin %s: %s", name, e.msg);
	vsx_params rp = *pin;
	if (!moves)
		rp.trajectory = VSX_TRAJ_SINE;
	if (vsx_report_compute(&rp, r, &e))
		return cli_error("--pin %s: %s", name, e.msg);
	return CLI_OK;
}

/* the laws with the optimal stiffness over frequency */
static int plot_laws(const vsx_view *v, vsx_grid *g)
{
	vsx_optim_axis ax;
	vsx_axis over;
	vsx_optim_result opt[VSX_VIEW_LAWS_NOPT];
	vsx_err e;
	vsx_view_laws_optimum_of(v->stiffness, &ax, &over);
	if (vsx_view_laws_optimum(v->p, &ax, &over, v->metric, NULL, opt, &e))
		return cli_error("plot: the optimal %s: %s", ax.key->name, e.msg);
	vsx_view_laws(v, &over, opt, NULL, g);
	return CLI_OK;
}

int cmd_plot(int argc, char **argv)
{
	if (argc < 1 || argv[0][0] == '-') {
		if (argc >= 1 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"))) {
			help_command("plot", stdout);
			return CLI_OK;
		}
		return cli_error("plot: name a picture: bode, modes, power, map, laws, drive, spectrum "
				 "or time");
	}
	int kind = -1;
	for (size_t k = 0; k < cli_nplot_kinds; k++)
		if (!strcmp(argv[0], cli_plot_kinds[k]))
			kind = (int)k;
	char hint[VSX_SUGGEST_BUF];
	if (kind < 0)
		return cli_error("plot: unknown picture '%s' (bode, modes, power, map, laws, drive, "
				 "spectrum, time)%s",
				 argv[0], vsx_suggest_list(argv[0], cli_plot_kinds, cli_nplot_kinds, hint,
							   sizeof hint));
	cli_args a;
	a.command = "plot";
	a.kind = cli_plot_kinds[kind];
	int st = cli_parse(argc - 1, argv + 1, cli_command_find("plot")->opts, &a);
	if (st)
		return st;
	if (a.help) {
		help_command("plot", stdout);
		return CLI_OK;
	}
	int metric = !strcmp(a.kind, "power") || !strcmp(a.kind, "map") || !strcmp(a.kind, "laws");
	if (a.pin && !strcmp(a.kind, "spectrum"))
		return cli_error("plot: --pin applies to bode, modes, power, map, laws, drive and time, "
				 "not spectrum");
	if (a.metric >= 0 && !metric)
		return cli_error("plot: --metric applies to the power, map and laws pictures, not %s",
				 a.kind);
	int spectrum = !strcmp(a.kind, "spectrum");
	if (a.have_format && !spectrum)
		return cli_error("plot: --format prints the table of the spectrum picture, not of %s",
				 a.kind);
	if (a.have_format && a.svg)
		return cli_error("plot: --format prints a table, --svg a picture: one of them");
	/* bode and modes draw nothing of the motion but its frequency */
	int moves = metric || !strcmp(a.kind, "spectrum") || !strcmp(a.kind, "drive") ||
		    !strcmp(a.kind, "time");
	if (moves && (st = cli_trajectory(&a.p)))
		return st;
	if (a.have_format)
		return write_spectrum(&a.p, a.csv);
	/* a picture for a file: its own size and colours, braille whatever
	 * the locale (it is drawn, not printed) */
	int w = 100, h = 30;
	if (!a.svg)
		term_size(&w, &h);
	if (a.width)
		w = a.width;
	if (a.height)
		h = a.height;
	const char *nc = getenv("NO_COLOR");
	int color = a.color >= 0 ? a.color
			: a.svg ? 1 : isatty(STDOUT_FILENO) && !(nc && nc[0]);
	int braille = !a.ascii && (a.svg || cli_utf8());

	vsx_report r;
	vsx_err e;
	vsx_params rp = a.p;
	if (!moves)
		rp.trajectory = VSX_TRAJ_SINE;
	if (vsx_report_compute(&rp, &r, &e))
		return cli_error("%s", e.msg);
	const vsx_param_info *stiff = a.key ? a.key : vsx_view_default_stiffness(&a.p);
	char why[64];
	if (vsx_param_unused_why(&a.p, stiff, why, sizeof why))
		return cli_error("plot: %s has no effect %s", stiff->name, why);
	static vsx_params pin;
	static vsx_report pr;
	if (a.pin && (st = load_pin(a.pin, moves, &pin, &pr)))
		return st;
	vsx_view v = { .p = &a.p, .r = &r, .braille = braille, .color = color, .stiffness = stiff,
		       .phase = 1.5707963267948966, .paused = -1,
		       .metric = a.metric >= 0 ? (vsx_metric)a.metric : VSX_MET_P_AVG,
		       .pin_p = a.pin ? &pin : NULL, .pin_r = a.pin ? &pr : NULL };
	vsx_grid g;
	if (vsx_grid_alloc(&g, w, h) || (a.svg && vsx_grid_record(&g))) {
		vsx_grid_free(&g);
		return cli_error("plot: out of memory");
	}
	st = CLI_OK;
	switch (kind) {
	case 0: vsx_view_bode(&v, &g); break;
	case 1: vsx_view_modes(&v, &g); break;
	case 2: vsx_view_power(&v, &g); break;
	case 3: {
		vsx_axis ax[2];
		vsx_params base;
		vsx_map m;
		vsx_view_map_grid(&v, w, h, ax, &base);
		if (vsx_map_run_metric(&m, &base, ax, 2, v.metric, 0, NULL, NULL, &e)) {
			st = cli_error("plot: %s", e.msg);
			break;
		}
		vsx_optim_result opt;
		if (vsx_view_map_optimum(v.p, &base, ax, v.metric, NULL, &opt, &e)) {
			vsx_map_free(&m);
			st = cli_error("plot: the optimum of the map: %s", e.msg);
			break;
		}
		vsx_view_map(&v, &m, &opt, NULL, &g);
		vsx_map_free(&m);
		break;
	}
	case 4: st = plot_laws(&v, &g); break;
	case 5: vsx_view_drive(&v, &g); break;
	case 7: vsx_view_time(&v, &g); break;
	default: vsx_view_spectrum(&v, &g); break;
	}
	if (st == CLI_OK)
		st = a.svg ? write_svg(a.svg, &g, color) : write_text(&g, color);
	vsx_grid_free(&g);
	return st;
}
