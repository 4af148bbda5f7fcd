/* The series of drive_lanes.c's lanes, included by drive_lanes_body.h
 * once per vector width (LANES_W doubles a vector, LANES_ATTR its
 * target): the vector types, dsig_init's series and products, and the
 * values, roots and antiderivatives on them. Each function does
 * drive_sig.c's arithmetic of the same name in its order, a stiffness
 * point a lane; those of both groups of a step (drive_lanes_body.h) do
 * each statement for the one group and then the other, so that the
 * chains of dependent operations of the two run side by side. */
#define vd LANES_CAT(dvd, LANES_W)
#define vm LANES_CAT(dvm, LANES_W)
#define L_(name) LANES_CAT(name, LANES_W)
#define dser L_(dser)
typedef double vd __attribute__((vector_size(LANES_W * sizeof(double))));
typedef int64_t vm __attribute__((vector_size(LANES_W * sizeof(int64_t))));
#define vi L_(dvi)
typedef int32_t vi __attribute__((vector_size(LANES_W * sizeof(int32_t))));

/* dsig's series of LANES_W points, a lane each */
typedef struct {
	int n, nh, np, k0, step, lin, pow2; /* pow2: n a power of two */
	double h, inv_n;
	const double *cos_i, *sin_i;
	vd ta[DL_MAXH], tb[DL_MAXH], va[DL_MAXH], vb[DL_MAXH];
	vd xa[DL_MAXH], xb[DL_MAXH], ua[DL_MAXH], ub[DL_MAXH];
	vd pa[2][DL_MAXP], pb[2][DL_MAXP];
	vd mean[NB], c0[NB];
} dser;

LANES_ATTR static inline vd L_(sel)(vm m, vd a, vd b)
{
	return (vd)(((vm)a & m) | ((vm)b & ~m));
}

LANES_ATTR static inline vd L_(vabs)(vd x)
{
	return (vd)((vm)x & ((vm){ 0 } + INT64_MAX));
}

LANES_ATTR static inline int L_(any)(vm m)
{
#ifdef LANES_ANY
	return LANES_ANY(m);
#else
	int64_t r = 0;
	for (int l = 0; l < LANES_W; l++)
		r |= m[l];
	return r != 0;
#endif
}

/* dsig_init's product_n */
LANES_ATTR static inline __attribute__((always_inline)) void
L_(product)(int nh, int np, int k0, int sq, const vd *xa, const vd *xb, const vd *ya, const vd *yb,
	    vd *pa, vd *pb)
{
	for (int m = 0; m < np; m++)
		pa[m] = pb[m] = (vd){ 0 };
#pragma GCC unroll 8
	for (int j = 0; j < nh; j++) {
		vd a = xa[j], b = xb[j];
		if (sq) {
			pa[2 * j + k0] += 0.5 * (a * a - b * b);
			pb[2 * j + k0] += a * b;
			pa[0] += 0.5 * (a * a + b * b);
		} else {
			a *= 0.5;
			b *= 0.5;
		}
#pragma GCC unroll 8
		for (int l = sq ? j + 1 : 0; l < nh; l++) {
			vd p = a * ya[l], q = b * yb[l], r = a * yb[l], u = b * ya[l];
			pa[j + l + k0] += p - q;
			pb[j + l + k0] += r + u;
			if (l > j) {
				pa[l - j] += p + q;
				pb[l - j] += r - u;
			} else {
				pa[j - l] += p + q;
				pb[j - l] += u - r;
			}
		}
	}
}

/* the products X^2 and X v, unrolled for the few harmonics of most
 * trajectories */
