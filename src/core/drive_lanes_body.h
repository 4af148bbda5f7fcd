/* The kernel of drive_lanes.c, included there once per vector width:
 * LANES_W doubles a vector, LANES_FN its name, LANES_ATTR its target,
 * LANES_NEG, LANES_SQRT (and where the target has them LANES_GATHER,
 * LANES_ANY) its instructions. drive_runs.c's sweep in the lanes of two
 * groups of LANES_W points: each step (L_(step)) the next breakpoint of
 * every lane not done, its roots and antiderivatives on the series
 * (drive_lanes_ser.h), its sums under masks. */
#include "drive_lanes_ser.h"

/* a lane's samples and sign masks (chg[k]: of variant k, as dsig's);
 * lane l's are stride doubles after lane 0's */
typedef struct {
	double *tau, *v;
	ptrdiff_t stride;
	uint64_t *mask[NVAR + 1];
	const uint64_t *chg[NVAR];
} L_(lane);

/* drive_runs.c's dsweep of every lane: in segment ii at lo, the
 * functions of the signs sv, sh, se there y[]; done: the sweep has
 * reached the end; bad: it met a case the lanes leave to dsweep_run (a
 * segment's DSWEEP_GUARD breakpoints, the most runs) */
typedef struct {
	int end;
	vi ii;
	vd di, lo, start, sv, sh, se, y[3], guard, nr, max;
	vm inseg, done, bad;
	vd fA[3], fB[3], fG[3]; /* the functions of the signs sv, sh */
	vd sT[4], sV[4];        /* the samples at ii - 1 .. ii + 2 */
	vm chg[NVAR];           /* end < 64: each lane's mask word of each variant */
	vd prev[NB];
	vd ppos, pa, ta2, g2ta2, pe_pos, pe_neg;
} L_(sweep);

/* a group of LANES_W points: their samples, series and sweep */
typedef struct {
	L_(lane) ln[LANES_W];
	L_(sweep) q;
	dser x;
	int live;
} L_(grp);

/* dsig_init_samples's samples and masks of each lane, vector over the
 * samples: tau = c . TI, v = d . QI at 0 .. end; the sign masks of the
 * distinct functions f[0 .. nf - 1], as drive_sig.c's masks */
LANES_ATTR static void L_(samples)(const vsx_power *w, const double *cd, int end, const dlin *f,
				   int nf, L_(lane) * ln)
{
	int n = w->n, m = end < n ? end + 1 : n, ns = end + 1, nw = DL_WORDS(end);
	/* over half the period: whole vectors past the end, the basis read
	 * within its n samples, the bits past the end dropped */
	int pad = end < n && DL_UP(ns, LANES_W) <= n;
	if (pad)
		m = DL_UP(ns, LANES_W);
	const double *x0 = w->x[Q2], *x1 = w->x[T2], *x2 = w->x[T0], *x3 = w->x[Q0];
	const double *q0 = w->x[Q1], *q1 = w->x[T1];
	for (int l = 0; l < LANES_W; l++) {
		double c0 = cd[l], c1 = cd[DRIVE_LANES + l], c2 = cd[2 * DRIVE_LANES + l];
		double c3 = cd[3 * DRIVE_LANES + l], d0 = cd[4 * DRIVE_LANES + l];
		double d1 = cd[5 * DRIVE_LANES + l], *tau = ln[l].tau, *v = ln[l].v;
		int i = 0;
		for (; i + LANES_W <= m; i += LANES_W) {
			vd a0, a1, a2, a3, b0, b1;
			memcpy(&a0, x0 + i, sizeof a0);
			memcpy(&a1, x1 + i, sizeof a1);
			memcpy(&a2, x2 + i, sizeof a2);
			memcpy(&a3, x3 + i, sizeof a3);
			memcpy(&b0, q0 + i, sizeof b0);
			memcpy(&b1, q1 + i, sizeof b1);
			vd t = c0 * a0 + c1 * a1 + c2 * a2 + c3 * a3, u = d0 * b0 + d1 * b1;
			memcpy(tau + i, &t, sizeof t);
			memcpy(v + i, &u, sizeof u);
		}
		for (; i < m; i++) {
			tau[i] = c0 * x0[i] + c1 * x1[i] + c2 * x2[i] + c3 * x3[i];
			v[i] = d0 * q0[i] + d1 * q1[i];
		}
		if (end == n) {
			tau[n] = tau[0];
			v[n] = v[0];
		}
		for (int k = 0; k < nf; k++) {
			uint64_t *x = ln[l].mask[k];
			vd A = (vd){ 0 } + f[k].a, B = (vd){ 0 } + f[k].b, G = (vd){ 0 } + f[k].g;
			for (int wd = 0; wd < nw; wd++) {
				uint64_t bits = 0;
				int j = wd * 64, top = j + 64 < ns ? j + 64 : ns;
				int vtop = pad ? DL_UP(top, LANES_W) : top;
				for (; j + LANES_W <= vtop; j += LANES_W) {
					vd t, u;
					memcpy(&t, tau + j, sizeof t);
					memcpy(&u, v + j, sizeof u);
					bits |= (uint64_t)LANES_NEG(A * t + B * u + G) << (j & 63);
				}
				for (; j < top; j++)
					bits |= (uint64_t)(f[k].a * tau[j] + f[k].b * v[j] +
								   f[k].g <
							   0)
						<< (j & 63);
				if (top - wd * 64 < 64)
					bits &= ~(~0ULL << (top - wd * 64));
				x[wd] = bits;
			}
			for (int wd = 0; wd < nw; wd++)
				x[wd] ^= (x[wd] >> 1) | (wd + 1 < nw ? x[wd + 1] << 63 : 0);
			x[end >> 6] &= ~(~0ULL << (end & 63));
		}
	}
}

