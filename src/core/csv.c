#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "infile.h"
#include "vsx/num.h"
#include "vsx/traj.h"

#define MAX_LINE 4096

double vsx_csv_resolution(const char *s)
{
	int decimals = 0, digits = 0;
	long ex = 0;
	if (*s == '+' || *s == '-')
		s++;
	for (; isdigit((unsigned char)*s); s++)
		digits++;
	if (*s == '.')
		for (s++; isdigit((unsigned char)*s); s++)
			digits++, decimals++;
	if (!digits)
		return 0;
	if (*s == 'e' || *s == 'E') {
		char *end;
		ex = strtol(s + 1, &end, 10);
		if (end == s + 1 || ex < -400 || ex > 400)
			return 0;
		s = end;
	}
	return *s ? 0 : pow(10, (double)(ex - decimals));
}

typedef struct {
	const char *path;
	vsx_csv *c;
	size_t cap;
	char sep;      /* 0: one field per line; ' ': runs of blanks */
	int nfields;   /* of the first data line */
	int first_line;
	int started;   /* a line with content seen */
	double *res;   /* resolution of each q */
	vsx_err *e;
} csv_state;

static char pick_sep(const char *s)
{
	if (strchr(s, ';'))
		return ';';
	if (strchr(s, ','))
		return ',';
	if (strchr(s, '\t'))
		return '\t';
	return strpbrk(s, " ") ? ' ' : 0;
}

/* fields of s split at sep, blanks around each trimmed; returns the count */
static int split(char *s, char sep, char **f, int max)
{
	int n = 0;
	for (;;) {
		while (*s == ' ' || *s == '\t')
			s++;
		char *end = sep == ' ' ? s + strcspn(s, " \t") : sep ? strchr(s, sep) : NULL;
		if (!end)
			end = s + strlen(s);
		char next = *end;
		char *t = end;
		while (t > s && (t[-1] == ' ' || t[-1] == '\t'))
			t--;
		*t = '\0';
		if (n < max)
			f[n] = s;
		n++;
		if (!next)
			break;
		s = end + 1;
		if (sep == ' ') {
			while (*s == ' ' || *s == '\t')
				s++;
			if (!*s)
				break;
		}
	}
	return n;
}

static int header_like(char *const *f, int n)
{
	for (int i = 0; i < n; i++)
		if (!(isalpha((unsigned char)f[i][0]) || f[i][0] == '_' || f[i][0] == '"'))
			return 0;
	return 1;
}

static int decimal_comma(const char *s)
{
	if (*s == '-' || *s == '+')
		s++;
	size_t a = strspn(s, "0123456789");
	return a && s[a] == ',' && s[a + 1 + strspn(s + a + 1, "0123456789")] == '\0' &&
	       isdigit((unsigned char)s[a + 1]);
}

static int number(csv_state *st, int lineno, const char *f, double *x)
{
	if (!vsx_parse_double(f, x))
		return VSX_OK;
	return vsx_err_set(st->e, VSX_EFORMAT, "%s:%d: not a number: '%.40s'%s", st->path, lineno, f,
			   decimal_comma(f) ? " (a decimal comma: vsx reads a decimal point)" : "");
}

static int grow(csv_state *st)
{
	size_t cap = st->cap ? 2 * st->cap : 1024;
	vsx_csv *c = st->c;
	double *q = realloc(c->q, cap * sizeof *q);
	if (q)
		c->q = q;
	double *r = q ? realloc(st->res, cap * sizeof *r) : NULL;
	if (r)
		st->res = r;
	int *l = r ? realloc(c->line, cap * sizeof *l) : NULL;
	if (l)
		c->line = l;
	double *t = l && st->nfields == 2 ? realloc(c->t, cap * sizeof *t) : NULL;
	if (t)
		c->t = t;
	if (!l || (st->nfields == 2 && !t))
		return vsx_err_set(st->e, VSX_ENOMEM, "%s: out of memory", st->path);
	st->cap = cap;
	return VSX_OK;
}

static int data_line(csv_state *st, char *s, int lineno)
{
	vsx_csv *c = st->c;
	char sep = st->nfields ? st->sep : pick_sep(s);
	char *f[3];
	int nf = split(s, sep, f, 3);
	if (!st->nfields) {
		/* one header line, before the data */
		if (!st->started && header_like(f, nf < 3 ? nf : 3)) {
			st->started = 1;
			return VSX_OK;
		}
		st->started = 1;
		st->sep = c->sep = sep;
		st->nfields = nf;
		st->first_line = lineno;
	}
	if (nf > 2)
		return vsx_err_set(st->e, VSX_EFORMAT,
				   "%s:%d: %d fields; a line holds VALUE or TIME,VALUE", st->path, lineno,
				   nf);
	if (nf != st->nfields)
		return vsx_err_set(st->e, VSX_EFORMAT, "%s:%d: %d field%s, line %d has %d", st->path,
				   lineno, nf, nf == 1 ? "" : "s", st->first_line, st->nfields);
	for (int i = 0; i < nf; i++)
		if (!f[i][0])
			return vsx_err_set(st->e, VSX_EFORMAT, "%s:%d: field %d is empty", st->path,
					   lineno, i + 1);
	double x, t = 0;
	int r;
	if ((nf == 2 && (r = number(st, lineno, f[0], &t))) || (r = number(st, lineno, f[nf - 1], &x)))
		return r;
	if (c->n == VSX_TRAJ_MAX_SAMPLES)
		return vsx_err_set(st->e, VSX_ELIMIT, "%s:%d: more than %d samples", st->path, lineno,
				   VSX_TRAJ_MAX_SAMPLES);
	if (fabs(x) > 180)
		return vsx_err_set(st->e, VSX_ERANGE, "%s:%d: q_o must be within +-180 deg, got %g",
				   st->path, lineno, x);
	if ((size_t)c->n == st->cap && (r = grow(st)))
		return r;
	c->q[c->n] = x;
	st->res[c->n] = vsx_csv_resolution(f[nf - 1]);
	c->line[c->n] = lineno;
	if (nf == 2) {
		c->t[c->n] = t;
		c->t_res = fmax(c->t_res, vsx_csv_resolution(f[0]));
	}
	c->n++;
	return VSX_OK;
}

