"""The bad-input matrix: every entry point of include/respect.h, called with
every pointer NULL in turn, every length zero, NaN/+inf/-inf in every double
input (array element and scalar), misaligned pointers, outputs overlapping
inputs, a sweep of awkward finite values (negative, zero, subnormal, huge),
and the documented domain / mismatched-length cases of each kernel.

Every call checks the exact status (a sweep value only has to give a known
status that is not RESPECT_ERR_PANIC), that canary-filled outputs (and
in-place buffers) are unchanged on every error, that inputs are never
modified, and that outputs are finite on success.

One spec per entry point in SPECS: a valid baseline call plus the exceptions
to the default expectations. The argument types come from
python/respect/_api.py (generated from the header); a header function without
a spec fails test_every_entry_point_has_a_spec. Adding an entry point = one
SPECS entry. Standard library only.
"""
import ctypes
import importlib.util
import math
import os
import unittest

from respect_ctypes import (ERR_BAD_LENGTH, ERR_BAD_OPTION, ERR_DOMAIN,
                            ERR_MISALIGNED, ERR_NON_FINITE, ERR_NOT_MONOTONIC,
                            ERR_NOT_PSD, ERR_NULL_POINTER, ERR_NULLSPACE,
                            ERR_OVERLAP, ERR_PANIC, ERR_SINGULAR, OK, ROOT, lib)

_spec = importlib.util.spec_from_file_location("respect_api", ROOT / "python" / "respect" / "_api.py")
_api = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_api)
API = _api.API
STATUSES = set(range(0, 13))
TRACE = os.environ.get("RESPECT_MATRIX_TRACE") == "1"

CANARY = 1234.5678
ICANARY = -777
ZCANARY = 777777
NAN, INF = math.nan, math.inf
NOT_LENGTH = {"seed"}  # uint64_t is c_ulong like size_t
SWEEP = [-1.0, 0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1e308, -1e308]


def canary_of(ctype):
    return {ctypes.c_double: CANARY, ctypes.c_int32: ICANARY}.get(ctype, ZCANARY)


# --- argument kinds -------------------------------------------------------
class Arg:
    """A pointer argument: `kind` in 'in', 'out', 'inout'; `ctype` the element."""

    def __init__(self, kind, values, ctype=ctypes.c_double):
        self.kind, self.values, self.ctype = kind, list(values), ctype

    def fresh(self, pad=0):
        vals = list(self.values)
        if self.kind == "out":
            vals = [canary_of(self.ctype)] * len(vals)
        vals += [vals[-1] if vals else 0] * pad
        return (self.ctype * len(vals))(*vals)

    @property
    def initial(self):
        if self.kind == "out":
            return [canary_of(self.ctype)] * len(self.values)
        return list(self.values)


def I(v):  # noqa: E743 (input doubles)
    return Arg("in", v)


def O(n):  # noqa: E743 (output doubles)
    return Arg("out", [0.0] * n)


def IO(v):  # in-place doubles
    return Arg("inout", v)


def II(v):  # input int32
    return Arg("in", v, ctypes.c_int32)


def OI(n):  # output int32
    return Arg("out", [0] * n, ctypes.c_int32)


def IOI(v):  # in-place int32
    return Arg("inout", v, ctypes.c_int32)


def OZ(n):  # output size_t
    return Arg("out", [0] * n, ctypes.c_size_t)


def spec(args, optional=(), zero=None, nonfinite=None, cases=(), sweep=True, finite=True,
         work=("nlat", "nlon", "ndraw", "order", "max_order")):
    """`args`: the baseline call (name -> Arg or scalar, in header order).
    `optional`: pointers that may be NULL (baseline status then OK) or a dict
    name -> status. `zero`: size_t arguments whose 0 is not BAD_LENGTH ->
    expected status (None = not tested). `nonfinite`: name -> status (or dict
    value -> status) where NaN/inf is not NON_FINITE. `cases`: (label,
    {name: value}, status) for domain, option and mismatched-length cases.
    `finite`: outputs must be finite on success. `work`: size_t arguments
    that count work, not buffer elements (not swept to huge values)."""
    if not isinstance(optional, dict):
        optional = {k: OK for k in optional}
    return dict(args=args, optional=optional, zero=zero or {}, nonfinite=nonfinite or {},
                cases=list(cases), sweep=sweep, finite=finite, work=set(work))


# --- baselines -------------------------------------------------------------
P5 = [1e-4, 1e-3, 1e-2, 1e-1, 1.0]
GUILLOT = [-2.0, -1.0, 0.5, 0.3, 1200.0, 100.0]
MADHU = [-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0]
NL, NW = 4, 2
TAU = [0, 0, 1, 2, 2, 4, 3, 6]
BB = [5.0] * (NL * NW)
PRESS4 = [0.01, 0.1, 1.0, 10.0]
COEF2 = [1.0, 0.2, -0.1, 0.05, 0.03]
COEF1 = [1.0, 0.1, 0.0]
COV1 = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
XI15 = [2 * math.pi * ((i + 1) / 16 - 0.5) for i in range(15)]
Y15 = [1 + 0.3 * math.cos(x) - 0.1 * math.sin(2 * x) for x in XI15]
PH15 = [(i + 1) / 16 for i in range(15)]
FLUX15 = [(1 + 0.1 * j) * (4e-4 + 2.5e-4 * math.cos(x) + 6e-5 * math.cos(2 * x)) for x in XI15 for j in range(2)]
S14P, S14S = [4e-4, 2e-4, 0.0], [1e-5, 1e-5, 3.0]
S17P, S17S = [2.3e-3, 1.9e-3, -0.02, 2.0e-4, 0.01], [4e-5, 5e-5, 0.002, 3e-5, 0.004]
PERIOD = 0.813475