/* dsig_next_change of a lane under the signs sv, sh */
static inline int L_(next_change)(const L_(lane) * ln, double sv, double sh, int from, int end)
{
	const uint64_t *a = ln->chg[0], *b = ln->chg[sv > 0 ? 1 : 2];
	const uint64_t *c = ln->chg[3 + 2 * (sv < 0) + (sh < 0)];
	int nw = DL_WORDS(end);
	for (int wd = from >> 6; wd < nw; wd++) {
		uint64_t x = a[wd] | b[wd] | c[wd];
		if (wd == from >> 6)
			x &= ~0ULL << (from & 63);
		if (x)
			return wd * 64 + __builtin_ctzll(x);
	}
	return end;
}

/* the coefficients of the sweep's three functions under the signs sv, sh
 * (drive_runs.c's funcs) */
LANES_ATTR static void L_(funcs)(const dmodel *md, vd sv, vd sh, vd A[3], vd B[3], vd G[3])
{
	const dlin *f = md->var;
	vm p = (vm)(sv > 0), n = (vm)(sv < 0), h = (vm)(sh < 0);
	vd z = { 0 };
	A[0] = z + f[0].a, B[0] = z + f[0].b, G[0] = z + f[0].g;
	A[1] = L_(sel)(p, z + f[1].a, z + f[2].a);
	B[1] = L_(sel)(p, z + f[1].b, z + f[2].b);
	G[1] = L_(sel)(p, z + f[1].g, z + f[2].g);
	A[2] = L_(sel)(n, L_(sel)(h, z + f[6].a, z + f[5].a), L_(sel)(h, z + f[4].a, z + f[3].a));
	B[2] = L_(sel)(n, L_(sel)(h, z + f[6].b, z + f[5].b), L_(sel)(h, z + f[4].b, z + f[3].b));
	G[2] = L_(sel)(n, L_(sel)(h, z + f[6].g, z + f[5].g), L_(sel)(h, z + f[4].g, z + f[3].g));
}

/* each lane's samples at its ii + off (kept within 0 .. end) */
LANES_ATTR static void L_(at)(const L_(lane) * ln, vi ii, int off, int end, vd *T, vd *V)
{
	vi i = ii + off, lo = (vi)(i < 0), hi = (vi)(i > end), base;
	i = (i & ~lo & ~hi) | (end & hi);
	for (int l = 0; l < LANES_W; l++)
		base[l] = (int32_t)(l * ln->stride);
	*T = L_(gather)(ln->tau, i + base);
	*V = L_(gather)(ln->v, i + base);
}

