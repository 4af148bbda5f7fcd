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

The drive's means (docs/model.md#drive), where TABLE has their columns
(p_pos_w p_elec_w p_joule_w tau_rms_nm i_rms_a p_dd_elec_w): tau_a = tau_i
+ tau_fric sign(q_i') + d_fric q_i', P_a = tau_a q_i', g = 1/eta where P_a
>= 0 and eta where P_a < 0, I = g tau_a / (k_t n), P_e = (R_a I + k_t n
q_i') I. The breakpoints are the zeros, found as above, of every variant of
the functions whose signs change the integrand: q_i', tau_i + d_fric q_i'
+- tau_fric, and c g (tau_i + d_fric q_i' +- tau_fric) + q_i' (c = R_a /
(k_t n)^2, g = 1/eta or eta; P_e = g tau_a (c g tau_a + q_i')); a zero of a
variant that is not in force only adds a harmless cut. On each piece
between consecutive cuts and samples the signs are those at its midpoint,
and the integrands are smooth there: Gauss-Legendre as above.

usage: accuracy.py TABLE TOPOLOGY [--stride K] [--harmonics AMP/PH,...]
                   [--freq HZ] [--drive KEY=VALUE,...]
--drive: the drive's keys gear_ratio eta_gear k_t R_a regen tau_fric
d_fric (vsx's defaults otherwise; a gear_ratio column overrides).
Prints the worst and median relative error of p_avg_w (and p_dd_w) over
every K-th row of TABLE and the row of the worst, and the worst of the
drive means present, with the worst of each; exit status 0.
"""
import os
import sys

import numpy as np

M_O, GRAV, L, I_O, I_I = 6.81, 9.81, 0.35, 0.93, 1.15
N = int(os.environ.get("ACC_N", "4096"))  # samples a period; more: a check of convergence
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


DRIVE = {"gear_ratio": 50.0, "eta_gear": 0.75, "k_t": 0.231, "R_a": 0.844, "regen": 0.0,
         "tau_fric": 0.0, "d_fric": 0.0}
DRIVE_KEYS = ("p_pos_w", "p_elec_w", "p_joule_w", "tau_rms_nm", "i_rms_a", "p_dd_elec_w")


def piecewise_integrals(fs, integrand, T):
    """integrals over [0, T) of integrand(t) -> array of values, a smooth
    function on each piece between the zeros of the functions fs"""
    h = T / N
    z = np.concatenate([zeros(f, 0.0, h) for f in fs])
    z = z[(z > 0) & (z < T)]
    edges = np.unique(np.concatenate([h * np.arange(N + 1), z]))
    a, b = edges[:-1], edges[1:]
    mid, half = 0.5 * (a + b), 0.5 * (b - a)
    nodes = mid[:, None] + half[:, None] * GX[None, :]
    vals = integrand(nodes, mid)  # (k, pieces, 8)
    return (vals * GW[None, None, :] * half[None, :, None]).sum(axis=(1, 2))


def drive_means(tr, c, d, dr):
    """p_pos, p_elec, p_joule, tau_rms, i_rms of the drive dr (DRIVE's keys)"""
    n, eta, kt, R = dr["gear_ratio"], dr["eta_gear"], dr["k_t"], dr["R_a"]
    tf, df, regen = dr["tau_fric"], dr["d_fric"], dr["regen"]
    cR = R / (kt * n) ** 2

    def sig(t):
        ti, qi = tr.basis(t)
        tau = c[0] * ti[0] + c[1] * ti[1] + c[2] * ti[2] + c[3] * ti[3]
        return tau, d[0] * qi[0] + d[1] * qi[1]

    fs = [lambda t: sig(t)[1]]
    for s in (1.0, -1.0):
        fs.append(lambda t, s=s: (lambda x: x[0] + df * x[1] + tf * s)(sig(t)))
        for g in (1 / eta, eta):
            fs.append(lambda t, s=s, g=g:
                      (lambda x: cR * g * (x[0] + df * x[1] + tf * s) + x[1])(sig(t)))

    def integrand(t, mid):
        tau, v = sig(t)
        tm, vm = sig(mid)
        sv = np.where(vm > 0, 1.0, np.where(vm < 0, -1.0, 0.0))[:, None]
        ta = tau + df * v + tf * sv
        tam = (tm + df * vm + tf * sv[:, 0])[:, None]
        g = np.where(tam * vm[:, None] >= 0, 1 / eta, eta)
        pa = ta * v
        pe = g * ta * (cR * g * ta + v)
        pem = (g * tam * (cR * g * tam + vm[:, None]))
        return np.array([np.where(tam * vm[:, None] > 0, pa, 0.0),
                         np.where(pem > 0, pe, regen * pe),
                         cR * g * g * ta * ta, ta * ta, g * g * ta * ta])

    pp, pe, pj, t2, g2 = piecewise_integrals(fs, integrand, tr.T) / tr.T
    return pp, pe, pj, np.sqrt(t2), np.sqrt(g2) / (kt * n)


def drive_reference(tr, topology, ks, kpi, kpo, dr, keys):
    """the reference of each drive key in keys"""
    out = {}
    if any(k != "p_dd_elec_w" for k in keys):
        c, d = coefficients(topology, ks, kpi, kpo)
        m = drive_means(tr, c, d, dr)
        out.update(zip(DRIVE_KEYS[:5], m))
    if "p_dd_elec_w" in keys:
        out["p_dd_elec_w"] = drive_means(tr, (I_I, 0.0, 1.0, 0.0), (1.0, 0.0), dr)[1]
    return out


def main(argv):
    path, topology = argv[0], argv[1]
    stride, harm, freq, dr = 1, [(10.0, 0.0)], 2.5, dict(DRIVE)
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
        elif argv[i] == "--drive":
            for e in argv[i + 1].split(","):
                k, v = e.split("=")
                if k not in dr:
                    sys.exit("accuracy.py: unknown drive key " + k)
                dr[k] = float(v)
        else:
            sys.exit("accuracy.py: unknown option " + argv[i])
        i += 2
    with open(path) as f:
        names = f.readline().split()
    tab = np.loadtxt(path, skiprows=1, ndmin=2)[::stride]
    col = {n: k for k, n in enumerate(names)}
    dkeys = [k for k in DRIVE_KEYS if k in col]
    axes = [n for n in names if n in ("k_s", "k_pi", "k_po", "k_p", "gear_ratio")]
    tr = Traj(harm, freq)
    worst, wrow, errs, errs_dd = 0.0, None, [], []
    derr = {k: (0.0, None) for k in dkeys}
    for row in tab:
        get = lambda k, dflt=50.0: row[col[k]] if k in col else dflt
        kpo = get("k_p") if topology == "pea" else get("k_po")
        where = " ".join("%s=%g" % (n, row[col[n]]) for n in axes)
        if "p_avg_w" in col:
            ref, ref_dd = reference(tr, topology, get("k_s"), get("k_pi"), kpo)
            e = abs(row[col["p_avg_w"]] / ref - 1)
            errs.append(e)
            if "p_dd_w" in col:
                errs_dd.append(abs(row[col["p_dd_w"]] / ref_dd - 1))
            if e >= worst:
                worst, wrow = e, (row[col["p_avg_w"]], ref, where)
        if dkeys:
            if "gear_ratio" in col:
                dr["gear_ratio"] = row[col["gear_ratio"]]
            rd = drive_reference(tr, topology, get("k_s"), get("k_pi"), kpo, dr, dkeys)
            for k in dkeys:
                e = abs(row[col[k]] / rd[k] - 1) if rd[k] != 0 else abs(row[col[k]])
                if e >= derr[k][0]:
                    derr[k] = (e, (row[col[k]], rd[k], where))
    if errs:
        errs = np.array(errs)
        v, ref, where = wrow
        print("p_avg_w: worst relative error %.2g at %s (vsx %.17g, reference %.17g); median "
              "%.2g; %.2f %% of %d points above 1e-10"
              % (worst, where, v, ref, np.median(errs), 100 * np.mean(errs > 1e-10), len(errs)))
    if errs_dd:
        print("p_dd_w: worst relative error %.2g" % max(errs_dd))
    if dkeys:
        k = max(dkeys, key=lambda k: derr[k][0])
        e, (v, ref, where) = derr[k]
        print("drive means: worst relative error %.2g (%s at %s: vsx %.17g, reference %.17g); "
              "by key: %s" % (e, k, where, v, ref,
                              ", ".join("%s %.2g" % (k, derr[k][0]) for k in dkeys)))

if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1:])
