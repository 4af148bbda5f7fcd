/* The mean |P| of up to POWER_LANES stiffness points, as many at once as
 * a vector holds, one a lane, where absint would find no root to place:
 * the quarter-wave case in which A (tau_i) runs from its zero at t = 0
 * with one sign and monotone magnitude to T/4, B (q_i') runs with one
 * sign and falling magnitude to its zero at T/4, and neither end's slope
 * hides a root. Then absint's only roots are A's at sample 0 (when A < 0
 * after it), where F is 0, and B's at T/4 (when B < 0 before it, placed
 * there exactly), where F is F(m); its sum is sym |F(m)|, and it keeps it
 * unless the rounding of F is too large (ABS_EXACT_TOL). Each lane does
 * absint's and power.c's arithmetic in their order, so the values are
 * theirs to the bit at every vector width; the other lanes go to absint. */
#include <float.h>
#include <stdatomic.h>
#include <stdint.h>
#include <string.h>

#include "absint.h"
#include "locpoly.h"
#include "power_impl.h"
#include "vsx/power.h"

#define LANES_CAT_(a, b) a##b
#define LANES_CAT(a, b) LANES_CAT_(a, b)

#define LANES_W 2
#define LANES_FN lanes_base
#define LANES_ATTR
#include "lanes_body.h"
#undef LANES_W
#undef LANES_FN
#undef LANES_ATTR

#if defined(__x86_64__) && defined(__GNUC__)
#define LANES_W 4
#define LANES_FN lanes_avx2
#define LANES_ATTR __attribute__((target("avx2")))
#include "lanes_body.h"
#undef LANES_W
#undef LANES_FN
#undef LANES_ATTR

#define LANES_W 8
#define LANES_FN lanes_avx512
#define LANES_ATTR __attribute__((target("avx512f")))
#include "lanes_body.h"

static int cpu_level(void)
{
	__builtin_cpu_init();
	return __builtin_cpu_supports("avx512f") ? VSX_SIMD_AVX512
	       : __builtin_cpu_supports("avx2")  ? VSX_SIMD_AVX2
						 : VSX_SIMD_SSE2;
}
#else
static int cpu_level(void)
{
	return VSX_SIMD_SSE2;
}
#endif

static atomic_int level = VSX_SIMD_BEST; /* until resolved */

int vsx_power_simd(int want)
{
	int have = cpu_level(), l = want < VSX_SIMD_NONE || want > have ? have : want;
	atomic_store(&level, l);
	return l;
}

int power_simd_level(void)
{
	int l = atomic_load_explicit(&level, memory_order_relaxed);
	return l == VSX_SIMD_BEST ? vsx_power_simd(VSX_SIMD_BEST) : l;
}

uint64_t power_lanes(const vsx_power *w, const double *cd, int n, double *out)
{
	int l = power_simd_level();
	if (l == VSX_SIMD_NONE)
		return 0;
#if defined(__x86_64__) && defined(__GNUC__)
	if (l == VSX_SIMD_AVX512)
		return lanes_avx512(w, cd, n, out);
	if (l == VSX_SIMD_AVX2)
		return lanes_avx2(w, cd, n, out);
#endif
	return lanes_base(w, cd, n, out);
}