/* drive_runs.c's run_sums where m, the antiderivatives pb at the end */
LANES_ATTR static void L_(run_sums)(const dmodel *md, L_(sweep) * q, vm m, const vd pb[NB])
{
	const vsx_drive *dr = md->dr;
	vd B[NB], z = { 0 }, sv = q->sv, sh = q->sh;
	for (int k = 0; k < NB; k++)
		B[k] = pb[k] - q->prev[k];
	vd f0 = dr->tau_fric * sv, g = L_(sel)((vm)(sv * sh < 0), z + md->g[1], z + md->g[0]);
	vd ta2 = B[BXX] + 2 * f0 * B[BX] + f0 * f0 * B[B1];
	ta2 = L_(sel)((vm)(ta2 > 0), ta2, z);
	vd tav = B[BXV] + f0 * B[BV];
	vd pe = md->cR * g * g * ta2 + g * tav, spe = sh * q->se;
	q->pa = L_(sel)(m, q->pa + tav, q->pa);
	q->ta2 = L_(sel)(m, q->ta2 + ta2, q->ta2);
	q->g2ta2 = L_(sel)(m, q->g2ta2 + g * g * ta2, q->g2ta2);
	q->ppos = L_(sel)(m & (vm)(sv * sh > 0), q->ppos + tav, q->ppos);
	vm pos = (vm)(spe > 0);
	q->pe_pos = L_(sel)(m & pos, q->pe_pos + pe, q->pe_pos);
	q->pe_neg = L_(sel)(m & ~pos, q->pe_neg + pe, q->pe_neg);
}

/* drive_runs.c's close_run where m, of the run ending at b */
LANES_ATTR static void L_(close_run)(const dmodel *md, L_(sweep) * q, vm m, vd b, const vd phi[NB])
{
	q->bad |= m & ~(vm)(q->nr < q->max);
	m &= ~q->bad;
	L_(run_sums)(md, q, m & (vm)(b > q->start), phi);
	for (int k = 0; k < NB; k++)
		q->prev[k] = L_(sel)(m, phi[k], q->prev[k]);
	q->nr = L_(sel)(m, q->nr + 1, q->nr);
}

/* drive_runs.c's dsweep_seek in every lane not done, of both groups:
 * ready[h], the lanes with candidates, cand[h][k] where function k is
 * one (its value at ii + 1 in yr[h][k]); the others are done */
