"""respect from Python, through ctypes.

Standard library only; numpy is used when it is importable (inputs may then
be numpy arrays and results are numpy arrays), otherwise plain sequences in
and lists out.

The shared library is found, in order, at ``$RESPECT_LIB`` (a path to
librespect.so), under ``$RESPECT_PREFIX/lib``, in the build tree
(``target/release``, ``target/debug`` next to this file's repository), then
by ``ctypes.util.find_library("respect")`` (an installed prefix).

Every entry point's signature is declared once, in ``_API``. A non-OK status
raises a :class:`RespectError` subclass carrying the status and the library's
message; wrong dtype (``TypeError``), non-contiguous arrays, wrong shapes and
mismatched lengths (``ValueError``) are caught here, before the call.
Output arrays passed as ``out=`` must be float64 and C-contiguous: they are
written in place, never copied (an ``out`` aliasing an input is an
OverlapError); on any error they are left untouched.

Wrappers (shapes as the C header: ``[nlayers][nwave]`` etc.; a 2-D input is a
2-D numpy array or a list of rows): profiles ``tp_guillot``, ``tp_madhu``,
``tp_isothermal`` and their ``*_jacobian`` (``[nlayers][nparams]``);
``planck_wn``, ``planck_wl`` (per micron), ``planck_wn_dt`` (dB/dT) and
their ``*_2d`` forms; ``optical_depth``, ``optical_depth_pressure``
(-> ``(tau, ideep)``); ``intensity`` (``[nmu][nwave]``), ``flux``,
``flux_gauss``, ``flux_e3``, ``gauss_legendre_mu``, ``pyratbay_angles``,
``cloud_deck``, ``intensity_jacobian`` (``[nmu][nlayers][nwave]``),
``flux_jacobian``; Fourier ``phase_curve``, ``longitude_map``, ``map_sigma``,
``map_sigma_diag``, ``map_difference``, ``fourier_fit``, ``select_order``,
``stevenson2014_to_fourier``, ``stevenson2017_to_fourier``,
``resolve_spectra``, ``map_minimum``, ``montecarlo_map``,
``nonnegative_fraction``, ``montecarlo_map_stevenson2014/2017``; disk
``disk_weights``, ``disk_flux_nodes``, ``disk_flux``; ``expn``,
``expn_array``. Options are names (``scheme="linear"``,
``criterion="aic"``) or the integer constants.
"""
import ctypes
import ctypes.util
import os
import pathlib

try:  # optional
    import numpy as _np
except ImportError:  # pragma: no cover - exercised by the no-numpy test run
    _np = None

if os.environ.get("RESPECT_NO_NUMPY") == "1":
    _np = None

__all__ = [
    "RespectError", "NullPointerError", "BadLengthError", "NonFiniteError",
    "DomainError", "NullspaceError", "SingularError", "PanicError",
    "NotMonotonicError", "NotPSDError", "BadOptionError", "MisalignedError",
    "OverlapError", "library_path", "version", "expn", "expn_array",
    "planck_wn", "planck_wn_2d", "disk_weights", "disk_flux_nodes", "HAVE_NUMPY",
]

HAVE_NUMPY = _np is not None
_ROOT = pathlib.Path(__file__).resolve().parents[2]


def _candidates():
    env = os.environ.get("RESPECT_LIB")
    if env:
        yield env
        return
    prefix = os.environ.get("RESPECT_PREFIX")
    if prefix:
        yield os.path.join(prefix, "lib", "librespect.so")
    for prof in ("release", "debug"):
        yield str(_ROOT / "target" / prof / "librespect.so")
    found = ctypes.util.find_library("respect")
    if found:
        yield found


def _load():
    tried = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path):
            tried.append(path)
            continue
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            tried.append(f"{path} ({e})")
    raise ImportError("librespect not found; set RESPECT_LIB. Tried: " + "; ".join(tried))


_lib, library_path = _load()

# --- status codes -> exceptions -------------------------------------------


class RespectError(Exception):
    """A non-OK respect_status. ``.status`` is the code, ``str()`` its message."""

    status = None

    def __init__(self, status, message):
        super().__init__(f"{message} (respect status {status})")
        self.status = status


class NullPointerError(RespectError, ValueError):
    pass


class BadLengthError(RespectError, ValueError):
    pass


class NonFiniteError(RespectError, ValueError):
    pass


class DomainError(RespectError, ValueError):
    pass


class NullspaceError(RespectError, ValueError):
    pass


class SingularError(RespectError, ArithmeticError):
    pass


class PanicError(RespectError, RuntimeError):
    pass


class NotMonotonicError(RespectError, ValueError):
    pass


class NotPSDError(RespectError, ValueError):
    pass


class BadOptionError(RespectError, ValueError):
    pass


class MisalignedError(RespectError, ValueError):
    pass


class OverlapError(RespectError, ValueError):
    pass


_ERRORS = {
    1: NullPointerError, 2: BadLengthError, 3: NonFiniteError, 4: DomainError,
    5: NullspaceError, 6: SingularError, 7: PanicError, 8: NotMonotonicError,
    9: NotPSDError, 10: BadOptionError, 11: MisalignedError, 12: OverlapError,
}

# --- the declarations, once -------------------------------------------------

from ._api import _D, _PD, _I32, _PI32, _SZ  # noqa: E402

