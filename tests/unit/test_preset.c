/* Unit tests of src/core/preset.c: INI presets, read/write round trip,
 * error messages with FILE:LINE, atomic replacement. */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "check.h"

#include "vsx/preset.h"

static char dir[64];

static int setup(void **state)
{
	(void)state;
	return test_dir_make(dir, sizeof dir, "preset");
}

static int teardown(void **state)
{
	(void)state;
	return test_dir_remove(dir);
}

static const char *path_of(const char *name)
{
	static char path[4][256];
	static int k;
	k = (k + 1) % 4;
	snprintf(path[k], sizeof path[k], "%s/%s", dir, name);
	return path[k];
}

static const char *write_raw(const char *name, const char *text, size_t len)
{
	const char *p = path_of(name);
	FILE *fp = fopen(p, "wb");
	assert_non_null(fp);
	assert_int_equal(fwrite(text, 1, len, fp), len);
	fclose(fp);
	return p;
}

static const char *write_text(const char *name, const char *text)
{
	return write_raw(name, text, strlen(text));
}

static void expect_contains(const char *msg, const char *part)
{
	if (!strstr(msg, part))
		fail_msg("message \"%s\" lacks \"%s\"", msg, part);
}

/* every key away from its default, with values that need all 17 digits */
static vsx_params odd_params(void)
{
	vsx_params p;
	vsx_params_default(&p);
	p.topology = VSX_SIOPEA;
	p.k_s = 0.1 + 0.2;
	p.k_pi = 1.0 / 3;
	p.k_po = 123456.789e3;
	p.k_p = 7e-9;
	p.d_s = 2.0 / 3;
	p.d_pi = 1e-300;
	p.d_po = 5e8;
	p.d_p = M_E;
	p.m_o = 6.81 * (1 + 0x1p-52);
	p.g = 9.80665;
	p.l = 0.35000000000000003;
	p.I_o = M_PI;
	p.I_i = M_SQRT2;
	p.freq_hz = 2.5000000000000004;
	p.amp_deg = 179.99999999999997;
	p.periods = 999;
	p.trajectory = VSX_TRAJ_HARMONICS;
	p.n_harm = VSX_HARM_MAX; /* the longest line a preset has */
	for (int h = 0; h < VSX_HARM_MAX; h++) {
		p.harm_amp[h] = -179.99999999999997 + h / 7.0;
		p.harm_phase[h] = 1.0 / (h + 3) - 100;
	}
	snprintf(p.trajectory_file, sizeof p.trajectory_file, "%s/q.csv", dir);
	p.gravity = 0;
	p.input_inertia = 0;
	return p;
}

static void expect_same_params(const vsx_params *a, const vsx_params *b)
{
	for (size_t i = 0; i < vsx_param_count; i++) {
		const vsx_param_info *pi = &vsx_param_table[i];
		if (pi->type == VSX_PT_HARMONICS || pi->type == VSX_PT_PATH)
			continue;
		double x = vsx_param_get_double(a, pi), y = vsx_param_get_double(b, pi);
		if (memcmp(&x, &y, sizeof x))
			fail_msg("%s: %.17g read back as %.17g", pi->name, x, y);
	}
	assert_int_equal(a->n_harm, b->n_harm);
	assert_memory_equal(a->harm_amp, b->harm_amp, sizeof(double) * (size_t)a->n_harm);
	assert_memory_equal(a->harm_phase, b->harm_phase, sizeof(double) * (size_t)a->n_harm);
	assert_string_equal(a->trajectory_file, b->trajectory_file);
}

static int count_entries(void)
{
	DIR *d = opendir(dir);
	assert_non_null(d);
	int n = 0;
	struct dirent *de;
	while ((de = readdir(d)))
		if (strcmp(de->d_name, ".") && strcmp(de->d_name, ".."))
			n++;
	closedir(d);
	return n;
}

static void clear_dir(void)
{
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'/*", dir);
	assert_int_equal(system(cmd), 0);
}