LANES_ATTR static void L_(products)(dser *x)
{
	int k0 = x->k0;
#define DL_PRODUCT(N, NP)                                                                          \
	do {                                                                                       \
		L_(product)(N, NP, k0, 1, x->xa, x->xb, x->xa, x->xb, x->pa[0], x->pb[0]);         \
		L_(product)(N, NP, k0, 0, x->xa, x->xb, x->va, x->vb, x->pa[1], x->pb[1]);         \
	} while (0)
	switch (x->nh) {
	case 4: DL_PRODUCT(4, 7 + k0); break;
	case 5: DL_PRODUCT(5, 9 + k0); break;
	case 6: DL_PRODUCT(6, 11 + k0); break;
	case 7: DL_PRODUCT(7, 13 + k0); break;
	case 8: DL_PRODUCT(8, 15 + k0); break;
	default: DL_PRODUCT(x->nh, x->np);
	}
#undef DL_PRODUCT
}

/* dsig_init's antiderivative */
LANES_ATTR static void L_(antider)(const dser *x, vd *a, vd *b, int cnt, int k0, int step, vd *mean,
				   vd *c0)
{
	double om = 2 * M_PI / (x->n * x->h), k = k0;
	vd c = { 0 };
	int j = 0;
	*mean = (vd){ 0 };
	if (k0 == 0) {
		*mean = a[0];
		a[0] = b[0] = (vd){ 0 };
		j = 1;
		k = step;
	}
	for (; j < cnt; j++, k += step) {
		double r = 1 / (k * om);
		a[j] *= r;
		b[j] *= r;
		c += b[j];
	}
	*c0 = c;
}

/* dsig_init's series of the points cd (rows of DRIVE_LANES) */
LANES_ATTR static void L_(ser_init)(dser *x, const vsx_power *w, const double *cd, double d_fric,
				    int lin, int half)
{
	int n = w->n, hn = n / 2;
	x->n = n;
	x->pow2 = (n & (n - 1)) == 0;
	x->inv_n = 1.0 / n;
	x->h = w->T / n;
	x->cos_i = w->cos_i;
	x->sin_i = w->sin_i;
	x->lin = lin;
	x->k0 = half ? 1 : 0;
	x->step = half ? 2 : 1;
	x->nh = half ? w->nband / 2 : w->nband;
	int kmax = x->k0 + (x->nh - 1) * x->step;
	x->np = 2 * kmax / x->step + 1;
	vd c[4], d[2];
	for (int k = 0; k < 4; k++)
		memcpy(&c[k], cd + k * DRIVE_LANES, sizeof c[k]);
	for (int k = 0; k < 2; k++)
		memcpy(&d[k], cd + (4 + k) * DRIVE_LANES, sizeof d[k]);
	const double *t0 = w->ser[Q2], *t1 = w->ser[T2], *t2 = w->ser[T0], *t3 = w->ser[Q0];
	const double *q0 = w->ser[Q1], *q1 = w->ser[T1];
	/* (drive_lanes takes nh >= 1: what the compiler cannot see) */
	x->ta[0] = x->tb[0] = x->va[0] = x->vb[0] = x->xa[0] = x->xb[0] = (vd){ 0 };
	x->pa[0][0] = x->pb[0][0] = x->pa[1][0] = x->pb[1][0] = (vd){ 0 };
	for (int j = 0, k = x->k0; j < x->nh; j++, k += x->step) {
		x->ta[j] = c[0] * t0[k] + c[1] * t1[k] + c[2] * t2[k] + c[3] * t3[k];
		x->tb[j] = c[0] * t0[hn + k] + c[1] * t1[hn + k] + c[2] * t2[hn + k] +
			   c[3] * t3[hn + k];
		x->va[j] = d[0] * q0[k] + d[1] * q1[k];
		x->vb[j] = d[0] * q0[hn + k] + d[1] * q1[hn + k];
		x->xa[j] = x->ta[j] + d_fric * x->va[j];
		x->xb[j] = x->tb[j] + d_fric * x->vb[j];
	}
	L_(products)(x);
	for (int k = 0; k < 2; k++)
		L_(antider)(x, x->pa[k], x->pb[k], x->np, 0, x->step, &x->mean[k], &x->c0[k]);
	x->mean[BX] = x->mean[BV] = x->c0[BX] = x->c0[BV] = (vd){ 0 };
	if (lin) {
		memcpy(x->ua, x->va, sizeof(vd) * (size_t)x->nh);
		memcpy(x->ub, x->vb, sizeof(vd) * (size_t)x->nh);
		L_(antider)(x, x->xa, x->xb, x->nh, x->k0, x->step, &x->mean[BX], &x->c0[BX]);
		L_(antider)(x, x->ua, x->ub, x->nh, x->k0, x->step, &x->mean[BV], &x->c0[BV]);
	}
	x->mean[B1] = (vd){ 0 } + 1;
	x->c0[B1] = (vd){ 0 };
}

