#include <stdarg.h>
#include <stdio.h>

#include "vsx/error.h"

const char *vsx_strerror(int status)
{
	switch (status) {
	case VSX_OK: return "success";
	case VSX_EINVAL: return "invalid value";
	case VSX_ERANGE: return "value out of range";
	case VSX_EUNKNOWN: return "unknown name";
	case VSX_ENOMEM: return "out of memory";
	case VSX_EIO: return "input/output error";
	case VSX_EFORMAT: return "malformed file";
	case VSX_ELIMIT: return "limit exceeded";
	default: return "unknown error";
	}
}

int vsx_err_set(vsx_err *e, int status, const char *fmt, ...)
{
	if (e) {
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(e->msg, sizeof e->msg, fmt, ap);
		va_end(ap);
	}
	return status;
}
