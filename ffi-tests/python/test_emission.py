"""Emission through ctypes: optical depth, intensity, flux, cloud deck and
Jacobians, with their bad-input cases (standard library only)."""
import ctypes
import math
import unittest

from respect_ctypes import (D, ERR_BAD_LENGTH, ERR_BAD_OPTION, ERR_DOMAIN,
                            ERR_NON_FINITE, ERR_NOT_MONOTONIC,
                            ERR_NULL_POINTER, ERR_OVERLAP, I32, OK, PD, PI32,
                            SZ, arr, canary, declare, lib, untouched)

declare("respect_optical_depth", I32, PD, PD, SZ, SZ, SZ, D, PD, PI32)
declare("respect_optical_depth_pressure", I32, PD, PD, SZ, SZ, PD, SZ, SZ, D, PD, PI32)
declare("respect_intensity", I32, PD, PD, SZ, SZ, PI32, SZ, PD, SZ, I32, PD)
declare("respect_flux", I32, PD, PD, SZ, SZ, PI32, SZ, PD, PD, SZ, I32, PD)
declare("respect_flux_gauss", I32, PD, PD, SZ, SZ, PI32, SZ, SZ, I32, PD)
declare("respect_flux_e3", I32, PD, PD, SZ, SZ, PI32, SZ, PD)
declare("respect_gauss_legendre_mu", I32, SZ, PD, PD)
declare("respect_pyratbay_angles", I32, PD, PD)
declare("respect_cloud_deck", I32, PD, SZ, SZ, D, PD, PD, PI32, PI32)
declare("respect_intensity_jacobian", I32, PD, PD, SZ, SZ, PI32, SZ, PD, SZ, I32, PD, PD)
declare("respect_flux_jacobian", I32, PD, PD, SZ, SZ, PI32, SZ, PD, PD, SZ, I32, PD, PD)

TRAPEZOID, LINEAR = 0, 1
NL, NW = 4, 2


def iarr(values):
    values = list(values)
    return (ctypes.c_int32 * len(values))(*values)


