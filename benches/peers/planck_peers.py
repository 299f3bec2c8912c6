#!/usr/bin/env python3
"""Side-by-side timing of respect against its peers on the same inputs.

    cargo build --release -p respect-capi
    /tmp/pbvenv/bin/python benches/peers/planck_peers.py

- Planck 2-D on the paper grid (61 layers x 17,000 wavenumbers log-spaced over
  1-5.5 micron, 500-2500 K): respect_planck_wn_2d (ctypes, target/release/
  librespect.so), Pyrat Bay 2.1.2 pyratbay.spectrum.blackbody_wn_2D (its C
  extension, with a preallocated output), numpy expm1 with preallocated buffers,
  and a plain numpy fill of the same buffer (memory-bound reference).
- E2 on 1e6 points log-uniform in [1e-4, 1e2]: scipy.special.expn(2, x, out=)
  vs respect_expn_array.
Prints ns/element (best of several repeats) and ratios. Single core; the
machine is shared, so figures are indicative.
"""
import ctypes
import pathlib
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
LIB = ROOT / "target" / "release" / "librespect.so"


def best(f, repeats=7):
    f()
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return min(ts)


def main():
    lib = ctypes.CDLL(str(LIB))
    pd = ctypes.POINTER(ctypes.c_double)
    lib.respect_planck_wn_2d.argtypes = [pd, ctypes.c_size_t, pd, ctypes.c_size_t, pd]
    lib.respect_planck_wn_2d.restype = ctypes.c_int32
    lib.respect_expn_array.argtypes = [ctypes.c_int32, pd, ctypes.c_size_t, pd]
    lib.respect_expn_array.restype = ctypes.c_int32

    nwave, nlayers = 17_000, 61
    wn = np.geomspace(1e4 / 5.5, 1e4 / 1.0, nwave)
    temp = np.linspace(500.0, 2500.0, nlayers)
    n = nwave * nlayers
    out = np.empty((nlayers, nwave))
    ptr = lambda a: a.ctypes.data_as(pd)

    def respect():
        s = lib.respect_planck_wn_2d(ptr(wn), nwave, ptr(temp), nlayers, ptr(out))
        assert s == 0

    # numpy, preallocated: B = C1 wn^3 / expm1(C2 wn / T)
    c1, c2 = 1.1910429723971884e-05, 1.4387768775039338
    num = c1 * wn**3
    tmp = np.empty_like(out)
    inv_t = (c2 / temp)[:, None]

    def numpy_planck():
        np.multiply(inv_t, wn, out=tmp)
        np.expm1(tmp, out=tmp)
        np.divide(num, tmp, out=out)

    def fill():
        out.fill(1.0)

    rows = [("respect_planck_wn_2d", best(respect)), ("numpy expm1 (prealloc)", best(numpy_planck)),
            ("fill (memory bound)", best(fill))]
    respect()
    try:
        import pyratbay
        from pyratbay.spectrum import blackbody_wn_2D
        pb_out = np.empty((nlayers, nwave))
        rows.insert(1, ("pyratbay %s blackbody_wn_2D" % pyratbay.__version__,
                        best(lambda: blackbody_wn_2D(wn, temp, pb_out))))
        print("max |respect/pyratbay - 1| = %.2e" % np.max(np.abs(out / pb_out - 1)))
    except ImportError as e:
        print("pyratbay unavailable:", e)
    resp = out.copy()
    numpy_planck()
    print("max |respect/numpy - 1| = %.2e" % np.max(np.abs(resp / out - 1)))
    t_resp = rows[0][1]
    print("Planck 2-D, %d layers x %d wavenumbers (%d elements)" % (nlayers, nwave, n))
    for name, t in rows:
        print("  %-32s %7.2f ns/el   %5.2fx respect" % (name, t / n * 1e9, t / t_resp))

    # E2: scipy vs respect
    from scipy import special
    rng = np.random.default_rng(20210519)
    x = 10 ** rng.uniform(-4, 2, 1_000_000)
    e_out = np.empty_like(x)
    t_r = best(lambda: lib.respect_expn_array(2, ptr(x), x.size, ptr(e_out)), 5)
    r = e_out.copy()
    t_s = best(lambda: special.expn(2, x, out=e_out), 5)
    print("E2 on %d points log-uniform in [1e-4, 1e2]" % x.size)
    print("  %-32s %7.2f ns/el   %5.2fx respect" % ("respect_expn_array", t_r / x.size * 1e9, 1.0))
    print("  %-32s %7.2f ns/el   %5.2fx respect" % ("scipy.special.expn", t_s / x.size * 1e9, t_s / t_r))
    print("  max |respect/scipy - 1| = %.2e" % np.max(np.abs(r / e_out - 1)))
    print("python", sys.version.split()[0], "numpy", np.__version__)


if __name__ == "__main__":
    main()
