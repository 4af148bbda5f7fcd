/* The kernel of power_lanes.c, included there once per vector width:
 * LANES_W doubles a vector, LANES_FN its name, LANES_ATTR its target.
 * The first n of POWER_LANES points, LANES_W at a time; returns the
 * mask of the lanes whose out is set (see power_lanes.c). */
#define vd LANES_CAT(vd, LANES_W)
#define vm LANES_CAT(vm, LANES_W)
typedef double vd __attribute__((vector_size(LANES_W * sizeof(double))));
typedef int64_t vm __attribute__((vector_size(LANES_W * sizeof(int64_t))));

LANES_ATTR static uint64_t LANES_FN(const vsx_power *w, const double *cd, int n, double *out)
{
	const double *q0 = w->x[Q0], *q1 = w->x[Q1], *q2 = w->x[Q2];
	const double *t0 = w->x[T0], *t1 = w->x[T1], *t2 = w->x[T2];
	int m = w->n / SYM_QUARTER;
	uint64_t mask = 0;
	for (int g = 0; g < n; g += LANES_W) {
		vd c0, c1, c2, c3, d0, d1;
		memcpy(&c0, cd + g, sizeof c0);
		memcpy(&c1, cd + POWER_LANES + g, sizeof c1);
		memcpy(&c2, cd + 2 * POWER_LANES + g, sizeof c2);
		memcpy(&c3, cd + 3 * POWER_LANES + g, sizeof c3);
		memcpy(&d0, cd + 4 * POWER_LANES + g, sizeof d0);
		memcpy(&d1, cd + 5 * POWER_LANES + g, sizeof d1);
		/* the end stencils: A[-3 .. 4] (odd about 0, A[0] = 0), B[m - 3 ..
		 * m + 4] (odd about m, B[m] = 0) and B's at segment m - 1 */
		vd zero = { 0 }, ya[NLOC], yb[NLOC], yl[NLOC];
		ya[LOC0] = yb[LOC0] = yl[LOC0 + 1] = zero;
		for (int k = 1; k < NLOC - LOC0; k++) {
			vd a = c0 * q2[k] + c1 * t2[k] + c2 * t0[k] + c3 * q0[k];
			vd b = d0 * q1[m - k] + d1 * t1[m - k];
			ya[LOC0 + k] = a;
			yb[LOC0 + k] = -b;
			yl[LOC0 + 1 - k] = b;
			if (k <= LOC0) {
				ya[LOC0 - k] = -a;
				yb[LOC0 - k] = b;
			}
			if (k < NLOC - LOC0 - 1)
				yl[LOC0 + 1 + k] = -b;
		}
		vd a1 = ya[LOC0 + 1], bm = yl[LOC0], b0 = d0 * q1[0] + d1 * t1[0];
		/* |A| rising from A[1], |B| falling from B[0], each of one sign:
		 * the sign bits of A[1] and B[0] flipped off */
		vm sgn = (vm){ 0 } + INT64_MIN, fa = (vm)a1 & sgn, fb = (vm)b0 & sgn;
		vd pa = zero, pb = (vd)((vm)b0 ^ fb);
		vm ok = (vm)((vd)((vm)a1 ^ fa) > zero) & (vm)((vd)((vm)bm ^ fb) > zero);
		for (int i = 1; i <= m; i++) {
			vd a = (vd)((vm)(c0 * q2[i] + c1 * t2[i] + c2 * t0[i] + c3 * q0[i]) ^ fa);
			ok &= (vm)(a >= pa);
			pa = a;
			if (i == m)
				break;
			vd b = (vd)((vm)(d0 * q1[i] + d1 * t1[i]) ^ fb);
			ok &= (vm)(b < pb);
			pb = b;
		}
		/* odd_end_root: the slopes of A at 0 (dir 1) and B at m (dir -1) */
		vd sa = zero, sb = zero;
		for (int j = 0; j < NLOC; j++) {
			sa += absint_Lmat[1][j] * ya[j];
			sb += absint_Lmat[1][j] * yb[j];
		}
		vm root = (((vm)(sa < 0) ^ (vm)(a1 < 0)) & (vm)(sa != 0)) |
			  (((vm)(sb * -1 < 0) ^ (vm)(bm < 0)) & (vm)(sb != 0));
		ok &= ~root;
		/* B < 0 crosses to its zero at m: root01 must place the root at
		 * u = 1 exactly (its polynomial at 1 not above 0), where F is
		 * F(m) and the sum |F(m)| again */
		vm neg = ok & (vm)(bm < 0);
		int any = 0;
		for (int l = 0; l < LANES_W; l++)
			any |= neg[l] != 0;
		if (any) {
			vd fhi = zero;
			for (int k = NLOC - 1; k >= 0; k--) {
				vd ck = zero;
				for (int j = 0; j < NLOC; j++)
					ck += absint_Lmat[k][j] * yl[j];
				fhi = k == NLOC - 1 ? ck : fhi * 1 + ck;
			}
			vm mag = (vm){ 0 } + INT64_MAX;
			vm at1 = ((vm)(fhi < 0) & ~(vm)((vd)((vm)bm & mag) < (vd)((vm)fhi & mag))) |
				 (vm)(fhi == 0);
			ok &= ~neg | at1;
		}
		/* F_at(F, m) and F->scale of power.c's weights */
		vd F = zero, scale = zero, total, cj[4] = { c0, c1, c2, c3 }, dk[2] = { d0, d1 };
		vm mag = (vm){ 0 } + INT64_MAX;
		for (int j = 0; j < 4; j++)
			for (int k = 0; k < 2; k++) {
				vd wt = cj[j] * dk[k];
				F += wt * w->phi[j][k][m];
				scale += (vd)((vm)wt & mag) * w->phimax[j][k];
			}
		total = (vd)((vm)F & mag);
		ok &= ~(vm)(2 * DBL_EPSILON * scale > ABS_EXACT_TOL * total);
		vd v = SYM_QUARTER * total / w->T;
		memcpy(out + g, &v, sizeof v);
		for (int l = 0; l < LANES_W; l++)
			mask |= ok[l] ? (uint64_t)1 << (g + l) : 0;
	}
	return mask;
}

#undef vd
#undef vm
