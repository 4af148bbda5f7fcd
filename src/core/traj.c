#include <ctype.h>
#include <errno.h>
#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fftplan.h"
#include "vsx/fft.h"
#include "vsx/num.h"
#include "vsx/traj.h"

static const double DEG = M_PI / 180;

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
		return vsx_traj_read_csv(tr, p->trajectory_file, e);
	default:
		return vsx_err_set(e, VSX_EINVAL, "unknown trajectory");
	}
}

static int has_alpha(const char *s)
{
	for (; *s; s++)
		if (isalpha((unsigned char)*s) && *s != 'e' && *s != 'E')
			return 1;
	return 0;
}

static int read_samples(FILE *fp, const char *path, double **out, int *count, vsx_err *e)
{
	size_t cap = 1024, n = 0;
	double *v = malloc(cap * sizeof *v);
	char line[4096];
	int lineno = 0, header_ok = 1;
	if (!v)
		return vsx_err_set(e, VSX_ENOMEM, "%s: out of memory", path);
	for (;;) {
		/* a line by bytes, so that a NUL in it is seen */
		size_t len = 0;
		int c = EOF;
		while (len < sizeof line - 1 && (c = getc(fp)) != EOF && c != '\n') {
			if (c == '\0') {
				free(v);
				return vsx_err_set(e, VSX_EFORMAT, "%s:%d: binary data (NUL byte), not a CSV",
						   path, lineno + 1);
			}
			line[len++] = (char)c;
		}
		if (c == EOF && len == 0)
			break;
		line[len] = '\0';
		lineno++;
		if (len == sizeof line - 1 && c != '\n' && c != EOF) {
			free(v);
			return vsx_err_set(e, VSX_EFORMAT, "%s:%d: line longer than %zu characters",
					   path, lineno, sizeof line - 2);
		}
		line[strcspn(line, "\r\n")] = '\0';
		char *s = line;
		while (*s == ' ' || *s == '\t')
			s++;
		if (!*s || *s == '#')
			continue;
		if (header_ok && has_alpha(s)) {
			header_ok = 0;
			continue;
		}
		header_ok = 0;
		char *field = strrchr(s, ',');
		if (!field)
			field = strrchr(s, ';');
		field = field ? field + 1 : s;
		double x;
		if (vsx_parse_double(field, &x)) {
			free(v);
			return vsx_err_set(e, VSX_EFORMAT, "%s:%d: not a number: '%.40s'", path,
					   lineno, field);
		}
		if (n == VSX_TRAJ_MAX_SAMPLES) {
			free(v);
			return vsx_err_set(e, VSX_ELIMIT, "%s:%d: more than %d samples", path,
					   lineno, VSX_TRAJ_MAX_SAMPLES);
		}
		if (n == cap) {
			double *nv = realloc(v, 2 * cap * sizeof *v);
			if (!nv) {
				free(v);
				return vsx_err_set(e, VSX_ENOMEM, "%s: out of memory", path);
			}
			v = nv;
			cap *= 2;
		}
		if (fabs(x) > 180) {
			free(v);
			return vsx_err_set(e, VSX_ERANGE, "%s:%d: q_o must be within +-180 deg, got %g",
					   path, lineno, x);
		}
		v[n++] = x;
	}
	if (ferror(fp)) {
		free(v);
		return vsx_err_set(e, VSX_EIO, "%s: read error", path);
	}
	*out = v;
	*count = (int)n;
	return VSX_OK;
}

int vsx_traj_read_csv(vsx_traj *tr, const char *path, vsx_err *e)
{
	struct stat sb;
	if (stat(path, &sb))
		return vsx_err_set(e, VSX_EIO, "%s: %s", path, strerror(errno));
	if (!S_ISREG(sb.st_mode))
		return vsx_err_set(e, VSX_EIO, "%s: not a regular file (a CSV of one period of q_o)", path);
	FILE *fp = fopen(path, "r");
	if (!fp)
		return vsx_err_set(e, VSX_EIO, "%s: %s", path, strerror(errno));
	double *v = NULL;
	int n = 0;
	int st = read_samples(fp, path, &v, &n, e);
	fclose(fp);
	if (st)
		return st;
	if (n < VSX_TRAJ_MIN_SAMPLES) {
		free(v);
		return vsx_err_set(e, VSX_EFORMAT, "%s: %d samples, at least %d needed for one period",
				   path, n, VSX_TRAJ_MIN_SAMPLES);
	}
	/* real DFT of the samples; a file is read once, so plan here */
	memset(tr, 0, sizeof *tr);
	int nh = (n - 1) / 2;
	if (nh > VSX_TRAJ_HMAX)
		nh = VSX_TRAJ_HMAX;
	fftw_complex *S = fftw_alloc_complex((size_t)(n / 2 + 1));
	fftw_plan plan = S ? vsx_fft_plan_r2c(n, v, S) : NULL;
	if (!plan) {
		fftw_free(S);
		free(v);
		return vsx_err_set(e, VSX_ENOMEM, "%s: out of memory", path);
	}
	fftw_execute(plan);
	tr->c0 = S[0][0] / n * DEG;
	tr->nh = nh;
	double top = fabs(tr->c0);
	for (int k = 1; k <= nh; k++) {
		tr->a[k - 1] = 2 * S[k][0] / n * DEG;
		tr->b[k - 1] = -2 * S[k][1] / n * DEG;
		top = fmax(top, hypot(tr->a[k - 1], tr->b[k - 1]));
	}
	/* rounding noise of the file would be differentiated four times:
	 * terms below 1e-12 of the largest are taken as zero */
	double floor_ = 1e-12 * top;
	if (fabs(tr->c0) < floor_)
		tr->c0 = 0;
	for (int k = 1; k <= nh; k++) {
		if (fabs(tr->a[k - 1]) < floor_)
			tr->a[k - 1] = 0;
		if (fabs(tr->b[k - 1]) < floor_)
			tr->b[k - 1] = 0;
	}
	while (tr->nh > 1 && tr->a[tr->nh - 1] == 0 && tr->b[tr->nh - 1] == 0)
		tr->nh--;
	vsx_fft_plan_destroy(plan);
	fftw_free(S);
	free(v);
	return VSX_OK;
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
