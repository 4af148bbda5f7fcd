#include <errno.h>
#include <string.h>
#include <sys/stat.h>

#include "infile.h"

FILE *vsx_infile_open(const char *path, const char *what, const char *notreg, long long limit,
		      const char *limit_text, long long *size, vsx_err *e, int *status)
{
	struct stat st;
	FILE *fp = NULL;
	if (stat(path, &st))
		*status = vsx_err_set(e, VSX_EIO, "%s: %s", path, strerror(errno));
	else if (S_ISDIR(st.st_mode))
		*status = vsx_err_set(e, VSX_EIO, "%s: is a directory, not %s", path, what);
	else if (!S_ISREG(st.st_mode))
		*status = vsx_err_set(e, VSX_EIO, "%s: not a regular file%s", path, notreg);
	else if (st.st_size > limit)
		*status = vsx_err_set(e, VSX_ELIMIT, "%s: %lld bytes, more than the %s %s may have",
				      path, (long long)st.st_size, limit_text, what);
	else if (!(fp = fopen(path, "rb")))
		*status = vsx_err_set(e, VSX_EIO, "%s: %s", path, strerror(errno));
	else
		*status = VSX_OK;
	if (size)
		*size = fp ? (long long)st.st_size : 0;
	return fp;
}
