"""Loads librespect through ctypes for the tests (standard library only).

The library path comes from RESPECT_LIB (set by capi/tests/ffi.rs), else the
build tree. Signatures are declared once here; tests import `lib` and the
status constants.
"""
import ctypes
import os
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _find():
    env = os.environ.get("RESPECT_LIB")
    if env:
        return env
    for prof in ("release", "debug"):
        p = ROOT / "target" / prof / "librespect.so"
        if p.exists():
            return str(p)
    raise RuntimeError("librespect.so not found: set RESPECT_LIB or run cargo build")


lib = ctypes.CDLL(_find())

D = ctypes.c_double
PD = ctypes.POINTER(ctypes.c_double)
PI32 = ctypes.POINTER(ctypes.c_int32)
SZ = ctypes.c_size_t
I32 = ctypes.c_int32

# Status codes (keep in sync with include/respect.h; test_core checks them).
OK = 0
ERR_NULL_POINTER = 1
ERR_BAD_LENGTH = 2
ERR_NON_FINITE = 3
ERR_DOMAIN = 4
ERR_NULLSPACE = 5
ERR_SINGULAR = 6
ERR_PANIC = 7
ERR_NOT_MONOTONIC = 8
ERR_NOT_PSD = 9
ERR_BAD_OPTION = 10
ERR_MISALIGNED = 11
ERR_OVERLAP = 12


def declare(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


declare("respect_status_message", ctypes.c_char_p, I32)
declare("respect_version", ctypes.c_char_p)
declare("respect_expn", D, I32, D)
declare("respect_expn_array", I32, I32, PD, SZ, PD)
declare("respect_planck_wn", D, D, D)
declare("respect_planck_wn_2d", I32, PD, SZ, PD, SZ, PD)


def arr(values):
    """A ctypes double array holding `values`."""
    values = list(values)
    return (D * len(values))(*values)


def canary(n):
    return arr([1234.5678] * n)


def untouched(buf):
    return all(v == 1234.5678 for v in buf)