# Every entry point's (restype, argtypes) is declared once, in _api.API,
# generated from include/respect.h by scripts/gen_bindings.py.
from ._api import API as _API, CONSTANTS  # noqa: E402


class _Api:
    pass


api = _Api()
for _name, (_res, _args, _argnames) in _API.items():
    _f = getattr(_lib, _name)
    _f.restype = _res
    _f.argtypes = _args
    setattr(api, _name[len("respect_"):], _f)


def _check(status):
    if status != 0:
        msg = api.status_message(status).decode()
        raise _ERRORS.get(status, RespectError)(status, msg)


# --- array conversion -------------------------------------------------------


class _Buf:
    """A double buffer handed to C: pointer, length and the owner kept alive."""

    __slots__ = ("ptr", "n", "owner", "shape")

    def __init__(self, ptr, n, owner, shape):
        self.ptr, self.n, self.owner, self.shape = ptr, n, owner, shape


def _nested(x, name, ndim):
    """Flattens a nested sequence of depth `ndim` (rectangular) -> (values, shape)."""
    if ndim == 1:
        vals = [float(v) for v in x]
        return vals, (len(vals),)
    rows = [_nested(r, name, ndim - 1) for r in x]
    shapes = {r[1] for r in rows}
    if len(shapes) > 1:
        raise ValueError(f"{name}: rows of unequal length")
    inner = shapes.pop() if shapes else (0,) * (ndim - 1)
    return [v for r in rows for v in r[0]], (len(rows),) + inner


def _inp(x, name, ndim=1, shape=None):
    """An input array of float64 (numpy array, or any sequence / nested
    sequence of depth `ndim`). `shape`, when given, is the expected shape
    (None entries are free); a mismatch is a ValueError."""
    if _np is not None and isinstance(x, _np.ndarray):
        if x.dtype != _np.float64:
            raise TypeError(f"{name}: dtype must be float64, not {x.dtype}")
        if not x.flags.c_contiguous:
            raise ValueError(f"{name}: array must be C-contiguous")
        if x.ndim != ndim:
            raise ValueError(f"{name}: expected {ndim}-D array, got shape {x.shape}")
        buf = _Buf(x.ctypes.data_as(_PD), x.size, x, x.shape)
    else:
        if isinstance(x, (str, bytes)) or not hasattr(x, "__iter__"):
            raise TypeError(f"{name}: expected a sequence of numbers, not {type(x).__name__}")
        try:
            vals, shp = _nested(x, name, ndim)
        except TypeError as e:
            raise TypeError(f"{name}: expected a {ndim}-D sequence of numbers ({e})") from None
        arr = (_D * max(len(vals), 1))(*vals)
        buf = _Buf(ctypes.cast(arr, _PD), len(vals), arr, shp)
    if shape is not None:
        if len(shape) != ndim or any(w is not None and w != g for w, g in zip(shape, buf.shape)):
            want = tuple("*" if w is None else w for w in shape)
            raise ValueError(f"{name}: shape {tuple(buf.shape)}, expected {want}")
    return buf


def _inp_i32(x, name, n):
    """An int32 input of length n (numpy int32 array or a sequence of ints)."""
    if _np is not None and isinstance(x, _np.ndarray):
        if x.dtype != _np.int32:
            raise TypeError(f"{name}: dtype must be int32, not {x.dtype}")
        if not x.flags.c_contiguous or x.ndim != 1:
            raise ValueError(f"{name}: must be a C-contiguous 1-D array")
        if x.size != n:
            raise ValueError(f"{name}: length {x.size}, expected {n}")
        return _Buf(x.ctypes.data_as(_PI32), n, x, (n,))
    if isinstance(x, ctypes.Array) and x._type_ is _I32:
        if len(x) != n:
            raise ValueError(f"{name}: length {len(x)}, expected {n}")
        return _Buf(ctypes.cast(x, _PI32), n, x, (n,))
    vals = []
    for v in x:
        if isinstance(v, float) or not hasattr(v, "__index__"):
            raise TypeError(f"{name}: expected integers, got {type(v).__name__}")
        vals.append(int(v))
    if len(vals) != n:
        raise ValueError(f"{name}: length {len(vals)}, expected {n}")
    arr = (_I32 * max(n, 1))(*vals)
    return _Buf(ctypes.cast(arr, _PI32), n, arr, (n,))


def _out_i32(n):
    if _np is not None:
        arr = _np.empty(n, dtype=_np.int32)
        return _Buf(arr.ctypes.data_as(_PI32), n, arr, (n,))
    arr = (_I32 * max(n, 1))()
    return _Buf(ctypes.cast(arr, _PI32), n, arr, (n,))


def _out(out, shape, name="out"):
    """An output buffer of `shape`: the caller's `out` (checked, written in
    place) or a new one."""
    n = 1
    for s in shape:
        n *= s
    if out is not None:
        if _np is not None and isinstance(out, _np.ndarray):
            if out.dtype != _np.float64:
                raise TypeError(f"{name}: dtype must be float64, not {out.dtype}")
            if not out.flags.c_contiguous or not out.flags.writeable:
                raise ValueError(f"{name}: array must be C-contiguous and writeable")
            if tuple(out.shape) != tuple(shape):
                raise ValueError(f"{name}: shape {out.shape}, expected {tuple(shape)}")
            return _Buf(out.ctypes.data_as(_PD), n, out, shape)
        if isinstance(out, ctypes.Array) and out._type_ is _D:
            if len(out) != n:
                raise ValueError(f"{name}: length {len(out)}, expected {n}")
            return _Buf(ctypes.cast(out, _PD), n, out, shape)
        raise TypeError(f"{name}: must be a float64 numpy array or a ctypes c_double array")
    if _np is not None:
        arr = _np.empty(shape, dtype=_np.float64)
        return _Buf(arr.ctypes.data_as(_PD), n, arr, shape)
    arr = (_D * max(n, 1))()
    return _Buf(ctypes.cast(arr, _PD), n, arr, shape)


