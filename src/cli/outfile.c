/* Output files replaced whole or not at all: written to a temporary
 * beside the file, renamed into place, removed on any failure. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

int out_file_open(out_file *f, const char *who, const char *path)
{
	f->fp = NULL;
	f->path = path;
	int n = snprintf(f->tmp, sizeof f->tmp, "%s.XXXXXX", path);
	if (n < 0 || (size_t)n >= sizeof f->tmp)
		return cli_error("%s: output path too long: %s", who, path), CLI_FAIL;
	int fd = mkstemp(f->tmp);
	if (fd < 0)
		return cli_error("%s: cannot write %s: %s", who, path, strerror(errno)), CLI_FAIL;
	fchmod(fd, 0644);
	if (!(f->fp = fdopen(fd, "w"))) {
		close(fd);
		unlink(f->tmp);
		return cli_error("%s: out of memory", who), CLI_FAIL;
	}
	return CLI_OK;
}

int out_file_commit(out_file *f, const char *who, int st)
{
	int werr = fflush(f->fp) || ferror(f->fp);
	if (fclose(f->fp))
		werr = 1;
	f->fp = NULL;
	if (st == CLI_OK && werr)
		st = (cli_error("%s: write error on %s", who, f->path), CLI_FAIL);
	if (st == CLI_OK && rename(f->tmp, f->path))
		st = (cli_error("%s: cannot write %s: %s", who, f->path, strerror(errno)), CLI_FAIL);
	if (st != CLI_OK)
		unlink(f->tmp);
	return st;
}