TAU4 = TAU * 4
_sl = lib.respect_disk_flux_scratch_len
_sl.restype, _sl.argtypes = API["respect_disk_flux_scratch_len"][:2]
DISK_SCRATCH, DISK_SCRATCH3 = _sl(8, 16, 4, NW, 2, 0), _sl(8, 16, 4, NW, 2, 3)


def column(extra_args):
    """The emission column arguments common to intensity/flux kernels."""
    a = dict(tau=I(TAU), bbody=I(BB), nlayers=NL, nwave=NW, ideep=II([3, 3]), itop=0)
    a.update(extra_args)
    return a


COLUMN_CASES = [
    ("itop = nlayers", {"itop": NL}, ERR_DOMAIN),
    ("ideep out of range", {"ideep": II([4, 1])}, ERR_DOMAIN),
    ("ideep above itop", {"ideep": II([0, 1]), "itop": 1}, ERR_DOMAIN),
    ("tau not monotonic", {"tau": I([0, 0, 1, 2, 0.5, 4, 3, 6])}, ERR_NOT_MONOTONIC),
    ("negative tau", {"tau": I([-1, 0, 1, 2, 2, 4, 3, 6])}, ERR_DOMAIN),
    ("nwave * nlayers overflows", {"nwave": 2**63}, ERR_BAD_LENGTH),
]
MU_CASES = [
    ("mu = 0", {"mu": I([1.0, 0.0])}, ERR_DOMAIN),
    ("mu > 1", {"mu": I([1.0, 1.01])}, ERR_DOMAIN),
    ("scheme unknown", {"scheme": 5}, ERR_BAD_OPTION),
    ("scheme negative", {"scheme": -1}, ERR_BAD_OPTION),
]
MC_OUT = dict(percentiles=I([50.0]), npct=1, scratch=O(100), nscratch=100, mean=O(2), stddev=O(2), pct=O(2))
MC_CASES = [
    ("scratch too small", {"nscratch": 99}, ERR_BAD_LENGTH),
    ("percentile > 100", {"percentiles": I([101.0])}, ERR_DOMAIN),
    ("percentile < 0", {"percentiles": I([-1.0])}, ERR_DOMAIN),
    ("no percentiles: NULLs allowed", {"npct": 0, "percentiles": None, "scratch": None, "nscratch": 0, "pct": None}, OK),
    ("ndraw * nlon overflows", {"ndraw": 2**62}, ERR_BAD_LENGTH),
]

