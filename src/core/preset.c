#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <fcntl.h>
#include <ini.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "infile.h"
#include "vsx/map.h"
#include "vsx/num.h"
#include "vsx/preset.h"
#include "vsx/sweep.h"
#include "vsx/suggest.h"

#ifndef VSX_VERSION
#define VSX_VERSION "dev"
#endif

void vsx_output_default(vsx_output *o)
{
	memset(o, 0, sizeof *o);
	o->bode_from = 0.1;
	o->bode_to = 10;
	o->bode_points = 400;
	o->laws_from = 0.1;
	o->laws_to = 3.5;
	o->laws_points = 400;
}

typedef struct {
	FILE *fp;
	const char *path;
	char dir[VSX_PATH_MAX];
	int lineno;
	int failed;       /* status; message already in e */
	vsx_params *p;
	vsx_output *out;
	vsx_preset_info *info;
	vsx_err *e;
	int nkeys;
	long bytes;
	char seen[64][48];
	int nseen;
	int in_header;
} reader;

/* A line of the comments a preset starts with: 1 a comment (the first
 * is the description), 0 blank, -1 the end of them. */
static int header_line(const char *line, vsx_preset_info *info)
{
	const char *s = line + strspn(line, " \t");
	if (*s != '#' && *s != ';')
		return *s && *s != '\n' && *s != '\r' ? -1 : 0;
	if (!info->description[0]) {
		s++;
		s += strspn(s, " #");
		snprintf(info->description, sizeof info->description, "%s", s);
		info->description[strcspn(info->description, "\r\n")] = '\0';
	}
	return 1;
}

/* fgets-like, counting lines; LF, CRLF or CR ends a line (handed to
 * inih as LF), a UTF-8 BOM is skipped; refuses overlong lines, NUL
 * bytes and files over the size limit */
static char *read_line(char *str, int num, void *stream)
{
	reader *r = stream;
	int n = 0, c;
	if (r->failed)
		return NULL;
	while ((c = getc(r->fp)) != EOF) {
		if (++r->bytes > VSX_PRESET_MAX_BYTES) {
			r->failed = VSX_ELIMIT;
			vsx_err_set(r->e, VSX_ELIMIT, "%s: more than the %d KiB a preset may have",
				    r->path, VSX_PRESET_MAX_BYTES >> 10);
			return NULL;
		}
		if (c == '\0') {
			r->failed = VSX_EFORMAT;
			vsx_err_set(r->e, VSX_EFORMAT, "%s:%d: binary data (NUL byte), not a preset",
				    r->path, r->lineno + 1);
			return NULL;
		}
		if (n >= num - 2) {
			r->failed = VSX_EFORMAT;
			vsx_err_set(r->e, VSX_EFORMAT, "%s:%d: line longer than %d characters",
				    r->path, r->lineno + 1, num - 3);
			return NULL;
		}
		if (c == '\r') {
			int d = getc(r->fp);
			if (d != '\n' && d != EOF)
				ungetc(d, r->fp);
			else
				r->bytes += d == '\n';
			c = '\n';
		}
		str[n++] = (char)c;
		if (c == '\n')
			break;
	}
	if (n == 0)
		return NULL;
	str[n] = '\0';
	r->lineno++;
	if (r->lineno == 1 && !strncmp(str, "\xef\xbb\xbf", 3))
		memmove(str, str + 3, (size_t)n - 2);
	/* inih also splits KEY: VALUE; vsx's format is KEY = VALUE */
	{
		const char *s = str + strspn(str, " \t");
		size_t k = strcspn(s, "=:");
		if (*s && *s != '#' && *s != ';' && *s != '[' && s[k] == ':') {
			r->failed = VSX_EFORMAT;
			vsx_err_set(r->e, VSX_EFORMAT, "%s:%d: expected KEY = VALUE", r->path, r->lineno);
			return NULL;
		}
	}
	if (r->in_header && r->info)
		r->in_header = header_line(str, r->info) >= 0;
	return str;
}

static int fail(reader *r, int status, const char *msg)
{
	r->failed = status ? status : VSX_EFORMAT;
	vsx_err_set(r->e, status, "%s:%d: %s", r->path, r->lineno, msg);
	return 0;
}

static const char *const output_kinds[] = { "report", "bode", "map", "laws" };
static const char *const output_keys[] = { "outputs", "format", "bode_from", "bode_to",
					   "bode_points", "laws_from", "laws_to", "laws_points",
					   "map_x", "map_y", "map_z", "map_metric" };