/* base[idx] of each lane */
LANES_ATTR static inline vd L_(gather)(const double *base, vi idx)
{
#ifdef LANES_GATHER
	return LANES_GATHER(base, idx);
#else
	vd r;
	for (int l = 0; l < LANES_W; l++)
		r[l] = base[idx[l]];
	return r;
#endif
}

/* drive_sig.c's angle: cos and sin of 2 pi t / n, of both groups */
LANES_ATTR static void L_(angle)(const dser *const x[2], vd t[2], vd c[2], vd sn[2])
{
	int n = x[0]->n;
	vd p[2], ci[2], si[2];
	DL_BOTH {
		vm out = ~((vm)(t[h] >= 0) & (vm)(t[h] <= n));
		if (L_(any)(out))
			for (int l = 0; l < LANES_W; l++)
				if (out[l])
					t[h][l] -= floor(t[h][l] / n) * n;
		vi i = __builtin_convertvector(t[h] + 0.5, vi), big = (vi)(i > n);
		i = (i & ~big) | (n & big);
		vd di = __builtin_convertvector(i, vd);
		ci[h] = L_(gather)(x[h]->cos_i, i);
		si[h] = L_(gather)(x[h]->sin_i, i);
		/* (x / n as x times 1 / n where n is a power of two: the same bits) */
		p[h] = 2 * M_PI * (t[h] - di);
		p[h] = x[h]->pow2 ? p[h] * x[h]->inv_n : p[h] / n;
	}
	DL_BOTH {
		vd p2 = p[h] * p[h];
		vd cp = 1 +
			p2 * (-1.0 / 2 + p2 * (1.0 / 24 + p2 * (-1.0 / 720 + p2 * (1.0 / 40320))));
		vd sp = p[h] *
			(1 + p2 * (-1.0 / 6 + p2 * (1.0 / 120 + p2 * (-1.0 / 5040 + p2 / 362880))));
		c[h] = ci[h] * cp - si[h] * sp;
		sn[h] = si[h] * cp + ci[h] * sp;
	}
}

/* drive_sig.c's start_step */
LANES_ATTR static void L_(start_step)(const dser *x, vd c1, vd s1, vd *ck, vd *sk, vd *cr, vd *sr)
{
	if (x->step == 2) {
		*cr = c1 * c1 - s1 * s1;
		*sr = 2 * c1 * s1;
	} else {
		*cr = c1;
		*sr = s1;
	}
	*ck = x->k0 ? c1 : (vd){ 0 } + 1;
	*sk = x->k0 ? s1 : (vd){ 0 };
}

/* drive_sig.c's lin_val, of both groups */
LANES_ATTR static void L_(lin_val)(const dser *const x[2], vd fa[2][DL_MAXH], vd fb[2][DL_MAXH],
				   const vd g[2], vd t[2], vd y[2], vd d[2][3])
{
	vd c1[2], s1[2], ck[2], sk[2], cr[2], sr[2], d1[2], d2[2], d3[2];
	L_(angle)(x, t, c1, s1);
	DL_BOTH {
		L_(start_step)(x[h], c1[h], s1[h], &ck[h], &sk[h], &cr[h], &sr[h]);
		y[h] = g[h];
		d1[h] = d2[h] = d3[h] = (vd){ 0 };
	}
	double k = x[0]->k0, step = x[0]->step;
	for (int j = 0; j < x[0]->nh; j++, k += step)
		DL_BOTH {
			vd yc = fa[h][j] * ck[h] + fb[h][j] * sk[h];
			vd ys = k * (fb[h][j] * ck[h] - fa[h][j] * sk[h]);
			y[h] += yc;
			d1[h] += ys;
			d2[h] -= k * k * yc;
			d3[h] -= k * k * ys;
			vd cn = ck[h] * cr[h] - sk[h] * sr[h];
			sk[h] = sk[h] * cr[h] + ck[h] * sr[h];
			ck[h] = cn;
		}
	double dth = 2 * M_PI / x[0]->n;
	DL_BOTH {
		d[h][0] = dth * d1[h];
		d[h][1] = dth * dth * d2[h];
		d[h][2] = dth * dth * dth * d3[h];
	}
}