LANES_ATTR static void L_(seek)(L_(grp) * gr, vm ready[2], vm cand[2][3], vd yr[2][3])
{
	vd z = { 0 };
	vm todo[2];
	DL_BOTH
		ready[h] = (vm){ 0 };
	for (;;) {
		DL_BOTH
			todo[h] = ~gr[h].q.done & ~ready[h];
		if (!L_(any)(todo[0] | todo[1]))
			return;
		DL_BOTH {
			L_(sweep) *q = &gr[h].q;
			const L_(lane) *ln = gr[h].ln;
			const vd *A = q->fA, *B = q->fB, *G = q->fG;
			int end = q->end;
			vm fresh = todo[h] & ~q->inseg;
			if (L_(any)(fresh)) {
				if (end < 64) {
					/* dsig_next_change in one word: the variants' words of
					 * the signs, the bits from ii + 1 */
					const vm *c = q->chg;
					vm p = (vm)(q->sv > 0), n = (vm)(q->sv < 0),
					   s = (vm)(q->sh < 0);
					vm b = (c[1] & p) | (c[2] & ~p);
					vm e = (((c[6] & s) | (c[5] & ~s)) & n) |
					       (((c[4] & s) | (c[3] & ~s)) & ~n);
					vm from = __builtin_convertvector(q->ii + 1, vm);
					vm x = (c[0] | b | e) & ((vm){ 0 } - 1) << from;
					for (int l = 0; l < LANES_W; l++)
						if (fresh[l]) {
							int i = x[l] ? __builtin_ctzll(
									       (uint64_t)x[l])
								     : end;
							q->ii[l] = i;
							if (i >= end)
								q->done[l] = -1;
						}
				} else
					for (int l = 0; l < LANES_W; l++)
						if (fresh[l]) {
							int i = L_(next_change)(&ln[l], q->sv[l],
										q->sh[l],
										q->ii[l] + 1, end);
							q->ii[l] = i;
							if (i >= end)
								q->done[l] = -1;
						}
				q->di = __builtin_convertvector(q->ii, vd);
				todo[h] &= ~q->done;
				fresh &= ~q->done;
				q->inseg |= fresh;
				q->guard = L_(sel)(fresh, z, q->guard);
				q->lo = L_(sel)(fresh, z, q->lo);
				for (int o = 0; o < 4; o++) {
					vd T, V;
					L_(at)(ln, q->ii, o - 1, end, &T, &V);
					q->sT[o] = L_(sel)(fresh, T, q->sT[o]);
					q->sV[o] = L_(sel)(fresh, V, q->sV[o]);
				}
				for (int k = 0; k < 3; k++)
					q->y[k] = L_(sel)(fresh,
							  A[k] * q->sT[1] + B[k] * q->sV[1] + G[k],
							  q->y[k]);
			}
			/* a segment's breakpoints past the guard: to the scalar sweep */
			vm full = todo[h] & (vm)(q->guard == DSWEEP_GUARD);
			q->bad |= full;
			q->done |= full;
			todo[h] &= ~full;
			q->guard = L_(sel)(todo[h], q->guard + 1, q->guard);
			vd Tn = q->sT[2], Vn = q->sV[2];
			vm has = { 0 };
			for (int k = 0; k < 3; k++) {
				vd r = A[k] * Tn + B[k] * Vn + G[k];
				vm c = todo[h] & ((vm)(q->y[k] < 0) ^ (vm)(r < 0));
				cand[h][k] = c | (cand[h][k] & ~todo[h]);
				yr[h][k] = L_(sel)(todo[h], r, yr[h][k]);
				has |= c;
			}
			ready[h] |= has;
			q->inseg &= ~(todo[h] & ~has);
		}
	}
}

/* the candidates' roots of each lane in ready of both groups, in the
 * order of k (pass c the c-th candidate of every lane: of the functions
 * 0, 1, 2 where cand[0], cand[1], cand[2], the first; then of 1, 2 the
 * first after it; then 2); the first root after lo in cut, its function
 * in which (-1: none) */
LANES_ATTR static void L_(roots)(L_(grp) * gr, const vm ready[2], vm cand[2][3], vd yr[2][3],
				 vd cut[2], vd which[2])
{
	vd z = { 0 };
	vm has[2][3], is0[2][3], is1[2][3], none = { 0 };
	const dser *x[2] = { &gr[0].x, &gr[1].x };
	DL_BOTH {
		vm c0 = cand[h][0] & ready[h], c1 = cand[h][1] & ready[h],
		   c2 = cand[h][2] & ready[h];
		/* pass c: has, the lanes with a c-th candidate; is0, is1: it is
		 * function 0, 1 (else 2) */
		has[h][0] = c0 | c1 | c2;
		has[h][1] = (c0 & c1) | ((c0 ^ c1) & c2);
		has[h][2] = c0 & c1 & c2;
		is0[h][0] = c0, is0[h][1] = is0[h][2] = none;
		is1[h][0] = ~c0 & c1, is1[h][1] = c0 & c1, is1[h][2] = none;
		cut[h] = z + 2;
		which[h] = z - 1;
	}
	for (int c = 0; c < 3 && L_(any)(has[0][c] | has[1][c]); c++) {
		L_(prob) p[2];
		vd kc[2], u[2];
		DL_BOTH {
			const L_(sweep) *q = &gr[h].q;
			vm k0 = is0[h][c], k1 = is1[h][c];
			const vd *A = q->fA, *B = q->fB, *G = q->fG;
			p[h].act = has[h][c];
			p[h].fA = L_(sel)(k0, A[0], L_(sel)(k1, A[1], A[2]));
			p[h].fB = L_(sel)(k0, B[0], L_(sel)(k1, B[1], B[2]));
			p[h].fG = L_(sel)(k0, G[0], L_(sel)(k1, G[1], G[2]));
			p[h].ylo = L_(sel)(k0, q->y[0], L_(sel)(k1, q->y[1], q->y[2]));
			p[h].yhi = L_(sel)(k0, yr[h][0], L_(sel)(k1, yr[h][1], yr[h][2]));
			kc[h] = L_(sel)(k0, z, L_(sel)(k1, z + 1, z + 2));
			p[h].di = q->di;
			p[h].lo = q->lo;
			p[h].ym = p[h].fA * q->sT[0] + p[h].fB * q->sV[0] + p[h].fG;
			p[h].y2 = p[h].fA * q->sT[3] + p[h].fB * q->sV[3] + p[h].fG;
			p[h].cub = (vm)(q->lo == 0) & (vm)(q->di >= 1) & (vm)(q->di + 2 <= q->end);
		}
		L_(root)(x, p, u);
		DL_BOTH {
			vm up = p[h].act & (vm)(u[h] > gr[h].q.lo) & (vm)(u[h] < cut[h]);
			cut[h] = L_(sel)(up, u[h], cut[h]);
			which[h] = L_(sel)(up, kc[h], which[h]);
		}
	}
}