def _result(buf):
    """What a wrapper returns: the numpy array, or a (nested) list."""
    o = buf.owner
    if _np is not None and isinstance(o, _np.ndarray):
        return o
    flat = list(o[: buf.n])

    def nest(vals, shape):
        if len(shape) == 1:
            return vals
        step = len(vals) // shape[0] if shape[0] else 0
        return [nest(vals[i * step:(i + 1) * step], shape[1:]) for i in range(shape[0])]
    return nest(flat, tuple(buf.shape))


# --- wrappers ---------------------------------------------------------------


def version():
    """The library version string."""
    return api.version().decode()


def expn(n, x):
    """Exponential integral E_n(x) (NaN for invalid input)."""
    return api.expn(n, x)


def expn_array(n, x, out=None):
    """E_n over an array x (the values of ``expn``). Raises NonFiniteError
    for a NaN x and DomainError for n < 0 or an x < 0; E_n(0) and
    E_n(+inf) = 0 are values."""
    xb = _inp(x, "x")
    ob = _out(out, (xb.n,))
    _check(api.expn_array(n, xb.ptr, xb.n, ob.ptr))
    return _result(ob)


def planck_wn(wn, temp):
    """Planck intensity per unit wavenumber (erg s-1 cm-2 sr-1 cm) at wn (cm-1), temp (K)."""
    return api.planck_wn(wn, temp)


def _grid2d(f, spectral, name, temp, out):
    """f(spectral, nwave, temp, nlayers, out) on a [nlayers][nwave] grid."""
    w, t = _inp(spectral, name), _inp(temp, "temp")
    ob = _out(out, (t.n, w.n))
    _check(f(w.ptr, w.n, t.ptr, t.n, ob.ptr))
    return _result(ob)


def planck_wn_2d(wn, temp, out=None):
    """B(wn, T) on a [nlayers][nwave] grid: temp has nlayers values, wn nwave."""
    return _grid2d(api.planck_wn_2d, wn, "wn", temp, out)


def planck_wl(wl_um, temp):
    """Planck intensity per unit wavelength (erg s-1 cm-2 sr-1 um-1) at wl_um (micron), temp (K)."""
    return api.planck_wl(wl_um, temp)


def planck_wn_dt(wn, temp):
    """dB/dT of the Planck intensity per unit wavenumber (erg s-1 cm-2 sr-1 cm K-1)."""
    return api.planck_wn_dt(wn, temp)


def planck_wl_2d(wl_um, temp, out=None):
    """B_lambda(wl_um, T) on a [nlayers][nwave] grid (per micron)."""
    return _grid2d(api.planck_wl_2d, wl_um, "wl_um", temp, out)


def planck_wn_dt_2d(wn, temp, out=None):
    """dB/dT(wn, T) on a [nlayers][nwave] grid (the dbdt of the Jacobians)."""
    return _grid2d(api.planck_wn_dt_2d, wn, "wn", temp, out)


def disk_weights(nslice, nodes, phase, nlat=32, nlon=64, out=None):
    """Node-mode disk weights [nphase][nslice][nnode] (see respect_disk_weights)."""
    nb, pb = _inp(nodes, "nodes"), _inp(phase, "phase")
    ob = _out(out, (pb.n, nslice, nb.n))
    _check(api.disk_weights(nlat, nlon, nslice, nb.ptr, nb.n, pb.ptr, pb.n, ob.ptr))
    return _result(ob)


def disk_flux_nodes(nslice, nodes, inodes, nwave, phase, nlat=32, nlon=64, out=None):
    """Disk-integrated flux [nphase][nwave] from intensities at the mu nodes,
    inodes flattened [nslice][nnode][nwave]."""
    nb, ib, pb = _inp(nodes, "nodes"), _inp(_flat(inodes), "inodes"), _inp(phase, "phase")
    if ib.n != nslice * nb.n * nwave:
        raise ValueError(f"inodes: {ib.n} values, expected nslice*nnode*nwave = {nslice * nb.n * nwave}")
    ob = _out(out, (pb.n, nwave))
    _check(api.disk_flux_nodes(nlat, nlon, nslice, nb.ptr, nb.n, ib.ptr, nwave, pb.ptr, pb.n, ob.ptr))
    return _result(ob)


def _flat(x):
    """A numpy array flattened without copy when contiguous, or a flat list."""
    if _np is not None and isinstance(x, _np.ndarray):
        return x.reshape(-1) if x.flags.c_contiguous else x
    out = []

    def rec(v):
        if isinstance(v, (list, tuple)):
            for e in v:
                rec(e)
        else:
            out.append(v)
    rec(x)
    return out


# --- shared helpers of the wrappers ----------------------------------------

