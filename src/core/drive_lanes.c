/* The drive's means of several stiffness points at once, as many as a
 * vector holds, one a lane: each lane's sweep takes drive_runs.c's
 * steps, and where they ask for roots and antiderivatives all lanes'
 * are found together on the lanes' series (a lane whose sweep asks for
 * fewer roots, or has ended, computes a copy of another's and drops
 * it). Each lane does drive_sig.c's arithmetic in its order, so the
 * sums are dsweep_run's to the bit at every vector width. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "drive_impl.h"
#include "power_impl.h"

/* the most harmonics the lanes take (their series on the stack) */
#define DL_MAXH 16
#define DL_MAXP (2 * DL_MAXH)

#define LANES_CAT_(a, b) a##b
#define LANES_CAT(a, b) LANES_CAT_(a, b)

#define LANES_W 2
#define LANES_FN lanes_base
#define LANES_ATTR
#include "drive_lanes_body.h"
#undef LANES_W
#undef LANES_FN
#undef LANES_ATTR

#if defined(__x86_64__) && defined(__GNUC__)
#define LANES_W 4
#define LANES_FN lanes_avx2
#define LANES_ATTR __attribute__((target("avx2")))
#include "drive_lanes_body.h"
#undef LANES_W
#undef LANES_FN
#undef LANES_ATTR

#define LANES_W 8
#define LANES_FN lanes_avx512
#define LANES_ATTR __attribute__((target("avx512f")))
#include "drive_lanes_body.h"
#undef LANES_W
#undef LANES_FN
#undef LANES_ATTR
#endif

int drive_lanes_scratch_len(const vsx_power *w)
{
	return DRIVE_LANES * dsig_samples_len(w);
}

int drive_lanes(const vsx_power *w, const dmodel *md, const double *cd, int n, int half,
		double *scratch, dsums *out)
{
	int level = power_simd_level(), nh = half ? w->nband / 2 : w->nband;
	/* dsig_init's products of series (not of samples) */
	if (level == VSX_SIMD_NONE || nh < 1 || nh > DL_MAXH || nh * nh > 2 * w->n)
		return -1;
#if defined(__x86_64__) && defined(__GNUC__)
	if (level == VSX_SIMD_AVX512) {
		lanes_avx512(w, md, cd, n, half, scratch, out);
		return 0;
	}
	if (level == VSX_SIMD_AVX2) {
		lanes_avx2(w, md, cd, n, half, scratch, out);
		return 0;
	}
#endif
	lanes_base(w, md, cd, n, half, scratch, out);
	return 0;
}