/* a root problem a lane: f = (fA, fB, fG) on segment di from lo, where it
 * is ylo, to yhi at 1; cub: the lanes with the samples at di - 1 and
 * di + 2 (ym, y2) for drive_sig.c's cubic_root */
typedef struct {
	vd fA, fB, fG, di, lo, ylo, yhi, ym, y2;
	vm cub, act; /* act: the lanes with a problem (the others end at once) */
} L_(prob);

/* drive_sig.c's dsig_root, each lane to its own end, of both groups */
LANES_ATTR static void L_(root)(const dser *const x[2], const L_(prob) q[2], vd res[2])
{
	vd fa[2][DL_MAXH], fb[2][DL_MAXH], one = (vd){ 0 } + 1, zero = { 0 };
	vd u[2], a[2], b[2], fg[2], t[2], y[2], d[2][3];
	vm live[2];
	DL_BOTH {
		for (int j = 0; j < x[h]->nh; j++) {
			fa[h][j] = q[h].fA * x[h]->ta[j] + q[h].fB * x[h]->va[j];
			fb[h][j] = q[h].fA * x[h]->tb[j] + q[h].fB * x[h]->vb[j];
		}
		vd lo = q[h].lo, ylo = q[h].ylo;
		/* cubic_root's, from the secant's: -1 where it gives none */
		vd y0 = ylo, y1 = q[h].yhi, ym = q[h].ym, y2 = q[h].y2;
		/* (x / 2 as x * 0.5: the same bits) */
		vd a1 = -ym / 3 - y0 * 0.5 + y1 - y2 / 6, a2 = (ym + y1) * 0.5 - y0;
		vd a3 = (y2 - ym) / 6 + (y0 - y1) * 0.5, v = y0 / (y0 - y1);
		vd p = y0 + v * (a1 + v * (a2 + v * a3)), dp = a1 + v * (2 * a2 + 3 * v * a3);
		v -= p / dp;
		vm cok = q[h].cub & (vm)(lo == 0) & ~(vm)(dp == 0) & (vm)(v > 0) & (vm)(v < 1);
		v = L_(sel)(cok, v, zero - 1);
		vm in = (vm)(v > lo) & (vm)(v < 1);
		v = L_(sel)(in, v, lo + (1 - lo) * ylo / (ylo - q[h].yhi));
		in = (vm)(v > lo) & (vm)(v < 1);
		u[h] = L_(sel)(in, v, 0.5 * (lo + 1));
		a[h] = lo, b[h] = one, res[h] = u[h];
		live[h] = q[h].act;
		fg[h] = q[h].fG;
	}
	for (int it = 0; it < 100 && L_(any)(live[0] | live[1]); it++) {
		DL_BOTH
			t[h] = q[h].di + u[h];
		L_(lin_val)(x, fa, fb, fg, t, y, d);
		DL_BOTH {
			vm z = live[h] & (vm)(y[h] == 0);
			res[h] = L_(sel)(z, u[h], res[h]);
			live[h] &= ~z;
			vm side = ~((vm)(y[h] < 0) ^ (vm)(q[h].ylo < 0));
			a[h] = L_(sel)(side, u[h], a[h]);
			b[h] = L_(sel)(side, b[h], u[h]);
			vd d0 = d[h][0], d1 = d[h][1], d2 = d[h][2];
			vd den = 2 * d0 * d0 - y[h] * d1, mid = 0.5 * (a[h] + b[h]);
			vd un = L_(sel)((vm)(den != 0), u[h] - 2 * y[h] * d0 / den, mid);
			un = L_(sel)((vm)(un > a[h]) & (vm)(un < b[h]), un, mid);
			vd step = L_(vabs)(un - u[h]), s3 = step * step * step;
			vm done = (vm)(step <= 1e-14) |
				  ((vm)(step <= 1e-3) &
				   (vm)(s3 * (L_(vabs)(d2 * d0) / 6 + d1 * d1 / 4) <=
					1e-14 * d0 * d0));
			done &= live[h];
			res[h] = L_(sel)(done, un, res[h]);
			live[h] &= ~done;
			/* the lanes done stay where they ended (a valid angle) */
			u[h] = L_(sel)(live[h], un, u[h]);
		}
	}
	DL_BOTH
		res[h] = L_(sel)(live[h], u[h], res[h]);
}

