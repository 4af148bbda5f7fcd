#!/usr/bin/python3
"""Accuracy reference for bench/map_vs_numpy.sh: p_avg_w and p_dd_w of a
vsx map table recomputed at 4096 samples a period, with this file's own
handling of the zero crossings, and the relative errors of vsx's values.

The model (docs/model.md, inverse dynamics), in the time domain:
    q_o   = sum_h a_h sin(h w t + phi_h)          (derivatives analytic)
    tau_o = I_o q_o'' + G sin q_o
    tau_s = tau_o + k_po q_o,   q_i = q_o + tau_s / k_s
    tau_i = I_i q_i'' + tau_s + k_pi q_i,   P = tau_i q_i'
P is the product of tau_i = c . (q'', tau_o'', tau_o, q) and q_i' = d .
(q', tau_o'), with c and d from the stiffnesses. The zeros of P are those
of its two factors: their sign changes over the 4096 samples, and around
each local minimum of a factor's magnitude 256 sub-samples (a pair of
zeros between two samples), each zero refined by bisection to 1e-16 of
the period. The integral of P between consecutive zeros is a sum of
8-point Gauss-Legendre rules over the sample intervals (split at the
zeros), exact to rounding for these band-limited signals; p_avg is the
sum of their magnitudes over the period.

usage: accuracy.py TABLE TOPOLOGY [--stride K] [--harmonics AMP/PH,...]
                   [--freq HZ]
Prints the worst and median relative error of p_avg_w (and p_dd_w) over
every K-th row of TABLE and the row of the worst; exit status 0.
"""
import sys

import numpy as np

M_O, GRAV, L, I_O, I_I = 6.81, 9.81, 0.35, 0.93, 1.15
N = 4096
GX, GW = np.polynomial.legendre.leggauss(8)


class Traj:
    def __init__(self, harm, freq):
        self.w = 2 * np.pi * freq
        self.T = 1 / freq
        self.h = [(k + 1, np.deg2rad(a), np.deg2rad(p)) for k, (a, p) in enumerate(harm)]
        self.G = M_O * GRAV * L

    def basis(self, t):
        """tau_i basis (q'', tau'', tau, q) and q_i' basis (q', tau') at t"""
        q = [np.zeros_like(t) for _ in range(5)]
        for k, a, p in self.h:
            if a == 0:
                continue
            x = k * self.w * t + p
            s, c, kw = np.sin(x), np.cos(x), k * self.w
            q[0] += a * s
            q[1] += a * kw * c
            q[2] -= a * kw**2 * s
            q[3] -= a * kw**3 * c
            q[4] += a * kw**4 * s
        sq, cq = np.sin(q[0]), np.cos(q[0])
        G = self.G
        to = I_O * q[2] + G * sq
        to1 = I_O * q[3] + G * cq * q[1]
        to2 = I_O * q[4] + G * (cq * q[2] - sq * q[1] ** 2)
        return (q[2], to2, to, q[0]), (q[1], to1)


def coefficients(topology, ks, kpi, kpo):
    """c, d with tau_i = c . TI and q_i' = d . QI (vsx_power_coefficients)"""
    if topology == "pea":
        inv, kpi, kpo = 0.0, 0.0, kpo
    else:
        inv = 1 / ks
        kpi = kpi if topology in ("sipea", "siopea") else 0.0
        kpo = kpo if topology in ("sopea", "siopea") else 0.0
    alpha = 1 + kpo * inv
    return (I_I * alpha, I_I * inv, 1 + kpi * inv, kpo + kpi * alpha), (alpha, inv)


def zeros(f, t0, h):
    """zeros of f over [t0, t0 + N h): sign changes at the samples and
    pairs hidden between them near a local minimum of |f|"""
    t = t0 + h * np.arange(N + 1)
    y = f(t)
    br = list(np.nonzero(np.signbit(y[:-1]) != np.signbit(y[1:]))[0])
    a = np.abs(y)
    lm = np.nonzero((a[1:-1] <= a[:-2]) & (a[1:-1] <= a[2:]))[0] + 1
    sub = []
    for j in lm:
        u = t[j - 1] + 2 * h * np.arange(257) / 256
        v = f(u)
        k = np.nonzero(np.signbit(v[:-1]) != np.signbit(v[1:]))[0]
        sub += [(u[i], u[i + 1]) for i in k]
    lo = np.array([t[j] for j in br] + [s[0] for s in sub])
    hi = np.array([t[j + 1] for j in br] + [s[1] for s in sub])
    if lo.size == 0:
        return lo
    flo = f(lo)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        left = np.signbit(fm) == np.signbit(flo)
        lo = np.where(left, mid, lo)
        flo = np.where(left, fm, flo)
        hi = np.where(left, hi, mid)
    return np.unique(0.5 * (lo + hi))