static int output_key(reader *r, const char *name, const char *value)
{
	vsx_output *o = r->out;
	vsx_output dummy;
	char msg[400];
	if (!o)
		o = &dummy;
	if (!strcmp(name, "outputs")) {
		char buf[256];
		if (strlen(value) >= sizeof buf) {
			snprintf(msg, sizeof msg, "outputs: list longer than %zu characters", sizeof buf - 1);
			return fail(r, VSX_ELIMIT, msg);
		}
		strcpy(buf, value);
		o->kinds = 0;
		char *save = NULL;
		for (char *t = strtok_r(buf, ", \t", &save); t; t = strtok_r(NULL, ", \t", &save)) {
			if (!strcmp(t, "report"))
				o->kinds |= VSX_OUT_REPORT;
			else if (!strcmp(t, "bode"))
				o->kinds |= VSX_OUT_BODE;
			else if (!strcmp(t, "map"))
				o->kinds |= VSX_OUT_MAP;
			else if (!strcmp(t, "laws"))
				o->kinds |= VSX_OUT_LAWS;
			else {
				char hint[VSX_SUGGEST_BUF];
				snprintf(msg, sizeof msg,
					 "outputs: unknown output '%.40s' (report, bode, map, laws)%s", t,
					 vsx_suggest_list(t, output_kinds, 4, hint, sizeof hint));
				return fail(r, VSX_EINVAL, msg);
			}
		}
		return 1;
	}
	if (!strcmp(name, "format")) {
		static const char *const formats[] = { "tsv", "csv" };
		char hint[VSX_SUGGEST_BUF];
		if (strcmp(value, "csv") && strcmp(value, "tsv")) {
			snprintf(msg, sizeof msg, "format must be tsv or csv, got '%.40s'%s", value,
				 vsx_suggest_list(value, formats, 2, hint, sizeof hint));
			return fail(r, VSX_EINVAL, msg);
		}
		o->csv = !strcmp(value, "csv");
		return 1;
	}
	struct { const char *k; double *d; } dk[] = {
		{ "bode_from", &o->bode_from }, { "bode_to", &o->bode_to },
		{ "laws_from", &o->laws_from }, { "laws_to", &o->laws_to },
	};
	vsx_err se;
	for (size_t i = 0; i < sizeof dk / sizeof dk[0]; i++)
		if (!strcmp(name, dk[i].k))
			return vsx_sweep_parse_freq(name, value, dk[i].d, &se) ? fail(r, VSX_EINVAL, se.msg) : 1;
	struct { const char *k; int *n; } ik[] = {
		{ "bode_points", &o->bode_points }, { "laws_points", &o->laws_points },
	};
	for (size_t i = 0; i < sizeof ik / sizeof ik[0]; i++)
		if (!strcmp(name, ik[i].k))
			return vsx_sweep_parse_points(name, value, ik[i].n, &se) ? fail(r, VSX_EINVAL, se.msg) : 1;
	if (!strcmp(name, "map_metric")) {
		if (!(o->map_nmetrics = vsx_metric_parse_list(value, o->map_metric, &se))) {
			snprintf(msg, sizeof msg, "map_metric: %.300s", se.msg);
			return fail(r, VSX_EINVAL, msg);
		}
		return 1;
	}
	const char *axes[3] = { "map_x", "map_y", "map_z" };
	for (int i = 0; i < 3; i++)
		if (!strcmp(name, axes[i])) {
			vsx_axis ax;
			vsx_err ae;
			if (strlen(value) >= sizeof o->map_axis[i]) {
				snprintf(msg, sizeof msg, "%s: longer than %zu characters", axes[i],
					 sizeof o->map_axis[i] - 1);
				return fail(r, VSX_ELIMIT, msg);
			}
			if (vsx_axis_parse(value, &ax, &ae)) {
				snprintf(msg, sizeof msg, "%s: %.300s", axes[i], ae.msg);
				return fail(r, VSX_EINVAL, msg);
			}
			strcpy(o->map_axis[i], value);
			o->map_line[i] = r->lineno;
			return 1;
		}
	char hint[VSX_SUGGEST_BUF];
	snprintf(msg, sizeof msg, "unknown key '%.60s' in [output]%s", name,
		 vsx_suggest_list(name, output_keys, sizeof output_keys / sizeof output_keys[0], hint,
				  sizeof hint));
	return fail(r, VSX_EUNKNOWN, msg);
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
	reader *r = user;
	char msg[600];
	if (r->failed)
		return 0;
	for (int i = 0; i < r->nseen; i++)
		if (!strcmp(r->seen[i], name)) {
			snprintf(msg, sizeof msg, "duplicate key '%.40s'", name);
			return fail(r, VSX_EINVAL, msg);
		}
	if (r->nseen < 64)
		snprintf(r->seen[r->nseen++], sizeof r->seen[0], "%s", name);
	r->nkeys++;
	if (!section[0] || !strcmp(name, "version")) {
		long v;
		if (strcmp(name, "version")) {
			snprintf(msg, sizeof msg, "key '%.40s' outside a section", name);
			return fail(r, VSX_EFORMAT, msg);
		}
		if (vsx_parse_int(value, &v) || v < 1) {
			snprintf(msg, sizeof msg, "version must be a whole number >= 1, got '%.40s'", value);
			return fail(r, VSX_EINVAL, msg);
		}
		if (v > VSX_PRESET_VERSION) {
			snprintf(msg, sizeof msg,
				 "preset version %ld is newer than this vsx reads (%d); upgrade vsx", v,
				 VSX_PRESET_VERSION);
			return fail(r, VSX_EFORMAT, msg);
		}
		if (r->info)
			r->info->version = (int)v;
		return 1;
	}
	if (!strcmp(section, "output"))
		return output_key(r, name, value);
	const vsx_param_info *pi = vsx_param_find(name);
	if (!pi) {
		char hint[VSX_SUGGEST_BUF];
		snprintf(msg, sizeof msg, "unknown key '%.60s'%s", name,
			 vsx_param_suggest(name, 0, hint, sizeof hint));
		return fail(r, VSX_EUNKNOWN, msg);
	}
	if (strcmp(pi->section, section)) {
		snprintf(msg, sizeof msg, "key '%s' belongs in [%s], not [%.40s]", name, pi->section,
			 section);
		return fail(r, VSX_EFORMAT, msg);
	}
	char path[VSX_PATH_MAX], real[PATH_MAX];
	if (pi->type == VSX_PT_PATH && value[0] && value[0] != '/') {
		/* relative to the preset's folder; stored absolute, so that a
		 * preset written back elsewhere still finds the file */
		char cwd[VSX_PATH_MAX / 2] = "";
		if (r->dir[0] != '/' && !getcwd(cwd, sizeof cwd))
			cwd[0] = '\0';
		if ((size_t)snprintf(path, sizeof path, "%s%s%s/%s", cwd, cwd[0] ? "/" : "",
				     r->dir[0] ? r->dir : ".", value) >= sizeof path)
			return fail(r, VSX_ELIMIT, "trajectory_file: path too long");
		/* a file that does not exist (yet) keeps the joined path */
		value = realpath(path, real) ? real : path;
	}
	vsx_err e;
	int st = vsx_param_set(r->p, name, value, &e);
	if (st)
		return fail(r, st, e.msg);
	return 1;
}

