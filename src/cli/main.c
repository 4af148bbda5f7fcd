#include <fftw3.h>
#include <locale.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

#ifndef VSX_VERSION
#define VSX_VERSION "dev"
#endif

/* the explorer; a weak stub until src/tui provides it */
int vsx_tui_main(const char *preset, int tour) __attribute__((weak));

static const struct {
	const char *name;
	int (*run)(int argc, char **argv);
} commands[] = {
	{ "report", cmd_report }, { "bode", cmd_bode }, { "map", cmd_map },
	{ "laws", cmd_laws },     { "batch", cmd_batch }, { "plot", cmd_plot },
};

int main(int argc, char **argv)
{
	setlocale(LC_CTYPE, "");
	/* over a file size limit a write fails (EFBIG) instead of killing us */
	signal(SIGXFSZ, SIG_IGN);
	if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
		help_main(stdout);
		return CLI_OK;
	}
	if (argc == 2 && !strcmp(argv[1], "--tour")) {
		if (vsx_tui_main)
			return vsx_tui_main(NULL, 1);
		return cli_error("this vsx was built without the explorer");
	}
	if (argc >= 2 && !strcmp(argv[1], "--version")) {
		printf("vsx %s\n", VSX_VERSION);
		return CLI_OK;
	}
	if (argc >= 2)
		for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
			if (!strcmp(argv[1], commands[i].name)) {
				int st = commands[i].run(argc - 2, argv + 2);
				/* every plan is destroyed by now; free the planner too,
				 * so that leak checkers see a clean exit */
				fftw_cleanup();
				return st;
			}
	if (argc > 2 || (argc == 2 && argv[1][0] == '-'))
		return cli_error("unknown command or option '%s' (see vsx --help)", argv[1]);
	if (argc == 2 && access(argv[1], F_OK) && !strchr(argv[1], '/') && !strchr(argv[1], '.'))
		return cli_error("'%s' is neither a command nor a preset file (see vsx --help)", argv[1]);
	if (vsx_tui_main)
		return vsx_tui_main(argc == 2 ? argv[1] : NULL, 0);
	if (argc == 2)
		return cli_error("unknown command '%s' (see vsx --help)", argv[1]);
	help_main(stderr);
	return CLI_USAGE;
}