def abs_integral(tr, fa, fb, T):
    """integral of |fa fb| over [0, T)"""
    h = T / N
    z = np.concatenate([zeros(fa, 0.0, h), zeros(fb, 0.0, h)])
    z = np.sort(z[(z > 0) & (z < T)])
    edges = np.unique(np.concatenate([h * np.arange(N + 1), z]))
    a, b = edges[:-1], edges[1:]
    mid, half = 0.5 * (a + b), 0.5 * (b - a)
    nodes = mid[:, None] + half[:, None] * GX[None, :]
    piece = (fa(nodes) * fb(nodes) * GW[None, :]).sum(axis=1) * half
    # the pieces between consecutive zeros
    cut = np.searchsorted(edges, z)  # indices of the zeros among the edges
    groups = np.split(piece, cut)
    return sum(abs(g.sum()) for g in groups)


def reference(tr, topology, ks, kpi, kpo):
    c, d = coefficients(topology, ks, kpi, kpo)

    def fa(t):
        ti, _ = tr.basis(t)
        return c[0] * ti[0] + c[1] * ti[1] + c[2] * ti[2] + c[3] * ti[3]

    def fb(t):
        _, qi = tr.basis(t)
        return d[0] * qi[0] + d[1] * qi[1]

    def tau(t):
        return tr.basis(t)[0][2]

    def qd(t):
        return tr.basis(t)[1][0]

    return abs_integral(tr, fa, fb, tr.T) / tr.T, abs_integral(tr, tau, qd, tr.T) / tr.T


def main(argv):
    path, topology = argv[0], argv[1]
    stride, harm, freq = 1, [(10.0, 0.0)], 2.5
    i = 2
    while i < len(argv):
        if argv[i] == "--stride":
            stride = int(argv[i + 1])
        elif argv[i] == "--harmonics":
            harm = []
            for e in argv[i + 1].split(","):
                ap = e.split("/")
                harm.append((float(ap[0]), float(ap[1]) if len(ap) > 1 else 0.0))
        elif argv[i] == "--freq":
            freq = float(argv[i + 1])
        else:
            sys.exit("accuracy.py: unknown option " + argv[i])
        i += 2
    with open(path) as f:
        names = f.readline().split()
    tab = np.loadtxt(path, skiprows=1, ndmin=2)[::stride]
    col = {n: k for k, n in enumerate(names)}
    tr = Traj(harm, freq)
    worst, wrow, errs, errs_dd = 0.0, None, [], []
    for row in tab:
        get = lambda k, dflt=50.0: row[col[k]] if k in col else dflt
        kpo = get("k_p") if topology == "pea" else get("k_po")
        ref, ref_dd = reference(tr, topology, get("k_s"), get("k_pi"), kpo)
        e = abs(row[col["p_avg_w"]] / ref - 1)
        errs.append(e)
        if "p_dd_w" in col:
            errs_dd.append(abs(row[col["p_dd_w"]] / ref_dd - 1))
        if e >= worst:
            worst, wrow = e, (row, ref)
    errs = np.array(errs)
    r, ref = wrow
    where = " ".join("%s=%g" % (n, r[col[n]]) for n in names[:-2] if n in col)
    print("p_avg_w: worst relative error %.2g at %s (vsx %.17g, reference %.17g); median %.2g; "
          "%.2f %% of %d points above 1e-10"
          % (worst, where, r[col["p_avg_w"]], ref, np.median(errs),
             100 * np.mean(errs > 1e-10), len(errs)))
    if errs_dd:
        print("p_dd_w: worst relative error %.2g" % max(errs_dd))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1:])
