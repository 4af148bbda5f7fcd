/* Strict number parsing and round-trip number formatting. */
#ifndef VSX_NUM_H
#define VSX_NUM_H

#include <stddef.h>

/* Whole string must be a finite decimal number (no nan, inf, 1e999,
 * trailing junk); leading/trailing blanks allowed. 0 on success. */
int vsx_parse_double(const char *s, double *out);
int vsx_parse_int(const char *s, long *out);

/* Shortest text that reads back as the same double; "nan", "inf",
 * "-inf" for the non-finite. buf holds VSX_NUM_BUF bytes, any of which
 * may be written; returns the text's length (< 32). */
#define VSX_NUM_BUF 32
int vsx_fmt_double(char *buf, double v);

#endif
