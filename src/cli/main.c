#include <fftw3.h>
#include <signal.h>
#include <string.h>

#include "cli.h"
#include "vsx/places.h"

#ifndef VSX_VERSION
#define VSX_VERSION "dev"
#endif

/* the explorer; a weak stub until src/tui provides it */
int vsx_tui_main(const char *preset, int tour, const char *theme, int mouse)
	__attribute__((weak));

static int unknown(const char *arg, const char *hint)
{
	return cli_error("unknown command or option '%s'%s", arg,
			 hint[0] ? hint : " (see vsx --help)");
}

/* vsx [--tour] [--theme NAME] [--no-mouse] [PRESET]: the explorer */
static int explorer(int argc, char **argv)
{
	static char path[VSX_PATH_MAX];
	const char *preset = NULL, *theme = NULL;
	int tour = 0, mouse = 1, words = 0, first = -1;
	char hint[VSX_SUGGEST_BUF];
	for (int i = 0; i < argc; i++)
		if (argv[i][0] != '-' && !(i > 0 && !strcmp(argv[i - 1], "--theme")) && words++ == 0)
			first = i;
	if (words > 1)
		return unknown(argv[first], cli_command_suggest(argv[first], hint, sizeof hint));
	for (int i = 0; i < argc; i++) {
		const char *arg = argv[i];
		if (!strcmp(arg, "--tour")) {
			tour = 1;
		} else if (!strcmp(arg, "--no-mouse")) {
			mouse = 0;
		} else if (!strcmp(arg, "--theme") || !strncmp(arg, "--theme=", 8)) {
			theme = arg[7] == '=' ? arg + 8 : i + 1 < argc ? argv[++i] : "";
			if (!theme[0])
				return cli_error("--theme needs a value: auto, dark, light or mono");
		} else if (arg[0] == '-') {
			return unknown(arg, cli_global_suggest(arg, hint, sizeof hint));
		} else {
			/* a preset path or name */
			vsx_err e;
			vsx_suggest s;
			vsx_suggest_init(&s, arg);
			cli_command_offer(&s);
			if (vsx_places_resolve(arg, path, sizeof path, &s, &e))
				return cli_error("'%s' is neither a command nor a preset: %s", arg, e.msg);
			preset = path;
		}
	}
	if (tour && preset)
		return cli_error("--tour opens the tour's own presets: give it no PRESET");
	if (vsx_tui_main) {
		cli_utf8(); /* the explorer's text follows the locale */
		return vsx_tui_main(preset, tour, theme, mouse);
	}
	if (preset || tour)
		return cli_error("this vsx was built without the explorer");
	help_main(stderr);
	return CLI_USAGE;
}

int main(int argc, char **argv)
{
	/* over a file size limit a write fails (EFBIG) instead of killing us */
	signal(SIGXFSZ, SIG_IGN);
	if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
		help_main(stdout);
		return CLI_OK;
	}
	if (argc >= 2 && !strcmp(argv[1], "--version")) {
		printf("vsx %s\n", VSX_VERSION);
		return CLI_OK;
	}
	if (argc >= 2 && !strcmp(argv[1], "--complete"))
		return cli_complete(argc - 2, argv + 2, stdout);
	const cli_command *c = argc >= 2 ? cli_command_find(argv[1]) : NULL;
	if (c) {
		int st = c->run(argc - 2, argv + 2);
		/* every plan is destroyed by now; free the planner too, so
		 * that leak checkers see a clean exit */
		fftw_cleanup();
		return st;
	}
	return explorer(argc - 1, argv + 1);
}
