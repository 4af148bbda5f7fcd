/* The batch command line: shared declarations of src/cli. */
#ifndef VSX_CLI_H
#define VSX_CLI_H

#include <stdio.h>

#include "vsx/map.h"
#include "vsx/optim.h"
#include "vsx/params.h"
#include "vsx/preset.h"
#include "vsx/suggest.h"

/* map --shard K/N: shard k of n (n 0: none given) */
typedef struct {
	long k, n;
} map_shard;

/* exit statuses */
enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2 };

/* buffered TSV/CSV writer (npy: map's rows as binary, npymap.c) */
typedef struct {
	FILE *fp;
	int csv, npy;
	int col;
	char *buf;
	size_t len, cap;
	int failed;
} table;

int table_open(table *t, FILE *fp, int csv);
void table_str(table *t, const char *s);
void table_num(table *t, double v);
void table_raw(table *t, const char *s, size_t n); /* pre-formatted cell */
void table_end_row(table *t);
void table_write(table *t, const char *s, size_t n); /* whole rows, after the buffer */
void table_header(table *t, const char *const *names, int n);
int table_close(table *t); /* 0 when everything was written */

/* outfile.c: a file replaced whole or not at all, through a temporary
 * beside it; errors are printed as "WHO: ..." */
typedef struct {
	FILE *fp; /* write here between open and commit */
	const char *path;
	char tmp[VSX_PATH_MAX + 80];
} out_file;

int out_file_open(out_file *f, const char *who, const char *path);
/* st: the writer's status; CLI_OK renames into place (when everything
 * was written), anything else removes the temporary; returns the final
 * status */
int out_file_commit(out_file *f, const char *who, int st);

/* options a command accepts */
enum {
	OPT_SET = 1, OPT_FORMAT = 2, OPT_RANGE = 4, OPT_AXES = 8, OPT_OUTDIR = 16,
	OPT_THREADS = 32, OPT_MANY = 64, OPT_PLOT = 128, OPT_METRIC = 256, OPT_OPTIM = 512
};

typedef struct {
	const char *command;
	const char *kind;           /* plot: the picture; set before cli_parse */
	vsx_params p;
	vsx_output out;             /* from the preset's [output] */
	const char *preset;         /* as given; NULL: built-in default */
	char preset_path[VSX_PATH_MAX]; /* its file (by name on the search path) */
	const char *presets[256];   /* batch */
	int npresets;
	int csv, have_format;
	int npy;                    /* map --format npy */
	int have_from, have_to, have_points;
	double from, to;
	int points;
	vsx_axis axis[VSX_MAP_MAX_AXES]; /* --x --y --z: 0 to 2 */
	int have_axis[VSX_MAP_MAX_AXES];
	vsx_axis more[VSX_MAP_MAX_AXES]; /* map --axis, in order, after --x --y --z */
	int nmore;
	map_shard shard;                 /* map --shard K/N */
	const char *outdir;
	int threads;
	vsx_metric metrics[VSX_MAP_MAX_VALUES]; /* --metric KEY[,KEY...] */
	int nmetrics;
	int width, height, ascii, color; /* plot; color -1: automatic */
	const char *svg;                 /* plot --svg FILE, "-" standard output */
	const vsx_param_info *key;       /* plot --key */
	int metric;                      /* plot --metric (vsx_metric), -1: none given */
	vsx_optim_axis vary[VSX_OPTIM_MAX_KEYS]; /* optimize --vary */
	int nvary;
	vsx_axis over;                   /* optimize --over */
	int have_over;
	double robust;                   /* optimize --robust PCT, 0: none */
	const char *pin;                 /* plot --pin PRESET, NULL: none */
	int help;
} cli_args;

/* Parses argv (after the command name), loads the preset and applies
 * -s in order. Prints the error and returns CLI_USAGE on bad input. */