SPECS = {
    # --- core (scalar returns: see TestScalars) ---
    "respect_status_message": None,
    "respect_version": None,
    "respect_planck_wn": None,
    "respect_planck_wn_dt": None,
    "respect_planck_wl": None,
    "respect_expn": None,
    # --- atmosphere ---
    "respect_tp_guillot": spec(
        dict(pressure=I(P5), nlayers=5, params=I(GUILLOT), gravity=I([980.0] * 5), temp_out=O(5)),
        optional=["gravity"],
        cases=[("pressure decreasing", {"pressure": I(P5[::-1])}, ERR_NOT_MONOTONIC),
               ("pressure negative", {"pressure": I([-1.0] + P5[1:])}, ERR_DOMAIN),
               ("gravity zero", {"gravity": I([0.0] * 5)}, ERR_DOMAIN)]),
    "respect_tp_guillot_jacobian": spec(
        dict(pressure=I(P5), nlayers=5, params=I(GUILLOT), gravity=I([980.0] * 5), temp_out=O(5), jac=O(30)),
        optional=["gravity", "temp_out"],
        cases=[("T_irr = T_int = 0", {"params": I(GUILLOT[:4] + [0.0, 0.0])}, ERR_DOMAIN),
               ("pressure decreasing", {"pressure": I(P5[::-1])}, ERR_NOT_MONOTONIC)]),
    "respect_tp_madhu": spec(
        dict(pressure=I(P5), nlayers=5, params=I(MADHU), smooth=1, temp_out=O(5)),
        cases=[("smooth unknown", {"smooth": 2}, ERR_BAD_OPTION),
               ("smooth negative", {"smooth": -1}, ERR_BAD_OPTION),
               ("p1 > p3", {"params": I([1.0, -4.0, 0.5, 1.0, 0.5, 1000.0])}, ERR_DOMAIN),
               ("smoothing with one layer", {"nlayers": 1}, ERR_BAD_LENGTH),
               ("raw with one layer", {"nlayers": 1, "smooth": 0}, OK),
               ("pressure decreasing", {"pressure": I(P5[::-1])}, ERR_NOT_MONOTONIC),
               ("smoothing radius too large", {"pressure": I([1.0, 1.0001, 1.0002, 1.0003, 1.0004])}, ERR_BAD_LENGTH)]),
    "respect_tp_madhu_jacobian": spec(
        dict(pressure=I(P5), nlayers=5, params=I(MADHU), smooth=1, temp_out=O(5), jac=O(30)),
        optional=["temp_out"],
        cases=[("smooth unknown", {"smooth": 2}, ERR_BAD_OPTION),
               ("p1 > p3", {"params": I([1.0, -4.0, 0.5, 1.0, 0.5, 1000.0])}, ERR_DOMAIN)]),
    "respect_tp_isothermal": spec(
        dict(pressure=I(P5), nlayers=5, params=I([1500.0]), temp_out=O(5)),
        cases=[("T = 0", {"params": I([0.0])}, ERR_DOMAIN), ("T < 0", {"params": I([-1.0])}, ERR_DOMAIN),
               ("pressure decreasing", {"pressure": I(P5[::-1])}, ERR_NOT_MONOTONIC)]),
    "respect_tp_isothermal_jacobian": spec(
        dict(pressure=I(P5), nlayers=5, params=I([1500.0]), temp_out=O(5), jac=O(5)),
        optional=["temp_out"],
        cases=[("T = 0", {"params": I([0.0])}, ERR_DOMAIN)]),
    # --- disk ---
    "respect_disk_weights": spec(
        dict(nlat=8, nlon=16, nslice=4, nodes=I([0.2, 0.5, 0.9]), nnode=3, phase=I([0.3, 0.6]), nphase=2, out=O(24)),
        cases=[("nslice does not divide nlon", {"nslice": 3, "out": O(18)}, ERR_BAD_LENGTH),
               ("phase >= 1", {"phase": I([0.3, 1.0])}, ERR_DOMAIN),
               ("phase < 0", {"phase": I([-0.1, 0.3])}, ERR_DOMAIN),
               ("node 0", {"nodes": I([0.0, 0.5, 0.9])}, ERR_DOMAIN),
               ("node > 1", {"nodes": I([0.2, 0.5, 1.1])}, ERR_DOMAIN),
               ("duplicate nodes", {"nodes": I([0.5, 0.5, 0.9])}, ERR_DOMAIN),
               ("nnode > 64", {"nnode": 65, "nodes": I([(i + 1) / 66 for i in range(65)]), "out": O(2 * 4 * 65)}, ERR_BAD_LENGTH),
               ("nphase * nslice overflows", {"nphase": 2**62}, ERR_BAD_LENGTH)]),
    "respect_disk_flux_nodes": spec(
        dict(nlat=8, nlon=16, nslice=4, nodes=I([0.2, 0.5, 0.9]), nnode=3, inodes=I([1.0 + 0.01 * i for i in range(24)]),
             nwave=2, phase=I([0.3, 0.6]), nphase=2, out=O(4)),
        cases=[("nslice does not divide nlon", {"nslice": 3}, ERR_BAD_LENGTH),
               ("nwave overflows", {"nwave": 2**64 - 1}, ERR_BAD_LENGTH),
               ("phase >= 1", {"phase": I([0.3, 1.5])}, ERR_DOMAIN),
               ("duplicate nodes", {"nodes": I([0.5, 0.5, 0.9])}, ERR_DOMAIN)]),
    "respect_disk_flux_scratch_len": None,
    "respect_disk_flux": spec(
        dict(nlat=8, nlon=16, nslice=4, tau=I(TAU4), bbody=I([5.0 + 0.1 * i for i in range(32)]), nlayers=NL, nwave=NW,
             ideep=II([3] * 8), itop=0, scheme=1, nnode=0, phase=I([0.3, 0.6]), nphase=2, scratch=O(DISK_SCRATCH),
             nscratch=DISK_SCRATCH, out=O(4)),
        optional=["ideep"], zero={"itop": OK, "nnode": OK},
        cases=[("Gauss nodes", {"nnode": 3, "scratch": O(DISK_SCRATCH3), "nscratch": DISK_SCRATCH3}, OK),
               ("Gauss nodes, 65", {"nnode": 65, "scratch": O(DISK_SCRATCH3), "nscratch": DISK_SCRATCH3}, ERR_DOMAIN),
               ("nslice does not divide nlon", {"nslice": 3}, ERR_BAD_LENGTH),
               ("scratch too small", {"nscratch": DISK_SCRATCH - 1}, ERR_BAD_LENGTH),
               ("phase >= 1", {"phase": I([0.3, 1.0])}, ERR_DOMAIN),
               ("scheme unknown", {"scheme": 2}, ERR_BAD_OPTION),
               ("itop = nlayers", {"itop": NL}, ERR_DOMAIN),
               ("tau not monotonic", {"tau": I([0, 0, 1, 2, 0.5, 4, 3, 6] * 4)}, ERR_NOT_MONOTONIC)]),
    # --- emission ---
    "respect_optical_depth": spec(
        dict(extinction=I([1, 2] * NL), altitude=I([3, 2, 1, 0]), nlayers=NL, nwave=NW, itop=0, tau_max=2.0,
             tau=O(NL * NW), ideep=OI(NW)),
        zero={"itop": OK},
        nonfinite={"tau_max": {INF: OK, -INF: ERR_DOMAIN}},
        cases=[("itop = nlayers", {"itop": NL}, ERR_DOMAIN),
               ("altitude not decreasing", {"altitude": I([3, 3, 1, 0])}, ERR_NOT_MONOTONIC),
               ("negative extinction", {"extinction": I([-1, 2] + [1, 2] * (NL - 1))}, ERR_DOMAIN),
               ("nwave * nlayers overflows", {"nwave": 2**63}, ERR_BAD_LENGTH)]),
    "respect_optical_depth_pressure": spec(
        dict(kappa=I([1, 2] * NL), pressure=I(PRESS4), nlayers=NL, nwave=NW, gravity=I([980.0]), ngravity=1, itop=0,
             tau_max=INF, tau=O(NL * NW), ideep=OI(NW)),
        zero={"itop": OK},
        nonfinite={"tau_max": {INF: OK, -INF: ERR_DOMAIN}},
        cases=[("ngravity neither 1 nor nlayers", {"ngravity": 3, "gravity": I([980.0] * 3)}, ERR_BAD_LENGTH),
               ("ngravity = nlayers", {"ngravity": NL, "gravity": I([980.0] * NL)}, OK),
               ("gravity zero", {"gravity": I([0.0])}, ERR_DOMAIN),
               ("pressure decreasing", {"pressure": I(PRESS4[::-1])}, ERR_NOT_MONOTONIC),
               ("itop = nlayers", {"itop": NL}, ERR_DOMAIN)]),
    "respect_intensity": spec(
        column(dict(mu=I([1.0, 0.5]), nmu=2, scheme=1, out=O(2 * NW))),
        optional=["ideep"], zero={"itop": OK}, cases=COLUMN_CASES + MU_CASES),
    "respect_flux": spec(
        column(dict(mu=I([1.0, 0.5]), weights=I([1.5, 1.6]), nmu=2, scheme=0, out=O(NW))),
        optional=["ideep"], zero={"itop": OK}, cases=COLUMN_CASES + MU_CASES),
    "respect_flux_gauss": spec(
        column(dict(order=4, scheme=1, out=O(NW))),
        optional=["ideep"], zero={"itop": OK, "order": ERR_DOMAIN},
        cases=COLUMN_CASES + [("order > 64", {"order": 65}, ERR_DOMAIN), ("scheme unknown", {"scheme": 2}, ERR_BAD_OPTION)]),
    "respect_flux_e3": spec(
        column(dict(out=O(NW))), optional=["ideep"], zero={"itop": OK}, cases=COLUMN_CASES),
    "respect_gauss_legendre_mu": spec(
        dict(order=4, mu=O(4), weights=O(4)), zero={"order": ERR_DOMAIN},
        cases=[("order > 64", {"order": 65, "mu": O(65), "weights": O(65)}, ERR_DOMAIN)]),
    "respect_pyratbay_angles": spec(dict(mu=O(5), weights=O(5))),
    "respect_cloud_deck": spec(
        dict(pressure=I(PRESS4), nlayers=NL, nwave=NW, p_cloud=0.55, tau=IO(TAU), bbody=IO(BB), ideep=IOI([3, 3]),
             icloud=OI(1)),
        cases=[("cloud above the top", {"p_cloud": 1e-3}, ERR_DOMAIN),
               ("pressure decreasing", {"pressure": I(PRESS4[::-1])}, ERR_NOT_MONOTONIC)]),
    "respect_intensity_jacobian": spec(
        column(dict(mu=I([1.0, 0.5]), nmu=2, scheme=1, dbdt=I([0.1] * (NL * NW)), out=O(2 * NL * NW))),
        optional=["ideep", "dbdt"], zero={"itop": OK}, cases=COLUMN_CASES + MU_CASES),
    "respect_flux_jacobian": spec(
        column(dict(mu=I([1.0, 0.5]), weights=I([1.5, 1.6]), nmu=2, scheme=1, dbdt=I([0.1] * (NL * NW)),
                    out=O(NL * NW))),
        optional=["ideep", "dbdt"], zero={"itop": OK}, cases=COLUMN_CASES + MU_CASES),
    # --- fourier ---
    "respect_phase_curve": spec(
        dict(coef=I(COEF2), order=2, xi=I([0.0, 1.0, 2.0]), n=3, out=O(3)), zero={"order": OK}),
    "respect_longitude_map": spec(
        dict(coef=I(COEF2), order=2, phi=I([0.0, 1.0, 2.0]), n=3, out=O(3)), zero={"order": OK},
        cases=[("odd harmonic k = 3", {"coef": I([1, 0, 0, 0, 0, 0.1, 0]), "order": 3}, ERR_NULLSPACE)]),
    "respect_map_sigma": spec(
        dict(cov=I(COV1), order=1, phi=I([0.0, 1.0]), n=2, out=O(2)), zero={"order": OK},
        cases=[("not PSD", {"cov": I([1, 2, 0, 2, 1, 0, 0, 0, 1])}, ERR_NOT_PSD),
               ("not symmetric", {"cov": I([1, 0.5, 0, 0, 1, 0, 0, 0, 1])}, ERR_NOT_PSD),
               ("order > 4", {"order": 5, "cov": I([0.0] * 121)}, ERR_BAD_LENGTH)]),
    "respect_map_sigma_diag": spec(
        dict(sigma=I([1e-2] * 3), order=1, phi=I([0.0, 1.0]), n=2, out=O(2)), zero={"order": OK},
        cases=[("negative sigma", {"sigma": I([-1e-2] * 3)}, ERR_DOMAIN)]),
    "respect_map_difference": spec(
        dict(coef=I(COEF1), cov=I(COV1), order=1, phi=I([0.0, 1.0]), n=2, delta=O(2), sigma_delta=O(2),
             sigma_big_delta=O(2)),
        zero={"order": None},
        cases=[("not PSD", {"cov": I([1, 2, 0, 2, 1, 0, 0, 0, 1])}, ERR_NOT_PSD)]),
    "respect_fourier_fit": spec(
        dict(xi=I(XI15), y=I(Y15), sigma=I([0.01] * 15), n=15, order=2, coef=O(5), cov=O(25), chi2=O(1)),
        optional=["cov", "chi2"], zero={"order": None},
        cases=[("n < 1 + 2N", {"n": 4}, ERR_BAD_LENGTH), ("order > 4", {"order": 5, "coef": O(11), "cov": O(121)}, ERR_BAD_LENGTH),
               ("sigma = 0", {"sigma": I([0.0] * 15)}, ERR_DOMAIN), ("degenerate phases", {"xi": I([0.5] * 15)}, ERR_SINGULAR)]),
    "respect_select_order": spec(
        dict(xi=I(XI15), y=I(Y15), sigma=I([0.01] * 15), n=15, max_order=3, criterion=0, best_order=OZ(1), bic=O(1),
             aic=O(1)),
        optional=["bic", "aic"],
        cases=[("criterion unknown", {"criterion": 7}, ERR_BAD_OPTION), ("AIC", {"criterion": 1}, OK),
               ("max_order > 4", {"max_order": 5}, ERR_BAD_LENGTH), ("sigma = 0", {"sigma": I([0.0] * 15)}, ERR_DOMAIN)]),
    "respect_stevenson2014_to_fourier": spec(
        dict(params=I(S14P), sigma=I(S14S), period=PERIOD, coef=O(3), cov=O(9)),
        cases=[("period < 0", {"period": -1.0}, ERR_DOMAIN), ("period = 0", {"period": 0.0}, ERR_DOMAIN)]),
    "respect_stevenson2017_to_fourier": spec(
        dict(params=I(S17P), sigma=I(S17S), period=PERIOD, t_e=0.0, coef=O(5), cov=O(25)),
        cases=[("period < 0", {"period": -1.0}, ERR_DOMAIN), ("period = 0", {"period": 0.0}, ERR_DOMAIN)]),
    "respect_resolve_spectra": spec(
        dict(phase=I(PH15), nphase=15, flux=I(FLUX15), flux_err=I([5e-5] * 30), nwave=2, order=2,
             out_phase=I([0.5, 0.0]), nout=2, resolved=O(4), resolved_err=O(4)),
        zero={"order": None},
        cases=[("nphase < 1 + 2N", {"nphase": 4}, ERR_BAD_LENGTH), ("order 3 (nullspace)", {"order": 3}, ERR_NULLSPACE),
               ("negative error", {"flux_err": I([5e-5] * 29 + [-1.0])}, ERR_DOMAIN),
               ("degenerate phases", {"phase": I([0.2] * 15)}, ERR_SINGULAR),
               ("nwave * nphase overflows", {"nwave": 2**62}, ERR_BAD_LENGTH)]),
    "respect_map_minimum": spec(dict(coef=I(COEF2), order=2, phi_min=O(1), j_min=O(1)), zero={"order": None},
                                cases=[("order > 4", {"order": 5, "coef": I([1.0] + [0.0] * 10)}, ERR_BAD_LENGTH),
                                       # regression: used to loop ~forever (bounds overflowed to inf)
                                       ("map coefficients overflow", {"coef": I([1e308] * 5)}, ERR_DOMAIN),
                                       ("bounds overflow, map finite", {"coef": I([1e306] * 5)}, OK)]),
    "respect_montecarlo_map": spec(
        dict(coef=I(COEF1), cov=I(COV1), nwave=1, order=1, phi=I([0.0, 1.0]), nlon=2, ndraw=50, seed=7, **MC_OUT),
        zero={"order": None, "npct": None, "ndraw": None},
        cases=MC_CASES + [("not PSD", {"cov": I([1, 2, 0, 2, 1, 0, 0, 0, 1])}, ERR_NOT_PSD)]),
    "respect_nonnegative_fraction": spec(
        dict(coef=I(COEF1), cov=I(COV1), nwave=1, order=1, ndraw=50, seed=7, out=O(1)),
        zero={"order": None, "ndraw": None},
        cases=[("not PSD", {"cov": I([1, 2, 0, 2, 1, 0, 0, 0, 1])}, ERR_NOT_PSD)]),
    "respect_montecarlo_map_stevenson2017": spec(
        dict(params=I(S17P), sigma=I(S17S), nwave=1, period=PERIOD, t_e=0.0, phi=I([0.0, 1.0]), nlon=2, ndraw=50, seed=3,
             **MC_OUT),
        zero={"npct": None, "ndraw": None},
        cases=MC_CASES + [("period < 0", {"period": -1.0}, ERR_DOMAIN), ("negative sigma", {"sigma": I([-1.0] * 5)}, ERR_DOMAIN)]),
    "respect_montecarlo_map_stevenson2014": spec(
        dict(params=I(S14P), sigma=I(S14S), nwave=1, period=PERIOD, phi=I([0.0, 1.0]), nlon=2, ndraw=50, seed=3, **MC_OUT),
        zero={"npct": None, "ndraw": None},
        cases=MC_CASES + [("period < 0", {"period": -1.0}, ERR_DOMAIN), ("negative sigma", {"sigma": I([-1.0] * 3)}, ERR_DOMAIN)]),
    # --- special / radiation ---
    "respect_planck_wn_2d": spec(
        dict(wn=I([1000.0, 2000.0]), nwave=2, temp=I([1000.0, 1500.0, 2000.0]), nlayers=3, out=O(6)),
        cases=[("temp = 0", {"temp": I([0.0, 1500.0, 2000.0])}, ERR_DOMAIN),
               ("wn < 0", {"wn": I([-1.0, 2000.0])}, ERR_DOMAIN),
               ("nwave * nlayers overflows", {"nwave": 2**63}, ERR_BAD_LENGTH)]),
    "respect_planck_wn_dt_2d": spec(
        dict(wn=I([1000.0, 2000.0]), nwave=2, temp=I([1000.0, 1500.0, 2000.0]), nlayers=3, out=O(6)),
        cases=[("temp = 0", {"temp": I([0.0, 1500.0, 2000.0])}, ERR_DOMAIN),
               ("wn < 0", {"wn": I([-1.0, 2000.0])}, ERR_DOMAIN), ("wn = 0", {"wn": I([0.0, 2000.0])}, OK),
               ("nwave * nlayers overflows", {"nwave": 2**63}, ERR_BAD_LENGTH)]),
    "respect_planck_wl_2d": spec(
        dict(wl_um=I([1.0, 10.0]), nwave=2, temp=I([1000.0, 1500.0, 2000.0]), nlayers=3, out=O(6)),
        cases=[("temp = 0", {"temp": I([0.0, 1500.0, 2000.0])}, ERR_DOMAIN),
               ("wl = 0", {"wl_um": I([0.0, 10.0])}, ERR_DOMAIN), ("wl < 0", {"wl_um": I([-1.0, 10.0])}, ERR_DOMAIN),
               ("nwave * nlayers overflows", {"nwave": 2**63}, ERR_BAD_LENGTH)]),
    # NaN x -> NON_FINITE, n < 0 or x < 0 -> DOMAIN; E_n(+inf) = 0 and
    # E_1(0) = +inf are values
    "respect_expn_array": spec(
        dict(n=1, x=I([0.5, 1.0, 2.0]), len=3, out=O(3)),
        nonfinite={"x": {INF: OK, -INF: ERR_DOMAIN}}, finite=False,
        cases=[("n < 0", {"n": -1}, ERR_DOMAIN), ("x < 0", {"x": I([0.5, -1.0, 2.0])}, ERR_DOMAIN),
               ("E_1(0) is infinite", {"x": I([0.0, 1.0, 2.0])}, OK), ("E_2(0) = 1", {"n": 2, "x": I([0.0, 1.0, 2.0])}, OK)]),
}