RT_TRAPEZOID = CONSTANTS["RESPECT_RT_TRAPEZOID"]
RT_LINEAR = CONSTANTS["RESPECT_RT_LINEAR"]
MADHU_RAW = CONSTANTS["RESPECT_MADHU_RAW"]
MADHU_SMOOTH = CONSTANTS["RESPECT_MADHU_SMOOTH"]
CRITERION_BIC = CONSTANTS["RESPECT_CRITERION_BIC"]
CRITERION_AIC = CONSTANTS["RESPECT_CRITERION_AIC"]
_SCHEMES = {"trapezoid": RT_TRAPEZOID, "linear": RT_LINEAR}
_CRITERIA = {"bic": CRITERION_BIC, "aic": CRITERION_AIC}


def _option(value, table, name):
    """A named option ('linear') or its integer value (passed through: the
    library reports unknown values as BadOptionError)."""
    if isinstance(value, str):
        try:
            return table[value.lower()]
        except KeyError:
            raise ValueError(f"{name}: unknown value {value!r}; one of {sorted(table)}") from None
    if isinstance(value, bool) or not hasattr(value, "__index__"):
        raise TypeError(f"{name}: expected a name or an int, not {type(value).__name__}")
    return int(value)


def _ncoef_order(coef, name="coef"):
    n = coef.shape[-1] if len(coef.shape) else 0
    if n < 1 or n % 2 != 1:
        raise ValueError(f"{name}: 1 + 2*order coefficients expected, got {n}")
    return (n - 1) // 2


def _column(tau, bbody, ideep):
    """Validates a column: tau and bbody [nlayers][nwave], ideep (nwave) or None."""
    t = _inp(tau, "tau", 2)
    b = _inp(bbody, "bbody", 2, shape=t.shape)
    nl, nw = t.shape
    d = None if ideep is None else _inp_i32(ideep, "ideep", nw)
    return t, b, d, nl, nw


def _ptr(buf):
    return None if buf is None else buf.ptr


def _scalar_array(x, name):
    """A float scalar as a 1-element input, or a sequence."""
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return _inp([float(x)], name)
    return _inp(x, name)


# --- temperature profiles ---------------------------------------------------


def tp_guillot(pressure, params, gravity=None, out=None):
    """Guillot (2010) / Line et al. (2013) profile T (K, nlayers) at `pressure`
    (bar, strictly increasing); params = [log10 kappa', log10 gamma1,
    log10 gamma2, alpha, T_irr, T_int]; gravity (cm s-2, nlayers) or None (g = 1)."""
    p = _inp(pressure, "pressure")
    th = _inp(params, "params", shape=(6,))
    g = None if gravity is None else _inp(gravity, "gravity", shape=(p.n,))
    ob = _out(out, (p.n,))
    _check(api.tp_guillot(p.ptr, p.n, th.ptr, _ptr(g), ob.ptr))
    return _result(ob)


def tp_guillot_jacobian(pressure, params, gravity=None, out=None, temp_out=None):
    """(T, jac): the Guillot profile and its Jacobian jac[nlayers][6] = dT_i/dparams_j."""
    p = _inp(pressure, "pressure")
    th = _inp(params, "params", shape=(6,))
    g = None if gravity is None else _inp(gravity, "gravity", shape=(p.n,))
    tb, jb = _out(temp_out, (p.n,), "temp_out"), _out(out, (p.n, 6))
    _check(api.tp_guillot_jacobian(p.ptr, p.n, th.ptr, _ptr(g), tb.ptr, jb.ptr))
    return _result(tb), _result(jb)


def tp_madhu(pressure, params, smooth=False, out=None):
    """Madhusudhan & Seager (2009) profile (K) at `pressure` (bar); params =
    [log10 p1, log10 p2, log10 p3, a1, a2, T0]; smooth: Pyrat Bay's Gaussian
    smoothing (True/False, or MADHU_RAW / MADHU_SMOOTH)."""
    p = _inp(pressure, "pressure")
    th = _inp(params, "params", shape=(6,))
    ob = _out(out, (p.n,))
    _check(api.tp_madhu(p.ptr, p.n, th.ptr, int(smooth), ob.ptr))
    return _result(ob)


def tp_madhu_jacobian(pressure, params, smooth=False, out=None, temp_out=None):
    """(T, jac[nlayers][6]) of the Madhu profile."""
    p = _inp(pressure, "pressure")
    th = _inp(params, "params", shape=(6,))
    tb, jb = _out(temp_out, (p.n,), "temp_out"), _out(out, (p.n, 6))
    _check(api.tp_madhu_jacobian(p.ptr, p.n, th.ptr, int(smooth), tb.ptr, jb.ptr))
    return _result(tb), _result(jb)


def tp_isothermal(pressure, temperature, out=None):
    """Isothermal profile T_i = temperature (K) on `pressure` (bar)."""
    p = _inp(pressure, "pressure")
    th = _scalar_array(temperature, "temperature")
    if th.n != 1:
        raise ValueError("temperature: one value expected")
    ob = _out(out, (p.n,))
    _check(api.tp_isothermal(p.ptr, p.n, th.ptr, ob.ptr))
    return _result(ob)


def tp_isothermal_jacobian(pressure, temperature, out=None, temp_out=None):
    """(T, jac[nlayers][1]) of the isothermal profile (jac = 1)."""
    p = _inp(pressure, "pressure")
    th = _scalar_array(temperature, "temperature")
    if th.n != 1:
        raise ValueError("temperature: one value expected")
    tb, jb = _out(temp_out, (p.n,), "temp_out"), _out(out, (p.n, 1))
    _check(api.tp_isothermal_jacobian(p.ptr, p.n, th.ptr, tb.ptr, jb.ptr))
    return _result(tb), _result(jb)