static void test_roundtrip(void **state)
{
	(void)state;
	clear_dir();
	vsx_params p = odd_params(), q;
	vsx_err e;
	const char *path = path_of("odd.preset");
	if (vsx_preset_write(path, &p, "every key changed", &e))
		fail_msg("write: %s", e.msg);
	vsx_params_default(&q);
	vsx_preset_info info;
	vsx_output out;
	vsx_output_default(&out);
	if (vsx_preset_read(path, &q, &out, &info, &e))
		fail_msg("read: %s", e.msg);
	expect_same_params(&p, &q);
	assert_string_equal(info.description, "every key changed");
	assert_int_equal(info.version, VSX_PRESET_VERSION);
	/* and the defaults round-trip too (reading applies over a default set) */
	vsx_params d;
	vsx_params_default(&d);
	assert_int_equal(vsx_preset_write(path, &d, NULL, &e), 0);
	vsx_params_default(&q);
	assert_int_equal(vsx_preset_read(path, &q, NULL, NULL, &e), 0);
	expect_same_params(&d, &q);
	/* write again over the same file: still one file, no temp left */
	assert_int_equal(count_entries(), 1);
	assert_int_equal(vsx_preset_write(path, &p, "again", &e), 0);
	assert_int_equal(count_entries(), 1);
}

/* A relative trajectory_file is taken relative to the preset's folder;
 * what a preset file says and what the parameters say must stay the
 * same file across write and read. */
static void test_relative_trajectory_file(void **state)
{
	(void)state;
	clear_dir();
	vsx_err e;
	write_text("q.csv", "1\n2\n3\n4\n5\n6\n7\n8\n");
	const char *path = write_text("rel.preset", "[trajectory]\ntrajectory = file\n"
						    "trajectory_file = q.csv\n");
	vsx_params p, q;
	vsx_params_default(&p);
	if (vsx_preset_read(path, &p, NULL, NULL, &e))
		fail_msg("read: %s", e.msg);
	assert_string_equal(p.trajectory_file, path_of("q.csv"));
	/* write it elsewhere (a subfolder) and read it back: the same file */
	char sub[256];
	snprintf(sub, sizeof sub, "%s/sub", dir);
	assert_int_equal(mkdir(sub, 0755), 0);
	const char *p2 = path_of("sub/copy.preset");
	assert_int_equal(vsx_preset_write(p2, &p, NULL, &e), 0);
	vsx_params_default(&q);
	if (vsx_preset_read(p2, &q, NULL, NULL, &e))
		fail_msg("read back: %s", e.msg);
	struct stat a, b;
	assert_int_equal(stat(p.trajectory_file, &a), 0);
	if (stat(q.trajectory_file, &b) || a.st_ino != b.st_ino)
		fail_msg("trajectory_file '%s' written to %s reads back as '%s'", p.trajectory_file,
			 p2, q.trajectory_file);
	/* the same with a relative preset path (the explorer saves to the
	 * path it loaded): read, write, read must be a fixed point */
	char cwd[PATH_MAX];
	assert_non_null(getcwd(cwd, sizeof cwd));
	assert_int_equal(chdir("/tmp"), 0);
	char relpath[256];
	snprintf(relpath, sizeof relpath, "%s/rel.preset", dir + strlen("/tmp/"));
	vsx_params_default(&p);
	int st = vsx_preset_read(relpath, &p, NULL, NULL, &e);
	if (!st)
		st = vsx_preset_write(relpath, &p, NULL, &e);
	vsx_params_default(&q);
	if (!st)
		st = vsx_preset_read(relpath, &q, NULL, NULL, &e);
	int same = !st && stat(p.trajectory_file, &a) == 0 && stat(q.trajectory_file, &b) == 0 &&
		   a.st_ino == b.st_ino;
	char got[VSX_PATH_MAX * 2 + 64];
	snprintf(got, sizeof got, "'%s' -> '%s'", p.trajectory_file, q.trajectory_file);
	assert_int_equal(chdir(cwd), 0);
	if (st)
		fail_msg("relative preset path: %s", e.msg);
	if (!same)
		fail_msg("read/write/read of %s moves trajectory_file: %s", relpath, got);
}

