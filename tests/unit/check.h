/* Shared by the unit tests, included after cmocka.h: closeness checks
 * that say what differed, and a temporary folder for a test file. */
#ifndef VSX_TEST_CHECK_H
#define VSX_TEST_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static inline void close_rel(double got, double want, double rtol, const char *what)
{
	if (!(fabs(got - want) <= rtol * fabs(want)))
		fail_msg("%s: got %.17g, want %.17g (rel err %.3g > %.3g)", what, got, want,
			 fabs(got - want) / fabs(want), rtol);
}

static inline void close_abs(double got, double want, double atol, const char *what)
{
	if (!(fabs(got - want) <= atol))
		fail_msg("%s: got %.17g, want %.17g (err %.3g > %.3g)", what, got, want,
			 fabs(got - want), atol);
}

/* a new folder /tmp/vsx-test-NAME-XXXXXX into dir (n bytes); 0 on success */
static inline int test_dir_make(char *dir, size_t n, const char *name)
{
	int len = snprintf(dir, n, "/tmp/vsx-test-%s-XXXXXX", name);
	return len > 0 && (size_t)len < n && mkdtemp(dir) ? 0 : -1;
}

static inline int test_dir_remove(const char *dir)
{
	char cmd[128];
	int len = snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	return len > 0 && (size_t)len < sizeof cmd && system(cmd) == 0 ? 0 : -1;
}

#endif