# --- optical depth, intensity, flux ----------------------------------------


def optical_depth(extinction, altitude, itop=0, tau_max=float("inf"), out=None):
    """(tau [nlayers][nwave], ideep (nwave, int32)) from extinction (cm-1,
    [nlayers][nwave]) over altitude (cm, strictly decreasing)."""
    e = _inp(extinction, "extinction", 2)
    nl, nw = e.shape
    z = _inp(altitude, "altitude", shape=(nl,))
    tb, db = _out(out, (nl, nw)), _out_i32(nw)
    _check(api.optical_depth(e.ptr, z.ptr, nl, nw, itop, tau_max, tb.ptr, db.ptr))
    return _result(tb), _result(db)


def optical_depth_pressure(kappa, pressure, gravity, itop=0, tau_max=float("inf"), out=None):
    """(tau, ideep) from mass opacity kappa (cm2 g-1, [nlayers][nwave]) over
    pressure (bar, increasing): dtau = kappa dp / g; gravity (cm s-2) is a
    number or nlayers values."""
    k = _inp(kappa, "kappa", 2)
    nl, nw = k.shape
    p = _inp(pressure, "pressure", shape=(nl,))
    g = _scalar_array(gravity, "gravity")
    if g.n not in (1, nl):
        raise ValueError(f"gravity: 1 or nlayers = {nl} values expected, got {g.n}")
    tb, db = _out(out, (nl, nw)), _out_i32(nw)
    _check(api.optical_depth_pressure(k.ptr, p.ptr, nl, nw, g.ptr, g.n, itop, tau_max, tb.ptr, db.ptr))
    return _result(tb), _result(db)


def intensity(tau, bbody, mu, ideep=None, itop=0, scheme="trapezoid", out=None):
    """Emergent intensity [nmu][nwave] of a column (tau, bbody [nlayers][nwave];
    ideep (nwave) or None for the bottom layer) at the cosines mu;
    scheme 'trapezoid' (Pyrat Bay 2.x) or 'linear'."""
    t, b, d, nl, nw = _column(tau, bbody, ideep)
    m = _inp(mu, "mu")
    ob = _out(out, (m.n, nw))
    sch = _option(scheme, _SCHEMES, "scheme")
    _check(api.intensity(t.ptr, b.ptr, nl, nw, _ptr(d), itop, m.ptr, m.n, sch, ob.ptr))
    return _result(ob)


def flux(tau, bbody, mu, weights, ideep=None, itop=0, scheme="trapezoid", out=None):
    """Hemispheric flux (nwave) = sum_j weights[j] I(mu[j])."""
    t, b, d, nl, nw = _column(tau, bbody, ideep)
    m = _inp(mu, "mu")
    w = _inp(weights, "weights", shape=(m.n,))
    ob = _out(out, (nw,))
    sch = _option(scheme, _SCHEMES, "scheme")
    _check(api.flux(t.ptr, b.ptr, nl, nw, _ptr(d), itop, m.ptr, w.ptr, m.n, sch, ob.ptr))
    return _result(ob)


def flux_gauss(tau, bbody, order=8, ideep=None, itop=0, scheme="trapezoid", out=None):
    """Hemispheric flux (nwave) by Gauss-Legendre quadrature of `order` in mu."""
    t, b, d, nl, nw = _column(tau, bbody, ideep)
    ob = _out(out, (nw,))
    sch = _option(scheme, _SCHEMES, "scheme")
    _check(api.flux_gauss(t.ptr, b.ptr, nl, nw, _ptr(d), itop, order, sch, ob.ptr))
    return _result(ob)


def flux_e3(tau, bbody, ideep=None, itop=0, out=None):
    """Angle-free hemispheric flux (nwave), exact for a source linear in tau per layer."""
    t, b, d, nl, nw = _column(tau, bbody, ideep)
    ob = _out(out, (nw,))
    _check(api.flux_e3(t.ptr, b.ptr, nl, nw, _ptr(d), itop, ob.ptr))
    return _result(ob)


def gauss_legendre_mu(order):
    """(mu, weights) of Gauss-Legendre order `order` on (0, 1], F = sum W I(mu)."""
    mb, wb = _out(None, (order,), "mu"), _out(None, (order,), "weights")
    _check(api.gauss_legendre_mu(order, mb.ptr, wb.ptr))
    return _result(mb), _result(wb)


def pyratbay_angles():
    """(mu, weights) of Pyrat Bay 2.x's default angles (0, 20, 40, 60, 80 deg)."""
    n = CONSTANTS["RESPECT_PYRATBAY_NANGLES"]
    mb, wb = _out(None, (n,), "mu"), _out(None, (n,), "weights")
    _check(api.pyratbay_angles(mb.ptr, wb.ptr))
    return _result(mb), _result(wb)


