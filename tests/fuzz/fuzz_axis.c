/* vsx_axis_parse, the grid spec KEY:FROM:TO:N of --x/--y/--z, on
 * arbitrary text; a grid that parses has its ends and N as given, and
 * vsx_map_check decides on it without crashing. */
#include <math.h>

#include "fuzz.h"
#include "vsx/map.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *s = fuzz_string(data, size);
	vsx_axis a;
	vsx_err e;
	e.msg[0] = '\0';
	if (vsx_axis_parse(s, &a, &e)) {
		if (!e.msg[0])
			abort();
		free(s);
		return 0;
	}
	if (!a.key || a.n < 1 || a.n > VSX_AXIS_MAX_N || !isfinite(a.from) || !isfinite(a.to))
		abort();
	if (vsx_axis_value(&a, 0) != a.from || vsx_axis_value(&a, a.n - 1) != a.to)
		abort();
	vsx_params p;
	vsx_params_default(&p);
	if (vsx_map_check(&p, &a, 1, &e) == VSX_OK) {
		/* a grid the map takes stays finite and between its ends */
		double lo = fmin(a.from, a.to), hi = fmax(a.from, a.to);
		for (int i = 0; i < a.n; i += 1 + a.n / 7) {
			double v = vsx_axis_value(&a, i);
			if (!isfinite(v) || v < lo || v > hi)
				abort();
		}
	} else if (!e.msg[0]) {
		abort();
	}
	free(s);
	return 0;
}
