#include <string.h>

#include "cli.h"
#include "vsx/num.h"
#include "vsx/places.h"

void help_main(FILE *fp)
{
	fputs("usage: vsx [PRESET]                  the explorer (terminal UI)\n"
	      "       vsx --tour                    the explorer's guided tour of the paper\n"
	      "                  (both with [--theme auto|dark|light|mono] [--no-mouse])\n"
	      "       vsx report [PRESET] [-s KEY=VALUE]...\n"
	      "       vsx bode   [PRESET] [-s ...] [--from HZ] [--to HZ] [--points N]\n"
	      "       vsx map    [PRESET] [-s ...] --x KEY:FROM:TO:N [--y ...] [--z ...]\n"
	      "                  [--axis KEY:FROM:TO:N]... [--shard K/N]\n"
	      "       vsx laws   [PRESET] [-s ...] [--from HZ] [--to HZ] [--points N]\n"
	      "       vsx optimize [PRESET] [-s ...] --vary KEY:FROM:TO [--vary ...] [--metric KEY]\n"
	      "                  [--robust PCT] [--over KEY:FROM:TO:N]\n"
	      "       vsx batch  PRESET... [-o DIR]\n"
	      "       vsx plot   bode|modes|power|map|laws|drive|spectrum|time [PRESET] [-s ...]\n"
	      "                  [--width W] [--height H] [--ascii] [--color|--no-color]\n"
	      "                  [--key K] [--metric KEY] [--pin PRESET] [--svg FILE]\n"
	      "       vsx --help | --version | COMMAND --help\n"
	      "\n"
	      "Dynamics of variable-stiffness actuators (SEA, PEA, SoPEA, SiPEA, SioPEA):\n"
	      "transfer functions, characteristic frequencies, mode shapes, average power\n"
	      "by inverse dynamics and stiffness adjustment laws. Tables are tab-separated\n"
	      "(--format csv for CSV); numbers print so that they read back exactly.\n"
	      "\n",
	      fp);
	vsx_places pl;
	char where[VSX_PLACES_MAX * VSX_PATH_MAX];
	vsx_places_init(&pl, VSX_PLACES_ALL);
	fprintf(fp,
		"PRESET is a file (a word with a '/', or a file that exists) or a preset NAME,\n"
		"found as NAME.preset in %s.\n\n",
		vsx_places_describe(&pl, where, sizeof where));
	help_keys(fp);
	fputs("\nExit status: 0 success, 1 failure while writing, 2 bad input.\n"
	      "See vsx(1) for the output columns and the preset format.\n",
	      fp);
}

void help_keys(FILE *fp)
{
	fputs("Keys (presets, -s KEY=VALUE, map axes):\n", fp);
	int w = 0;
	for (size_t i = 0; i < vsx_param_count; i++)
		if ((int)strlen(vsx_param_table[i].name) > w)
			w = (int)strlen(vsx_param_table[i].name);
	for (size_t i = 0; i < vsx_param_count; i++) {
		const vsx_param_info *pi = &vsx_param_table[i];
		char def[64] = "", range[96] = "";
		vsx_params d;
		vsx_params_default(&d);
		vsx_param_format(&d, pi, def, sizeof def);
		if (pi->type == VSX_PT_DOUBLE || pi->type == VSX_PT_INT) {
			char lo[VSX_NUM_BUF], hi[VSX_NUM_BUF];
			/* an integer's zero word stands for 0: the range starts at 1 */
			int zint = pi->zero && pi->type == VSX_PT_INT;
			snprintf(lo, sizeof lo, "%g", pi->tiny > 0 ? pi->tiny : pi->min + zint);
			snprintf(hi, sizeof hi, "%g", pi->max);
			snprintf(range, sizeof range, "%s%s%s%s..%s", pi->zero ? pi->zero : "",
				 pi->zero ? "," : "",
				 pi->tiny > 0 ? "" : (pi->flags & VSX_PF_MIN_OPEN) ? ">" : "", lo, hi);
		}
		fprintf(fp, "  %-*s %-9s %-10s %-12s %s%s\n", w, pi->name, pi->unit[0] ? pi->unit : "-",
			def[0] ? def : "-", range[0] ? range : "", pi->help,
			(pi->flags & VSX_PF_MAPPABLE) ? " (map axis)" : "");
	}
}

