/* The readout under the pane: the model's line, the motion's line and
 * the pinned state's, each fitted to the width by leaving out whole
 * items from the end. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui.h"

/* four significant digits, trailing zeros kept (67.00: every digit
 * shown is known; five would not fit 80 columns); 0 as it is, - for nan */
void readout_num(char *buf, size_t len, double v)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else if (v == 0)
		snprintf(buf, len, "0");
	else
		snprintf(buf, len, "%#.4g", v);
}

/* a slider's value: exact where six significant digits are (a step, a
 * typed 123.25), else the readout's four (a snap to a law: 119.4 on
 * both) */
void readout_value(char *buf, size_t len, double v)
{
	snprintf(buf, len, "%.6g", v);
	if (strtod(buf, NULL) != v)
		snprintf(buf, len, "%.4g", v);
}

static void short_val(char *buf, size_t len, double v, const char *unit)
{
	char n[16];
	readout_num(n, sizeof n, v);
	snprintf(buf, len, "%s%s%s", n, unit[0] && !isnan(v) ? " " : "", isnan(v) ? "" : unit);
}

/* items joined by two blanks, or one where that is too wide; the items
 * that do not fit whole are left out, never cut. Returns the gap, 0
 * when items were left out. */
int readout_fit(char *out, size_t len, int width, char it[][64], int n)
{
	for (int gap = 2; gap >= 1; gap--) {
		size_t used = 0;
		out[0] = '\0';
		int k;
		for (k = 0; k < n; k++) {
			size_t need = strlen(it[k]) + (k ? (size_t)gap : 0);
			if (used + need > (size_t)width || used + need >= len)
				break;
			used += (size_t)snprintf(out + used, len - used, "%s%s", k ? (gap == 2 ? "  " : " ") : "",
						 it[k]);
		}
		if (k == n)
			return gap;
	}
	return 0;
}

/* "f_n 0.4957 1.689 Hz": a second value only where there is one */
static void pair(char *out, size_t len, const char *name, double v1, double v2, const char *unit)
{
	char a1[24], a2[24];
	int any = !(isnan(v1) && isnan(v2));
	short_val(a1, sizeof a1, v1, "");
	short_val(a2, sizeof a2, v2, "");
	snprintf(out, len, "%s %s%s%s%s%s", name, a1, isnan(v2) ? "" : " ", isnan(v2) ? "" : a2,
		 unit[0] && any ? " " : "", any ? unit : "");
}

/* the items fitted, item k replaced by its shorter form (a unit left
 * out) where that keeps two blanks or keeps an item that would drop */
static void fit_short(char *out, size_t len, int width, char it[][64], int n, int k,
		      const char *shorter)
{
	char with[256];
	int gap = readout_fit(with, sizeof with, width, it, n);
	if (gap < 2) {
		snprintf(it[k], sizeof it[k], "%s", shorter);
		if (readout_fit(out, len, width, it, n) == 2 || !gap)
			return;
	}
	snprintf(out, len, "%s", with);
}

/* the model's line: frequencies, mode shapes, laws; the unit of the
 * laws goes before a law does */
void readout_model(const app *a, char *out, size_t len)
{
	const vsx_report *r = &a->live.rep;
	char it[5][64], v1[32], v2[32];
	pair(it[0], sizeof it[0], "f_n", r->modes.f_n1, r->modes.f_n2, "Hz");
	short_val(v1, sizeof v1, r->modes.f_a, "Hz");
	snprintf(it[1], sizeof it[1], "f_a %s", v1);
	pair(it[2], sizeof it[2], "u", r->modes.u1, r->modes.u2, "");
	if (a->s.p.topology == VSX_PEA) {
		short_val(v1, sizeof v1, r->laws.k_p_natural, "Nm/rad");
		snprintf(it[3], sizeof it[3], "law k_p %s", v1);
		readout_fit(out, len, a->cols, it, 4);
		return;
	}
	short_val(v1, sizeof v1, r->laws.k_s_antiresonance, "");
	short_val(v2, sizeof v2, r->laws.k_s_natural, "Nm/rad");
	snprintf(it[3], sizeof it[3], "k_s,a %s", v1);
	snprintf(it[4], sizeof it[4], "k_s,n %s", v2);
	char bare[64];
	short_val(v2, sizeof v2, r->laws.k_s_natural, "");
	snprintf(bare, sizeof bare, "k_s,n %s", v2); /* before one blank with the unit */
	fit_short(out, len, a->cols, it, 5, 4, bare);
}

