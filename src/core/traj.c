#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "fftplan.h"
#include "vsx/fft.h"
#include "vsx/num.h"
#include "vsx/traj.h"

static const double DEG = M_PI / 180;

int vsx_traj_same(const vsx_traj *a, const vsx_traj *b)
{
	if (a->c0 != b->c0 || a->nh != b->nh)
		return 0;
	for (int i = 0; i < a->nh; i++)
		if (a->a[i] != b->a[i] || a->b[i] != b->b[i])
			return 0;
	return 1;
}

int vsx_traj_init(vsx_traj *tr, const vsx_params *p, vsx_err *e)
{
	memset(tr, 0, sizeof *tr);
	switch (p->trajectory) {
	case VSX_TRAJ_SINE:
		tr->nh = 1;
		tr->b[0] = p->amp_deg * DEG;
		return VSX_OK;
	case VSX_TRAJ_HARMONICS:
		if (p->n_harm < 1)
			return vsx_err_set(e, VSX_EINVAL, "trajectory = harmonics needs harmonics");
		tr->nh = p->n_harm;
		for (int h = 0; h < p->n_harm; h++) {
			double A = p->harm_amp[h] * DEG, ph = p->harm_phase[h] * DEG;
			tr->a[h] = A * sin(ph);
			tr->b[h] = A * cos(ph);
		}
		return VSX_OK;
	case VSX_TRAJ_FILE:
		if (!p->trajectory_file[0])
			return vsx_err_set(e, VSX_EINVAL, "trajectory = file needs trajectory_file");
		return vsx_traj_read_csv(tr, p->trajectory_file, p->traj_harmonics, e);
	default:
		return vsx_err_set(e, VSX_EINVAL, "unknown trajectory");
	}
}

int vsx_traj_alloc(const vsx_params *p, vsx_traj **out, vsx_err *e)
{
	*out = malloc(sizeof **out);
	if (!*out)
		return vsx_err_set(e, VSX_ENOMEM, "out of memory");
	int st = vsx_traj_init(*out, p, e);
	if (st) {
		free(*out);
		*out = NULL;
	}
	return st;
}