/* One bad preset: status, and the whole message (FILE:LINE: ...). */
static void expect_error(const char *name, const char *text, int status, int line,
			 const char *msg)
{
	const char *p = write_text(name, text);
	vsx_params par;
	vsx_params_default(&par);
	vsx_err e;
	memset(&e, 0, sizeof e);
	int st = vsx_preset_read(p, &par, NULL, NULL, &e);
	if (st == 0)
		fail_msg("%s accepted", name);
	if (status >= 0 && st != status)
		fail_msg("%s: status %d (%s), want %d; message: %s", name, st, vsx_strerror(st),
			 status, e.msg);
	char want[512];
	if (line > 0)
		snprintf(want, sizeof want, "%s:%d: %s", p, line, msg);
	else
		snprintf(want, sizeof want, "%s: %s", p, msg);
	expect_contains(e.msg, want);
}

static void test_errors(void **state)
{
	(void)state;
	clear_dir();
	expect_error("unknown.preset", "# x\n[stiffness]\nk_x = 3\n", VSX_EUNKNOWN, 3,
		     "unknown key 'k_x'");
	expect_error("dup.preset", "[stiffness]\nk_s = 1\n\nk_s = 2\n", -1, 4,
		     "duplicate key 'k_s'");
	expect_error("section.preset", "[model]\nk_s = 3\n", -1, 2,
		     "key 'k_s' belongs in [stiffness], not [model]");
	expect_error("range.preset", "[stiffness]\n; comment\nk_s = -3\n", -1, 3,
		     "k_s must be > 0 Nm/rad");
	expect_error("range2.preset", "[stiffness]\nk_s = -3\n", -1, 2, "k_s must be > 0");
	expect_error("nan.preset", "[model]\nm_o = nan\n", -1, 2, "m_o must be a finite number");
	expect_error("outside.preset", "k_s = 3\n", -1, 1, "key 'k_s' outside a section");
	expect_error("syntax.preset", "[stiffness]\nk_s = 3\nthis is not a pair\n", VSX_EFORMAT, 3,
		     "expected KEY = VALUE or [section]");
	expect_error("version.preset", "version = 2\n[stiffness]\nk_s = 3\n", -1, 1,
		     "preset version 2 is newer");
	expect_error("topology.preset", "[model]\ntopology = vsa\n", -1, 2, "topology must be");
	expect_error("output.preset", "[output]\nplot = yes\n", -1, 2,
		     "unknown key 'plot' in [output]");
	expect_error("outputs.preset", "[output]\noutputs = report, pdf\n", -1, 2,
		     "outputs: unknown output 'pdf'");
	expect_error("empty.preset", "", VSX_EFORMAT, 0, "empty preset");
	expect_error("comments.preset", "# only\n; comments\n\n[model]\n", VSX_EFORMAT, 0,
		     "empty preset");
	expect_error("nofile.preset", "[trajectory]\ntrajectory = file\n", -1, 0,
		     "trajectory = file needs trajectory_file");
	/* NUL byte on line 3 */
	const char nul[] = "[stiffness]\nk_s = 5\nk_pi = 1\0\n";
	const char *p = write_raw("nul.preset", nul, sizeof nul - 1);
	vsx_params par;
	vsx_err e;
	vsx_params_default(&par);
	assert_int_not_equal(vsx_preset_read(p, &par, NULL, NULL, &e), 0);
	char want[512];
	snprintf(want, sizeof want, "%s:3: binary data (NUL byte)", p);
	expect_contains(e.msg, want);
	/* overlong line (line 2) */
	char *big = malloc(VSX_PRESET_MAX_LINE + 100);
	strcpy(big, "[model]\n; ");
	memset(big + 10, 'x', VSX_PRESET_MAX_LINE + 50);
	strcpy(big + 10 + VSX_PRESET_MAX_LINE + 50, "\nm_o = 1\n");
	p = write_text("long.preset", big);
	free(big);
	assert_int_not_equal(vsx_preset_read(p, &par, NULL, NULL, &e), 0);
	snprintf(want, sizeof want, "%s:2: line longer than", p);
	expect_contains(e.msg, want);
	/* a directory, a missing file */
	assert_int_equal(vsx_preset_read(dir, &par, NULL, NULL, &e), VSX_EIO);
	snprintf(want, sizeof want, "%s: is a directory", dir);
	expect_contains(e.msg, want);
	const char *missing = path_of("missing.preset");
	assert_int_equal(vsx_preset_read(missing, &par, NULL, NULL, &e), VSX_EIO);
	expect_contains(e.msg, missing);
	expect_contains(e.msg, strerror(ENOENT));
}

