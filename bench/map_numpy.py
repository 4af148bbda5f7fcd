#!/usr/bin/python3
"""numpy reference for bench/map_vs_numpy.sh: the SioPEA power map.

Computes what `vsx map -s topology=siopea --x k_s:10:750:75 --y k_pi:10:750:75
--z k_po:10:750:75` computes, the average input power by inverse dynamics
(Section 2.3 of the paper, docs/model.md#inverse-dynamics), vectorised over
the grid, and writes the same table with np.savetxt.

    q_o   = A sin(w t)                  (derivatives analytic)
    tau_o = I_o q_o'' + G sin(q_o),     G = m_o g l
    tau_s = tau_o + k_po q_o
    q_i   = q_o + tau_s / k_s           (and its first two derivatives)
    tau_i = I_i q_i'' + tau_s + k_pi q_i
    P     = tau_i q_i'
    p_avg = mean |P| over one period, N uniform samples (periodic trapezoid)
    p_dd  = mean |tau_o q_o'|

The plain sample mean of |P| has an O(1/N^2) error from the kinks of |P|
(about 3e-5 relative at N = 1024, 6e-6 at 2048); choose --samples to suit.

usage: map_numpy.py run OUT [--samples N] [--n POINTS] [--block K_PI_BLOCK] [--npy]
       map_numpy.py compare VSX_TABLE NUMPY_TABLE REL_TOL
Prints 'compute_s=... save_s=...' (run) or the worst deviations (compare).
--npy: OUT as a .npy structured array (np.save), the form `vsx map --format
npy` writes, instead of the text table.
"""
import sys
import time

import numpy as np

# Table 2 of the paper, the vsx defaults
M_O, GRAV, L, I_O, I_I = 6.81, 9.81, 0.35, 0.93, 1.15
FREQ_HZ, AMP_DEG = 2.5, 10.0
LO, HI = 10.0, 750.0
HEADER = "k_s\tk_pi\tk_po\tp_avg_w\tp_dd_w"


def grid(n):
    # vsx: from + (to - from) * i / (n - 1), both ends exact
    g = LO + (HI - LO) * (np.arange(n) / (n - 1))
    g[0], g[-1] = LO, HI
    return g


def compute(n, samples, block=5):
    G = M_O * GRAV * L
    w = 2 * np.pi * FREQ_HZ
    A = np.deg2rad(AMP_DEG)
    t = np.arange(samples) / (samples * FREQ_HZ)
    s, c = np.sin(w * t), np.cos(w * t)
    q, q1, q2 = A * s, A * w * c, -A * w**2 * s
    q3, q4 = -A * w**3 * c, A * w**4 * s
    sq, cq = np.sin(q), np.cos(q)
    to = I_O * q2 + G * sq
    to1 = I_O * q3 + G * cq * q1
    to2 = I_O * q4 + G * (cq * q2 - sq * q1 * q1)
    p_dd = np.abs(to * q1).mean()

    k = grid(n)
    kpi = k[:, None, None]           # y: (k_pi, 1, 1) in a k_s slice
    kpo = k[:, None]                 # z, fastest: (k_po, 1)
    p_avg = np.empty((n, n, n))
    # blocks of `block` k_pi values keep the temporaries in cache (5 x 75 x
    # 1024 doubles = 3 MB): 2x faster than one (k_pi, k_po, t) slab per k_s
    buf = np.empty((block, n, samples))      # (k_pi, k_po, t)
    for i in range(n):
        kss = k[i]                   # x, slowest
        ts = to + kpo * q            # (k_po, t)
        ts1 = to1 + kpo * q1
        ts2 = to2 + kpo * q2
        qi = q + ts / kss
        qi1 = q1 + ts1 / kss
        qi2 = q2 + ts2 / kss
        base = I_I * qi2 + ts        # tau_i without the k_pi term
        for j in range(0, n, block):
            b = buf[:min(block, n - j)]
            np.multiply(kpi[j:j + block], qi[None, :, :], out=b)  # k_pi q_i
            b += base[None, :, :]                               # tau_i
            b *= qi1[None, :, :]                                # P = tau_i q_i'
            np.abs(b, out=b)
            p_avg[i, j:j + block] = b.mean(axis=2)
    K1, K2, K3 = np.meshgrid(k, k, k, indexing="ij")
    table = np.column_stack([K1.ravel(), K2.ravel(), K3.ravel(), p_avg.ravel(),
                             np.full(n**3, p_dd)])
    return table


def run(argv):
    out = argv[0]
    samples, n, block, npy = 1024, 75, 5, False
    i = 1
    while i < len(argv):
        if argv[i] == "--npy":
            npy = True
            i += 1
            continue
        if argv[i] == "--samples":
            samples = int(argv[i + 1])
        elif argv[i] == "--n":
            n = int(argv[i + 1])
        elif argv[i] == "--block":
            block = int(argv[i + 1])
        else:
            sys.exit("map_numpy.py: unknown option " + argv[i])
        i += 2
    t0 = time.perf_counter()
    table = compute(n, samples, block)
    t1 = time.perf_counter()
    if npy:
        rec = np.empty(len(table), dtype=[(k, "<f8") for k in HEADER.split("\t")])
        for c, k in enumerate(HEADER.split("\t")):
            rec[k] = table[:, c]
        np.save(out, rec)
    else:
        np.savetxt(out, table, fmt="%.17g", delimiter="\t", header=HEADER, comments="")
    t2 = time.perf_counter()
    print("compute_s=%.4f save_s=%.4f total_s=%.4f samples=%d points=%d"
          % (t1 - t0, t2 - t1, t2 - t0, samples, n**3))


def compare(argv):
    vfile, nfile, tol = argv[0], argv[1], float(argv[2])
    with open(vfile) as f:
        vh = f.readline().rstrip("\n")
    with open(nfile) as f:
        nh = f.readline().rstrip("\n")
    ok = True
    if vh != HEADER or nh != HEADER:
        print("header differs: vsx %r numpy %r" % (vh, nh))
        ok = False
    v = np.loadtxt(vfile, skiprows=1)
    r = np.loadtxt(nfile, skiprows=1)
    if v.shape != r.shape:
        print("shape differs: vsx %s numpy %s" % (v.shape, r.shape))
        return 1
    if not (np.isfinite(v).all() and (v[:, 3:] > 0).all()):
        print("vsx table has non-finite or non-positive powers")
        ok = False
    gdev = np.abs(v[:, :3] - r[:, :3]).max() / HI
    print("grid columns: max deviation %.3g (relative to %g)" % (gdev, HI))
    if gdev > 1e-12:
        ok = False
    for col, name in ((3, "p_avg_w"), (4, "p_dd_w")):
        rel = np.abs(v[:, col] / r[:, col] - 1)
        j = int(np.argmax(rel))
        print("%s: max relative deviation %.3g at k_s=%g k_pi=%g k_po=%g "
              "(vsx %.10g, numpy %.10g); median %.3g; tolerance %g"
              % (name, rel[j], v[j, 0], v[j, 1], v[j, 2], v[j, col], r[j, col],
                 np.median(rel), tol))
        if not rel.max() <= tol:
            ok = False
    print("agree" if ok else "DISAGREE")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "run":
        run(sys.argv[2:])
    elif len(sys.argv) == 5 and sys.argv[1] == "compare":
        sys.exit(compare(sys.argv[2:]))
    else:
        sys.exit(__doc__)