static const char *const sections[] = { "model", "stiffness", "damping", "trajectory", "drive",
					"output" };

int vsx_preset_read(const char *path, vsx_params *p, vsx_output *out, vsx_preset_info *info,
		    vsx_err *e)
{
	int status;
	FILE *fp = vsx_infile_open(path, "a preset", "", VSX_PRESET_MAX_BYTES, "1024 KiB", NULL, e,
				   &status);
	if (!fp)
		return status;
	reader r;
	memset(&r, 0, sizeof r);
	r.fp = fp;
	r.path = path;
	r.p = p;
	r.out = out;
	r.info = info;
	r.e = e;
	r.in_header = 1;
	if (info)
		memset(info, 0, sizeof *info);
	const char *slash = strrchr(path, '/');
	if (slash && (size_t)(slash - path) < sizeof r.dir)
		snprintf(r.dir, sizeof r.dir, "%.*s", (int)(slash - path), path);
	ini_stop_on_first_error = 1;
	ini_allow_multiline = 0;
	ini_max_line = VSX_PRESET_MAX_LINE;
	ini_inline_comment_prefixes = ";#";
	int rc = ini_parse_stream(read_line, &r, handler, &r);
	if (!r.failed && ferror(fp))
		vsx_err_set(e, VSX_EIO, "%s: %s", path, strerror(errno)), r.failed = VSX_EIO;
	fclose(fp);
	if (r.failed)
		return r.failed;
	if (rc > 0)
		return vsx_err_set(e, VSX_EFORMAT, "%s:%d: expected KEY = VALUE or [section]", path, rc);
	if (rc < 0)
		return vsx_err_set(e, VSX_EIO, "%s: cannot read", path);
	if (r.nkeys == 0)
		return vsx_err_set(e, VSX_EFORMAT, "%s: empty preset (no KEY = VALUE lines)", path);
	if (out && out->map_axis[2][0] && !out->map_axis[1][0])
		return vsx_err_set(e, VSX_EINVAL, "%s:%d: [output] map_z needs map_y", path,
				   out->map_line[2]);
	vsx_err se;
	if (out && (vsx_sweep_check("bode_from", "bode_to", "bode_points", out->bode_from,
				    out->bode_to, out->bode_points, &se) ||
		    vsx_sweep_check("laws_from", "laws_to", "laws_points", out->laws_from,
				    out->laws_to, out->laws_points, &se)))
		return vsx_err_set(e, VSX_EINVAL, "%s: [output] %s", path, se.msg);
	(void)sections;
	vsx_err ce;
	if (vsx_params_check(p, &ce))
		return vsx_err_set(e, VSX_EINVAL, "%s: %s", path, ce.msg);
	return VSX_OK;
}