/* drive_runs.c's dsweep_cut where m: the run ends at di + cut, where the
 * antiderivatives are phi and tau, v are tv; which crossed */
LANES_ATTR static void L_(cut)(const dmodel *md, L_(sweep) * q, vm m, vd cut, vd which,
			       const vd phi[NB], const vd tv[2])
{
	vd b = q->di + cut, z = { 0 }, tiny = z + 1e-300, A[3], B[3], G[3], y[3];
	L_(close_run)(md, q, m, b, phi);
	q->start = L_(sel)(m, b, q->start);
	vm w0 = m & (vm)(which == 0), w1 = m & (vm)(which == 1), w2 = m & (vm)(which == 2);
	q->sv = L_(sel)(w0, -q->sv, q->sv);
	q->sh = L_(sel)(w1, -q->sh, q->sh);
	q->se = L_(sel)(w2, -q->se, q->se);
	L_(funcs)(md, q->sv, q->sh, A, B, G);
	for (int k = 0; k < 3; k++)
		y[k] = A[k] * tv[0] + B[k] * tv[1] + G[k];
	vd a0 = L_(vabs)(y[0]), a1 = L_(vabs)(y[1]);
	y[0] = L_(sel)(~w0, q->sv * L_(sel)((vm)(a0 > tiny), a0, tiny), y[0]);
	y[1] = L_(sel)(w2, q->sh * L_(sel)((vm)(a1 > tiny), a1, tiny), y[1]);
	y[0] = L_(sel)(w0, q->sv * 1e-300, y[0]);
	y[1] = L_(sel)(w1, q->sh * 1e-300, y[1]);
	y[2] = L_(sel)(w2, q->se * 1e-300, y[2]);
	vm fx = m & ~w1 & ((vm)(y[1] < 0) ^ (vm)(q->sh < 0)) & (vm)(y[1] != 0);
	if (L_(any)(fx)) {
		q->sh = L_(sel)(fx, -q->sh, q->sh);
		L_(funcs)(md, q->sv, q->sh, A, B, G);
		y[2] = L_(sel)(fx, A[2] * tv[0] + B[2] * tv[1] + G[2], y[2]);
	}
	q->se = L_(sel)(m & ~w2, L_(sel)((vm)(y[2] < 0), z - 1, z + 1), q->se);
	for (int k = 0; k < 3; k++) {
		q->y[k] = L_(sel)(m, y[k], q->y[k]);
		q->fA[k] = A[k], q->fB[k] = B[k], q->fG[k] = G[k];
	}
	q->lo = L_(sel)(m, cut, q->lo);
}

/* the lanes' data in scratch: LANES_W of samples and masks */
static inline void L_(lanes_at)(L_(lane) * ln, double *scratch, int end, int nf, const int *map)
{
	int nw = DL_WORDS(end);
	ptrdiff_t stride = 2 * DL_ROOM(end) + (nf + 1) * nw;
	for (int l = 0; l < LANES_W; l++) {
		double *p = scratch + l * stride;
		ln[l].stride = stride;
		ln[l].tau = p, p += DL_ROOM(end);
		ln[l].v = p, p += DL_ROOM(end);
		for (int k = 0; k <= nf; k++)
			ln[l].mask[k] = (uint64_t *)p, p += nw;
		for (int wd = 0; wd < nw; wd++)
			ln[l].mask[nf][wd] = 0;
		for (int k = 0; k < NVAR; k++)
			ln[l].chg[k] = ln[l].mask[map[k] < 0 ? nf : map[k]];
	}
}

