"""Side-by-side timing of respect (through ctypes) and its peers (Pyrat Bay
2.1.2, numpy, scipy) on identical inputs, single thread, paper grid
(61 layers x 17,000 wavenumbers; the column of benches/emission.rs and
benches/peers/emission_peers.py).

Run (librespect.so from `cargo build --release -p respect-capi`):
  /tmp/pbvenv/bin/python benches/compare_peers.py [--lib PATH] [--repeat 3]
  python3 benches/compare_peers.py --venv DIR   # creates DIR with numpy, scipy,
                                                # pyratbay==2.1.2 and reruns in it
Each figure is the best of N calls; the table is measured --repeat times
(interleaved) and the medians are printed, with the ratio respect/peer.
The machine may be shared: read ratios, not absolute times.
"""
import argparse
import ctypes
import os
import pathlib
import statistics
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def make_venv(d):
    d = pathlib.Path(d)
    py = d / "bin" / "python"
    if not py.exists():
        subprocess.check_call([sys.executable, "-m", "venv", str(d)])
        subprocess.check_call([str(py), "-m", "pip", "install", "-q", "numpy", "scipy", "pyratbay==2.1.2"])
    return str(py)


ap = argparse.ArgumentParser()
ap.add_argument("--lib", default=os.environ.get("RESPECT_LIB", str(ROOT / "target/release/librespect.so")))
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("--venv", default=None)
args = ap.parse_args()
if args.venv:
    py = make_venv(args.venv)
    rest = [a for a in sys.argv[1:] if a != "--venv" and a != args.venv]
    sys.exit(subprocess.call([py, __file__] + rest))

import numpy as np  # noqa: E402
import scipy.special as ss  # noqa: E402
import pyratbay.atmosphere as pa  # noqa: E402
from pyratbay.lib import _blackbody as pbb  # noqa: E402
from pyratbay.lib import _trapezoid as ptr  # noqa: E402
from pyratbay.lib import cutils as cu  # noqa: E402

lib = ctypes.CDLL(args.lib)
PD = ctypes.POINTER(ctypes.c_double)
PI32 = ctypes.POINTER(ctypes.c_int32)
SZ, I32, D = ctypes.c_size_t, ctypes.c_int32, ctypes.c_double
for name, argt in (
    ("respect_planck_wn_2d", [PD, SZ, PD, SZ, PD]),
    ("respect_optical_depth", [PD, PD, SZ, SZ, SZ, D, PD, PI32]),
    ("respect_intensity", [PD, PD, SZ, SZ, PI32, SZ, PD, SZ, I32, PD]),
    ("respect_flux", [PD, PD, SZ, SZ, PI32, SZ, PD, PD, SZ, I32, PD]),
    ("respect_pyratbay_angles", [PD, PD]),
    ("respect_expn_array", [I32, PD, SZ, PD]),
    ("respect_tp_guillot", [PD, SZ, PD, PD, PD]),
):
    f = getattr(lib, name)
    f.restype = I32
    f.argtypes = argt

NL, NW, TAU_MAX = 61, 17000, 20.0
p = lambda a: a.ctypes.data_as(PD)
pi = lambda a: a.ctypes.data_as(PI32)


def inputs(nl, nw):
    rng = np.random.default_rng(12345)
    alt = 1e8 * (1.0 - np.arange(nl) / (nl - 1))
    ext = 10 ** (-4 * rng.random((nl, nw)) + 6 * np.arange(nl)[:, None] / nl - 8)
    wn = 1818.0 + np.arange(nw) * (10000.0 - 1818.0) / nw
    temp = 900.0 + 800.0 * (np.arange(nl) / nl) ** 2
    return ext, alt, wn, temp


def best(f, n):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return min(ts)


mu, w = np.zeros(5), np.zeros(5)
assert lib.respect_pyratbay_angles(p(mu), p(w)) == 0


