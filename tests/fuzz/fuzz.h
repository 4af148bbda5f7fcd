/* Shared helpers of the libFuzzer harnesses in tests/fuzz/. */
#ifndef VSX_FUZZ_H
#define VSX_FUZZ_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The input as a C string (cut at its first NUL byte); free() it. */
static inline char *fuzz_string(const uint8_t *data, size_t size)
{
	char *s = malloc(size + 1);
	if (!s)
		abort();
	memcpy(s, data, size);
	s[size] = '\0';
	return s;
}

/* One temporary file per process, in its own folder (a preset may name
 * a trajectory file relative to it), rewritten with each input. */
static inline const char *fuzz_file(const char *name, const uint8_t *data, size_t size)
{
	static char dir[512], path[600];
	if (!dir[0]) {
		const char *tmp = getenv("TMPDIR");
		snprintf(dir, sizeof dir, "%s/vsx-fuzz.XXXXXX", tmp && *tmp ? tmp : "/tmp");
		if (!mkdtemp(dir))
			abort();
		snprintf(path, sizeof path, "%s/%s", dir, name);
	}
	FILE *fp = fopen(path, "wb");
	if (!fp || (size && fwrite(data, 1, size, fp) != size) || fclose(fp))
		abort();
	return path;
}

#endif
