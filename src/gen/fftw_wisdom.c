/* Build tool: FFTW's wisdom for the transforms vsx plans, printed as C
 * (the string vsx_fft_wisdom, see src/core/fft.c). The plans are made
 * as src/core/fft.c makes them: FFTW_ESTIMATE, out of place, arrays
 * from FFTW's allocator, real to complex and back, for every power of
 * two from 64 to 65536 points (src/core/power.c's sizes). */
#include <fftw3.h>
#include <stdio.h>
#include <stdlib.h>

#define NMIN 64
#define NMAX 65536

/* s and its terminating zero as the bytes of a C array initializer (a
 * string literal this long is beyond what ISO C compilers must take) */
static void put_bytes(const char *s)
{
	for (size_t i = 0;; i++) {
		printf("%s%d,", i % 16 ? " " : i ? "\n\t" : "\t", (unsigned char)s[i]);
		if (!s[i])
			break;
	}
	putchar('\n');
}

int main(void)
{
	for (int n = NMIN; n <= NMAX; n *= 2) {
		double *r = fftw_alloc_real((size_t)n);
		fftw_complex *c = fftw_alloc_complex((size_t)n / 2 + 1);
		fftw_plan fwd = r && c ? fftw_plan_dft_r2c_1d(n, r, c, FFTW_ESTIMATE) : NULL;
		fftw_plan inv = r && c ? fftw_plan_dft_c2r_1d(n, c, r, FFTW_ESTIMATE) : NULL;
		int ok = fwd && inv;
		if (fwd)
			fftw_destroy_plan(fwd);
		if (inv)
			fftw_destroy_plan(inv);
		fftw_free(r);
		fftw_free(c);
		if (!ok) {
			fprintf(stderr, "fftw_wisdom: no plan for %d points\n", n);
			return 1;
		}
	}
	char *w = fftw_export_wisdom_to_string();
	if (!w) {
		fprintf(stderr, "fftw_wisdom: no wisdom\n");
		return 1;
	}
	printf("/* made by src/gen/fftw_wisdom.c with FFTW %s */\n", fftw_version);
	puts("extern const char vsx_fft_wisdom[];");
	puts("const char vsx_fft_wisdom[] = {");
	put_bytes(w);
	puts("};");
	free(w);
	fftw_cleanup();
	return ferror(stdout) ? 1 : 0;
}