class Column:
    """Buffers and the two implementations of the full column."""

    def __init__(self, nl, nw):
        self.nl, self.nw = nl, nw
        self.ext, self.alt, self.wn, self.temp = inputs(nl, nw)
        self.raypath = -cu.ediff(self.alt)
        self.bb = np.zeros((nl, nw))
        self.depth = np.zeros((nl, nw))
        self.ideep = np.tile(nl - 1, nw)
        self.tau = np.zeros((nl, nw))
        self.ideep32 = np.zeros(nw, np.int32)
        self.flux = np.zeros(nw)
        self.out = np.zeros((5, nw))

    def pb_planck(self):
        pbb.blackbody_wn_2D(self.wn, self.temp, self.bb)

    def pb_od(self):
        ptr.plane_parallel_optical_depth(self.depth, self.ideep, self.ext, self.raypath, TAU_MAX, 0, self.nl)

    def pb_intensity(self):
        return ptr.intensity(self.depth, self.ideep, self.bb, mu, 0)

    def pb_column(self):
        self.pb_planck()
        self.ideep[:] = self.nl - 1
        self.pb_od()
        return np.sum(self.pb_intensity() * w[:, None], axis=0)

    def rs_planck(self):
        assert lib.respect_planck_wn_2d(p(self.wn), self.nw, p(self.temp), self.nl, p(self.bb)) == 0

    def rs_od(self):
        assert lib.respect_optical_depth(p(self.ext), p(self.alt), self.nl, self.nw, 0, TAU_MAX, p(self.tau), pi(self.ideep32)) == 0

    def rs_intensity(self, scheme=0):
        assert lib.respect_intensity(p(self.tau), p(self.bb), self.nl, self.nw, pi(self.ideep32), 0, p(mu), 5, scheme, p(self.out)) == 0

    def rs_flux(self):
        assert lib.respect_flux(p(self.tau), p(self.bb), self.nl, self.nw, pi(self.ideep32), 0, p(mu), p(w), 5, 0, p(self.flux)) == 0

    def rs_column(self):
        self.rs_planck()
        self.rs_od()
        self.rs_flux()
        return self.flux


def numpy_planck(wn, temp, out, tmp):
    # 2 h c^2 wn^3 / expm1(c2 wn / T) with preallocated buffers (CODATA 2018)
    c1, c2 = 1.1910429723971884e-05, 1.4387768775039337
    np.multiply.outer(c2 / temp, wn, out=tmp)
    np.expm1(tmp, out=tmp)
    np.divide(c1 * wn**3, tmp, out=out)


c = Column(NL, NW)
# same answers first
c.pb_column()
c.rs_column()
assert np.array_equal(c.ideep32, c.ideep)
ref_col = c.pb_column()
rs_col = c.rs_column()
col_err = np.max(np.abs(rs_col / ref_col - 1))
ref_i = c.pb_intensity()
c.rs_intensity(0)
int_err = np.max(np.abs(c.out / ref_i - 1))
intervals = int(np.sum(c.ideep32))
nel = NL * NW
tmp = np.zeros((NL, NW))
npbb = np.zeros((NL, NW))
numpy_planck(c.wn, c.temp, npbb, tmp)
c.rs_planck()
bb_err = np.max(np.abs(npbb / c.bb - 1))
ex = 10 ** (6 * np.random.default_rng(7).random(NW) - 4)
e_out = np.zeros(NW)
e2_err = None

P = np.logspace(-8, 2, 61)
GUILLOT = np.array([-4.8, -0.6, 0.0, 0.3, 1200.0, 100.0])
guillot = pa.tmodels.Guillot(P)
tg = np.zeros(61)
assert lib.respect_tp_guillot(p(P), 61, p(GUILLOT), None, p(tg)) == 0
g_err = np.max(np.abs(tg / guillot(GUILLOT) - 1))


# pointers made once: the ctypes conversion (~1 us each) would dominate a
# 1 us kernel; what remains is the ctypes call itself (~0.3-0.5 us)
_pP, _pG, _pT = p(P), p(GUILLOT), p(tg)


def guillot_rs():
    f = lib.respect_tp_guillot
    for _ in range(1000):
        f(_pP, 61, _pG, None, _pT)