int vsx_preset_describe(const char *path, vsx_preset_info *info, vsx_err *e)
{
	memset(info, 0, sizeof *info);
	/* no waiting on a FIFO, nothing but a file's first lines */
	int fd = open(path, O_RDONLY | O_NONBLOCK);
	struct stat st;
	if (fd < 0)
		return vsx_err_set(e, VSX_EIO, "%s: %s", path, strerror(errno));
	if (fstat(fd, &st) || !S_ISREG(st.st_mode)) {
		close(fd);
		return vsx_err_set(e, VSX_EIO, "%s: not a regular file", path);
	}
	FILE *fp = fdopen(fd, "r");
	if (!fp) {
		close(fd);
		return vsx_err_set(e, VSX_EIO, "%s: %s", path, strerror(errno));
	}
	char line[VSX_PRESET_MAX_LINE];
	long budget = 4L * VSX_PRESET_MAX_LINE;
	while (!info->description[0] && budget > 0 && fgets(line, sizeof line, fp)) {
		budget -= (long)strlen(line) + 1;
		if (header_line(line, info) < 0)
			break;
		/* the rest of a line too long for line: not part of the description */
		while (!strchr(line, '\n') && budget > 0 && fgets(line, sizeof line, fp))
			budget -= (long)strlen(line) + 1;
	}
	fclose(fp);
	return VSX_OK;
}

/* The blanks inih strips around a value and before an inline comment. */
static int blank(char c)
{
	return strchr(" \t\n\v\f\r", c) || isspace((unsigned char)c);
}

/* Why the line "LEAD VALUE" (LEAD: "KEY = " or "# ") would not read
 * back as VALUE; NULL when it would. comment: VALUE ends the line
 * whatever it holds. */
static const char *not_carried(const char *lead, const char *value, int comment, char *why,
			       size_t len)
{
	size_t n = strlen(value);
	/* CR ends a line as LF does */
	if (strpbrk(value, "\r\n"))
		return "a line break would end it";
	if (strlen(lead) + n > VSX_PRESET_MAX_LINE - 3) {
		snprintf(why, len, "a preset line holds at most %d characters",
			 VSX_PRESET_MAX_LINE - 3);
		return why;
	}
	if (comment)
		return NULL;
	if (n && (blank(value[0]) || blank(value[n - 1])))
		return "a blank at its start or end would be dropped";
	for (size_t i = 1; i < n; i++)
		if ((value[i] == ';' || value[i] == '#') && blank(value[i - 1])) {
			snprintf(why, len, "'%c' after a blank would start a comment", value[i]);
			return why;
		}
	return NULL;
}

int vsx_preset_check(const vsx_params *p, const char *description, vsx_err *e)
{
	char val[2048], lead[64], why[80];
	const char *bad;
	if (description && (bad = not_carried("# ", description, 1, why, sizeof why)))
		return vsx_err_set(e, VSX_EINVAL, "the description cannot be saved in a preset: %s",
				   bad);
	for (size_t i = 0; i < vsx_param_count; i++) {
		const vsx_param_info *pi = &vsx_param_table[i];
		vsx_param_format(p, pi, val, sizeof val);
		snprintf(lead, sizeof lead, "%s = ", pi->name);
		bad = not_carried(lead, val, 0, why, sizeof why);
		if (!bad && pi->type == VSX_PT_PATH && val[0] && val[0] != '/')
			bad = "a relative path would be read relative to the preset's folder";
		if (bad)
			return vsx_err_set(e, VSX_EINVAL, "%s '%.300s' cannot be saved in a preset: %s",
					   pi->name, val, bad);
	}
	return VSX_OK;
}