/* the lines of buf[0..len): LF, CRLF or CR ends */
static int parse(csv_state *st, char *buf, size_t len)
{
	size_t i = 0;
	int lineno = 0;
	if (len >= 3 && !memcmp(buf, "\xef\xbb\xbf", 3))
		i = 3;
	while (i < len) {
		size_t j = i;
		while (j < len && buf[j] != '\n' && buf[j] != '\r' && buf[j] != '\0')
			j++;
		lineno++;
		if (j < len && buf[j] == '\0')
			return vsx_err_set(st->e, VSX_EFORMAT, "%s:%d: binary data (NUL byte), not a CSV",
					   st->path, lineno);
		if (j - i > MAX_LINE)
			return vsx_err_set(st->e, VSX_EFORMAT, "%s:%d: line longer than %d characters",
					   st->path, lineno, MAX_LINE);
		size_t next = j < len && buf[j] == '\r' && j + 1 < len && buf[j + 1] == '\n' ? j + 2 : j + 1;
		buf[j] = '\0';
		char *s = buf + i;
		while (*s == ' ' || *s == '\t')
			s++;
		i = next;
		if (!*s || *s == '#')
			continue;
		int r = data_line(st, s, lineno);
		if (r)
			return r;
	}
	return VSX_OK;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* The median unit of the last printed digit (%g-style output drops
 * trailing zeros: "10" may stand for 10.0000), or the quantum of values
 * that repeat (fewer than n/4 distinct: an encoder's steps, printed
 * with more digits than it resolves) if larger; work is overwritten. */
static double resolution(const double *q, double *work, int n)
{
	qsort(work, (size_t)n, sizeof *work, cmp_double);
	double res = work[n / 2];
	memcpy(work, q, sizeof *work * (size_t)n);
	qsort(work, (size_t)n, sizeof *work, cmp_double);
	int distinct = 1;
	double step = INFINITY;
	for (int i = 1; i < n; i++)
		if (work[i] != work[i - 1]) {
			distinct++;
			step = fmin(step, work[i] - work[i - 1]);
		}
	if (distinct > 1 && distinct < n / 4)
		res = fmax(res, step);
	return res;
}

int vsx_csv_read(const char *path, vsx_csv *c, vsx_err *e)
{
	memset(c, 0, sizeof *c);
	long long size;
	int status;
	FILE *fp = vsx_infile_open(path, "a trajectory file", " (a CSV of one period of q_o)",
				   VSX_TRAJ_MAX_BYTES, "64 MiB", &size, e, &status);
	if (!fp)
		return status;
	/* read at most one byte over the limit: the file may have grown */
	size_t cap = (size_t)size + 2, len = 0;
	if (cap > (size_t)VSX_TRAJ_MAX_BYTES + 2)
		cap = (size_t)VSX_TRAJ_MAX_BYTES + 2;
	char *buf = malloc(cap);
	if (!buf) {
		fclose(fp);
		return vsx_err_set(e, VSX_ENOMEM, "%s: out of memory", path);
	}
	len = fread(buf, 1, cap - 1, fp);
	int bad = ferror(fp) || (len == cap - 1 && getc(fp) != EOF);
	fclose(fp);
	if (bad || len > VSX_TRAJ_MAX_BYTES) {
		free(buf);
		return len > VSX_TRAJ_MAX_BYTES
			       ? vsx_err_set(e, VSX_ELIMIT, "%s: more than the %d MiB a trajectory file may have",
					     path, VSX_TRAJ_MAX_BYTES >> 20)
			       : vsx_err_set(e, VSX_EIO, "%s: read error", path);
	}
	csv_state st = { .path = path, .c = c, .e = e };
	int r = parse(&st, buf, len);
	free(buf);
	if (!r && c->n > 0)
		c->res = resolution(c->q, st.res, c->n);
	free(st.res);
	if (r)
		vsx_csv_free(c);
	return r;
}

void vsx_csv_free(vsx_csv *c)
{
	free(c->q);
	free(c->t);
	free(c->line);
	memset(c, 0, sizeof *c);
}