def guillot_pb():
    for _ in range(1000):
        guillot(GUILLOT)


def e2_rs():
    assert lib.respect_expn_array(2, p(ex), NW, p(e_out)) == 0


rows = {}  # name -> list of (respect, peer) per repeat
for rep in range(args.repeat):
    N = 7
    m = {}
    m["Planck 2-D, ns/element"] = (best(c.rs_planck, N) / nel * 1e9, best(c.pb_planck, N) / nel * 1e9, "Pyrat Bay blackbody_wn_2D")
    m["Planck 2-D vs numpy expm1"] = (m["Planck 2-D, ns/element"][0], best(lambda: numpy_planck(c.wn, c.temp, npbb, tmp), N) / nel * 1e9, "numpy (preallocated)")
    m["plain fill of the B buffer, ns/element"] = (best(lambda: c.bb.fill(1.0), N) / nel * 1e9, None, "numpy fill")
    m["optical depth, ms"] = (best(c.rs_od, N) * 1e3, best(c.pb_od, N) * 1e3, "Pyrat Bay")
    per = 1e9 / (intervals * 5)
    m["intensity TRAPEZOID 5 mu, ns/(interval x mu)"] = (best(lambda: c.rs_intensity(0), N) * per, best(c.pb_intensity, N) * per, "Pyrat Bay")
    m["intensity LINEAR 5 mu, ns/(interval x mu)"] = (best(lambda: c.rs_intensity(1), N) * per, None, "")
    m["E2 array (17,000 x in 1e-4..100), ns/value"] = (best(e2_rs, N) / NW * 1e9, best(lambda: ss.expn(2, ex, out=e_out), N) / NW * 1e9, "scipy.special.expn")
    m["Guillot 61 layers, us"] = (best(guillot_rs, 3) * 1e3, best(guillot_pb, 3) * 1e3, "Pyrat Bay tmodels.Guillot")
    m["full column (Planck+tau+I+flux), ms"] = (best(c.rs_column, N) * 1e3, best(c.pb_column, N) * 1e3, "Pyrat Bay calls")
    for k, v in m.items():
        rows.setdefault(k, []).append(v)

print(f"respect vs peers: grid {NL} x {NW}, {intervals} used layer-intervals per mu, 5 mu; "
      f"median of {args.repeat} repeats of best-of-N; {time.strftime('%Y-%m-%d %H:%M %Z')}")
print(f"agreement: column flux {col_err:.1e}, TRAPEZOID {int_err:.1e}, Planck vs numpy {bb_err:.1e}, Guillot {g_err:.1e} (max rel)")
print(f"| quantity | respect | peer | peer value | respect/peer |")
print(f"| --- | ---: | --- | ---: | ---: |")
for k, vs in rows.items():
    r = statistics.median(v[0] for v in vs)
    peer = vs[0][2]
    if vs[0][1] is None:
        print(f"| {k} | {r:.3g} | {peer} | | |")
    else:
        q = statistics.median(v[1] for v in vs)
        print(f"| {k} | {r:.3g} | {peer} | {q:.3g} | {r / q:.3f} |")

# scaling of the full column (respect; Pyrat Bay alongside)
print()
print("| column | respect ms | Pyrat Bay ms | respect ns per layer x wn | PB/respect |")
print("| --- | ---: | ---: | ---: | ---: |")
for nl, nw in [(61, 1000), (61, 3000), (61, 10000), (61, 30000), (61, 100000), (20, 17000), (50, 17000), (100, 17000), (200, 17000)]:
    cc = Column(nl, nw)
    n = 5 if nl * nw < 2e6 else 3
    tr = statistics.median(best(cc.rs_column, n) for _ in range(args.repeat))
    tp = statistics.median(best(cc.pb_column, n) for _ in range(args.repeat))
    print(f"| {nl} x {nw} | {tr * 1e3:.3g} | {tp * 1e3:.3g} | {tr / (nl * nw) * 1e9:.3g} | {tp / tr:.2f} |")
