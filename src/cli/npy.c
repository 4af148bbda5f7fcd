/* The header of a NumPy .npy file, format version 1.0: a structured
 * array of little-endian doubles, one field a column, one dimension. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

size_t npy_header(char *buf, size_t cap, const char *const *names, int n, size_t rows)
{
	static const char magic[8] = { '\x93', 'N', 'U', 'M', 'P', 'Y', 1, 0 };
	if (cap < 10 + NPY_ALIGN)
		return 0;
	size_t len = 10;
	len += (size_t)snprintf(buf + len, cap - len, "{'descr': [");
	for (int i = 0; i < n && len < cap; i++)
		len += (size_t)snprintf(buf + len, cap - len, "%s('%s', '<f8')", i ? ", " : "", names[i]);
	if (len < cap)
		len += (size_t)snprintf(buf + len, cap - len, "], 'fortran_order': False, 'shape': (%zu,), }",
					rows);
	/* spaces and a newline to the next multiple of NPY_ALIGN bytes */
	size_t total = (len + 1 + NPY_ALIGN - 1) / NPY_ALIGN * NPY_ALIGN;
	if (len >= cap || total > cap || total - 10 > 65535)
		return 0;
	memset(buf + len, ' ', total - 1 - len);
	buf[total - 1] = '\n';
	memcpy(buf, magic, 8);
	buf[8] = (char)((total - 10) & 0xff);
	buf[9] = (char)((total - 10) >> 8);
	return total;
}

void npy_to_le(char *buf, size_t n)
{
#if !(defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__)
	for (size_t i = 0; i < n; i++) {
		unsigned long long u;
		char *o = buf + 8 * i;
		memcpy(&u, o, 8);
		for (int b = 0; b < 8; b++)
			o[b] = (char)(u >> (8 * b));
	}
#else
	(void)buf, (void)n; /* already little-endian */
#endif
}