def cloud_deck(pressure, p_cloud, tau, bbody, ideep):
    """Opaque gray cloud deck at p_cloud (bar) on a column. numpy arrays
    (float64 tau, bbody [nlayers][nwave], int32 ideep) are modified in place
    and returned; plain sequences are copied. Returns (tau, bbody, ideep, icloud)."""
    inplace = []
    for x, name in ((tau, "tau"), (bbody, "bbody")):
        if _np is not None and isinstance(x, _np.ndarray) and not x.flags.writeable:
            raise ValueError(f"{name}: array must be writeable")
        inplace.append(_np is not None and isinstance(x, _np.ndarray))
    t, b, d, nl, nw = _column(tau, bbody, ideep)
    p = _inp(pressure, "pressure", shape=(nl,))
    if _np is not None and isinstance(ideep, _np.ndarray) and not ideep.flags.writeable:
        raise ValueError("ideep: array must be writeable")
    ic = _I32()
    _check(api.cloud_deck(p.ptr, nl, nw, p_cloud, t.ptr, b.ptr, d.ptr, ctypes.byref(ic)))
    return _result(t), _result(b), _result(d), ic.value


def intensity_jacobian(tau, bbody, mu, ideep=None, itop=0, scheme="trapezoid", dbdt=None, out=None):
    """dI/dB (dbdt None) or dI/dT (dbdt = dB/dT [nlayers][nwave]), [nmu][nlayers][nwave]."""
    t, b, d, nl, nw = _column(tau, bbody, ideep)
    m = _inp(mu, "mu")
    g = None if dbdt is None else _inp(dbdt, "dbdt", 2, shape=(nl, nw))
    ob = _out(out, (m.n, nl, nw))
    sch = _option(scheme, _SCHEMES, "scheme")
    _check(api.intensity_jacobian(t.ptr, b.ptr, nl, nw, _ptr(d), itop, m.ptr, m.n, sch, _ptr(g), ob.ptr))
    return _result(ob)


def flux_jacobian(tau, bbody, mu, weights, ideep=None, itop=0, scheme="trapezoid", dbdt=None, out=None):
    """dF/dB or dF/dT over the angle set, [nlayers][nwave]."""
    t, b, d, nl, nw = _column(tau, bbody, ideep)
    m = _inp(mu, "mu")
    w = _inp(weights, "weights", shape=(m.n,))
    g = None if dbdt is None else _inp(dbdt, "dbdt", 2, shape=(nl, nw))
    ob = _out(out, (nl, nw))
    sch = _option(scheme, _SCHEMES, "scheme")
    _check(api.flux_jacobian(t.ptr, b.ptr, nl, nw, _ptr(d), itop, m.ptr, w.ptr, m.n, sch, _ptr(g), ob.ptr))
    return _result(ob)


# --- Fourier maps and fits --------------------------------------------------


def phase_curve(coef, xi, out=None):
    """F(xi) = F0 + sum C_k cos k xi + D_k sin k xi; coef = [F0, C1, D1, ...],
    xi in rad from eclipse."""
    c = _inp(coef, "coef")
    order = _ncoef_order(c)
    x = _inp(xi, "xi")
    ob = _out(out, (x.n,))
    _check(api.phase_curve(c.ptr, order, x.ptr, x.n, ob.ptr))
    return _result(ob)


def longitude_map(coef, phi, out=None):
    """J(phi) = F0 + sum (C_k cos k phi - D_k sin k phi)/T_k at longitudes phi (rad)."""
    c = _inp(coef, "coef")
    order = _ncoef_order(c)
    x = _inp(phi, "phi")
    ob = _out(out, (x.n,))
    _check(api.longitude_map(c.ptr, order, x.ptr, x.n, ob.ptr))
    return _result(ob)


