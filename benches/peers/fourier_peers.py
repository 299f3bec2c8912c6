"""Side-by-side timing of the ReSpect pipeline and the map Monte Carlo:
librespect (ctypes, release build) vs a vectorised numpy equivalent, on the
same WASP-43b inputs (17 wavelengths x 15 phases -> 16 phases; 10,000 draws x
17 wavelengths x 16 longitudes). Prints times and ratios, and checks that the
two agree.

    cargo build --release -p respect-capi
    /tmp/pbvenv/bin/python benches/peers/fourier_peers.py
"""
import ctypes
import pathlib
import timeit

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
lib = ctypes.CDLL(str(ROOT / "target" / "release" / "librespect.so"))
PD = ctypes.POINTER(ctypes.c_double)
SZ = ctypes.c_size_t
lib.respect_resolve_spectra.restype = ctypes.c_int32
lib.respect_resolve_spectra.argtypes = [PD, SZ, PD, PD, SZ, SZ, PD, SZ, PD, PD]
lib.respect_montecarlo_map.restype = ctypes.c_int32
lib.respect_montecarlo_map.argtypes = [PD, PD, SZ, SZ, PD, SZ, SZ, ctypes.c_uint64, PD, SZ, PD, SZ, PD, PD, PD]


def ptr(a):
    return a.ctypes.data_as(PD)


d = np.genfromtxt(ROOT / "../shared/data/wasp43b/stevenson2017_disk_spectra.csv", delimiter=",", skip_header=4)
phase = np.unique(d[:, 0])
nw = 17
flux = np.ascontiguousarray(d[:, 2].reshape(15, nw))
err = np.ascontiguousarray(d[:, 3].reshape(15, nw))
out_phase = np.arange(16) / 16.0
T = np.array([np.pi / 4, 1 / 3])


def design(xi):
    return np.column_stack([np.ones_like(xi), np.cos(xi), np.sin(xi), np.cos(2 * xi), np.sin(2 * xi)])


def map_rows(phi):
    return np.column_stack([np.ones_like(phi), np.cos(phi) / T[0], -np.sin(phi) / T[0],
                            np.cos(2 * phi) / T[1], -np.sin(2 * phi) / T[1]])


def numpy_resolve():
    A = design(2 * np.pi * (phase - 0.5))                      # (15, 5)
    W = 1.0 / err**2                                            # (15, nw)
    N = np.einsum("pi,pw,pj->wij", A, W, A)                     # (nw, 5, 5)
    b = np.einsum("pi,pw->wi", A, W * flux)                     # (nw, 5)
    cov = np.linalg.inv(N)
    coef = np.einsum("wij,wj->wi", cov, b)
    G = map_rows(-2 * np.pi * (out_phase - 0.5))                # (16, 5)
    J = G @ coef.T                                              # (16, nw)
    sig = np.sqrt(np.einsum("oi,wij,oj->ow", G, cov, G))
    return J, sig, coef, cov


_r = np.empty((16, nw))
_e = np.empty((16, nw))
# pointers built once, so the timing is the call (ctypes overhead included)
_args = (ptr(phase), 15, ptr(flux), ptr(err), nw, 2, ptr(out_phase), 16, ptr(_r), ptr(_e))


def respect_resolve():
    st = lib.respect_resolve_spectra(*_args)
    assert st == 0, st
    return _r, _e


J, sig, coef, cov = numpy_resolve()
r, e = respect_resolve()
assert np.allclose(r, J, rtol=1e-10, atol=1e-14) and np.allclose(e, sig, rtol=1e-10), "mismatch"

phi = -2 * np.pi * (out_phase - 0.5)
G = map_rows(phi)
rng = np.random.default_rng(1)
L = np.linalg.cholesky(cov)                                     # (nw, 5, 5)
ndraw = 10_000


def numpy_mc():
    z = rng.standard_normal((nw, ndraw, 5))
    c = coef[:, None, :] + np.einsum("wij,wdj->wdi", L, z)      # (nw, ndraw, 5)
    maps = np.einsum("oi,wdi->wdo", G, c)                       # (nw, ndraw, 16)
    return maps.mean(axis=1).T, maps.std(axis=1, ddof=1).T


coef_c = np.ascontiguousarray(coef)
cov_c = np.ascontiguousarray(cov)


def respect_mc():
    m = np.empty((16, nw))
    s = np.empty((16, nw))
    st = lib.respect_montecarlo_map(ptr(coef_c), ptr(cov_c), nw, 2, ptr(phi), 16, ndraw, 1, None, 0, None, 0,
                                    ptr(m), ptr(s), None)
    assert st == 0, st
    return m, s


mn, sn = numpy_mc()
mr, sr = respect_mc()
assert np.all(np.abs(sr / sn - 1) < 0.05) and np.all(np.abs(sr / sig - 1) < 0.05)


def best(f, number, repeat=7):
    return min(timeit.repeat(f, number=number, repeat=repeat)) / number


t_np = best(numpy_resolve, 200)
t_rs = best(respect_resolve, 2000)
print(f"resolve 17 wl x 15 phases -> 16 phases: numpy {t_np * 1e6:8.1f} us, respect {t_rs * 1e6:8.1f} us,"
      f" ratio numpy/respect {t_np / t_rs:6.1f}")
t_np = best(numpy_mc, 3, 3)
t_rs = best(respect_mc, 3, 3)
print(f"MC 10,000 draws x 17 wl x 16 lon:       numpy {t_np * 1e3:8.2f} ms, respect {t_rs * 1e3:8.2f} ms,"
      f" ratio numpy/respect {t_np / t_rs:6.1f}")
