/* Where presets live: the user's folder, written by the explorer, and
 * the shipped ones, read from presets/ of a source tree or else from
 * the installed data folder. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tui.h"

#ifndef VSX_DATADIR
#define VSX_DATADIR "/usr/local/share/vsx"
#endif

const char *const shipped_dirs[NSHIPPED_DIRS] = { "presets", VSX_DATADIR "/presets" };

int shipped_preset_path(const char *name, char *buf, size_t len)
{
	for (int i = 0; i < NSHIPPED_DIRS; i++) {
		int n = snprintf(buf, len, "%s/%s.preset", shipped_dirs[i], name);
		if (n >= 0 && (size_t)n < len && access(buf, R_OK) == 0)
			return 0;
	}
	return -1;
}

static int mkdirs(char *path)
{
	for (char *s = path + 1; *s; s++) {
		if (*s != '/')
			continue;
		*s = '\0';
		int r = mkdir(path, 0777);
		*s = '/';
		if (r && errno != EEXIST)
			return -1;
	}
	if (mkdir(path, 0777) && errno != EEXIST)
		return -1;
	return 0;
}

int app_preset_dir(char *buf, size_t len)
{
	const char *x = getenv("XDG_CONFIG_HOME");
	const char *home = getenv("HOME");
	int n;
	if (x && x[0] == '/')
		n = snprintf(buf, len, "%s/vsx/presets", x);
	else if (home && home[0])
		n = snprintf(buf, len, "%s/.config/vsx/presets", home);
	else
		return -1;
	if (n < 0 || (size_t)n >= len)
		return -1;
	return mkdirs(buf);
}
