"""Core conventions, E_n and Planck through ctypes (standard library only)."""
import math
import pathlib
import re
import unittest

from respect_ctypes import (ERR_BAD_LENGTH, ERR_DOMAIN, ERR_NON_FINITE,
                            ERR_NULL_POINTER, ERR_OVERLAP, OK, ROOT, arr,
                            canary, lib, untouched)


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


if __name__ == "__main__":
    unittest.main()
