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
written in place, never copied.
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

from ._api import _D, _PD  # noqa: E402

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


def _inp(x, name, ndim=1):
    """An input array of float64 (numpy array, or any sequence / nested sequence)."""
    if _np is not None and isinstance(x, _np.ndarray):
        if x.dtype != _np.float64:
            raise TypeError(f"{name}: dtype must be float64, not {x.dtype}")
        if not x.flags.c_contiguous:
            raise ValueError(f"{name}: array must be C-contiguous")
        if x.ndim != ndim:
            raise ValueError(f"{name}: expected {ndim}-D array, got shape {x.shape}")
        return _Buf(x.ctypes.data_as(_PD), x.size, x, x.shape)
    if ndim == 1:
        vals = [float(v) for v in x]
        shape = (len(vals),)
    else:
        rows = [[float(v) for v in r] for r in x]
        if len({len(r) for r in rows}) > 1:
            raise ValueError(f"{name}: rows of unequal length")
        shape = (len(rows), len(rows[0]) if rows else 0)
        vals = [v for r in rows for v in r]
    arr = (_D * max(len(vals), 1))(*vals)
    return _Buf(ctypes.cast(arr, _PD), len(vals), arr, shape)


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
    """E_n over an array x."""
    xb = _inp(x, "x")
    ob = _out(out, (xb.n,))
    _check(api.expn_array(n, xb.ptr, xb.n, ob.ptr))
    return _result(ob)


def planck_wn(wn, temp):
    """Planck intensity per unit wavenumber (erg s-1 cm-2 sr-1 cm) at wn (cm-1), temp (K)."""
    return api.planck_wn(wn, temp)


def planck_wn_2d(wn, temp, out=None):
    """B(wn, T) on a [nlayers][nwave] grid: temp has nlayers values, wn nwave."""
    w, t = _inp(wn, "wn"), _inp(temp, "temp")
    ob = _out(out, (t.n, w.n))
    _check(api.planck_wn_2d(w.ptr, w.n, t.ptr, t.n, ob.ptr))
    return _result(ob)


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