# --- the engine ------------------------------------------------------------
_P = ctypes.POINTER


def is_ptr(t):
    return t is not None and hasattr(t, "_type_") and isinstance(t, type(_P(ctypes.c_double)))


class Call:
    """One call: builds fresh buffers from a spec's args (with overrides),
    runs it, and checks the buffers afterwards."""

    def __init__(self, name, sp, overrides=None, raw=None):
        self.name, self.sp = name, sp
        self.restype, self.argtypes, self.argnames = API[name]
        self.values = dict(sp["args"])
        self.values.update(overrides or {})
        self.raw = raw or {}  # name -> (ctypes pointer object, Arg kind) given as is
        self.buffers = {}

    def run(self):
        f = getattr(lib, self.name)
        f.restype, f.argtypes = self.restype, None
        call = []
        for name, t in zip(self.argnames, self.argtypes):
            if name in self.raw:
                call.append(self.raw[name])
                continue
            v = self.values[name]
            if isinstance(v, Arg):
                buf = v.fresh()
                self.buffers[name] = (v, buf)
                call.append(ctypes.cast(buf, t))
            elif v is None:
                call.append(t())
            else:
                call.append(t(v))
        self.status = f(*call)
        return self.status

    def check(self, test, want, label, finite=True):
        st = self.status
        ctx = f"{self.name} [{label}]"
        if want == "any":
            test.assertIn(st, STATUSES - {ERR_PANIC}, f"{ctx}: status {st}")
        else:
            test.assertEqual(st, want, f"{ctx}: status {st}, want {want}")
        for name, (arg, buf) in self.buffers.items():
            got = list(buf)
            if arg.kind == "in":
                test.assertTrue(same(got, arg.values), f"{ctx}: input {name} modified")
            elif st != OK:
                test.assertTrue(same(got, arg.initial), f"{ctx}: {name} written on error {st}")
            elif finite and self.sp["finite"] and arg.ctype is ctypes.c_double and arg.kind == "out":
                test.assertTrue(all(math.isfinite(x) for x in got), f"{ctx}: non-finite output {name} on success")