def map_sigma(cov, phi, out=None):
    """sigma_J(phi) from the full covariance cov [1+2N][1+2N]."""
    c = _inp(cov, "cov", 2)
    n = c.shape[0]
    if c.shape[1] != n or n % 2 != 1:
        raise ValueError(f"cov: shape {tuple(c.shape)}, expected square (1+2N, 1+2N)")
    x = _inp(phi, "phi")
    ob = _out(out, (x.n,))
    _check(api.map_sigma(c.ptr, (n - 1) // 2, x.ptr, x.n, ob.ptr))
    return _result(ob)


def map_sigma_diag(sigma, phi, out=None):
    """sigma_J(phi) from independent coefficient sigmas (1+2N)."""
    s = _inp(sigma, "sigma")
    order = _ncoef_order(s, "sigma")
    x = _inp(phi, "phi")
    ob = _out(out, (x.n,))
    _check(api.map_sigma_diag(s.ptr, order, x.ptr, x.n, ob.ptr))
    return _result(ob)


def map_difference(coef, cov, phi):
    """(delta, sigma_delta, sigma_big_delta) of App. B at longitudes phi."""
    c = _inp(coef, "coef")
    order = _ncoef_order(c)
    v = _inp(cov, "cov", 2, shape=(c.n, c.n))
    x = _inp(phi, "phi")
    bufs = [_out(None, (x.n,)) for _ in range(3)]
    _check(api.map_difference(c.ptr, v.ptr, order, x.ptr, x.n, *(b.ptr for b in bufs)))
    return tuple(_result(b) for b in bufs)


def fourier_fit(xi, y, sigma, order):
    """(coef (1+2N), cov [1+2N][1+2N], chi2) of the weighted least-squares fit."""
    x = _inp(xi, "xi")
    yb = _inp(y, "y", shape=(x.n,))
    sb = _inp(sigma, "sigma", shape=(x.n,))
    nc = 1 + 2 * order
    cb, vb, chi2 = _out(None, (nc,)), _out(None, (nc, nc)), _D()
    _check(api.fourier_fit(x.ptr, yb.ptr, sb.ptr, x.n, order, cb.ptr, vb.ptr, ctypes.byref(chi2)))
    return _result(cb), _result(vb), chi2.value


def select_order(xi, y, sigma, max_order, criterion="bic"):
    """(best_order, bic, aic) of the fits of orders 1..max_order."""
    x = _inp(xi, "xi")
    yb = _inp(y, "y", shape=(x.n,))
    sb = _inp(sigma, "sigma", shape=(x.n,))
    crit = _option(criterion, _CRITERIA, "criterion")
    best, bic, aic = _SZ(), _D(), _D()
    _check(api.select_order(x.ptr, yb.ptr, sb.ptr, x.n, max_order, crit,
                            ctypes.byref(best), ctypes.byref(bic), ctypes.byref(aic)))
    return best.value, bic.value, aic.value


def stevenson2014_to_fourier(params, sigma, period):
    """(coef (3), cov [3][3]) from Stevenson et al. (2014) [F0, c1, dt (min)] +- sigma, period (days)."""
    p = _inp(params, "params", shape=(3,))
    s = _inp(sigma, "sigma", shape=(3,))
    cb, vb = _out(None, (3,)), _out(None, (3, 3))
    _check(api.stevenson2014_to_fourier(p.ptr, s.ptr, period, cb.ptr, vb.ptr))
    return _result(cb), _result(vb)


def stevenson2017_to_fourier(params, sigma, period, t_e):
    """(coef (5), cov [5][5]) from Stevenson et al. (2017) [F0, c1, c2, c3, c4] +- sigma."""
    p = _inp(params, "params", shape=(5,))
    s = _inp(sigma, "sigma", shape=(5,))
    cb, vb = _out(None, (5,)), _out(None, (5, 5))
    _check(api.stevenson2017_to_fourier(p.ptr, s.ptr, period, t_e, cb.ptr, vb.ptr))
    return _result(cb), _result(vb)


def resolve_spectra(phase, flux, flux_err, order, out_phase, out=None, err_out=None):
    """The ReSpect pipeline: (resolved, resolved_err) [nout][nwave] at the
    sub-observer longitudes of `out_phase` from flux, flux_err [nphase][nwave]
    at orbital `phase`, by a Fourier fit of `order` (<= 2) per wavelength."""
    p = _inp(phase, "phase")
    f = _inp(flux, "flux", 2)
    if f.shape[0] != p.n:
        raise ValueError(f"flux: {f.shape[0]} rows, expected nphase = {p.n}")
    e = _inp(flux_err, "flux_err", 2, shape=tuple(f.shape))
    op = _inp(out_phase, "out_phase")
    nw = f.shape[1]
    rb, eb = _out(out, (op.n, nw)), _out(err_out, (op.n, nw), "err_out")
    _check(api.resolve_spectra(p.ptr, p.n, f.ptr, e.ptr, nw, order, op.ptr, op.n, rb.ptr, eb.ptr))
    return _result(rb), _result(eb)


def map_minimum(coef):
    """(phi_min (rad, [0, 2pi)), J_min): the exact minimum of the map."""
    c = _inp(coef, "coef")
    order = _ncoef_order(c)
    pm, jm = _D(), _D()
    _check(api.map_minimum(c.ptr, order, ctypes.byref(pm), ctypes.byref(jm)))
    return pm.value, jm.value


def _mc_outputs(nlon, nwave, percentiles, ndraw):
    pc = _inp(list(percentiles) if not (_np is not None and isinstance(percentiles, _np.ndarray))
              else percentiles, "percentiles")
    npct = pc.n
    mb, sb = _out(None, (nlon, nwave)), _out(None, (nlon, nwave))
    pb = _out(None, (npct, nlon, nwave)) if npct else None
    nscr = ndraw * nlon if npct else 0
    scr = (_D * nscr)() if npct else None
    return pc, npct, mb, sb, pb, scr, nscr


def montecarlo_map(coef, cov, phi, ndraw, seed, percentiles=()):
    """(mean, stddev [nlon][nwave], pct [npct][nlon][nwave] or None): ndraw
    multivariate-normal draws of coef [nwave][1+2N] with cov [nwave][1+2N][1+2N]."""
    c = _inp(coef, "coef", 2)
    nw = c.shape[0]
    order = _ncoef_order(c)
    nc = c.shape[1]
    v = _inp(cov, "cov", 3, shape=(nw, nc, nc))
    x = _inp(phi, "phi")
    pc, npct, mb, sb, pb, scr, nscr = _mc_outputs(x.n, nw, percentiles, ndraw)
    _check(api.montecarlo_map(c.ptr, v.ptr, nw, order, x.ptr, x.n, ndraw, seed,
                              pc.ptr if npct else None, npct,
                              ctypes.cast(scr, _PD) if scr is not None else None, nscr,
                              mb.ptr, sb.ptr, _ptr(pb)))
    return _result(mb), _result(sb), (None if pb is None else _result(pb))


def nonnegative_fraction(coef, cov, ndraw, seed):
    """Fraction (nwave) of draws whose map is non-negative at every longitude."""
    c = _inp(coef, "coef", 2)
    nw = c.shape[0]
    order = _ncoef_order(c)
    nc = c.shape[1]
    v = _inp(cov, "cov", 3, shape=(nw, nc, nc))
    ob = _out(None, (nw,))
    _check(api.nonnegative_fraction(c.ptr, v.ptr, nw, order, ndraw, seed, ob.ptr))
    return _result(ob)


def montecarlo_map_stevenson2017(params, sigma, period, t_e, phi, ndraw, seed, percentiles=()):
    """Monte Carlo of the map through the exact Stevenson et al. (2017)
    transform: params, sigma [nwave][5]; outputs as montecarlo_map."""
    p = _inp(params, "params", 2)
    nw = p.shape[0]
    if p.shape[1] != 5:
        raise ValueError(f"params: shape {tuple(p.shape)}, expected (nwave, 5)")
    s = _inp(sigma, "sigma", 2, shape=(nw, 5))
    x = _inp(phi, "phi")
    pc, npct, mb, sb, pb, scr, nscr = _mc_outputs(x.n, nw, percentiles, ndraw)
    _check(api.montecarlo_map_stevenson2017(p.ptr, s.ptr, nw, period, t_e, x.ptr, x.n, ndraw, seed,
                                            pc.ptr if npct else None, npct,
                                            ctypes.cast(scr, _PD) if scr is not None else None, nscr,
                                            mb.ptr, sb.ptr, _ptr(pb)))
    return _result(mb), _result(sb), (None if pb is None else _result(pb))


def montecarlo_map_stevenson2014(params, sigma, period, phi, ndraw, seed, percentiles=()):
    """Monte Carlo of the map through the exact Stevenson et al. (2014)
    transform: params, sigma [nwave][3]; outputs as montecarlo_map."""
    p = _inp(params, "params", 2)
    nw = p.shape[0]
    if p.shape[1] != 3:
        raise ValueError(f"params: shape {tuple(p.shape)}, expected (nwave, 3)")
    s = _inp(sigma, "sigma", 2, shape=(nw, 3))
    x = _inp(phi, "phi")
    pc, npct, mb, sb, pb, scr, nscr = _mc_outputs(x.n, nw, percentiles, ndraw)
    _check(api.montecarlo_map_stevenson2014(p.ptr, s.ptr, nw, period, x.ptr, x.n, ndraw, seed,
                                            pc.ptr if npct else None, npct,
                                            ctypes.cast(scr, _PD) if scr is not None else None, nscr,
                                            mb.ptr, sb.ptr, _ptr(pb)))
    return _result(mb), _result(sb), (None if pb is None else _result(pb))


def disk_flux(tau, bbody, phase, ideep=None, itop=0, scheme="trapezoid", nnode=0, nlat=32, nlon=64,
              out=None):
    """Disk-integrated flux [nphase][nwave] of a planet of nslice column slices
    (tau, bbody [nslice][nlayers][nwave]; ideep [nslice][nwave] int32 or None)
    at orbital `phase` in [0, 1); nnode = 0: exact mode, else that many
    Gauss-Legendre nodes in mu. A uniform planet of intensity I gives pi I."""
    t = _inp(tau, "tau", 3)
    ns, nl, nw = t.shape
    b = _inp(bbody, "bbody", 3, shape=tuple(t.shape))
    d = None
    if ideep is not None:
        if _np is not None and isinstance(ideep, _np.ndarray):
            if ideep.shape != (ns, nw):
                raise ValueError(f"ideep: shape {ideep.shape}, expected {(ns, nw)}")
            d = _inp_i32(ideep.reshape(-1) if ideep.flags.c_contiguous else ideep, "ideep", ns * nw)
        else:
            rows = [list(r) for r in ideep]
            if len(rows) != ns or any(len(r) != nw for r in rows):
                raise ValueError(f"ideep: expected shape {(ns, nw)}")
            d = _inp_i32([v for r in rows for v in r], "ideep", ns * nw)
    ph = _inp(phase, "phase")
    sch = _option(scheme, _SCHEMES, "scheme")
    nscr = api.disk_flux_scratch_len(nlat, nlon, ns, nw, ph.n, nnode)
    scr = (_D * max(nscr, 1))()
    ob = _out(out, (ph.n, nw))
    _check(api.disk_flux(nlat, nlon, ns, t.ptr, b.ptr, nl, nw, _ptr(d), itop, sch, nnode, ph.ptr, ph.n,
                         ctypes.cast(scr, _PD), nscr, ob.ptr))
    return _result(ob)


__all__ += [
    "disk_flux", "planck_wl", "planck_wn_dt", "planck_wl_2d", "planck_wn_dt_2d",
    "RT_TRAPEZOID", "RT_LINEAR", "MADHU_RAW", "MADHU_SMOOTH", "CRITERION_BIC", "CRITERION_AIC",
    "tp_guillot", "tp_guillot_jacobian", "tp_madhu", "tp_madhu_jacobian", "tp_isothermal",
    "tp_isothermal_jacobian", "optical_depth", "optical_depth_pressure", "intensity", "flux",
    "flux_gauss", "flux_e3", "gauss_legendre_mu", "pyratbay_angles", "cloud_deck",
    "intensity_jacobian", "flux_jacobian", "phase_curve", "longitude_map", "map_sigma",
    "map_sigma_diag", "map_difference", "fourier_fit", "select_order",
    "stevenson2014_to_fourier", "stevenson2017_to_fourier", "resolve_spectra", "map_minimum",
    "montecarlo_map", "nonnegative_fraction", "montecarlo_map_stevenson2017",
    "montecarlo_map_stevenson2014",
]