/* the group of the points cd (rows of DRIVE_LANES), its lanes' data in
 * scratch; dsweep_begin's signs */
LANES_ATTR static void L_(begin)(L_(grp) * gr, const vsx_power *w, const dmodel *md,
				 const double *cd, int half, const dlin *f, int nf, const int *map,
				 double *scratch)
{
	int end = half ? w->n / 2 : w->n;
	L_(lane) *ln = gr->ln;
	L_(sweep) *q = &gr->q;
	vd z = { 0 }, A[3], B[3], G[3], T, V;
	L_(lanes_at)(ln, scratch, end, nf, map);
	L_(samples)(w, cd, end, f, nf, ln);
	L_(ser_init)(&gr->x, w, cd, md->dr->d_fric, md->dr->tau_fric != 0, half);
	memset(q, 0, sizeof *q);
	if (end < 64)
		for (int k = 0; k < NVAR; k++)
			for (int l = 0; l < LANES_W; l++)
				q->chg[k][l] = (int64_t)ln[l].chg[k][0];
	q->end = end;
	q->max = z + DSWEEP_MAXRUNS(w->n);
	q->ii = (vi){ 0 } - 1;
	L_(at)(ln, q->ii, 1, end, &T, &V); /* sample 0 */
	q->sv = L_(sel)((vm)(V < 0), z - 1, z + 1);
	L_(funcs)(md, q->sv, q->sv, A, B, G);
	q->sh = L_(sel)((vm)(A[1] * T + B[1] * V + G[1] < 0), z - 1, z + 1);
	L_(funcs)(md, q->sv, q->sh, q->fA, q->fB, q->fG);
	q->se = L_(sel)((vm)(q->fA[2] * T + q->fB[2] * V + q->fG[2] < 0), z - 1, z + 1);
	gr->live = 1;
}

/* one step of both groups' sweeps: the next breakpoint of each lane
 * not done (a group whose lanes are all done: live 0) */
LANES_ATTR static void L_(step)(L_(grp) * gr, const dmodel *md)
{
	vm cand[2][3] = { { { 0 } } }, ready[2], cm[2];
	vd yr[2][3] = { { { 0 } } }, cut[2], which[2], phi[2][NB], tv[2][2], t[2], z = { 0 };
	L_(seek)(gr, ready, cand, yr);
	DL_BOTH
		gr[h].live = L_(any)(ready[h]);
	if (!(gr[0].live | gr[1].live))
		return;
	L_(roots)(gr, ready, cand, yr, cut, which);
	DL_BOTH {
		cm[h] = ready[h] & (vm)(which[h] >= 0);
		gr[h].q.inseg &= ~(ready[h] & ~cm[h]);
		t[h] = L_(sel)(cm[h], gr[h].q.di + cut[h], z);
	}
	if (!L_(any)(cm[0] | cm[1]))
		return;
	const dser *x[2] = { &gr[0].x, &gr[1].x };
	L_(phi)(x, t, phi, tv);
	DL_BOTH
		if (L_(any)(cm[h]))
			L_(cut)(md, &gr[h].q, cm[h], cut[h], which[h], phi[h], tv[h]);
}

/* the last run of every lane, to the end (dsig_phi_end), and the sums */
LANES_ATTR static void L_(finish)(L_(grp) * gr, const dmodel *md, int half)
{
	L_(sweep) *q = &gr->q;
	const dser *x = &gr->x;
	int end = q->end;
	vd pe[NB], z = { 0 }, sec = z + end * x->h;
	double odd = x->k0 ? 2 : 0;
	for (int k = 0; k < B1; k++)
		pe[k] = x->mean[k] * sec + (k >= BX ? odd * x->c0[k] : z);
	pe[B1] = sec;
	L_(close_run)(md, q, ~q->bad, z + end, pe);
	if (half) {
		q->ppos *= 2, q->pa *= 2, q->ta2 *= 2, q->g2ta2 *= 2;
		q->pe_pos *= 2, q->pe_neg *= 2;
	}
}

