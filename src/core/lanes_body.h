/* The kernel of power_lanes.c, included there once per vector width:
 * LANES_W doubles a vector, LANES_FN its name, LANES_ATTR its target.
 * POWER_LANES points, LANES_W at a time; returns the mask of the lanes
 * whose out is set (see power_lanes.c). */
#define vd LANES_CAT(vd, LANES_W)
#define vm LANES_CAT(vm, LANES_W)
typedef double vd __attribute__((vector_size(LANES_W * sizeof(double))));
typedef int64_t vm __attribute__((vector_size(LANES_W * sizeof(int64_t))));

LANES_ATTR static int LANES_FN(const vsx_power *w, const double *cd, double *out)
{
	const double *q0 = w->x[Q0], *q1 = w->x[Q1], *q2 = w->x[Q2];
	const double *t0 = w->x[T0], *t1 = w->x[T1], *t2 = w->x[T2];
	int m = w->n / SYM_QUARTER, mask = 0;
	for (int g = 0; g < POWER_LANES; g += LANES_W) {
		vd c[4], d[2];
		for (int j = 0; j < 6; j++)
			memcpy(j < 4 ? &c[j] : &d[j - 4], cd + j * POWER_LANES + g, sizeof(vd));
		/* A[0] and B[m] are 0 (absint_pad); ya, yb: the end stencils */
		vd zero = { 0 }, pa = zero, pb = d[0] * q1[0] + d[1] * t1[0], ya[NLOC], yb[NLOC];
		vm inc = (vm)(pa == pa), dec = inc, bdec = inc;
		ya[LOC0] = yb[LOC0] = zero;
		for (int i = 1; i <= m; i++) {
			vd a = c[0] * q2[i] + c[1] * t2[i] + c[2] * t0[i] + c[3] * q0[i];
			inc &= (vm)(a >= pa);
			dec &= (vm)(a <= pa);
			pa = a;
			if (i < NLOC - LOC0) {
				ya[LOC0 + i] = a;
				if (i <= LOC0)
					ya[LOC0 - i] = -a;
			}
			if (i == m)
				break;
			vd b = d[0] * q1[i] + d[1] * t1[i];
			bdec &= (vm)(b < pb);
			pb = b;
			int k = m - i; /* pb is B[m - k] */
			if (k < NLOC - LOC0) {
				yb[LOC0 + k] = -pb;
				if (k <= LOC0)
					yb[LOC0 - k] = pb;
			}
		}
		/* odd_end_root: the slopes of A at 0 (dir 1) and B at m (dir -1) */
		vd sa = zero, sb = zero, a1 = ya[LOC0 + 1], bm = pb;
		for (int j = 0; j < NLOC; j++) {
			sa += absint_Lmat[1][j] * ya[j];
			sb += absint_Lmat[1][j] * yb[j];
		}
		vm root = (((vm)(sa < 0) ^ (vm)(a1 < 0)) & (vm)(sa != 0)) |
			  (((vm)(sb * -1 < 0) ^ (vm)(bm < 0)) & (vm)(sb != 0));
		vm ok = ((vm)(a1 > 0) & inc) | ((vm)(a1 < 0) & dec);
		ok &= bdec & (vm)(bm > 0) & ~root;
		/* F_at(F, m) and F->scale of power.c's weights */
		vd F = zero, scale = zero, total;
		vm mag = (vm){ 0 } + INT64_MAX;
		for (int j = 0; j < 4; j++)
			for (int k = 0; k < 2; k++) {
				vd wt = c[j] * d[k];
				F += wt * w->phi[j][k][m];
				scale += (vd)((vm)wt & mag) * w->phimax[j][k];
			}
		total = (vd)((vm)F & mag);
		ok &= ~(vm)(2 * DBL_EPSILON * scale > ABS_EXACT_TOL * total);
		vd v = SYM_QUARTER * total / w->T;
		memcpy(out + g, &v, sizeof v);
		for (int l = 0; l < LANES_W; l++)
			mask |= ok[l] ? 1 << (g + l) : 0;
	}
	return mask;
}

#undef vd
#undef vm
