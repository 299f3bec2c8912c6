"""ctypes tests of the fourier entry points (standard library only)."""
import ctypes
import math
import unittest

from respect_ctypes import (D, PD, SZ, I32, arr, canary, declare, untouched, OK,
                            ERR_NULL_POINTER, ERR_BAD_LENGTH, ERR_NON_FINITE, ERR_DOMAIN,
                            ERR_NULLSPACE, ERR_SINGULAR, ERR_NOT_PSD)

U64 = ctypes.c_uint64
phase_curve = declare("respect_phase_curve", I32, PD, SZ, PD, SZ, PD)
longitude_map = declare("respect_longitude_map", I32, PD, SZ, PD, SZ, PD)
fourier_fit = declare("respect_fourier_fit", I32, PD, PD, PD, SZ, SZ, PD, PD, PD)
resolve = declare("respect_resolve_spectra", I32, PD, SZ, PD, PD, SZ, SZ, PD, SZ, PD, PD)
map_sigma = declare("respect_map_sigma", I32, PD, SZ, PD, SZ, PD)
montecarlo = declare("respect_montecarlo_map", I32, PD, PD, SZ, SZ, PD, SZ, SZ, U64, PD, SZ,
                     PD, SZ, PD, PD, PD)
difference = declare("respect_map_difference", I32, PD, PD, SZ, PD, SZ, PD, PD, PD)


def synth(nw=2):
    phase = [(i + 1) / 16 for i in range(15)]
    flux, err = [], []
    for p in phase:
        xi = 2 * math.pi * (p - 0.5)
        for j in range(nw):
            flux.append((1 + 0.1 * j) * (4e-4 + 2.5e-4 * math.cos(xi) + 6e-5 * math.cos(2 * xi)))
            err.append(5e-5)
    return phase, flux, err


class TestFourier(unittest.TestCase):
    def test_map_and_curve(self):
        c = arr([1.0, 0.2, -0.1, 0.05, 0.03])
        out = canary(2)
        self.assertEqual(longitude_map(c, 2, arr([0.0, 1.0]), 2, out), OK)
        want = 1 + 4 / math.pi * (0.2 * math.cos(1) + 0.1 * math.sin(1)) + 3 * (0.05 * math.cos(2) - 0.03 * math.sin(2))
        self.assertAlmostEqual(out[1], want, delta=1e-14)
        self.assertEqual(phase_curve(c, 2, arr([0.0]), 1, out), OK)
        self.assertAlmostEqual(out[0], 1.25, delta=1e-15)
        odd = arr([1, 0, 0, 0, 0, 0.1, 0])
        out = canary(1)
        self.assertEqual(longitude_map(odd, 3, arr([0.0]), 1, out), ERR_NULLSPACE)
        self.assertTrue(untouched(out))

    def test_fit(self):
        xi = [2 * math.pi * ((i + 1) / 16 - 0.5) for i in range(15)]
        y = [1 + 0.3 * math.cos(x) - 0.1 * math.sin(2 * x) for x in xi]
        c, v, chi2 = canary(5), canary(25), canary(1)
        self.assertEqual(fourier_fit(arr(xi), arr(y), arr([0.01] * 15), 15, 2, c, v, chi2), OK)
        for a, b in zip(c, [1, 0.3, 0, 0, -0.1]):
            self.assertAlmostEqual(a, b, delta=1e-12)
        c = canary(5)
        self.assertEqual(fourier_fit(arr([0.5] * 15), arr(y), arr([0.01] * 15), 15, 2, c, None, None), ERR_SINGULAR)
        self.assertEqual(fourier_fit(arr(xi), arr(y), arr([0.0] * 15), 15, 2, c, None, None), ERR_DOMAIN)
        self.assertEqual(fourier_fit(arr(xi), arr(y), arr([0.01] * 15), 4, 2, c, None, None), ERR_BAD_LENGTH)
        self.assertTrue(untouched(c))

    def test_pipeline(self):
        phase, flux, err = synth()
        r, e = canary(4), canary(4)
        self.assertEqual(resolve(arr(phase), 15, arr(flux), arr(err), 2, 2, arr([0.5, 0.0]), 2, r, e), OK)
        self.assertAlmostEqual(r[0], 4e-4 + 4 / math.pi * 2.5e-4 + 3 * 6e-5, delta=1e-14)
        r, e = canary(4), canary(4)
        bad = list(err)
        bad[-1] = float("nan")
        self.assertEqual(resolve(arr(phase), 15, arr(flux), arr(bad), 2, 2, arr([0.5, 0.0]), 2, r, e), ERR_NON_FINITE)
        bad[-1] = -1.0
        self.assertEqual(resolve(arr(phase), 15, arr(flux), arr(bad), 2, 2, arr([0.5, 0.0]), 2, r, e), ERR_DOMAIN)
        self.assertEqual(resolve(arr(phase), 4, arr(flux), arr(err), 2, 2, arr([0.5, 0.0]), 2, r, e), ERR_BAD_LENGTH)
        self.assertEqual(resolve(arr(phase), 15, arr(flux), arr(err), 0, 2, arr([0.5, 0.0]), 2, r, e), ERR_BAD_LENGTH)
        self.assertEqual(resolve(arr(phase), 15, arr(flux), arr(err), 2, 4, arr([0.5, 0.0]), 2, r, e), ERR_NULLSPACE)
        self.assertEqual(resolve(arr([0.2] * 15), 15, arr(flux), arr(err), 2, 2, arr([0.5, 0.0]), 2, r, e), ERR_SINGULAR)
        self.assertEqual(resolve(None, 15, arr(flux), arr(err), 2, 2, arr([0.5, 0.0]), 2, r, e), ERR_NULL_POINTER)
        self.assertTrue(untouched(r) and untouched(e))

    def test_covariance_and_mc(self):
        s = canary(1)
        self.assertEqual(map_sigma(arr([1, 2, 0, 2, 1, 0, 0, 0, 1]), 1, arr([0.0]), 1, s), ERR_NOT_PSD)
        self.assertTrue(untouched(s))
        c = arr([1.0, 0.1, 0.0])
        v = arr([1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4])
        m, sd = canary(1), canary(1)
        self.assertEqual(montecarlo(c, v, 1, 1, arr([0.0]), 1, 10000, 7, None, 0, None, 0, m, sd, None), OK)
        self.assertEqual(map_sigma(v, 1, arr([0.0]), 1, s), OK)
        self.assertLess(abs(sd[0] / s[0] - 1), 0.03)
        d, sdl, sbd = canary(1), canary(1), canary(1)
        self.assertEqual(difference(c, v, 1, arr([0.0]), 1, d, sdl, sbd), OK)
        self.assertAlmostEqual(d[0], (4 / math.pi - 1) * 0.1, delta=1e-15)


if __name__ == "__main__":
    unittest.main()