def same(a, b):
    return all((x == y) or (x != x and y != y) for x, y in zip(a, b)) and len(a) == len(b)


def pointer_args(name, sp):
    _, types, names = API[name]
    return [(n, t) for n, t in zip(names, types) if is_ptr(t) and isinstance(sp["args"].get(n), Arg)]


def misaligned(arg, t):
    """A pointer of type t, one byte past an aligned buffer holding arg's
    initial values (the kernel must refuse it before reading)."""
    size = ctypes.sizeof(arg.ctype) * max(1, len(arg.values))
    raw = (ctypes.c_char * (size + 16))()
    addr = ctypes.addressof(raw) + 1
    src = arg.fresh()
    ctypes.memmove(addr, src, size)
    return raw, ctypes.cast(ctypes.c_void_p(addr), t)


class TestMatrix(unittest.TestCase):
    def test_every_entry_point_has_a_spec(self):
        self.assertEqual(sorted(set(API) - set(SPECS)), [], "entry points of the header without a matrix spec")
        self.assertEqual(sorted(set(SPECS) - set(API)), [], "specs for functions not in the header")
        for name, sp in SPECS.items():
            if sp is not None:
                self.assertEqual(list(sp["args"]), list(API[name][2]), f"{name}: spec args out of header order")

    def test_c_matrix_is_generated_from_these_specs(self):
        spec = importlib.util.spec_from_file_location("gen_c_matrix", ROOT / "scripts" / "gen_c_matrix.py")
        gen = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(gen)
        self.assertEqual(gen.OUT.read_text(), gen.generate(),
                         "ffi-tests/c/test_matrix.c is stale: run python3 scripts/gen_c_matrix.py")

    def each(self):
        for name, sp in SPECS.items():
            if sp is not None:
                yield name, sp

    def expect(self, name, sp, overrides, want, label, raw=None, finite=True):
        if TRACE:
            print(name, label, flush=True)
        c = Call(name, sp, overrides, raw)
        c.run()
        with self.subTest(f"{name} [{label}]"):
            c.check(self, want, label, finite)
        return c

    def test_baseline(self):
        for name, sp in self.each():
            self.expect(name, sp, {}, OK, "baseline")

    def test_null_in_turn(self):
        for name, sp in self.each():
            for arg, _ in pointer_args(name, sp):
                want = sp["optional"].get(arg, ERR_NULL_POINTER)
                self.expect(name, sp, {arg: None}, want, f"{arg} NULL")

    def test_zero_lengths(self):
        for name, sp in self.each():
            _, types, names = API[name]
            for arg, t in zip(names, types):
                if t is ctypes.c_size_t:
                    want = sp["zero"].get(arg, None if arg in NOT_LENGTH else ERR_BAD_LENGTH)
                    if want is not None:
                        self.expect(name, sp, {arg: 0}, want, f"{arg} = 0")
                    else:
                        self.expect(name, sp, {arg: 0}, "any", f"{arg} = 0")

    def nonfinite_want(self, sp, arg, v):
        o = sp["nonfinite"].get(arg, ERR_NON_FINITE)
        if isinstance(o, dict):
            return o.get(v, ERR_NON_FINITE)
        return o

    def test_nonfinite(self):
        for name, sp in self.each():
            _, types, names = API[name]
            for arg, t in zip(names, types):
                a = sp["args"][arg]
                for v in (NAN, INF, -INF):
                    want = self.nonfinite_want(sp, arg, v)
                    if t is ctypes.c_double:
                        self.expect(name, sp, {arg: v}, want, f"{arg} = {v}")
                    elif isinstance(a, Arg) and a.kind != "out" and a.ctype is ctypes.c_double:
                        for pos in sorted({0, len(a.values) - 1}):
                            vals = list(a.values)
                            vals[pos] = v
                            self.expect(name, sp, {arg: Arg(a.kind, vals)}, want, f"{arg}[{pos}] = {v}")

    def test_sweep_awkward_values(self):
        """Negative, zero, subnormal, huge: any known status but PANIC, outputs
        untouched on error, finite on success."""
        for name, sp in self.each():
            if not sp["sweep"]:
                continue
            _, types, names = API[name]
            for arg, t in zip(names, types):
                a = sp["args"][arg]
                for v in SWEEP:
                    # huge values and divisions by subnormals may overflow
                    # to inf in valid arithmetic: finiteness is checked for
                    # -1 and +-0 only
                    fin = abs(v) < 1e300 and (v == 0.0 or abs(v) >= 1e-300)
                    if t is ctypes.c_double:
                        self.expect(name, sp, {arg: v}, "any", f"{arg} = {v}", finite=fin)
                    elif isinstance(a, Arg) and a.kind != "out" and a.ctype is ctypes.c_double:
                        self.expect(name, sp, {arg: Arg(a.kind, [v] + a.values[1:])}, "any", f"{arg}[0] = {v}", finite=fin)
                        self.expect(name, sp, {arg: Arg(a.kind, [v] * len(a.values))}, "any", f"{arg}[:] = {v}", finite=fin)
                # integers: smaller than the baseline (never reads past a
                # buffer) or so large that every buffer size overflows (must
                # be refused before any read); work counts (grid sizes, draws)
                # are not swept upwards: a huge valid one just takes long
                if t is ctypes.c_size_t:
                    vals = [v for v in (0, 1, a - 1) if 0 <= v < a]
                    if arg not in sp["work"]:
                        vals += [2**60, 2**63, 2**64 - 1]
                elif t is ctypes.c_int32:
                    vals = [-2**31, -1, 2, 2**31 - 1]
                elif t is ctypes.c_uint64:
                    vals = [0, 2**64 - 1]
                else:
                    vals = []
                for v in vals:
                    self.expect(name, sp, {arg: v}, "any", f"{arg} = {v}")

    def test_misaligned(self):
        for name, sp in self.each():
            for arg, t in pointer_args(name, sp):
                a = sp["args"][arg]
                keep, p = misaligned(a, t)
                c = self.expect(name, sp, {}, ERR_MISALIGNED, f"{arg} misaligned", raw={arg: p})
                if a.kind != "in":
                    off = ctypes.cast(p, ctypes.c_void_p).value
                    size = ctypes.sizeof(a.ctype) * len(a.values)
                    got = (ctypes.c_char * size).from_address(off).raw
                    want = bytes(a.fresh())
                    self.assertEqual(got, want, f"{name}: misaligned {arg} written")
                del keep, c

    def test_overlap(self):
        for name, sp in self.each():
            ptrs = pointer_args(name, sp)
            for out, t in ptrs:
                o = sp["args"][out]
                if o.kind == "in" or o.ctype is not ctypes.c_double:
                    continue
                for inp, _ in ptrs:
                    i = sp["args"][inp]
                    if inp == out or i.kind != "in" or i.ctype is not ctypes.c_double:
                        continue
                    # the input buffer is long enough for the output: a kernel
                    # that misses the overlap would corrupt only that buffer
                    pad = max(0, len(o.values) - len(i.values))
                    buf = i.fresh(pad)
                    c = Call(name, sp, {}, raw={inp: ctypes.cast(buf, t), out: ctypes.cast(buf, t)})
                    c.run()
                    with self.subTest(f"{name} [{out} overlaps {inp}]"):
                        c.check(self, ERR_OVERLAP, f"{out} overlaps {inp}")
                    self.assertTrue(same(list(buf)[:len(i.values)], i.values), f"{name}: {inp} written through {out}")
                    # partial overlap: the output starts inside the input
                    if len(i.values) > 1:
                        buf = i.fresh(pad + 1)
                        base = ctypes.addressof(buf) + 8 * (len(i.values) - 1)
                        c = Call(name, sp, {}, raw={inp: ctypes.cast(buf, t), out: ctypes.cast(ctypes.c_void_p(base), t)})
                        c.run()
                        with self.subTest(f"{name} [{out} partly overlaps {inp}]"):
                            c.check(self, ERR_OVERLAP, f"{out} partly overlaps {inp}")

    def test_documented_cases(self):
        for name, sp in self.each():
            for label, overrides, want in sp["cases"]:
                self.expect(name, sp, overrides, want, label)