static const struct {
	const char *name, *text;
} commands[] = {
	{ "report",
	  "usage: vsx report [PRESET] [-s KEY=VALUE]... [--format tsv|csv]\n"
	  "One KEY<TAB>VALUE line each: topology k_s k_pi k_po k_p freq_hz amp_deg\n"
	  "f_n1_hz f_n2_hz f_a_hz u1 u2 mag_qo_db phase_qo_deg mag_qi_db phase_qi_deg\n"
	  "p_avg_w p_dd_w p_peak_w e_cycle_j k_s_antiresonance k_s_natural k_p_natural\n"
	  "trajectory_harmonics, then the drive's p_pos_w p_elec_w p_joule_w tau_rms_nm\n"
	  "tau_peak_nm qd_peak_rads i_rms_a i_peak_a u_peak_v p_dd_elec_w drive_ok.\n"
	  "A value the topology does not have is nan.\n" },
	{ "bode",
	  "usage: vsx bode [PRESET] [-s KEY=VALUE]... [--from HZ] [--to HZ] [--points N]\n"
	  "Frequency response of q_o/tau_i and q_i/tau_i (dB re 1 rad/Nm, deg), log-spaced\n"
	  "from --from to --to inclusive (default 0.1 to 10 Hz, 400 points). Columns:\n"
	  "freq_hz mag_qo_db phase_qo_deg mag_qi_db phase_qi_deg.\n" },
	{ "map",
	  "usage: vsx map [PRESET] [-s KEY=VALUE]... --x KEY:FROM:TO:N [--y ...] [--z ...]\n"
	  "               [--axis KEY:FROM:TO:N]... [--shard K/N] [--threads N]\n"
	  "               [--metric KEY[,KEY...]] [--format tsv|csv|npy]\n"
	  "Average power over a linear grid of one to six of k_s k_pi k_po k_p freq_hz\n"
	  "amp_deg gear_ratio (both ends included): --x --y --z, then each --axis.\n"
	  "Columns: the varied keys, p_avg_w, p_dd_w; the first key varies slowest.\n"
	  "--metric: other value columns, up to 16 of the report's p_avg_w p_dd_w\n"
	  "p_peak_w p_pos_w p_elec_w p_joule_w tau_rms_nm tau_peak_nm qd_peak_rads\n"
	  "i_rms_a i_peak_a u_peak_v p_dd_elec_w. --shard K/N: only the K-th of N\n"
	  "contiguous blocks of the rows (the header in shard 1); the N shards\n"
	  "concatenated are the whole table. --format npy: a NumPy .npy file (each\n"
	  "shard one of its rows), never to a terminal.\n" },
	{ "laws",
	  "usage: vsx laws [PRESET] [-s KEY=VALUE]... [--from HZ] [--to HZ] [--points N]\n"
	  "Stiffness adjustment laws over a linear frequency grid (default 0.1 to 3.5 Hz,\n"
	  "400 points). Columns: freq_hz k_s_antiresonance k_s_natural k_p_natural\n"
	  "k_s_natural_mode k_pi_natural k_pi_natural_mode k_po_antiresonance k_po_natural\n"
	  "k_po_natural_mode: the k_s laws (the parallel springs fixed), the PEA's k_p law,\n"
	  "the laws of the parallel springs (k_s and the other spring fixed), and the mode\n"
	  "(1 or 2) each natural-frequency law tunes; nan where the topology has no such\n"
	  "law or no positive stiffness exists.\n" },
	{ "optimize",
	  "usage: vsx optimize [PRESET] [-s KEY=VALUE]... --vary KEY:FROM:TO [--vary ...]\n"
	  "                    [--metric KEY] [--robust PCT] [--over KEY:FROM:TO:N]\n"
	  "                    [--format tsv|csv]\n"
	  "The global minimum of a metric (default p_avg_w; any power or torque key of\n"
	  "report) over one to four --vary ranges of k_s k_pi k_po k_p freq_hz amp_deg\n"
	  "gear_ratio. Prints KEY<TAB>VALUE lines: the varied keys at the optimum, the\n"
	  "metric there, p_dd_w; with --robust PCT, KEY_lo and KEY_hi of each varied key:\n"
	  "its interval around the optimum (the others held, within its range) where the\n"
	  "metric stays at or below (1 + PCT/100) times the optimum. --over KEY:FROM:TO:N:\n"
	  "one optimum per value of KEY, a table with the columns KEY, the varied keys, the\n"
	  "metric (and KEY_lo KEY_hi with --robust). Ties, flat directions and optima at\n"
	  "an end of a range are noted on stderr. The method: vsx(1).\n" },
	{ "plot",
	  "usage: vsx plot KIND [PRESET] [-s KEY=VALUE]... [--width W] [--height H] [--ascii]\n"
	  "                [--color | --no-color] [--key k_s|k_pi|k_po|k_p] [--metric KEY]\n"
	  "                [--pin PRESET] [--svg FILE]\n"
	  "       vsx plot spectrum [PRESET] [-s KEY=VALUE]... --format tsv|csv\n"
	  "Prints the picture the explorer draws: KIND bode, modes, power, map, laws,\n"
	  "drive (the motor's torque over its speed against its limits), spectrum\n"
	  "(harmonics of q_o, tau_o, tau_i as stems; --format prints their table) or\n"
	  "time (q_o, q_i, tau_i, the power P with its negative part hatched, the\n"
	  "motor's current and voltage over one period, beside the direct drive's),\n"
	  "sized to the terminal or W x H (default 80 x 24 when not a terminal). Braille\n"
	  "in a UTF-8 locale, ASCII with --ascii or otherwise; colour on a terminal unless\n"
	  "NO_COLOR is set. --key: the stiffness the power and laws pictures vary.\n"
	  "--metric KEY: the report key the power and map pictures draw and the laws\n"
	  "picture's optimal stiffness minimises (default p_avg_w; p_peak_w p_pos_w\n"
	  "p_elec_w p_joule_w tau_rms_nm tau_peak_nm qd_peak_rads i_rms_a i_peak_a\n"
	  "u_peak_v). The map marks the optimum of its plane O (vsx optimize over its\n"
	  "two axes), the laws picture draws the optimal stiffness at 35 frequencies.\n"
	  "--pin PRESET: that preset's curves too (read over the default), dotted and\n"
	  "named 'pin ...' in the legend, as the explorer's P pins a state; not spectrum.\n"
	  "--svg FILE (- for standard output): the same picture as an SVG file for slides\n"
	  "and documents, W x H cells (default 100 x 30) of 8 x 16 px, the curves as lines\n"
	  "through their data, the map on the viridis scale, in colour unless --no-color.\n" },
	{ "batch",
	  "usage: vsx batch PRESET... [-o DIR] [--format tsv|csv]\n"
	  "Runs the [output] section of each preset (outputs = report, bode, map, laws;\n"
	  "bode_from bode_to bode_points laws_from laws_to laws_points map_x map_y map_z\n"
	  "map_metric format) into DIR (default .), one file PRESET-KIND.tsv per preset\n"
	  "and kind.\n" },
};

int help_command(const char *command, FILE *fp)
{
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
		if (!strcmp(commands[i].name, command)) {
			fputs(commands[i].text, fp);
			if (strcmp(command, "batch")) {
				fputc('\n', fp);
				help_keys(fp);
			}
			return 0;
		}
	return -1;
}