/* the motion's line: the metric, the direct drive's value of it and
 * their ratio, the drive's RMS torque, peak current and limits */
void readout_drive(const app *a, char *out, size_t len)
{
	const vsx_report *r = &a->live.rep;
	const vsx_metric_info *mi = &vsx_metric_table[a->metric];
	double v = vsx_metric_get(a->metric, &r->power, &r->drive);
	char it[6][64], v1[32];
	int n = 0;
	short_val(v1, sizeof v1, v, mi->unit);
	snprintf(it[n++], sizeof it[0], "%s %s", mi->label, v1);
	char dd[64];
	short_val(v1, sizeof v1, a->live.metric_dd, "");
	snprintf(dd, sizeof dd, "dd %s", v1); /* without the metric's unit where that fits better */
	short_val(v1, sizeof v1, a->live.metric_dd, mi->unit);
	snprintf(it[n++], sizeof it[0], "dd %s", v1);
	if (isfinite(v / a->live.metric_dd)) {
		short_val(v1, sizeof v1, v / a->live.metric_dd, "");
		snprintf(it[n++], sizeof it[0], "x%s", v1);
	}
	short_val(v1, sizeof v1, r->drive.tau_rms, "Nm");
	snprintf(it[n++], sizeof it[0], "tau_rms %s", v1);
	short_val(v1, sizeof v1, r->drive.i_peak, "A");
	snprintf(it[n++], sizeof it[0], "I_peak %s", v1);
	if (!isnan(r->drive.ok))
		snprintf(it[n++], sizeof it[0], "%s", r->drive.ok > 0 ? "drive ok" : "over limit");
	fit_short(out, len, a->cols, it, n, 1, dd);
}


/* "sea k_s=50 2.5 Hz g off": the topology, its stiffnesses (as the
 * sliders show them), the frequency and what is switched off */
void readout_state(const vsx_params *p, char *out, size_t len)
{
	int used = snprintf(out, len, "%s", vsx_topology_names[p->topology]);
	static const char *const keys[] = { "k_s", "k_pi", "k_po", "k_p" };
	for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
		const vsx_param_info *pi = vsx_param_find(keys[k]);
		char v[32];
		readout_value(v, sizeof v, vsx_param_get_double(p, pi));
		if (vsx_param_applies(p, pi) && used >= 0 && (size_t)used < len)
			used += snprintf(out + used, len - (size_t)used, " %s=%s", keys[k], v);
	}
	char f[32];
	readout_value(f, sizeof f, p->freq_hz);
	if (used >= 0 && (size_t)used < len)
		snprintf(out + used, len - (size_t)used, " %s Hz%s%s", f, p->gravity ? "" : " g off",
			 p->input_inertia ? "" : " i off");
}

/* "pin sea k_s=50 2.5 Hz  P_avg 323 W  live/pin 0.2476  f_n ...": what
 * was pinned, its metric and the live one's ratio to it first */
void readout_pin(const app *a, char *out, size_t len)
{
	const derived *d = &a->pinned;
	char it[6][64], v1[32], st[56];
	int n = 0;
	readout_state(&a->s.pin, st, sizeof st);
	snprintf(it[n++], sizeof it[0], "pin %s", st);
	if (!d->ok) {
		snprintf(it[n++], sizeof it[0], "%.60s", d->err);
		readout_fit(out, len, a->cols, it, n);
		return;
	}
	const vsx_metric_info *mi = &vsx_metric_table[a->metric];
	short_val(v1, sizeof v1, d->metric, mi->unit);
	snprintf(it[n++], sizeof it[0], "%s %s", mi->label, v1);
	if (a->live.ok && isfinite(a->live.metric / d->metric)) {
		short_val(v1, sizeof v1, a->live.metric / d->metric, "");
		snprintf(it[n++], sizeof it[0], "live/pin %s", v1);
	}
	const vsx_modes *m = &d->rep.modes;
	pair(it[n++], sizeof it[0], "f_n", m->f_n1, m->f_n2, "Hz");
	if (!isnan(m->f_a)) {
		short_val(v1, sizeof v1, m->f_a, "Hz");
		snprintf(it[n++], sizeof it[0], "f_a %s", v1);
	}
	readout_fit(out, len, a->cols, it, n);
}
