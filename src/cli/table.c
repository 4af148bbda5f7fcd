#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "vsx/num.h"

#define TABLE_BUF (1u << 20)

int table_open(table *t, FILE *fp, int csv)
{
	memset(t, 0, sizeof *t);
	t->fp = fp;
	t->csv = csv;
	t->cap = TABLE_BUF;
	t->buf = malloc(t->cap);
	return t->buf ? 0 : -1;
}

static void flush(table *t)
{
	if (t->len && fwrite(t->buf, 1, t->len, t->fp) != t->len)
		t->failed = 1;
	t->len = 0;
}

void table_raw(table *t, const char *s, size_t n)
{
	if (t->len + n + 2 > t->cap)
		flush(t);
	if (t->col++)
		t->buf[t->len++] = t->csv ? ',' : '\t';
	if (n + 2 > t->cap) {
		flush(t);
		if (fwrite(s, 1, n, t->fp) != n)
			t->failed = 1;
		return;
	}
	memcpy(t->buf + t->len, s, n);
	t->len += n;
}

void table_write(table *t, const char *s, size_t n)
{
	flush(t);
	if (n && fwrite(s, 1, n, t->fp) != n)
		t->failed = 1;
}

void table_str(table *t, const char *s)
{
	table_raw(t, s, strlen(s));
}

void table_num(table *t, double v)
{
	char b[VSX_NUM_BUF];
	int n = vsx_fmt_double(b, v);
	table_raw(t, b, (size_t)n);
}

void table_end_row(table *t)
{
	if (t->len + 1 > t->cap)
		flush(t);
	t->buf[t->len++] = '\n';
	t->col = 0;
}

void table_header(table *t, const char *const *names, int n)
{
	for (int i = 0; i < n; i++)
		table_str(t, names[i]);
	table_end_row(t);
}

int table_close(table *t)
{
	flush(t);
	if (fflush(t->fp) || ferror(t->fp))
		t->failed = 1;
	free(t->buf);
	t->buf = NULL;
	return t->failed ? -1 : 0;
}
