/* vsx_param_assign, the -s KEY=VALUE parser, on arbitrary text; a value
 * that is taken must format to text that assigns the same value again. */
#include "fuzz.h"
#include "vsx/params.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *s = fuzz_string(data, size);
	vsx_params p;
	vsx_err e;
	vsx_params_default(&p);
	e.msg[0] = '\0';
	int st = vsx_param_assign(&p, s, &e);
	if (st) {
		if (!e.msg[0])
			abort();
		free(s);
		return 0;
	}
	/* the key that was set: the text before '=', blanks trimmed */
	size_t n = strcspn(s, "=");
	while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
		n--;
	s[n] = '\0';
	const vsx_param_info *pi = vsx_param_find(s);
	if (!pi)
		abort();
	char val[2048], again[2200], val2[2048];
	vsx_param_format(&p, pi, val, sizeof val);
	snprintf(again, sizeof again, "%s=%s", pi->name, val);
	vsx_params q;
	vsx_params_default(&q);
	if (vsx_param_assign(&q, again, &e)) {
		fprintf(stderr, "'%s' does not assign again: %s\n", again, e.msg);
		abort();
	}
	vsx_param_format(&q, pi, val2, sizeof val2);
	if (strcmp(val, val2)) {
		fprintf(stderr, "%s: '%s' reads back as '%s'\n", pi->name, val, val2);
		abort();
	}
	vsx_params_check(&p, &e);
	free(s);
	return 0;
}