int vsx_preset_target(const char *path, char *buf, size_t len, vsx_err *e)
{
	char to[VSX_PATH_MAX];
	if ((size_t)snprintf(buf, len, "%s", path) >= len)
		return vsx_err_set(e, VSX_ELIMIT, "%s: path too long", path);
	for (int hops = 0; hops < 40; hops++) {
		ssize_t n = readlink(buf, to, sizeof to);
		if (n < 0)
			return errno == EINVAL || errno == ENOENT || errno == ENOTDIR
				       ? VSX_OK
				       : vsx_err_set(e, VSX_EIO, "%s: %s", buf, strerror(errno));
		if ((size_t)n >= sizeof to)
			return vsx_err_set(e, VSX_ELIMIT, "%s: link target too long", path);
		to[n] = '\0';
		/* a relative target is relative to the link's folder */
		char *slash = strrchr(buf, '/');
		size_t keep = to[0] == '/' || !slash ? 0 : (size_t)(slash - buf) + 1;
		if (keep + (size_t)n >= len)
			return vsx_err_set(e, VSX_ELIMIT, "%s: link target too long", path);
		memcpy(buf + keep, to, (size_t)n + 1);
	}
	return vsx_err_set(e, VSX_EIO, "%s: %s", path, strerror(ELOOP));
}

static int write_all(FILE *fp, const vsx_params *p, const char *description)
{
	fprintf(fp, "# %s\n", description && description[0] ? description : "vsx preset");
	fprintf(fp, "# written by vsx %s; keys as for -s, see vsx(1)\n\n", VSX_VERSION);
	fprintf(fp, "version = %d\n", VSX_PRESET_VERSION);
	for (int s = 0; s < 5; s++) {
		fprintf(fp, "\n[%s]\n", sections[s]);
		for (size_t i = 0; i < vsx_param_count; i++) {
			const vsx_param_info *pi = &vsx_param_table[i];
			if (strcmp(pi->section, sections[s]))
				continue;
			char val[2048];
			vsx_param_format(p, pi, val, sizeof val);
			if (pi->type == VSX_PT_PATH && !val[0])
				continue;
			fprintf(fp, "; %s%s%s%s\n%s = %s\n", pi->help, pi->unit[0] ? " [" : "",
				pi->unit, pi->unit[0] ? "]" : "", pi->name, val);
		}
	}
	return fflush(fp) == 0 && !ferror(fp);
}

int vsx_preset_fwrite(FILE *fp, const vsx_params *p, const char *description, vsx_err *e)
{
	int st = vsx_preset_check(p, description, e);
	if (st)
		return st;
	errno = 0;
	if (!write_all(fp, p, description))
		return vsx_err_set(e, VSX_EIO, "%s", strerror(errno ? errno : EIO));
	return VSX_OK;
}

int vsx_preset_write(const char *named, const vsx_params *p, const char *description, vsx_err *e)
{
	char tmp[VSX_PATH_MAX + 16], path[VSX_PATH_MAX];
	int st = vsx_preset_check(p, description, e);
	if (st)
		return st;
	/* a link stays a link: the file it leads to is replaced */
	if ((st = vsx_preset_target(named, path, sizeof path, e)))
		return st;
	if ((size_t)snprintf(tmp, sizeof tmp, "%s.XXXXXX", path) >= sizeof tmp)
		return vsx_err_set(e, VSX_ELIMIT, "%s: path too long", path);
	int fd = mkstemp(tmp);
	if (fd < 0)
		return vsx_err_set(e, VSX_EIO, "%s; %s not saved", strerror(errno), path);
	FILE *fp = fdopen(fd, "w");
	if (!fp) {
		int err = errno;
		close(fd);
		unlink(tmp);
		return vsx_err_set(e, VSX_EIO, "%s; %s not saved", strerror(err), path);
	}
	struct stat old;
	int had_old = stat(path, &old) == 0;
	fchmod(fd, had_old ? (old.st_mode & 07777) : 0644);
	int ok = write_all(fp, p, description);
	int err = ok ? 0 : (errno ? errno : EIO);
	if (ok && fsync(fd)) {
		ok = 0;
		err = errno;
	}
	if (fclose(fp) && ok) {
		ok = 0;
		err = errno;
	}
	if (ok && rename(tmp, path)) {
		ok = 0;
		err = errno;
	}
	if (!ok) {
		unlink(tmp);
		return vsx_err_set(e, VSX_EIO, "%s; %s not saved%s", strerror(err), path,
				   had_old ? ", the old file is untouched" : "");
	}
	/* make the rename itself durable */
	char dir[VSX_PATH_MAX];
	const char *slash = strrchr(path, '/');
	snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - path) : 1, slash ? path : ".");
	int dfd = open(dir[0] ? dir : "/", O_RDONLY);
	if (dfd >= 0) {
		fsync(dfd);
		close(dfd);
	}
	return VSX_OK;
}
