"""Side-by-side timing of Pyrat Bay 2.x's emission kernels and respect's on
the same inputs (benches/emission.rs's grid: 61 layers x 17,000 wavenumbers,
log-uniform random extinction, tau_max = 20, Pyrat Bay's 5 default angles).

Run (librespect.so from `cargo build --release -p respect-capi`):
  /tmp/pbvenv/bin/python benches/peers/emission_peers.py [path/to/librespect.so]
Prints best-of-N wall times, ns per layer-interval x mu and the ratios.
"""
import ctypes
import pathlib
import sys
import time

import numpy as np
from pyratbay.lib import _trapezoid as t
from pyratbay.lib import cutils as cu

ROOT = pathlib.Path(__file__).resolve().parents[2]
libpath = sys.argv[1] if len(sys.argv) > 1 else ROOT / "target/release/librespect.so"
lib = ctypes.CDLL(str(libpath))
PD = ctypes.POINTER(ctypes.c_double)
PI32 = ctypes.POINTER(ctypes.c_int32)
SZ, I32, D = ctypes.c_size_t, ctypes.c_int32, ctypes.c_double
lib.respect_intensity.restype = I32
lib.respect_intensity.argtypes = [PD, PD, SZ, SZ, PI32, SZ, PD, SZ, I32, PD]
lib.respect_optical_depth.restype = I32
lib.respect_optical_depth.argtypes = [PD, PD, SZ, SZ, SZ, D, PD, PI32]
lib.respect_planck_wn_2d.restype = I32
lib.respect_planck_wn_2d.argtypes = [PD, SZ, PD, SZ, PD]
lib.respect_pyratbay_angles.restype = I32
lib.respect_pyratbay_angles.argtypes = [PD, PD]

NL, NW, TAU_MAX = 61, 17000, 20.0
rng = np.random.default_rng(12345)
alt = 1e8 * (1.0 - np.arange(NL) / (NL - 1))
ext = 10 ** (-4 * rng.random((NL, NW)) + 6 * np.arange(NL)[:, None] / NL - 8)
wn = 1818.0 + np.arange(NW) * (10000.0 - 1818.0) / NW
temp = 900.0 + 800.0 * (np.arange(NL) / NL) ** 2
p = lambda a: a.ctypes.data_as(PD)
bb = np.zeros((NL, NW))
assert lib.respect_planck_wn_2d(p(wn), NW, p(temp), NL, p(bb)) == 0
mu, w = np.zeros(5), np.zeros(5)
assert lib.respect_pyratbay_angles(p(mu), p(w)) == 0


def best(f, n=7):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return min(ts)


# optical depth: Pyrat Bay
raypath = -cu.ediff(alt)
depth = np.zeros((NL, NW))
ideep = np.tile(NL - 1, NW)
def pb_od():
    t.plane_parallel_optical_depth(depth, ideep, ext, raypath, TAU_MAX, 0, NL)
t_pb_od = best(pb_od)
# optical depth: respect
tau = np.zeros((NL, NW))
ideep32 = np.zeros(NW, np.int32)
def rs_od():
    assert lib.respect_optical_depth(p(ext), p(alt), NL, NW, 0, TAU_MAX, p(tau), ideep32.ctypes.data_as(PI32)) == 0
t_rs_od = best(rs_od)
assert np.array_equal(ideep32, ideep)

intervals = int(np.sum(ideep))  # used layer-intervals per mu (itop = 0)
# intensity: Pyrat Bay
def pb_int():
    return t.intensity(depth, ideep, bb, mu, 0)
t_pb = best(pb_int)
ref = pb_int()
out = np.zeros((5, NW))
def rs_int(scheme):
    assert lib.respect_intensity(p(tau), p(bb), NL, NW, ideep32.ctypes.data_as(PI32), 0, p(mu), 5, scheme, p(out)) == 0
t_tr = best(lambda: rs_int(0))
rs_int(0)
err = np.max(np.abs(out / ref - 1))
t_li = best(lambda: rs_int(1))

per = lambda s: 1e9 * s / (intervals * 5)
print(f"grid {NL} x {NW}, mean ideep {ideep.mean():.1f}, {intervals} layer-intervals per mu, 5 mu")
print(f"optical depth  : Pyrat Bay {1e3*t_pb_od:8.2f} ms   respect {1e3*t_rs_od:8.2f} ms   ratio respect/PB {t_rs_od/t_pb_od:.3f}")
print(f"intensity PB   : {1e3*t_pb:8.2f} ms  {per(t_pb):6.2f} ns/(interval x mu)")
print(f"TRAPEZOID      : {1e3*t_tr:8.2f} ms  {per(t_tr):6.2f} ns/(interval x mu)  ratio respect/PB {t_tr/t_pb:.3f}  (max rel diff {err:.1e})")
print(f"LINEAR         : {1e3*t_li:8.2f} ms  {per(t_li):6.2f} ns/(interval x mu)  ratio LINEAR/TRAPEZOID {t_li/t_tr:.3f}")
