/* FFTW's planner is not thread-safe (only fftw_execute is): every plan
 * of the core is made and destroyed through these, under one lock, so
 * a worker thread may plan while another thread does. */
#ifndef VSX_FFTPLAN_H
#define VSX_FFTPLAN_H

#include <fftw3.h>

/* FFTW's wisdom made at build time (src/gen/fftw_wisdom.c), taken in
 * before the first plan */
extern const char vsx_fft_wisdom[];

fftw_plan vsx_fft_plan_r2c(int n, double *in, fftw_complex *out);
fftw_plan vsx_fft_plan_c2r(int n, fftw_complex *in, double *out);
void vsx_fft_plan_destroy(fftw_plan p);

#endif