void vsx_traj_free(vsx_traj *tr)
{
	free(tr);
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* A uniform time column (every step within half the median step of it);
 * the period it spans into info. */
static int check_time(const vsx_csv *c, const char *path, vsx_traj_info *info, vsx_err *e)
{
	int n = c->n;
	/* "0,5" lines with commas read as TIME,VALUE */
	const char *hint = c->sep == ',' ? " (decimal commas? vsx reads decimal points)" : "";
	for (int i = 1; i < n; i++)
		if (!(c->t[i] > c->t[i - 1]))
			return vsx_err_set(e, VSX_EFORMAT,
					   "%s:%d: time %g s after %g s: the time column must increase%s",
					   path, c->line[i], c->t[i], c->t[i - 1], hint);
	double *step = malloc(sizeof *step * (size_t)(n - 1));
	if (!step)
		return vsx_err_set(e, VSX_ENOMEM, "%s: out of memory", path);
	for (int i = 1; i < n; i++)
		step[i - 1] = c->t[i] - c->t[i - 1];
	qsort(step, (size_t)(n - 1), sizeof *step, cmp_double);
	double med = step[(n - 1) / 2];
	free(step);
	for (int i = 1; i < n; i++) {
		double d = c->t[i] - c->t[i - 1];
		if (fabs(d - med) > 0.5 * med)
			return vsx_err_set(e, VSX_EFORMAT,
					   "%s:%d: a time step of %g s where the steps are %g s; "
					   "samples must be uniform in time%s",
					   path, c->line[i], d, med, hint);
	}
	double dt = (c->t[n - 1] - c->t[0]) / (n - 1);
	info->period_s = (info->repeated_end ? n - 1 : n) * dt;
	return VSX_OK;
}

/* Drops a repeated end sample; refuses ends that do not join: a jump
 * at the wrap larger than three local steps and twice the rounding. */
static int check_ends(const vsx_csv *c, int *n, const char *path, vsx_traj_info *info,
		      vsx_err *e)
{
	const double *q = c->q;
	int m = c->n;
	if (q[m - 1] == q[0] && m - 1 >= VSX_TRAJ_MIN_SAMPLES) {
		info->repeated_end = 1;
		m--;
	}
	double step = fmax(fmax(fabs(q[1] - q[0]), fabs(q[2] - q[1])),
			   fmax(fabs(q[m - 1] - q[m - 2]), fabs(q[m - 2] - q[m - 3])));
	double jump = fabs(q[0] - q[m - 1]);
	if (jump > 3 * step + 2 * c->res)
		return vsx_err_set(e, VSX_EFORMAT,
				   "%s: the ends do not join: the first sample is %g deg, the last %g deg "
				   "(steps nearby are at most %g deg); give one period of a periodic motion",
				   path, q[0], q[m - 1], step);
	*n = m;
	return VSX_OK;
}

/* The noise's RMS amplitude per harmonic from the spectrum's upper half
 * (at least 8 harmonics there, else 0): for white noise |c_k|^2 is
 * exponential, its median ln 2 times its mean. */
static double noise_rms(const double *amp2, int avail, double *work)
{
	int lo = avail / 2, m = avail - lo;
	if (m < 8)
		return 0;
	memcpy(work, amp2 + lo, sizeof *work * (size_t)m);
	qsort(work, (size_t)m, sizeof *work, cmp_double);
	double med = m % 2 ? work[m / 2] : (work[m / 2 - 1] + work[m / 2]) / 2;
	return sqrt(med / M_LN2);
}

/* Harmonics 1..avail of the n samples x (deg) into tr (rad), band-limited. */
static int band_limit(vsx_traj *tr, const double *x, int n, double res, int highest,
		      const char *path, vsx_err *e)
{
	int avail = (n - 1) / 2;
	size_t nc = (size_t)(n / 2 + 1);
	fftw_complex *S = fftw_alloc_complex(nc);
	double *in = fftw_alloc_real((size_t)n);
	double *amp2 = malloc(sizeof *amp2 * (size_t)(2 * avail + 2));
	fftw_plan plan = S && in && amp2 ? vsx_fft_plan_r2c(n, in, S) : NULL;
	int st = VSX_OK;
	if (!plan) {
		st = vsx_err_set(e, VSX_ENOMEM, "%s: out of memory", path);
		goto out;
	}
	memcpy(in, x, sizeof *in * (size_t)n);
	fftw_execute(plan);
	double c0 = S[0][0] / n, top = fabs(c0);
	for (int k = 1; k <= avail; k++) {
		amp2[k - 1] = (4 * (S[k][0] * S[k][0] + S[k][1] * S[k][1])) / ((double)n * n);
		top = fmax(top, sqrt(amp2[k - 1]));
	}
	vsx_traj_info *info = &tr->info;
	info->available = avail;
	double tiny = 1e-12 * top;
	if (highest) {
		if (highest > avail) {
			st = vsx_err_set(e, VSX_ERANGE,
					 "%s: trajectory_harmonics = %d, but %d samples resolve harmonics up to %d",
					 path, highest, n, avail);
			goto out;
		}
		info->fixed = 1;
		info->floor = tiny;
	} else {
		/* rounding by at most res/2 a sample puts at most res into
		 * any one harmonic: (2/n) sum |e_i| <= res */
		double rms = noise_rms(amp2, avail, amp2 + avail + 1);
		info->floor = fmax(fmax(res, VSX_TRAJ_NOISE_FACTOR * rms), tiny);
		for (int k = avail; k >= 1 && !highest; k--)
			if (sqrt(amp2[k - 1]) > info->floor)
				highest = k;
		if (highest > VSX_TRAJ_HMAX) {
			st = vsx_err_set(e, VSX_ELIMIT,
					 "%s: harmonic %d stands above the noise floor (%.3g deg), vsx keeps up to %d: "
					 "smooth the data or set trajectory_harmonics",
					 path, highest, info->floor, VSX_TRAJ_HMAX);
			goto out;
		}
		int varies = 0;
		for (int i = 1; i < n && !varies; i++)
			varies = x[i] != x[0];
		if (!highest && varies) {
			st = vsx_err_set(e, VSX_EFORMAT,
					 "%s: no harmonic stands above the noise floor (%.3g deg): the motion is lost in the file's rounding",
					 path, info->floor);
			goto out;
		}
	}
	tr->c0 = fabs(c0) < tiny ? 0 : c0 * DEG;
	tr->nh = highest ? highest : 1;
	for (int k = 1; k <= tr->nh; k++) {
		int keep = sqrt(amp2[k - 1]) > info->floor || (info->fixed && amp2[k - 1] > 0);
		tr->a[k - 1] = keep ? 2 * S[k][0] / n * DEG : 0;
		tr->b[k - 1] = keep ? -2 * S[k][1] / n * DEG : 0;
		info->kept += keep;
	}
out:
	if (plan)
		vsx_fft_plan_destroy(plan);
	fftw_free(S);
	fftw_free(in);
	free(amp2);
	return st;
}

int vsx_traj_read_csv(vsx_traj *tr, const char *path, int highest, vsx_err *e)
{
	vsx_csv c;
	memset(tr, 0, sizeof *tr);
	int st = vsx_csv_read(path, &c, e);
	if (st)
		return st;
	vsx_traj_info *info = &tr->info;
	info->samples = c.n;
	info->resolution = c.res;
	info->period_s = NAN;
	int n = c.n;
	if (c.n < VSX_TRAJ_MIN_SAMPLES)
		st = vsx_err_set(e, VSX_EFORMAT, "%s: %d samples, at least %d needed for one period",
				 path, c.n, VSX_TRAJ_MIN_SAMPLES);
	if (!st)
		st = check_ends(&c, &n, path, info, e);
	if (!st && c.t)
		st = check_time(&c, path, info, e);
	if (!st)
		st = band_limit(tr, c.q, n, c.res, highest, path, e);
	vsx_csv_free(&c);
	if (st) {
		memset(tr, 0, sizeof *tr);
		tr->nh = 1;
	}
	return st;
}

void vsx_traj_describe(const vsx_traj *tr, const char *path, double freq_hz, int brief,
		       char *buf, size_t len)
{
	const vsx_traj_info *in = &tr->info;
	buf[0] = '\0';
	if (!in->samples)
		return;
	if (brief) {
		const char *base = strrchr(path, '/');
		snprintf(buf, len, "%s: %d of %d harmonics kept (floor %.3g deg)%s%s", base ? base + 1 : path,
			 in->kept, in->available, in->floor, in->repeated_end ? ", repeated end dropped" : "",
			 isfinite(in->period_s) && fabs(in->period_s * freq_hz - 1) > 1e-3
				 ? ", its time column's period is not 1/freq_hz" : "");
		return;
	}
	char band[160], period[160] = "";
	if (in->fixed)
		snprintf(band, sizeof band, "harmonics 1-%d kept (trajectory_harmonics), %d above them dropped",
			 tr->nh, in->available - tr->nh);
	else
		snprintf(band, sizeof band,
			 "%d of %d harmonics kept (up to %d), %d dropped below the noise floor %.3g deg "
			 "(values resolved to %.3g deg)",
			 in->kept, in->available, tr->nh, in->available - in->kept, in->floor,
			 in->resolution);
	if (isfinite(in->period_s) && fabs(in->period_s * freq_hz - 1) > 1e-3)
		snprintf(period, sizeof period,
			 "; its time column spans %.6g s, the motion is computed at freq_hz = %.6g Hz (%.6g s)",
			 in->period_s, freq_hz, 1 / freq_hz);
	snprintf(buf, len, "%s: %d samples%s; %s%s", path, in->samples,
		 in->repeated_end ? " (the last repeats the first: dropped)" : "", band, period);
}

int vsx_traj_check(const vsx_params *p, int brief, char *note, size_t len, vsx_err *e)
{
	note[0] = '\0';
	if (p->trajectory != VSX_TRAJ_FILE)
		return VSX_OK;
	vsx_traj *tr = malloc(sizeof *tr);
	if (!tr)
		return vsx_err_set(e, VSX_ENOMEM, "out of memory");
	int st = vsx_traj_init(tr, p, e);
	if (!st)
		vsx_traj_describe(tr, p->trajectory_file, p->freq_hz, brief, note, len);
	free(tr);
	return st;
}

double vsx_traj_peak(const vsx_traj *tr)
{
	int n = 64;
	while (n < 8 * tr->nh)
		n *= 2;
	vsx_fft *f = vsx_fft_init(n);
	if (!f)
		return NAN;
	double *q = malloc(sizeof *q * (size_t)n), peak = 0;
	if (q) {
		vsx_fft_synthesize(f, tr->c0, tr->nh, tr->a, tr->b, q);
		for (int i = 0; i < n; i++)
			if (fabs(q[i]) > peak)
				peak = fabs(q[i]);
	}
	free(q);
	vsx_fft_destroy(f);
	return peak;
}
