/* Status codes shared by every vsx module. */
#ifndef VSX_ERROR_H
#define VSX_ERROR_H

#include <stddef.h>

enum {
	VSX_OK = 0,
	VSX_EINVAL,   /* malformed value or argument */
	VSX_ERANGE,   /* value outside its valid range */
	VSX_EUNKNOWN, /* unknown key, command or option */
	VSX_ENOMEM,
	VSX_EIO,      /* file could not be read or written */
	VSX_EFORMAT,  /* file content malformed */
	VSX_ELIMIT    /* request exceeds a documented limit */
};

/* Optional detail for a failing call; every function that takes one
 * fills msg with a complete sentence when it returns non-zero. */
typedef struct {
	char msg[512];
} vsx_err;

const char *vsx_strerror(int status);

/* printf-style: sets e->msg (e may be NULL) and returns status. */
int vsx_err_set(vsx_err *e, int status, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

#endif
