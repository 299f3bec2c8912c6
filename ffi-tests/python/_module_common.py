"""Shared helpers of the test_module_*.py tests (not a test file itself):
the package import, list conversion and pure-Python references."""
import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
import respect  # noqa: E402

# CODATA 2018 (exact SI values) in cgs
H = 6.62607015e-27
C = 2.99792458e10
KB = 1.380649e-16


def L(x):
    """A result as nested lists (numpy arrays or lists alike)."""
    return x.tolist() if hasattr(x, "tolist") else x


def arr(x, np_dtype=None):
    """The input as a numpy array when numpy is in use, else the list."""
    if respect.HAVE_NUMPY:
        import numpy as np
        return np.array(x, dtype=np_dtype or np.float64)
    return x


def planck(wn, t):
    """B_wn (erg s-1 cm-2 sr-1 cm), CODATA 2018."""
    return 2.0 * H * C * C * wn ** 3 / math.expm1(H * C * wn / (KB * t))


def e1(x):
    """E1(x) by its power series (x < 1) or continued fraction (x >= 1)."""
    if x < 1.0:
        s, term, k = 0.0, 1.0, 1
        while True:
            term *= -x / k
            d = term / k
            s += d
            if abs(d) < 1e-18 * abs(s) + 1e-300:
                break
            k += 1
        return -0.57721566490153286061 - math.log(x) - s
    # modified Lentz on E1(x) = e^-x / (x + 1/(1 + 1/(x + 2/(1 + 2/(x + ...)))))
    b = x + 1.0
    c = 1e300
    d = 1.0 / b
    h = d
    for i in range(1, 200):
        a = -i * i
        b += 2.0
        d = 1.0 / (a * d + b)
        c = b + a / c
        de = c * d
        h *= de
        if abs(de - 1.0) < 1e-16:
            break
    return h * math.exp(-x)


def e2(x):
    return math.exp(-x) - x * e1(x)


def close(a, b, rel, abs_=0.0):
    return abs(a - b) <= rel * abs(b) + abs_


def logspace(a, b, n):
    return [10.0 ** (a + (b - a) * i / (n - 1)) for i in range(n)]
