"""Drop-in replacements, backed by respect, for the Pyrat Bay 2.x calls of a
plane-parallel emission forward model:

- ``blackbody_wn_2D(wn, temp, B=None, last=None)`` as
  ``pyratbay.spectrum.blackbody_wn_2D`` (``pyratbay.lib._blackbody``);
- ``intensity(tau, ideep, planck, mu, rtop)`` as
  ``pyratbay.lib._trapezoid.intensity`` (the trapezoid scheme, identical
  arithmetic to Pyrat Bay's);
- ``Guillot(pressure, gravity=None)``, ``Madhu(pressure)`` and
  ``Isothermal(pressure)`` as ``pyratbay.atmosphere.tmodels``: construct
  once on a pressure grid (bar), then call with the parameter vector; the
  call returns a new temperature array (K) and keeps it in ``.temperature``.

``patch()`` installs all of them into an imported Pyrat Bay (and returns a
function that undoes it); use it as a context manager with ``patched()``.

Behaviour matches Pyrat Bay 2.1.2 (tests/pyratbay_dropin), with these
documented differences:

- Planck constants: respect uses CODATA 2018 (h = 6.62607015e-27 erg s,
  k = 1.380649e-16 erg/K). Pyrat Bay 2.1.2's compiled blackbody uses
  h = 6.6260755e-27 and k = 1.380658e-16 (the CODATA 1986 values), so
  B_respect / B_pyratbay - 1 = (h18/h86) expm1(x86)/expm1(x18) - 1, x = hc wn / kT:
  -6.52e-6 in the Rayleigh-Jeans limit (k only), -8.1e-7 - 5.71e-6 x in the
  Wien limit: -8.3e-5 at 1000 cm-1 and 100 K (x = 14.4), -2.5e-3 at x = 431.
  tests/pyratbay_dropin measures it and checks this formula to 1e-10.
- ``Madhu`` with p1 > p3 returns zeros as Pyrat Bay does (respect itself
  reports this as a DomainError).
- Invalid input (NaN, non-monotonic pressure, T <= 0 in Planck) raises the
  respect exception (a ValueError) where Pyrat Bay would return NaN or
  garbage.

Requires numpy (as Pyrat Bay does).
"""
import numpy as np

import respect

__all__ = ["blackbody_wn_2D", "intensity", "Guillot", "Madhu", "Isothermal", "patch", "patched"]


def _f64(x, name):
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.ndim != 1:
        raise ValueError(f"{name}: a 1-D array expected, got shape {a.shape}")
    return a


def blackbody_wn_2D(wn, temp, B=None, last=None):
    """Planck emission B[nlayers][nwave] (erg s-1 sr-1 cm-2 cm) at wavenumbers
    `wn` (cm-1) and layer temperatures `temp` (K). When `B` is given it is
    filled in place (float64, C-contiguous, shape (nlayers, nwave)) and 1 is
    returned (as Pyrat Bay's extension does); `last[w]`, when given, is the last layer evaluated at
    wavenumber w (deeper rows of B are left as they are)."""
    wn, temp = _f64(wn, "wn"), _f64(temp, "temp")
    shape = (temp.size, wn.size)
    if B is None:
        if last is not None:
            raise ValueError("last requires B")  # Pyrat Bay segfaults here
        return respect.planck_wn_2d(wn, temp)
    if not isinstance(B, np.ndarray) or B.dtype != np.float64:
        raise TypeError("B: a float64 numpy array expected")
    if last is None:
        respect.planck_wn_2d(wn, temp, out=B)
        return 1
    last = np.asarray(last)
    if last.shape != (wn.size,):
        raise ValueError(f"last: shape {last.shape}, expected ({wn.size},)")
    if B.shape != shape:
        raise ValueError(f"B: shape {B.shape}, expected {shape}")
    full = respect.planck_wn_2d(wn, temp)
    rows = np.arange(temp.size)[:, None] <= last[None, :]
    B[rows] = full[rows]
    return 1


def intensity(tau, ideep, planck, mu, rtop):
    """Emergent intensity [nmu][nwave] (erg s-1 cm-2 cm sr-1) of the column
    (optical depth `tau` and `planck` [nlayers][nwave], bottom layers `ideep`,
    top layer `rtop`) at the cosines `mu`, by Pyrat Bay's trapezoid scheme."""
    tau = np.ascontiguousarray(tau, dtype=np.float64)
    planck = np.ascontiguousarray(planck, dtype=np.float64)
    ideep = np.ascontiguousarray(ideep, dtype=np.int32)
    mu = _f64(mu, "mu")
    return respect.intensity(tau, planck, mu, ideep=ideep, itop=int(rtop), scheme="trapezoid")