/* The status of a failing call must not depend on whether the caller
 * asked for the message (error.h: the detail is optional). */
static void test_status_without_detail(void **state)
{
	(void)state;
	clear_dir();
	const char *texts[] = { "[stiffness]\nk_x = 3\n", "[stiffness]\nk_s = -3\n",
				"[model]\nk_s = 3\n", "[stiffness]\nk_s = 1\nk_s = 2\n" };
	for (int i = 0; i < 4; i++) {
		const char *p = write_text("status.preset", texts[i]);
		vsx_params par;
		vsx_err e;
		vsx_params_default(&par);
		int with = vsx_preset_read(p, &par, NULL, NULL, &e);
		vsx_params_default(&par);
		int without = vsx_preset_read(p, &par, NULL, NULL, NULL);
		assert_int_not_equal(with, 0);
		if (with != without)
			fail_msg("preset %d: status %d with a message buffer, %d without (%s)", i, with,
				 without, e.msg);
	}
}

/* Longer lines than inih's default 200 characters, inline comments,
 * the [output] section, a description from the first comment. */
static void test_reader_features(void **state)
{
	(void)state;
	clear_dir();
	char text[4096];
	char longc[1500];
	memset(longc, 'c', sizeof longc - 1);
	longc[sizeof longc - 1] = '\0';
	snprintf(text, sizeof text,
		 "# Fig. 7a: SiPEA over two stiffnesses\n"
		 "# second comment line\n"
		 "version = 1\n"
		 "[model]\n"
		 "topology = sipea ; inline comment\n"
		 "; %s\n"
		 "gravity = off\n"
		 "[stiffness]\n"
		 "k_s = 120\n"
		 "  k_pi=  35.5  \n"
		 "[trajectory]\n"
		 "freq_hz = 1.25\n"
		 "[output]\n"
		 "outputs = report, bode, map, laws\n"
		 "format = csv\n"
		 "bode_from = 0.5\n"
		 "bode_to = 20\n"
		 "bode_points = 50\n"
		 "laws_points = 7\n"
		 "map_x = k_s:10:750:75\n"
		 "map_y = k_pi:10:750:75\n",
		 longc);
	const char *p = write_text("fig7a.preset", text);
	vsx_params par;
	vsx_output out;
	vsx_preset_info info;
	vsx_err e;
	vsx_params_default(&par);
	vsx_output_default(&out);
	if (vsx_preset_read(p, &par, &out, &info, &e))
		fail_msg("read: %s", e.msg);
	assert_string_equal(info.description, "Fig. 7a: SiPEA over two stiffnesses");
	assert_int_equal(par.topology, VSX_SIPEA);
	assert_int_equal(par.gravity, 0);
	assert_true(par.k_s == 120 && par.k_pi == 35.5 && par.freq_hz == 1.25);
	assert_true(par.k_po == 50 && par.m_o == 6.81); /* untouched keys keep their values */
	assert_int_equal(out.kinds, VSX_OUT_REPORT | VSX_OUT_BODE | VSX_OUT_MAP | VSX_OUT_LAWS);
	assert_int_equal(out.csv, 1);
	assert_true(out.bode_from == 0.5 && out.bode_to == 20);
	assert_int_equal(out.bode_points, 50);
	assert_int_equal(out.laws_points, 7);
	assert_string_equal(out.map_axis[0], "k_s:10:750:75");
	assert_string_equal(out.map_axis[1], "k_pi:10:750:75");
	assert_string_equal(out.map_axis[2], "");
	/* defaults of [output] */
	vsx_output_default(&out);
	assert_true(out.bode_from == 0.1 && out.bode_to == 10);
	assert_int_equal(out.bode_points, 400);
	/* a bad key after the long line is still reported on its own line */
	snprintf(text, sizeof text, "[model]\n; %s\nm_o = 1\nk_x = 1\n", longc);
	p = write_text("after-long.preset", text);
	assert_int_not_equal(vsx_preset_read(p, &par, NULL, NULL, &e), 0);
	char want[300];
	snprintf(want, sizeof want, "%s:4: unknown key 'k_x'", p);
	expect_contains(e.msg, want);
}

