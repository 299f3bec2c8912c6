"""Times Pyrat Bay 2.x's temperature profiles on the inputs of
benches/atmosphere.rs (61 layers, 1e-8..100 bar), next to respect called
through ctypes (which adds the ctypes call overhead, ~0.5-1 us; the
criterion bench gives respect's own cost).

Usage: cargo build --release -p respect-capi
       RESPECT_LIB=target/release/librespect.so /tmp/pbvenv/bin/python benches/peers/tp_peers.py
"""
import ctypes
import os
import pathlib
import timeit

import numpy as np
import pyratbay.atmosphere as pa
from pyratbay.lib import _pt

ROOT = pathlib.Path(__file__).resolve().parents[2]
lib = ctypes.CDLL(os.environ.get("RESPECT_LIB", str(ROOT / "target/release/librespect.so")))
PD = ctypes.POINTER(ctypes.c_double)
for name, args in (
    ("respect_tp_guillot", [PD, ctypes.c_size_t, PD, PD, PD]),
    ("respect_tp_guillot_jacobian", [PD, ctypes.c_size_t, PD, PD, PD, PD]),
    ("respect_tp_madhu", [PD, ctypes.c_size_t, PD, ctypes.c_int32, PD]),
    ("respect_tp_madhu_jacobian", [PD, ctypes.c_size_t, PD, ctypes.c_int32, PD, PD]),
):
    f = getattr(lib, name)
    f.restype = ctypes.c_int32
    f.argtypes = args

N = 61
p = np.logspace(-8, 2, N)
GUILLOT = np.array([-4.8, -0.6, 0.0, 0.3, 1200.0, 100.0])
MADHU = np.array([-3.5, -4.0, 0.5, 1.0, 0.5, 1100.0])
ptr = lambda a: a.ctypes.data_as(PD)
t = np.zeros(N)
jac = np.zeros(6 * N)
pp, gp, mp, tp, jp = ptr(p), ptr(GUILLOT), ptr(MADHU), ptr(t), ptr(jac)


def best(f, number=20000, repeat=5):
    return min(timeit.repeat(f, number=number, repeat=repeat)) / number * 1e6


guillot = pa.tmodels.Guillot(p)
madhu = pa.tmodels.Madhu(p)
pbar = p * 1e6
grav = np.ones(N)
rows = [
    ("Guillot: Pyrat Bay tmodels.Guillot", best(lambda: guillot(GUILLOT))),
    ("Guillot: Pyrat Bay raw C _pt.guillot", best(lambda: _pt.guillot(GUILLOT, pbar, grav))),
    ("Guillot: respect via ctypes", best(lambda: lib.respect_tp_guillot(pp, N, gp, None, tp))),
    ("Guillot Jacobian: respect via ctypes", best(lambda: lib.respect_tp_guillot_jacobian(pp, N, gp, None, tp, jp))),
    ("Madhu smoothed: Pyrat Bay tmodels.Madhu", best(lambda: madhu(MADHU), number=5000)),
    ("Madhu smoothed: respect via ctypes", best(lambda: lib.respect_tp_madhu(pp, N, mp, 1, tp))),
    ("Madhu raw: respect via ctypes", best(lambda: lib.respect_tp_madhu(pp, N, mp, 0, tp))),
    ("Madhu smoothed Jacobian: respect via ctypes", best(lambda: lib.respect_tp_madhu_jacobian(pp, N, mp, 1, tp, jp))),
]
assert np.allclose(guillot(GUILLOT), (lib.respect_tp_guillot(pp, N, gp, None, tp), t)[1], rtol=1e-12)
assert np.allclose(madhu(MADHU), (lib.respect_tp_madhu(pp, N, mp, 1, tp), t)[1], rtol=1e-12)
print(f"{'61 layers, per profile':45s} {'us':>8s}")
for name, us in rows:
    print(f"{name:45s} {us:8.2f}")