class _Model:
    npars = 0

    def _check(self, params):
        if np.size(params) != self.npars:
            raise ValueError(
                f"Number of temperature parameters ({np.size(params)}) does not match the "
                f"required number of parameters ({self.npars}) of the {self.name} model")
        return np.ascontiguousarray(np.ravel(params), dtype=np.float64)


class Guillot(_Model):
    """Guillot (2010) / Line et al. (2013) profile on `pressure` (bar), with
    `gravity` (cm s-2; None for 1, a scalar, or one value per layer).
    Parameters: log10 kappa', log10 gamma1, log10 gamma2, alpha, T_irr, T_int."""

    name = "guillot"
    pnames = ["log_kappa'", "log_gamma1", "log_gamma2", "alpha", "T_irr", "T_int"]
    npars = 6

    def __init__(self, pressure, gravity=None):
        self.pressure = np.ascontiguousarray(pressure, dtype=np.float64)
        if gravity is None:
            gravity = np.ones(self.pressure.size)
        elif np.isscalar(gravity):
            gravity = np.full(self.pressure.size, float(gravity))
        self.gravity = np.ascontiguousarray(gravity, dtype=np.float64)
        self.temperature = np.zeros(self.pressure.size)

    def __call__(self, params):
        respect.tp_guillot(self.pressure, self._check(params), self.gravity, out=self.temperature)
        return np.copy(self.temperature)


class Madhu(_Model):
    """Madhusudhan & Seager (2009) profile on `pressure` (bar) with Pyrat Bay's
    Gaussian smoothing. Parameters: log10 p1, log10 p2, log10 p3, a1, a2, T0."""

    name = "madhu"
    pnames = ["log_p1", "log_p2", "log_p3", "a1", "a2", "T0"]
    npars = 6

    def __init__(self, pressure):
        self.pressure = np.ascontiguousarray(pressure, dtype=np.float64)
        self.temperature = np.zeros(self.pressure.size)

    def __call__(self, params):
        theta = self._check(params)
        if theta[0] > theta[2]:  # Pyrat Bay returns zeros for overlapping layers
            self.temperature[:] = 0.0
        else:
            respect.tp_madhu(self.pressure, theta, smooth=True, out=self.temperature)
        return np.copy(self.temperature)


class Isothermal(_Model):
    """Isothermal profile on `pressure` (bar). Parameter: T0."""

    name = "isothermal"
    pnames = ["T_iso"]
    npars = 1

    def __init__(self, pressure):
        self.pressure = np.ascontiguousarray(pressure, dtype=np.float64)
        self.temperature = np.zeros(self.pressure.size)

    def __call__(self, params):
        respect.tp_isothermal(self.pressure, self._check(params), out=self.temperature)
        return np.copy(self.temperature)


def patch(planck=True, rt=True, profiles=True):
    """Installs the drop-ins into an imported Pyrat Bay 2.x; returns a
    function that restores the originals."""
    import pyratbay.atmosphere.tmodels as tm
    import pyratbay.lib._trapezoid as trap
    import pyratbay.spectrum as ps
    import pyratbay.spectrum.blackbody as psb

    saved = []

    def put(obj, name, value):
        saved.append((obj, name, getattr(obj, name)))
        setattr(obj, name, value)
    if planck:
        put(ps, "blackbody_wn_2D", blackbody_wn_2D)
        put(psb, "blackbody_wn_2D", blackbody_wn_2D)
    if rt:
        put(trap, "intensity", intensity)
    if profiles:
        put(tm, "Guillot", Guillot)
        put(tm, "Madhu", Madhu)
        put(tm, "Isothermal", Isothermal)

    def unpatch():
        for obj, name, value in reversed(saved):
            setattr(obj, name, value)
    return unpatch


class patched:
    """``with respect_pyratbay.patched(): ...`` runs Pyrat Bay with the drop-ins."""

    def __init__(self, **kw):
        self.kw = kw

    def __enter__(self):
        self._undo = patch(**self.kw)
        return self

    def __exit__(self, *exc):
        self._undo()
        return False
