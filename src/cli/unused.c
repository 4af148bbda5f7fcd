/* Warnings for -s keys that change nothing in a command's output: a
 * wrong number is worse than a warning, and a key silently ignored
 * looks like one. */
#include <string.h>

#include "cli.h"

/* groups of keys some outputs do not use */
enum { FREQ = 1, TRAJ = 2, DAMP = 4, DRIVE = 8 };

static const struct {
	const char *command, *kind; /* kind: plot's picture, NULL: any */
	unsigned unused;
	const char *why;
} rules[] = {
	{ "bode", NULL, FREQ | TRAJ, "its frequencies are --from to --to" },
	{ "bode", NULL, DRIVE, "the drive is not in the frequency response" },
	{ "laws", NULL, FREQ | TRAJ | DAMP | DRIVE, "the laws are of the undamped model, over --from to --to" },
	{ "map", NULL, DAMP, "the power is computed without damping" },
	{ "map", NULL, DRIVE, "no --metric of the drive is asked for" },
	{ "optimize", NULL, DAMP, "the power is computed without damping" },
	{ "optimize", NULL, DRIVE, "its metric is not one of the drive" },
	{ "plot", "bode", TRAJ | DRIVE, "of the trajectory only its frequency is drawn" },
	{ "plot", "modes", FREQ | TRAJ | DAMP | DRIVE, "the modes are of the undamped model" },
	{ "plot", "power", DAMP, "the power is computed without damping" },
	{ "plot", "power", DRIVE, "its metric is not one of the drive" },
	{ "plot", "map", DAMP, "the power is computed without damping" },
	{ "plot", "map", DRIVE, "its metric is not one of the drive" },
	{ "plot", "laws", DAMP, "the laws and the optimum are of the undamped model" },
	{ "plot", "laws", DRIVE, "its metric is not one of the drive" },
	{ "plot", "spectrum", DAMP, "the inverse dynamics have no damping" },
	{ "plot", "spectrum", DRIVE, "the spectra are of q_o, tau_o and tau_i" },
};

static unsigned group(const char *n)
{
	if (!strcmp(n, "freq_hz"))
		return FREQ;
	if (!strcmp(n, "amp_deg") || !strcmp(n, "trajectory") || !strcmp(n, "harmonics") ||
	    !strcmp(n, "trajectory_file") || !strcmp(n, "trajectory_harmonics"))
		return TRAJ;
	if (n[0] == 'd' && n[1] == '_' && strcmp(n, "d_fric")) /* d_fric: the drive's friction */
		return DAMP;
	const vsx_param_info *pi = vsx_param_find(n);
	if (pi && !strcmp(pi->section, "drive"))
		return DRIVE;
	return 0;
}

/* map and plot draw the drive only for a metric of the drive */
static int asks_drive(const cli_args *a)
{
	for (int k = 0; k < a->nmetrics; k++)
		if (vsx_metric_table[a->metrics[k]].drive)
			return 1;
	return a->metric >= 0 && vsx_metric_table[a->metric].drive;
}

static const char *command_why(const cli_args *a, const vsx_param_info *pi)
{
	unsigned g = group(pi->name);
	for (size_t i = 0; i < sizeof rules / sizeof rules[0]; i++)
		if (!strcmp(rules[i].command, a->command) &&
		    (!rules[i].kind || (a->kind && !strcmp(rules[i].kind, a->kind))) &&
		    (rules[i].unused & g) && !(g == DRIVE && asks_drive(a) &&
					       (!strcmp(a->command, "map") || !strcmp(a->command, "plot") ||
						!strcmp(a->command, "optimize"))))
			return rules[i].why;
	return NULL;
}

void cli_warn_unused(const cli_args *a, const char *const *sets, int nsets)
{
	for (int i = 0; i < nsets; i++) {
		char key[64], why[64];
		size_t n = strcspn(sets[i], "=");
		while (n > 0 && (sets[i][n - 1] == ' ' || sets[i][n - 1] == '\t'))
			n--;
		snprintf(key, sizeof key, "%.*s", (int)(n < sizeof key ? n : sizeof key - 1), sets[i]);
		const vsx_param_info *pi = vsx_param_find(key);
		const char *cw;
		if (!pi)
			continue;
		if (!strcmp(pi->name, "periods")) {
			cli_warning("-s %s has no effect: the orbit is periodic, no output depends on periods",
				    sets[i]);
		} else if (vsx_param_unused_why(&a->p, pi, why, sizeof why)) {
			cli_warning("-s %s has no effect %s", sets[i], why);
		} else if ((cw = command_why(a, pi))) {
			cli_warning("-s %s has no effect on vsx %s%s%s (%s)", sets[i], a->command,
				    a->kind ? " " : "", a->kind ? a->kind : "", cw);
		} else if (a->have_over && a->over.key == pi) {
			cli_warning("-s %s has no effect: --over sweeps %s", sets[i], pi->name);
		} else {
			for (int k = 0; k < 3 + a->nmore; k++) {
				const vsx_axis *ax = k < 3 ? &a->axis[k] : &a->more[k - 3];
				if ((k >= 3 || a->have_axis[k]) && ax->key == pi) {
					cli_warning("-s %s has no effect: %s varies %s", sets[i],
						    cli_axis_option(k), pi->name);
					break;
				}
			}
		}
	}
}
