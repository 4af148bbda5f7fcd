/* Internal to the core: a file given by a user, opened for reading
 * after the checks every reader makes (it exists, is a regular file and
 * within its size limit), with the messages they share. */
#ifndef VSX_INFILE_H
#define VSX_INFILE_H

#include <stdio.h>

#include "vsx/error.h"

/* what: "a preset", "a trajectory file"; notreg: the message's tail for
 * anything but a regular file; limit in bytes, shown as limit_text */
FILE *vsx_infile_open(const char *path, const char *what, const char *notreg, long long limit,
		      const char *limit_text, long long *size, vsx_err *e, int *status);

#endif