/* drive_sig.c's dsig_phi, of both groups */
LANES_ATTR static void L_(phi)(const dser *const x[2], vd t[2], vd out[2][NB], vd tv[2][2])
{
	vd c1[2], s1[2], ck[2], sk[2], cr[2], sr[2], xx[2], xv[2], pc[2], ps[2];
	vd xs[2], us[2], tau[2], v[2];
	L_(angle)(x, t, c1, s1);
	DL_BOTH {
		L_(start_step)(x[h], c1[h], s1[h], &ck[h], &sk[h], &cr[h], &sr[h]);
		xx[h] = xv[h] = (vd){ 0 };
		pc[h] = cr[h];
		ps[h] = sr[h];
	}
	for (int j = 1; j < x[0]->np; j++)
		DL_BOTH {
			const dser *g = x[h];
			xx[h] += g->pa[0][j] * ps[h] - g->pb[0][j] * pc[h];
			xv[h] += g->pa[1][j] * ps[h] - g->pb[1][j] * pc[h];
			vd cn = pc[h] * cr[h] - ps[h] * sr[h];
			ps[h] = ps[h] * cr[h] + pc[h] * sr[h];
			pc[h] = cn;
		}
	int j0 = x[0]->k0 ? 0 : 1;
	DL_BOTH {
		xs[h] = us[h] = (vd){ 0 };
		tau[h] = j0 ? x[h]->ta[0] : (vd){ 0 };
		v[h] = j0 ? x[h]->va[0] : (vd){ 0 };
		ck[h] = c1[h];
		sk[h] = s1[h];
	}
	for (int j = j0; j < x[0]->nh; j++)
		DL_BOTH {
			const dser *g = x[h];
			if (g->lin) {
				xs[h] += g->xa[j] * sk[h] - g->xb[j] * ck[h];
				us[h] += g->ua[j] * sk[h] - g->ub[j] * ck[h];
			}
			tau[h] += g->ta[j] * ck[h] + g->tb[j] * sk[h];
			v[h] += g->va[j] * ck[h] + g->vb[j] * sk[h];
			vd cn = ck[h] * cr[h] - sk[h] * sr[h];
			sk[h] = sk[h] * cr[h] + ck[h] * sr[h];
			ck[h] = cn;
		}
	DL_BOTH {
		const dser *g = x[h];
		tv[h][0] = tau[h];
		tv[h][1] = v[h];
		vd sec = t[h] * g->h;
		out[h][BXX] = g->mean[BXX] * sec + g->c0[BXX] + xx[h];
		out[h][BXV] = g->mean[BXV] * sec + g->c0[BXV] + xv[h];
		out[h][BX] = g->mean[BX] * sec + g->c0[BX] + xs[h];
		out[h][BV] = g->mean[BV] * sec + g->c0[BV] + us[h];
		out[h][B1] = sec;
	}
}