/* The file is replaced, never rewritten in place: no temporary left,
 * the permissions of an existing file kept, and a failed write leaves
 * nothing behind. */
static void test_atomic_write(void **state)
{
	(void)state;
	clear_dir();
	vsx_params p;
	vsx_err e;
	vsx_params_default(&p);
	const char *path = path_of("a.preset");
	assert_int_equal(vsx_preset_write(path, &p, "first", &e), 0);
	assert_int_equal(count_entries(), 1);
	struct stat st0;
	assert_int_equal(stat(path, &st0), 0);
	assert_true(S_ISREG(st0.st_mode));
	assert_int_equal(chmod(path, 0600), 0);
	p.k_s = 321;
	assert_int_equal(vsx_preset_write(path, &p, "second", &e), 0);
	assert_int_equal(count_entries(), 1);
	struct stat st1;
	assert_int_equal(stat(path, &st1), 0);
	assert_int_equal(st1.st_mode & 07777, 0600);
	/* replaced by rename: a new inode (an in-place rewrite keeps it) */
	assert_true(st1.st_ino != st0.st_ino || st1.st_dev != st0.st_dev);
	vsx_params q;
	vsx_preset_info info;
	vsx_params_default(&q);
	assert_int_equal(vsx_preset_read(path, &q, NULL, &info, &e), 0);
	assert_true(q.k_s == 321);
	assert_string_equal(info.description, "second");
	/* into a folder that does not exist: an error, nothing created */
	const char *bad = path_of("no/such/dir/b.preset");
	assert_int_equal(vsx_preset_write(bad, &p, NULL, &e), VSX_EIO);
	expect_contains(e.msg, bad);
	assert_int_equal(count_entries(), 1);
	/* over a directory: the rename fails, the temp file is removed */
	char sub[256];
	snprintf(sub, sizeof sub, "%s/adir", dir);
	assert_int_equal(mkdir(sub, 0755), 0);
	assert_int_not_equal(vsx_preset_write(sub, &p, NULL, &e), 0);
	assert_int_equal(count_entries(), 2);
	/* the written text has every key, with its unit as a comment */
	FILE *fp = fopen(path, "r");
	char buf[16384];
	size_t n = fread(buf, 1, sizeof buf - 1, fp);
	fclose(fp);
	buf[n] = '\0';
	for (size_t i = 0; i < vsx_param_count; i++) {
		const vsx_param_info *pi = &vsx_param_table[i];
		if (pi->type == VSX_PT_PATH)
			continue; /* empty path: not written */
		char key[64];
		snprintf(key, sizeof key, "\n%s = ", pi->name);
		expect_contains(buf, key);
	}
	expect_contains(buf, "[Nm/rad]");
	expect_contains(buf, "[stiffness]");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_roundtrip),
		cmocka_unit_test(test_relative_trajectory_file),
		cmocka_unit_test(test_errors),
		cmocka_unit_test(test_status_without_detail),
		cmocka_unit_test(test_reader_features),
		cmocka_unit_test(test_atomic_write),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
