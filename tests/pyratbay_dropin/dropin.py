"""Pyrat Bay 2.x side of tests/pyratbay_dropin: a small plane-parallel
emission forward model written with Pyrat Bay's own calls (Guillot / Madhu
profile, blackbody_wn_2D, plane_parallel_rt -> _trapezoid.intensity, the
raygrid angle quadrature of pyrat.Spectrum), run natively and with the
respect drop-ins of python/respect_pyratbay.py patched in.

Usage: dropin.py OUTDIR   (RESPECT_LIB points at librespect.so)
Writes (numpy.savetxt '%.17e'):
  OUTDIR/spectra_<profile>.txt  rows: wn, F_pyratbay, F_dropin_pbplanck,
                                F_dropin_all, rmin, rmax  (rmin/rmax: the
                                smallest/largest B_respect/B_pyratbay over
                                the column's layers at that wn)
  OUTDIR/components.txt         rows: [temperature rel. diff Guillot,
                                Madhu, Madhu(p1>p3) max |T|, intensity rel.
                                diff, Planck formula rel. diff, last-mask
                                mismatches, Planck offset RJ, offset at
                                1000 cm-1 and 100 K]
"""
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))

import pyratbay.atmosphere as pa  # noqa: E402
import pyratbay.lib._trapezoid as trap  # noqa: E402
import pyratbay.spectrum as ps  # noqa: E402
import scipy.constants as sc  # noqa: E402

import respect_pyratbay as rp  # noqa: E402

out = pathlib.Path(sys.argv[1])
NLAYERS = 61
pressure = np.logspace(-6.0, 2.0, NLAYERS)  # bar
wn = np.linspace(800.0, 9000.0, 300)
gravity = 2187.0
GUILLOT = [-4.2, -0.6, -1.2, 0.4, 1450.0, 120.0]
MADHU = [-3.5, -4.0, 0.5, 3.0, 0.5, 1100.0]


def angles():
    """mu and weights as pyrat.Spectrum builds them from the default raygrid."""
    raygrid = np.array([0.0, 20.0, 40.0, 60.0, 80.0]) * sc.degree
    bounds = np.linspace(0, 0.5 * np.pi, len(raygrid) + 1)
    bounds[1:-1] = 0.5 * (raygrid[:-1] + raygrid[1:])
    weights = np.pi * (np.sin(bounds[1:]) ** 2 - np.sin(bounds[:-1]) ** 2)
    return np.cos(raygrid), np.expand_dims(weights, axis=1)


def column():
    """A simple column: gray + band mass opacity, tau = kappa p / g, ideep at tau >= 15."""
    kappa = 0.004 + 0.3 * np.exp(-(((wn - 2350.0) / 250.0) ** 2)) + 0.05 * np.exp(-(((wn - 6000.0) / 400.0) ** 2))
    tau = kappa[None, :] * (pressure * 1e6)[:, None] / gravity
    ideep = np.array([min(np.searchsorted(tau[:, w], 15.0), NLAYERS - 1) for w in range(wn.size)])
    return tau, ideep


def forward(profile):
    """Pyrat Bay's emission path: profile -> blackbody_wn_2D -> plane_parallel_rt -> sum(I w)."""
    if profile == "guillot":
        temp = pa.tmodels.Guillot(pressure, gravity=gravity)(GUILLOT)
    else:
        temp = pa.tmodels.Madhu(pressure)(MADHU)
    B = np.zeros((NLAYERS, wn.size))
    ps.blackbody_wn_2D(wn, temp, B)
    tau, ideep = column()
    mu, weights = angles()
    intensity, _ = ps.plane_parallel_rt(tau, B, wn, mu, weights, ideep, 0)
    return temp, B, np.sum(intensity * weights, axis=0)


def rel(a, b):
    return float(np.max(np.abs(a / b - 1.0)))


comps = []
for profile in ("guillot", "madhu"):
    t_pb, b_pb, f_pb = forward(profile)
    with rp.patched(planck=False):
        t_1, _, f_1 = forward(profile)
    with rp.patched():
        t_2, b_2, f_2 = forward(profile)
    assert np.array_equal(t_1, t_2)
    comps.append(rel(t_1, t_pb))
    ratio = b_2 / b_pb
    np.savetxt(out / f"spectra_{profile}.txt",
               np.column_stack([wn, f_pb, f_1, f_2, ratio.min(axis=0), ratio.max(axis=0)]), fmt="%.17e")

# Madhu with p1 > p3: zeros, as Pyrat Bay
bad = [0.5, -4.0, -3.5, 3.0, 0.5, 1100.0]
t_bad_pb = pa.tmodels.Madhu(pressure)(bad)
assert np.all(t_bad_pb == 0.0)
comps.append(float(np.max(np.abs(rp.Madhu(pressure)(bad)))))

# the intensity drop-in alone, on a column with a top layer and varied ideep
rng = np.random.default_rng(3)
tau = np.cumsum(rng.uniform(0.0, 0.6, (NLAYERS, 40)), axis=0)
tau[0] = 0.0
bb = rng.uniform(1e3, 5e4, (NLAYERS, 40))
ideep = rng.integers(5, NLAYERS, 40)
mu, _ = angles()
comps.append(max(rel(rp.intensity(tau, ideep, bb, mu, itop), trap.intensity(tau, ideep, bb, mu, itop))
                 for itop in (0, 3)))

# Planck: Pyrat Bay's constants are CODATA 1986; the ratio formula to 1e-10
h86, k86 = 6.6260755e-27, 1.380658e-16
h18, k18, c = 6.62607015e-27, 1.380649e-16, 2.99792458e10
wns = np.array([1.0, 10.0, 100.0, 1000.0, 3000.0, 10000.0, 30000.0])
temps = np.array([100.0, 300.0, 1000.0, 3000.0])
b_pb = ps.blackbody_wn_2D(wns, temps)
b_rp = rp.blackbody_wn_2D(wns, temps)
x86 = h86 * c * wns[None, :] / (k86 * temps[:, None])
x18 = h18 * c * wns[None, :] / (k18 * temps[:, None])
predicted = (h18 / h86) * np.expm1(x86) / np.expm1(x18)
comps.append(rel(b_rp / b_pb, predicted))

# blackbody_wn_2D(..., B, last): rows deeper than last[w] untouched, as Pyrat Bay
last = np.array([0, 1, 2, 3, 1, 0, 2])
m_pb = np.full((4, 7), -1.0)
m_rp = np.full((4, 7), -1.0)
assert ps.blackbody_wn_2D(wns, temps, m_pb, last) == 1
assert rp.blackbody_wn_2D(wns, temps, m_rp, last) == 1
comps.append(float(np.sum((m_pb == -1.0) != (m_rp == -1.0))))

comps.append(float(rp.blackbody_wn_2D(np.array([0.01]), np.array([3000.0]))[0, 0]
                   / ps.blackbody_wn_2D(np.array([0.01]), np.array([3000.0]))[0, 0] - 1.0))
comps.append(float(b_rp[0, 3] / b_pb[0, 3] - 1.0))
np.savetxt(out / "components.txt", np.array([comps]), fmt="%.17e")
print("ok")
