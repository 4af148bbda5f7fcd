/* The drive's means of several stiffness points at once, as many as a
 * vector holds, one a lane: drive_runs.c's sweep in every lane at once,
 * each lane's signs, segment and sums in its own lane, masks where a
 * lane takes another branch (a lane that has fewer roots to find, or
 * has ended, computes along and keeps nothing); only the search of the
 * sign masks for the next segment is a lane at a time. A lane that
 * meets what the sweep seldom does (DSWEEP_GUARD breakpoints in one
 * segment, the most runs) is done again by dsweep_point. Each lane does
 * drive_sig.c's and drive_runs.c's arithmetic in their order, so the
 * sums are dsweep_point's to the bit at every vector width. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "drive_impl.h"
#include "power_impl.h"

/* the most harmonics the lanes take (their series on the stack) */
#define DL_MAXH 16
#define DL_MAXP (2 * DL_MAXH)

/* the statement after it for each of the two groups h of a step, one
 * after the other (their chains of operations side by side) */
#define DL_BOTH _Pragma("GCC unroll 2") for (int h = 0; h < 2; h++)

/* the 64-bit words of a mask of samples 0 .. end */
#define DL_WORDS(end) (((end) + 1 + 63) / 64)
/* x rounded up to a multiple of k */
#define DL_UP(x, k) (((x) + (k)-1) / (k) * (k))
/* doubles for a lane's samples 0 .. end, whole vectors of the widest */
#define DL_ROOM(end) DL_UP((end) + 1, 8)

#define LANES_CAT_(a, b) a##b
#define LANES_CAT(a, b) LANES_CAT_(a, b)

typedef double dvd2_t __attribute__((vector_size(2 * sizeof(double))));
/* bit l: lane l of y below 0 */
static inline unsigned neg2(dvd2_t y)
{
	return (unsigned)(y[0] < 0) | (unsigned)(y[1] < 0) << 1;
}

/* sqrt of each lane */
static inline dvd2_t sqrt2(dvd2_t x)
{
	return (dvd2_t){ sqrt(x[0]), sqrt(x[1]) };
}

#define LANES_W 2
#define LANES_FN lanes_base
#define LANES_ATTR
#define LANES_NEG(y) neg2(y)
#define LANES_SQRT(x) sqrt2(x)
#include "drive_lanes_body.h"

#if defined(__x86_64__) && defined(__GNUC__)
#define LANES_W 4
#define LANES_FN lanes_avx2
#define LANES_ATTR __attribute__((target("avx2")))
#define LANES_NEG(y)                                                                               \
	(unsigned)_mm256_movemask_pd(_mm256_cmp_pd((__m256d)(y), _mm256_setzero_pd(), _CMP_LT_OQ))
#define LANES_GATHER(base, idx) (vd) _mm256_i32gather_pd((base), (__m128i)(idx), 8)
#define LANES_ANY(m) (_mm256_movemask_pd((__m256d)(m)) != 0)
#define LANES_SQRT(x) (vd) _mm256_sqrt_pd((__m256d)(x))
#include "drive_lanes_body.h"

#define LANES_W 8
#define LANES_FN lanes_avx512
#define LANES_ATTR __attribute__((target("avx512f")))
#define LANES_NEG(y) (unsigned)_mm512_cmp_pd_mask((__m512d)(y), _mm512_setzero_pd(), _CMP_LT_OQ)
#define LANES_GATHER(base, idx) (vd) _mm512_i32gather_pd((__m256i)(idx), (base), 8)
#define LANES_ANY(m) (_mm512_test_epi64_mask((__m512i)(m), (__m512i)(m)) != 0)
#define LANES_SQRT(x) (vd) _mm512_sqrt_pd((__m512d)(x))
#include "drive_lanes_body.h"

#endif

int drive_lanes_scratch_len(const vsx_power *w)
{
	/* each lane's samples and masks (LANES_FN's lanes_at) */
	return DRIVE_LANES * (2 * DL_ROOM(w->n) + (NVAR + 1) * DL_WORDS(w->n));
}

int drive_lanes(const vsx_power *w, const dmodel *md, const double *cd, int n, int half,
		double *scratch, vsx_drive_result *out)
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
