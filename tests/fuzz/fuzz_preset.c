/* vsx_preset_read on arbitrary file contents; a preset that reads is
 * written back with vsx_preset_write and must read again to the same
 * parameters. */
#include <math.h>

#include "fuzz.h"
#include "vsx/preset.h"

static int same(const vsx_params *a, const vsx_params *b)
{
	for (size_t i = 0; i < vsx_param_count; i++) {
		char x[2048], y[2048];
		vsx_param_format(a, &vsx_param_table[i], x, sizeof x);
		vsx_param_format(b, &vsx_param_table[i], y, sizeof y);
		if (strcmp(x, y)) {
			fprintf(stderr, "round trip: %s was '%s', read back '%s'\n",
				vsx_param_table[i].name, x, y);
			return 0;
		}
	}
	return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fuzz_file("fuzz.preset", data, size);
	vsx_params p;
	vsx_output o;
	vsx_preset_info info;
	vsx_err e;
	vsx_params_default(&p);
	e.msg[0] = '\0';
	int st = vsx_preset_read(path, &p, &o, &info, &e);
	if (st) {
		/* every failure says why */
		if (!e.msg[0] || !memchr(e.msg, '\0', sizeof e.msg))
			abort();
		return 0;
	}
	/* write it back beside the input and read it again */
	char back[700];
	snprintf(back, sizeof back, "%s.back", path);
	if (vsx_preset_write(back, &p, info.description, &e)) {
		fprintf(stderr, "write failed: %s\n", e.msg);
		abort();
	}
	vsx_params q;
	vsx_params_default(&q);
	if (vsx_preset_read(back, &q, NULL, NULL, &e)) {
		fprintf(stderr, "written preset does not read: %s\n", e.msg);
		abort();
	}
	if (!same(&p, &q))
		abort();
	return 0;
}