int cli_parse(int argc, char **argv, unsigned allowed, cli_args *a);
int cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "vsx: note: ..." on stderr */
void cli_note(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* reads a file trajectory (trajnote.c): CLI_USAGE when it is refused,
 * else its band limit as a note */
int cli_trajectory(const vsx_params *p);
/* "vsx: warning: ..." on stderr; the exit status stays */
void cli_warning(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* 1 when the locale's characters are UTF-8. The locale (LC_CTYPE from
 * the environment) is set the first time, not at the start: only the
 * messages, the pictures and the explorer depend on it, and loading it
 * takes about half a millisecond that a map without a message spares. */
int cli_utf8(void);

/* unused.c: a warning for each -s whose key changes nothing in what the
 * command prints (the topology or trajectory lacks it, or the command
 * does not use it), judged after every -s */
void cli_warn_unused(const cli_args *a, const char *const *sets, int nsets);

/* writers shared by the commands and batch */
int write_report(table *t, const vsx_params *p);
int write_bode(table *t, const vsx_params *p, double from, double to, int n);
int write_laws(table *t, const vsx_params *p, double from, double to, int n);
/* npy.c: a .npy (version 1.0) header for rows of n little-endian
 * doubles named names, padded so that the data start at a multiple of
 * NPY_ALIGN bytes; its length, 0 when it does not fit in cap */
#define NPY_ALIGN 64
#define NPY_HEADER_MAX 4096
size_t npy_header(char *buf, size_t cap, const char *const *names, int n, size_t rows);
/* n host doubles at buf made little-endian, in place */
void npy_to_le(char *buf, size_t n);

/* map --shard K/N: the K-th of N contiguous blocks of the grid's rows */
#define MAP_SHARDS_MAX 1000000000
int map_shard_parse(const char *v, map_shard *sh);
/* the rows of shard sh: first .. end - 1 */
void map_shard_rows(const map_shard *sh, size_t total, size_t *first, size_t *end);
/* metrics: the value columns (nmetrics 0: p_avg_w and p_dd_w); sh:
 * one shard (its rows; the header in shard 1), NULL: the whole grid */
int write_map(table *t, const vsx_params *p, const vsx_axis *axes, int naxes,
	      const vsx_metric *metrics, int nmetrics, int threads, const map_shard *sh);

int cmd_report(int argc, char **argv);
int cmd_bode(int argc, char **argv);
int cmd_laws(int argc, char **argv);
int cmd_map(int argc, char **argv);
int cmd_batch(int argc, char **argv);
int cmd_plot(int argc, char **argv);
int cmd_optimize(int argc, char **argv);

/* commands.c: parse argv for the command name into a (its --help
 * printed: -1) and open t on standard output; cli_finish closes t and
 * returns st, or CLI_FAIL when the output could not be written */
int cli_start(int argc, char **argv, const char *name, cli_args *a, table *t);
int cli_finish(table *t, int st);

/* cmdtab.c: the commands, the options cli_parse takes (by OPT_ flag,
 * 0: every command), the plot kinds */
typedef struct {
	const char *name;
	int (*run)(int argc, char **argv);
	unsigned opts;
} cli_command;
typedef struct {
	unsigned flag;
	const char *name;
} cli_option;
extern const cli_command cli_commands[];
extern const size_t cli_ncommands;
extern const cli_option cli_options[];
extern const size_t cli_noptions;
extern const char *const cli_global_options[];
extern const size_t cli_nglobal_options;
extern const char *const cli_plot_kinds[];
extern const size_t cli_nplot_kinds;
extern const char *const cli_formats[3];        /* tsv, csv, npy (map alone) */
#define CLI_NTHEMES 4
extern const char *const cli_themes[CLI_NTHEMES]; /* the explorer's --theme */
extern const char *const cli_stiffness_keys[4]; /* plot --key */
/* the keys plot --metric takes (vsx_view_metric_ok), in the table's
 * order; returns their count */
int cli_plot_metrics(const char *names[], int cap);
const cli_command *cli_command_find(const char *name);
/* map's axis k: --x, --y, --z (k 0 to 2), else --axis */
const char *cli_axis_option(int k);
void cli_command_offer(vsx_suggest *s); /* the command names to s */
/* " (did you mean ...?)" or "": among the commands, the options of
 * OPT_ flags allowed, vsx's own options */
const char *cli_command_suggest(const char *word, char *buf, size_t len);
const char *cli_option_suggest(unsigned allowed, const char *arg, char *buf, size_t len);
const char *cli_global_suggest(const char *arg, char *buf, size_t len);

/* complete.c: vsx --complete WHAT [ARG], the words of the shell
 * completions */
int cli_complete(int argc, char **argv, FILE *fp);

/* help.c */
void help_main(FILE *fp);
int help_command(const char *command, FILE *fp); /* 0 when known */
void help_keys(FILE *fp);

#endif