class TestEmission(unittest.TestCase):
    def setUp(self):
        self.ext = arr([1, 2] * NL)
        self.alt = arr([3, 2, 1, 0])
        self.tau = canary(NL * NW)
        self.ideep = iarr([0] * NW)
        self.assertEqual(lib.respect_optical_depth(self.ext, self.alt, NL, NW, 0, 2.0, self.tau, self.ideep), OK)
        self.bb = arr([5.0] * (NL * NW))
        self.mu = arr([1.0, 0.5])

    def test_optical_depth(self):
        self.assertEqual(list(self.tau), [0, 0, 1, 2, 2, 4, 3, 6])
        self.assertEqual(list(self.ideep), [2, 1])
        tau, ideep = canary(NL * NW), iarr([0] * NW)
        p, g = arr([0.01, 0.1, 1.0, 10.0]), arr([980.0])
        self.assertEqual(lib.respect_optical_depth_pressure(self.ext, p, NL, NW, g, 1, 0, math.inf, tau, ideep), OK)
        self.assertAlmostEqual(tau[2], 0.09e6 / 980.0, delta=1e-12)

    def test_intensity_and_flux_isothermal(self):
        out = canary(2 * NW)
        self.assertEqual(lib.respect_intensity(self.tau, self.bb, NL, NW, None, 0, self.mu, 2, LINEAR, out), OK)
        for v in out:
            self.assertAlmostEqual(v / 5.0, 1.0, delta=1e-13)
        mu, w = canary(5), canary(5)
        self.assertEqual(lib.respect_pyratbay_angles(mu, w), OK)
        self.assertEqual(mu[0], 1.0)
        f = canary(NW)
        self.assertEqual(lib.respect_flux(self.tau, self.bb, NL, NW, self.ideep, 0, mu, w, 5, TRAPEZOID, f), OK)
        self.assertAlmostEqual(f[0] / (5 * math.pi), 1.0, delta=1e-13)
        self.assertEqual(lib.respect_flux_gauss(self.tau, self.bb, NL, NW, None, 0, 12, LINEAR, f), OK)
        self.assertAlmostEqual(f[1] / (5 * math.pi), 1.0, delta=1e-13)
        self.assertEqual(lib.respect_flux_e3(self.tau, self.bb, NL, NW, None, 0, f), OK)
        self.assertAlmostEqual(f[1] / (5 * math.pi), 1.0, delta=1e-13)
        gm, gw = canary(4), canary(4)
        self.assertEqual(lib.respect_gauss_legendre_mu(4, gm, gw), OK)
        self.assertAlmostEqual(sum(gw), math.pi, delta=1e-14)

    def test_jacobians(self):
        jac = canary(2 * NL * NW)
        self.assertEqual(lib.respect_intensity_jacobian(self.tau, self.bb, NL, NW, None, 0, self.mu, 2, LINEAR, None, jac), OK)
        self.assertAlmostEqual(sum(jac[0:NL * NW:NW]), 1.0, delta=1e-14)
        mu, w = canary(5), canary(5)
        lib.respect_pyratbay_angles(mu, w)
        fj = canary(NL * NW)
        self.assertEqual(lib.respect_flux_jacobian(self.tau, self.bb, NL, NW, None, 0, mu, w, 5, LINEAR, None, fj), OK)
        self.assertAlmostEqual(sum(fj[1::NW]), math.pi, delta=1e-13)

    def test_cloud_deck(self):
        p = arr([0.01, 0.1, 1.0, 10.0])
        ic = iarr([-1])
        ideep = iarr([3, 3])
        self.assertEqual(lib.respect_cloud_deck(p, NL, NW, 0.55, self.tau, self.bb, ideep, ic), OK)
        self.assertEqual((ic[0], list(ideep)), (2, [2, 2]))
        self.assertEqual(lib.respect_cloud_deck(p, NL, NW, 1e-3, self.tau, self.bb, ideep, ic), ERR_DOMAIN)
        self.assertEqual(lib.respect_cloud_deck(p, NL, NW, math.nan, self.tau, self.bb, ideep, ic), ERR_NON_FINITE)

    def test_bad_input(self):
        f = lib.respect_intensity
        t, b, mu = self.tau, self.bb, self.mu
        out = canary(2 * NW)
        cases = [
            ((None, b, NL, NW, None, 0, mu, 2, 0, out), ERR_NULL_POINTER),
            ((t, None, NL, NW, None, 0, mu, 2, 0, out), ERR_NULL_POINTER),
            ((t, b, NL, NW, None, 0, None, 2, 0, out), ERR_NULL_POINTER),
            ((t, b, NL, NW, None, 0, mu, 2, 0, None), ERR_NULL_POINTER),
            ((t, b, 0, NW, None, 0, mu, 2, 0, out), ERR_BAD_LENGTH),
            ((t, b, NL, 0, None, 0, mu, 2, 0, out), ERR_BAD_LENGTH),
            ((t, b, NL, NW, None, 0, mu, 0, 0, out), ERR_BAD_LENGTH),
            ((t, b, NL, NW, None, 0, mu, 2, 5, out), ERR_BAD_OPTION),
            ((t, b, NL, NW, None, NL, mu, 2, 0, out), ERR_DOMAIN),
            ((t, b, NL, NW, iarr([4, 1]), 0, mu, 2, 0, out), ERR_DOMAIN),
            ((t, b, NL, NW, iarr([0, 1]), 1, mu, 2, 0, out), ERR_DOMAIN),
            ((t, b, NL, NW, None, 0, arr([1.0, 0.0]), 2, 0, out), ERR_DOMAIN),
            ((t, b, NL, NW, None, 0, arr([1.0, 1.01]), 2, 0, out), ERR_DOMAIN),
            ((t, b, NL, NW, None, 0, arr([1.0, math.nan]), 2, 0, out), ERR_NON_FINITE),
            ((arr([0, 0, 1, 2, 0.5, 4, 3, 6]), b, NL, NW, None, 0, mu, 2, 1, out), ERR_NOT_MONOTONIC),
            ((arr([-1, 0, 1, 2, 2, 4, 3, 6]), b, NL, NW, None, 0, mu, 2, 1, out), ERR_DOMAIN),
            ((arr([0, 0, math.nan, 2, 2, 4, 3, 6]), b, NL, NW, None, 0, mu, 2, 1, out), ERR_NON_FINITE),
            ((t, arr([1] * 7 + [math.inf]), NL, NW, None, 0, mu, 2, 1, out), ERR_NON_FINITE),
            ((t, b, NL, NW, None, 0, mu, 2, 0, t), ERR_OVERLAP),
        ]
        for args, status in cases:
            self.assertEqual(f(*args), status, args)
        self.assertTrue(untouched(out))
        fl = canary(NW)
        self.assertEqual(lib.respect_flux_gauss(t, b, NL, NW, None, 0, 0, 1, fl), ERR_DOMAIN)
        self.assertEqual(lib.respect_flux_gauss(t, b, NL, NW, None, 0, 65, 1, fl), ERR_DOMAIN)
        self.assertEqual(lib.respect_flux_e3(t, b, NL, NW, None, 0, None), ERR_NULL_POINTER)
        self.assertTrue(untouched(fl))
        tau, ideep = canary(NL * NW), iarr([9, 9])
        self.assertEqual(lib.respect_optical_depth(self.ext, self.alt, NL, NW, NL, 1.0, tau, ideep), ERR_DOMAIN)
        self.assertEqual(lib.respect_optical_depth(self.ext, arr([3, 3, 1, 0]), NL, NW, 0, 1.0, tau, ideep), ERR_NOT_MONOTONIC)
        self.assertEqual(lib.respect_optical_depth(None, self.alt, NL, NW, 0, 1.0, tau, ideep), ERR_NULL_POINTER)
        self.assertTrue(untouched(tau) and list(ideep) == [9, 9])


if __name__ == "__main__":
    unittest.main()
