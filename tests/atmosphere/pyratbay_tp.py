"""Pyrat Bay 2.x side of the temperature-profile parity tests (run by
tests/atmosphere/main.rs through common::run_python).

Usage:
  pyratbay_tp.py parity DIR K   reads DIR/pressure_N.txt, DIR/gravity_N.txt,
                                DIR/guillot_params.txt, DIR/madhu_params.txt;
                                writes DIR/{guillot,madhu}_N_{...}.bin
                                (raw float64, C order [nsets][nlayers];
                                the first K sets on the 1000-layer grid).
  pyratbay_tp.py mpmath DIR     reads DIR/pressure.txt, DIR/params.txt
                                (Guillot), writes DIR/mpmath.txt (40-digit
                                reference) and DIR/pyratbay.txt.
  pyratbay_tp.py published DIR  reads DIR/pressure.txt and DIR/params.txt,
                                writes DIR/pyratbay.txt (smoothed Madhu).

The raw Madhu profile is Pyrat Bay's own code with its smoothing step
replaced by the identity (Pyrat Bay always smooths).
"""
import sys

import numpy as np
import pyratbay.atmosphere as pa
import pyratbay.atmosphere.tmodels.tmodels as tm


def parity(d, nsets_1000):
    gp_all = np.loadtxt(f"{d}/guillot_params.txt", ndmin=2)
    mp_all = np.loadtxt(f"{d}/madhu_params.txt", ndmin=2)
    for n in (61, 1000):
        k = len(gp_all) if n == 61 else int(nsets_1000)
        gp, mp = gp_all[:k], mp_all[:k]
        p = np.loadtxt(f"{d}/pressure_{n}.txt")
        g = np.loadtxt(f"{d}/gravity_{n}.txt")
        for tag, grav in (("nograv", None), ("grav", g)):
            model = pa.tmodels.Guillot(p, gravity=grav)
            out = np.array([model(theta) for theta in gp])
            out.tofile(f"{d}/guillot_{n}_{tag}.bin")
        model = pa.tmodels.Madhu(p)
        np.array([model(theta) for theta in mp]).tofile(f"{d}/madhu_{n}_smooth.bin")
        smooth = tm.gaussian_filter1d
        tm.gaussian_filter1d = lambda x, **kw: np.asarray(x).copy()
        try:
            np.array([model(theta) for theta in mp]).tofile(f"{d}/madhu_{n}_raw.bin")
        finally:
            tm.gaussian_filter1d = smooth


def guillot_mpmath(d):
    import mpmath as mpm
    mpm.mp.dps = 40
    p = np.loadtxt(f"{d}/pressure.txt")
    params = np.loadtxt(f"{d}/params.txt", ndmin=2)
    third = mpm.mpf(1) / 3
    ref = []
    for theta in params:
        lk, lg1, lg2, alpha, t_irr, t_int = [mpm.mpf(float(v)) for v in theta]
        kappa, g1, g2 = 10**lk, 10**lg1, 10**lg2

        def xi(g, tau):
            x = g * tau
            return 2 * third * (1 + (1 + (x / 2 - 1) * mpm.exp(-x)) / g
                                + g * (1 - tau**2 / 2) * mpm.expint(2, x))
        row = []
        for pb in p:
            tau = kappa * mpm.mpf(float(pb)) * 10**6
            s = (t_int**4 * (2 * third + tau)
                 + t_irr**4 * ((1 - alpha) * xi(g1, tau) + alpha * xi(g2, tau)))
            row.append(float(mpm.root(3 * s / 4, 4)))
        ref.append(row)
    np.savetxt(f"{d}/mpmath.txt", np.array(ref), fmt="%.17e")
    model = pa.tmodels.Guillot(p)
    np.savetxt(f"{d}/pyratbay.txt", np.array([model(t) for t in params]), fmt="%.17e")


def published(d):
    p = np.loadtxt(f"{d}/pressure.txt")
    params = np.loadtxt(f"{d}/params.txt", ndmin=2)
    model = pa.tmodels.Madhu(p)
    out = np.array([model(theta) for theta in params])
    np.savetxt(f"{d}/pyratbay.txt", out, fmt="%.17e")


if __name__ == "__main__":
    {"parity": parity, "published": published, "mpmath": guillot_mpmath}[
        sys.argv[1]](*sys.argv[2:])
