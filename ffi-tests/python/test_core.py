"""Core conventions, E_n and Planck through ctypes (standard library only)."""
import math
import pathlib
import re
import unittest

from respect_ctypes import (D, ERR_BAD_LENGTH, ERR_DOMAIN, ERR_NON_FINITE,
                            ERR_NULL_POINTER, ERR_OVERLAP, I32, OK, PD, ROOT,
                            SZ, arr, canary, declare, lib, untouched)

declare("respect_planck_wn_dt", D, D, D)
declare("respect_planck_wl", D, D, D)
declare("respect_planck_wn_dt_2d", I32, PD, SZ, PD, SZ, PD)
declare("respect_planck_wl_2d", I32, PD, SZ, PD, SZ, PD)


class TestCore(unittest.TestCase):
    def test_status_codes_match_header(self):
        header = (ROOT / "include" / "respect.h").read_text()
        import respect_ctypes as rc
        for name, value in re.findall(r"RESPECT_(OK|ERR_\w+) = (\d+)", header):
            self.assertEqual(getattr(rc, name), int(value), name)
            self.assertNotEqual(lib.respect_status_message(int(value)), b"unknown status")

    def test_version(self):
        cargo = (ROOT / "Cargo.toml").read_text()
        want = re.search(r'^version = "([^"]+)"', cargo, re.M).group(1)
        self.assertEqual(lib.respect_version().decode(), want)

    def test_expn(self):
        self.assertAlmostEqual(lib.respect_expn(1, 1.0), 0.21938393439552027368, delta=1e-16)
        self.assertTrue(math.isnan(lib.respect_expn(-1, 1.0)))
        self.assertTrue(math.isnan(lib.respect_expn(1, -1.0)))
        self.assertTrue(math.isinf(lib.respect_expn(1, 0.0)))
        x = arr([0.5, 1.0, 2.0])
        out = canary(3)
        self.assertEqual(lib.respect_expn_array(2, x, 3, out), OK)
        self.assertEqual(out[1], lib.respect_expn(2, 1.0))

    def test_expn_bad_input(self):
        x = arr([0.5, 1.0, 2.0])
        out = canary(3)
        self.assertEqual(lib.respect_expn_array(2, None, 3, out), ERR_NULL_POINTER)
        self.assertEqual(lib.respect_expn_array(2, x, 3, None), ERR_NULL_POINTER)
        self.assertEqual(lib.respect_expn_array(2, x, 0, out), ERR_BAD_LENGTH)
        self.assertEqual(lib.respect_expn_array(2, x, 3, x), ERR_OVERLAP)
        self.assertTrue(untouched(out))

    def test_planck_2d(self):
        wn, temp = arr([1000.0, 2000.0]), arr([500.0, 1000.0, 1500.0])
        out = canary(6)
        self.assertEqual(lib.respect_planck_wn_2d(wn, 2, temp, 3, out), OK)
        self.assertEqual(out[5], lib.respect_planck_wn(2000.0, 1500.0))
        self.assertTrue(math.isnan(lib.respect_planck_wn(1000.0, 0.0)))

    def test_planck_2d_bad_input(self):
        wn, temp = arr([1000.0, 2000.0]), arr([500.0, 1000.0, 1500.0])
        out = canary(6)
        f = lib.respect_planck_wn_2d
        self.assertEqual(f(None, 2, temp, 3, out), ERR_NULL_POINTER)
        self.assertEqual(f(wn, 2, None, 3, out), ERR_NULL_POINTER)
        self.assertEqual(f(wn, 2, temp, 3, None), ERR_NULL_POINTER)
        self.assertEqual(f(wn, 0, temp, 3, out), ERR_BAD_LENGTH)
        self.assertEqual(f(wn, 2, temp, 0, out), ERR_BAD_LENGTH)
        for bad, status in [(math.nan, ERR_NON_FINITE), (math.inf, ERR_NON_FINITE),
                            (-math.inf, ERR_NON_FINITE), (-5.0, ERR_DOMAIN), (0.0, ERR_DOMAIN)]:
            self.assertEqual(f(wn, 2, arr([500.0, bad, 1.0]), 3, out), status)
        self.assertTrue(untouched(out))

    def test_planck_wl_and_dt(self):
        # B_lambda per micron = B_wn * wn^2 * 1e-4 at wn = 1e4 / wl
        bl = lib.respect_planck_wl(2.0, 1000.0)
        self.assertAlmostEqual(bl / (lib.respect_planck_wn(5000.0, 1000.0) * 5000.0**2 * 1e-4),
                               1.0, delta=1e-14)
        fd = (lib.respect_planck_wn(2000.0, 1200.001) - lib.respect_planck_wn(2000.0, 1199.999)) / 0.002
        self.assertAlmostEqual(lib.respect_planck_wn_dt(2000.0, 1200.0) / fd, 1.0, delta=1e-7)
        self.assertAlmostEqual(lib.respect_planck_wn(1000.0, 1000.0) / 3704.0256137208544, 1.0, delta=1e-15)
        self.assertEqual(lib.respect_planck_wn(1e6, 1.0), 0.0)
        self.assertGreater(lib.respect_planck_wn(480.0, 1.0), 0.0)
        for f, w, t in [(lib.respect_planck_wl, 0.0, 1000.0), (lib.respect_planck_wl, 1.0, -1.0),
                        (lib.respect_planck_wl, math.nan, 1.0), (lib.respect_planck_wn_dt, 1.0, 0.0),
                        (lib.respect_planck_wn_dt, -1.0, 1.0), (lib.respect_planck_wn_dt, 1.0, math.nan)]:
            self.assertTrue(math.isnan(f(w, t)), (f, w, t))

    def test_planck_dt_wl_2d(self):
        wn, temp = arr([1000.0, 2000.0]), arr([500.0, 1000.0, 1500.0])
        out = canary(6)
        self.assertEqual(lib.respect_planck_wn_dt_2d(wn, 2, temp, 3, out), OK)
        self.assertEqual(out[4], lib.respect_planck_wn_dt(1000.0, 1500.0))
        self.assertEqual(lib.respect_planck_wl_2d(wn, 2, temp, 3, out), OK)
        self.assertEqual(out[1], lib.respect_planck_wl(2000.0, 500.0))

    def test_planck_dt_wl_2d_bad_input(self):
        wn, temp = arr([1000.0, 2000.0]), arr([500.0, 1000.0, 1500.0])
        out = canary(6)
        for f in (lib.respect_planck_wn_dt_2d, lib.respect_planck_wl_2d):
            self.assertEqual(f(None, 2, temp, 3, out), ERR_NULL_POINTER)
            self.assertEqual(f(wn, 2, None, 3, out), ERR_NULL_POINTER)
            self.assertEqual(f(wn, 2, temp, 3, None), ERR_NULL_POINTER)
            self.assertEqual(f(wn, 0, temp, 3, out), ERR_BAD_LENGTH)
            self.assertEqual(f(wn, 2, temp, 0, out), ERR_BAD_LENGTH)
            self.assertEqual(f(wn, 2, temp, 3, wn), ERR_OVERLAP)
            for bad, st in [(math.nan, ERR_NON_FINITE), (math.inf, ERR_NON_FINITE),
                            (-5.0, ERR_DOMAIN), (0.0, ERR_DOMAIN)]:
                self.assertEqual(f(wn, 2, arr([500.0, bad, 1.0]), 3, out), st)
            self.assertEqual(f(arr([1.0, -1.0]), 2, temp, 3, out), ERR_DOMAIN)
        self.assertEqual(lib.respect_planck_wl_2d(arr([1.0, 0.0]), 2, temp, 3, out), ERR_DOMAIN)
        self.assertTrue(untouched(out))


if __name__ == "__main__":
    unittest.main()