class TestScalars(unittest.TestCase):
    """The functions that return a value instead of a status."""

    def test_status_message(self):
        f = lib.respect_status_message
        f.restype, f.argtypes = API["respect_status_message"][:2]
        for s in list(range(-3, 16)) + [-2**31, 2**31 - 1]:
            msg = f(s)
            self.assertTrue(msg and len(msg) > 3)
        self.assertEqual(f(99), b"unknown status")

    def test_version(self):
        f = lib.respect_version
        f.restype, f.argtypes = API["respect_version"][:2]
        self.assertRegex(f().decode(), r"^\d+\.\d+\.\d+$")

    def test_planck_wn(self):
        f = lib.respect_planck_wn
        f.restype, f.argtypes = API["respect_planck_wn"][:2]
        self.assertGreater(f(1000.0, 1000.0), 0.0)
        self.assertEqual(f(0.0, 1000.0), 0.0)
        for wn, t in [(NAN, 1000.0), (1000.0, NAN), (-1.0, 1000.0), (1000.0, 0.0), (1000.0, -1.0), (1000.0, -INF)]:
            self.assertTrue(math.isnan(f(wn, t)), (wn, t))
        for wn in SWEEP + [INF]:
            for t in SWEEP + [INF]:
                v = f(wn, t)
                self.assertTrue(math.isnan(v) or v >= 0.0, (wn, t, v))

    def test_planck_wn_dt_and_wl(self):
        for name in ("respect_planck_wn_dt", "respect_planck_wl"):
            f = getattr(lib, name)
            f.restype, f.argtypes = API[name][:2]
            self.assertGreater(f(1000.0 if name.endswith("dt") else 10.0, 1000.0), 0.0)
            for x, t in [(NAN, 1000.0), (1000.0, NAN), (-1.0, 1000.0), (1000.0, 0.0), (1000.0, -1.0), (1000.0, -INF)]:
                self.assertTrue(math.isnan(f(x, t)), (name, x, t))
            for x in SWEEP + [INF]:
                for t in SWEEP + [INF]:
                    v = f(x, t)
                    self.assertTrue(math.isnan(v) or v >= 0.0, (name, x, t, v))
        self.assertTrue(math.isnan(lib.respect_planck_wl(0.0, 1000.0)))

    def test_planck_valid_arguments_never_nan(self):
        """Regression: subnormal / huge wavenumbers or wavelengths gave NaN
        (0/0, inf/inf) for valid arguments, and the 2-D entry points then
        returned OK with NaN elements."""
        vals = [5e-324, 1e-310, 1e-300, 1e-60, 1e-3, 1.0, 1e3, 1e60, 1e200, 1e308]
        for name in ("respect_planck_wn", "respect_planck_wn_dt", "respect_planck_wl"):
            f = getattr(lib, name)
            f.restype, f.argtypes = API[name][:2]
            for x in vals + [INF]:
                for t in vals:
                    v = f(x, t)
                    self.assertFalse(math.isnan(v), (name, x, t))
                    self.assertGreaterEqual(v, 0.0, (name, x, t))
        for name in ("respect_planck_wn_2d", "respect_planck_wn_dt_2d", "respect_planck_wl_2d"):
            f = getattr(lib, name)
            f.restype, f.argtypes = API[name][:2]
            xs, ts = (ctypes.c_double * len(vals))(*vals), (ctypes.c_double * len(vals))(*vals)
            out = (ctypes.c_double * (len(vals) ** 2))()
            self.assertEqual(f(xs, len(vals), ts, len(vals), out), OK)
            self.assertFalse(any(math.isnan(v) for v in out), name)

    def test_disk_flux_scratch_len(self):
        f = lib.respect_disk_flux_scratch_len
        self.assertGreater(f(8, 16, 4, 2, 2, 0), 0)
        self.assertEqual(f(8, 16, 3, 2, 2, 0), 0)  # nslice does not divide nlon
        self.assertEqual(f(0, 16, 4, 2, 2, 0), 0)
        for v in (2**32, 2**63, 2**64 - 1):
            for i in range(6):
                args = [8, 16, 4, 2, 2, 3]
                args[i] = v
                f(*args)  # no crash, no hang (overflow saturates or gives 0)

    def test_expn(self):
        f = lib.respect_expn
        f.restype, f.argtypes = API["respect_expn"][:2]
        self.assertAlmostEqual(f(1, 1.0), 0.21938393439552027368, delta=1e-16)
        for n, x in [(-1, 1.0), (1, -1.0), (1, NAN), (-2**31, 1.0)]:
            self.assertTrue(math.isnan(f(n, x)), (n, x))
        self.assertEqual(f(1, INF), 0.0)
        for n in (0, 1, 2, 3, 100, 2**31 - 1):
            for x in SWEEP + [INF]:
                v = f(n, x)
                self.assertTrue(math.isnan(v) or v >= 0.0, (n, x, v))


if __name__ == "__main__":
    unittest.main()
