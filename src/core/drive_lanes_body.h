/* The kernel of drive_lanes.c, included there once per vector width:
 * LANES_W doubles a vector, LANES_FN its name, LANES_ATTR its target.
 * Each function does drive_sig.c's arithmetic of the same name in its
 * order, one stiffness point (or one root) a lane. */
#define vd LANES_CAT(dvd, LANES_W)
#define vm LANES_CAT(dvm, LANES_W)
#define L_(name) LANES_CAT(name, LANES_W)
#define dser L_(dser)
typedef double vd __attribute__((vector_size(LANES_W * sizeof(double))));
typedef int64_t vm __attribute__((vector_size(LANES_W * sizeof(int64_t))));

/* dsig's series of LANES_W points, a lane each */
typedef struct {
	int n, nh, np, k0, step, lin;
	double h;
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
	int64_t r = 0;
	for (int l = 0; l < LANES_W; l++)
		r |= m[l];
	return r != 0;
}

/* dsig_init's product_n */
LANES_ATTR static void L_(product)(int nh, int np, int k0, int sq, const vd *xa, const vd *xb,
				   const vd *ya, const vd *yb, vd *pa, vd *pb)
{
	for (int m = 0; m < np; m++)
		pa[m] = pb[m] = (vd){ 0 };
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

/* dsig_init's antiderivative */
LANES_ATTR static void L_(antider)(const dser *x, vd *a, vd *b, int cnt, int k0, int step,
				   vd *mean, vd *c0)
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
	for (int j = 0, k = x->k0; j < x->nh; j++, k += x->step) {
		x->ta[j] = c[0] * t0[k] + c[1] * t1[k] + c[2] * t2[k] + c[3] * t3[k];
		x->tb[j] = c[0] * t0[hn + k] + c[1] * t1[hn + k] + c[2] * t2[hn + k] + c[3] * t3[hn + k];
		x->va[j] = d[0] * q0[k] + d[1] * q1[k];
		x->vb[j] = d[0] * q0[hn + k] + d[1] * q1[hn + k];
		x->xa[j] = x->ta[j] + d_fric * x->va[j];
		x->xb[j] = x->tb[j] + d_fric * x->vb[j];
	}
	L_(product)(x->nh, x->np, x->k0, 1, x->xa, x->xb, x->xa, x->xb, x->pa[0], x->pb[0]);
	L_(product)(x->nh, x->np, x->k0, 0, x->xa, x->xb, x->va, x->vb, x->pa[1], x->pb[1]);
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

/* drive_sig.c's angle: cos and sin of 2 pi t / n */
LANES_ATTR static void L_(angle)(const dser *x, vd t, vd *c, vd *sn)
{
	int n = x->n;
	vd ci, si, di;
	for (int l = 0; l < LANES_W; l++) {
		double tl = t[l];
		if (!(tl >= 0 && tl <= n))
			t[l] = tl - floor(tl / n) * n;
		int i = (int)(t[l] + 0.5);
		if (i > n)
			i = n;
		di[l] = i;
		ci[l] = x->cos_i[i];
		si[l] = x->sin_i[i];
	}
	vd p = 2 * M_PI * (t - di) / n, p2 = p * p;
	vd cp = 1 + p2 * (-1.0 / 2 + p2 * (1.0 / 24 + p2 * (-1.0 / 720 + p2 * (1.0 / 40320))));
	vd sp = p * (1 + p2 * (-1.0 / 6 + p2 * (1.0 / 120 + p2 * (-1.0 / 5040 + p2 / 362880))));
	*c = ci * cp - si * sp;
	*sn = si * cp + ci * sp;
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

/* drive_sig.c's lin_val */
LANES_ATTR static vd L_(lin_val)(const dser *x, const vd *fa, const vd *fb, vd g, vd t, vd d[3])
{
	vd c1, s1, ck, sk, cr, sr, y = g, d1 = { 0 }, d2 = { 0 }, d3 = { 0 };
	L_(angle)(x, t, &c1, &s1);
	L_(start_step)(x, c1, s1, &ck, &sk, &cr, &sr);
	double k = x->k0, step = x->step;
	for (int j = 0; j < x->nh; j++, k += step) {
		vd yc = fa[j] * ck + fb[j] * sk, ys = k * (fb[j] * ck - fa[j] * sk);
		y += yc;
		d1 += ys;
		d2 -= k * k * yc;
		d3 -= k * k * ys;
		vd cn = ck * cr - sk * sr;
		sk = sk * cr + ck * sr;
		ck = cn;
	}
	double dth = 2 * M_PI / x->n;
	d[0] = dth * d1;
	d[1] = dth * dth * d2;
	d[2] = dth * dth * dth * d3;
	return y;
}

/* a root problem a lane: f = (fA, fB, fG) on segment ii from lo, where it
 * is ylo, to yhi at 1; cub: the lanes with the samples at ii - 1 and
 * ii + 2 (ym, y2) for drive_sig.c's cubic_root */
typedef struct {
	vd fA, fB, fG, di, lo, ylo, yhi, ym, y2;
	vm cub;
} L_(prob);

/* drive_sig.c's dsig_root, each lane to its own end */
LANES_ATTR static vd L_(root)(const dser *x, const L_(prob) *q)
{
	vd fa[DL_MAXH], fb[DL_MAXH], one = (vd){ 0 } + 1, zero = { 0 };
	for (int j = 0; j < x->nh; j++) {
		fa[j] = q->fA * x->ta[j] + q->fB * x->va[j];
		fb[j] = q->fA * x->tb[j] + q->fB * x->vb[j];
	}
	vd lo = q->lo, ylo = q->ylo;
	/* cubic_root's, from the secant's: -1 where it gives none */
	vd y0 = ylo, y1 = q->yhi, ym = q->ym, y2 = q->y2;
	vd a1 = -ym / 3 - y0 / 2 + y1 - y2 / 6, a2 = (ym + y1) / 2 - y0;
	vd a3 = (y2 - ym) / 6 + (y0 - y1) / 2, u = y0 / (y0 - y1);
	vd p = y0 + u * (a1 + u * (a2 + u * a3)), dp = a1 + u * (2 * a2 + 3 * u * a3);
	u -= p / dp;
	vm cok = q->cub & (vm)(lo == 0) & ~(vm)(dp == 0) & (vm)(u > 0) & (vm)(u < 1);
	u = L_(sel)(cok, u, zero - 1);
	vm in = (vm)(u > lo) & (vm)(u < 1);
	u = L_(sel)(in, u, lo + (1 - lo) * ylo / (ylo - q->yhi));
	in = (vm)(u > lo) & (vm)(u < 1);
	u = L_(sel)(in, u, 0.5 * (lo + 1));
	vd a = lo, b = one, res = u;
	vm live = ~(vm){ 0 };
	for (int it = 0; it < 100 && L_(any)(live); it++) {
		vd d[3], y = L_(lin_val)(x, fa, fb, q->fG, q->di + u, d);
		vm z = live & (vm)(y == 0);
		res = L_(sel)(z, u, res);
		live &= ~z;
		vm side = ~((vm)(y < 0) ^ (vm)(ylo < 0));
		a = L_(sel)(side, u, a);
		b = L_(sel)(side, b, u);
		vd den = 2 * d[0] * d[0] - y * d[1], mid = 0.5 * (a + b);
		vd un = L_(sel)((vm)(den != 0), u - 2 * y * d[0] / den, mid);
		un = L_(sel)((vm)(un > a) & (vm)(un < b), un, mid);
		vd step = L_(vabs)(un - u), s3 = step * step * step;
		vm done = (vm)(step <= 1e-14) |
			  ((vm)(step <= 1e-3) & (vm)(s3 * (L_(vabs)(d[2] * d[0]) / 6 + d[1] * d[1] / 4) <=
						     1e-14 * d[0] * d[0]));
		done &= live;
		res = L_(sel)(done, un, res);
		live &= ~done;
		/* the lanes done stay where they ended (a valid angle) */
		u = L_(sel)(live, un, u);
	}
	return L_(sel)(live, u, res);
}

/* drive_sig.c's dsig_phi */
LANES_ATTR static void L_(phi)(const dser *x, vd t, vd out[NB], vd tv[2])
{
	vd c1, s1, ck, sk, cr, sr;
	L_(angle)(x, t, &c1, &s1);
	L_(start_step)(x, c1, s1, &ck, &sk, &cr, &sr);
	const vd *a0 = x->pa[0], *b0 = x->pb[0], *a1 = x->pa[1], *b1 = x->pb[1];
	vd xx = { 0 }, xv = { 0 }, pc = cr, ps = sr;
	for (int j = 1; j < x->np; j++) {
		xx += a0[j] * ps - b0[j] * pc;
		xv += a1[j] * ps - b1[j] * pc;
		vd cn = pc * cr - ps * sr;
		ps = ps * cr + pc * sr;
		pc = cn;
	}
	int j0 = x->k0 ? 0 : 1;
	vd xs = { 0 }, us = { 0 }, tau = j0 ? x->ta[0] : (vd){ 0 }, v = j0 ? x->va[0] : (vd){ 0 };
	ck = c1;
	sk = s1;
	for (int j = j0; j < x->nh; j++) {
		if (x->lin) {
			xs += x->xa[j] * sk - x->xb[j] * ck;
			us += x->ua[j] * sk - x->ub[j] * ck;
		}
		tau += x->ta[j] * ck + x->tb[j] * sk;
		v += x->va[j] * ck + x->vb[j] * sk;
		vd cn = ck * cr - sk * sr;
		sk = sk * cr + ck * sr;
		ck = cn;
	}
	tv[0] = tau;
	tv[1] = v;
	vd sec = t * x->h;
	out[BXX] = x->mean[BXX] * sec + x->c0[BXX] + xx;
	out[BXV] = x->mean[BXV] * sec + x->c0[BXV] + xv;
	out[BX] = x->mean[BX] * sec + x->c0[BX] + xs;
	out[BV] = x->mean[BV] * sec + x->c0[BV] + us;
	out[B1] = sec;
}

/* candidate c of lane l's sweep into lane k of q */
LANES_ATTR static inline void L_(put)(L_(prob) *q, int k, const dsweep *st, const dsig *s, const dmodel *md,
			   int c)
{
	const dlin *f = dsweep_func(st, md, c);
	int i = st->i;
	q->fA[k] = f->a;
	q->fB[k] = f->b;
	q->fG[k] = f->g;
	q->di[k] = i;
	q->lo[k] = st->lo;
	q->ylo[k] = st->y[st->ck[c]];
	q->yhi[k] = st->yr[c];
	int cub = st->lo == 0 && i >= 1 && i + 2 <= s->end;
	q->cub[k] = -(int64_t)cub;
	q->ym[k] = cub ? dsig_sample(s, f, i - 1) : 0;
	q->y2[k] = cub ? dsig_sample(s, f, i + 2) : 0;
}

LANES_ATTR static void LANES_FN(const vsx_power *w, const dmodel *md, const double *cd, int n,
				int half, double *scratch, dsums *out)
{
	int slen = dsig_samples_len(w), lin = md->dr->tau_fric != 0;
	for (int g = 0; g < n; g += LANES_W) {
		dser x;
		dsig ls[LANES_W];
		dsweep st[LANES_W];
		for (int l = 0; l < LANES_W; l++) {
			double c[4], d[2];
			for (int k = 0; k < 4; k++)
				c[k] = cd[k * DRIVE_LANES + g + l];
			for (int k = 0; k < 2; k++)
				d[k] = cd[(4 + k) * DRIVE_LANES + g + l];
			dsig_init_samples(&ls[l], w, c, d, md->var, md->motoring, lin, half,
					  scratch + l * slen);
			dsweep_begin(&st[l], &ls[l], md, 0, half);
		}
		L_(ser_init)(&x, w, cd + g, md->dr->d_fric, lin, half);
		/* what dsig_phi_end reads of the series */
		for (int l = 0; l < LANES_W; l++)
			for (int k = 0; k < NB; k++) {
				ls[l].mean[k] = x.mean[k][l];
				ls[l].c0[k] = x.c0[k][l];
			}
		unsigned live = (1u << LANES_W) - 1;
		for (;;) {
			int nc[LANES_W], maxc = 0, ref = -1;
			for (int l = 0; l < LANES_W; l++) {
				nc[l] = live >> l & 1 ? dsweep_seek(&st[l], &ls[l], md) : 0;
				if (!nc[l])
					live &= ~(1u << l);
				else if (nc[l] > maxc)
					maxc = nc[l], ref = l;
			}
			if (!live)
				break;
			double u[LANES_W][3];
			for (int c = 0; c < maxc; c++) {
				L_(prob) q;
				for (int l = 0; l < LANES_W; l++) {
					int k = nc[l] > c ? l : ref; /* the others: a copy of ref's */
					L_(put)(&q, l, &st[k], &ls[k], md, c);
				}
				vd r = L_(root)(&x, &q);
				for (int l = 0; l < LANES_W; l++)
					u[l][c] = r[l];
			}
			unsigned cut = 0;
			vd t = { 0 };
			for (int l = 0; l < LANES_W; l++)
				if (nc[l] && dsweep_choose(&st[l], u[l])) {
					t[l] = st[l].i + st[l].cut;
					cut |= 1u << l;
				}
			if (!cut)
				continue;
			vd phi[NB], tv[2];
			L_(phi)(&x, t, phi, tv);
			for (int l = 0; l < LANES_W; l++)
				if (cut >> l & 1) {
					double p[NB], v2[2] = { tv[0][l], tv[1][l] };
					for (int k = 0; k < NB; k++)
						p[k] = phi[k][l];
					dsweep_cut(&st[l], &ls[l], md, p, v2);
				}
		}
		for (int l = 0; l < LANES_W && g + l < n; l++)
			out[g + l] = st[l].r;
	}
}

#undef vd
#undef vm
#undef dser
#undef L_