/* drive.c's drive_results without peaks of the group's first n lanes
 * into out; a lane the sweep left (bad) by dsweep_point, once the lanes'
 * samples are used */
LANES_ATTR static void L_(results)(const L_(grp) * gr, const vsx_power *w, const dmodel *md,
				   const double *cd, int n, int half, double *scratch,
				   vsx_drive_result *out)
{
	const L_(sweep) *q = &gr->q;
	const vsx_drive *dr = md->dr;
	double T = w->T, kn = dr->k_t * dr->n;
	vd p_pos = q->ppos / T, p_elec = (q->pe_pos + dr->regen * q->pe_neg) / T;
	vd p_joule = dr->R * q->g2ta2 / (kn * kn) / T, tau_rms = LANES_SQRT(q->ta2 / T);
	vd i_rms = LANES_SQRT(q->g2ta2 / T) / kn;
	for (int l = 0; l < LANES_W && l < n; l++) {
		vsx_drive_result *r = &out[l];
		if (q->bad[l]) {
			double c[4], d[2];
			dsums t;
			for (int j = 0; j < 4; j++)
				c[j] = cd[j * DRIVE_LANES + l];
			for (int j = 0; j < 2; j++)
				d[j] = cd[(4 + j) * DRIVE_LANES + l];
			dsweep_point(w, md, c, d, 0, half, scratch, &t);
			drive_results(dr, &t, T, 0, r);
			continue;
		}
		r->p_pos = p_pos[l];
		r->p_elec = p_elec[l];
		r->p_joule = p_joule[l];
		r->tau_rms = tau_rms[l];
		r->i_rms = i_rms[l];
		r->ok = NAN;
		r->tau_peak = r->qd_peak = r->i_peak = r->u_peak = r->tau_m_peak = r->w_m_peak =
			NAN;
		r->p_dd_elec = NAN;
	}
}

/* two groups at a time: the steps of one wait on chains of dependent
 * operations that the other's fill */
LANES_ATTR static void LANES_FN(const vsx_power *w, const dmodel *md, const double *cd, int n,
				int half, double *scratch, vsx_drive_result *out)
{
	int nf = 0, map[NVAR];
	/* the distinct functions whose masks the variants share (masks') */
	dlin f[NVAR];
	for (int k = 0; k < NVAR; k++) {
		const dlin *v = &md->var[k];
		int j = 0;
		while (j < nf && !(f[j].a == v->a && f[j].b == v->b && f[j].g == v->g))
			j++;
		if (md->motoring >> k & 1) {
			map[k] = -1;
			continue;
		}
		if (j == nf)
			f[nf++] = *v;
		map[k] = j;
	}
	int end = half ? w->n / 2 : w->n;
	ptrdiff_t glen = LANES_W * (2 * DL_ROOM(end) + (nf + 1) * DL_WORDS(end));
	for (int g = 0; g < n; g += 2 * LANES_W) {
		/* (the lanes past n: copies of a point) */
		L_(grp) gr[2];
		int ng = 2;
		for (int h = 0; h < ng; h++)
			L_(begin)
		(&gr[h], w, md, cd + g + h * LANES_W, half, f, nf, map, scratch + h * glen);
		while (gr[0].live | gr[1].live)
			L_(step)(gr, md);
		for (int h = 0; h < ng; h++)
			L_(finish)(&gr[h], md, half);
		for (int h = 0; h < ng; h++)
			L_(results)
		(&gr[h], w, md, cd + g + h * LANES_W, n - g - h * LANES_W, half, scratch,
		 out + g + h * LANES_W);
	}
}

#undef vd
#undef vm
#undef vi
#undef dser
#undef L_
/* the including file's parameters: it sets them anew for the next width */
#undef LANES_W
#undef LANES_FN
#undef LANES_ATTR
#undef LANES_NEG
#undef LANES_SQRT
#undef LANES_GATHER
#undef LANES_ANY
