"""The Python module python/respect.py: library discovery, declarations,
exceptions, numpy and plain-sequence paths. Runs with and without numpy
(RESPECT_NO_NUMPY=1 forces the plain path)."""
import ctypes
import math
import pathlib
import re
import sys
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
import respect  # noqa: E402


class TestModule(unittest.TestCase):
    def test_every_header_function_is_declared(self):
        header = (ROOT / "include" / "respect.h").read_text()
        names = set(re.findall(r"\b(respect_\w+)\(", header))
        missing = sorted(names - set(respect._API))
        self.assertEqual(missing, [], "entry points missing from python/respect.py _API")
        extra = sorted(set(respect._API) - names)
        self.assertEqual(extra, [], "declared but not in the header")

    def test_version(self):
        cargo = (ROOT / "Cargo.toml").read_text()
        want = re.search(r'^version = "([^"]+)"', cargo, re.M).group(1)
        self.assertEqual(respect.version(), want)

    def test_scalars(self):
        self.assertAlmostEqual(respect.expn(1, 1.0), 0.21938393439552027368, delta=1e-16)
        self.assertTrue(math.isnan(respect.expn(-1, 1.0)))
        self.assertTrue(math.isnan(respect.planck_wn(1000.0, -1.0)))

    def test_planck_2d_shape_and_values(self):
        b = respect.planck_wn_2d([1000.0, 2000.0, 3000.0], [500.0, 1000.0])
        self.assertEqual(len(b), 2)
        self.assertEqual(len(b[0]), 3)
        self.assertEqual(b[1][2], respect.planck_wn(3000.0, 1000.0))

    def test_status_exceptions(self):
        with self.assertRaises(respect.DomainError) as cm:
            respect.planck_wn_2d([1000.0], [0.0])
        self.assertEqual(cm.exception.status, 4)
        self.assertIsInstance(cm.exception, ValueError)
        self.assertIn("domain", str(cm.exception))
        with self.assertRaises(respect.NonFiniteError):
            respect.planck_wn_2d([math.nan], [1000.0])
        with self.assertRaises(respect.BadLengthError):
            respect.expn_array(2, [])
        with self.assertRaises(respect.NonFiniteError):
            respect.expn_array(2, [1.0, math.nan])
        with self.assertRaises(respect.DomainError):
            respect.expn_array(2, [1.0, -1.0])
        with self.assertRaises(respect.DomainError):
            respect.expn_array(-1, [1.0])
        self.assertEqual(list(respect.expn_array(2, [0.0, math.inf])), [1.0, 0.0])

    def test_ctypes_out_written_in_place(self):
        out = (ctypes.c_double * 3)()
        respect.expn_array(2, [0.5, 1.0, 2.0], out=out)
        self.assertEqual(out[1], respect.expn(2, 1.0))
        with self.assertRaises(ValueError):
            respect.expn_array(2, [0.5, 1.0], out=out)
        with self.assertRaises(TypeError):
            respect.expn_array(2, [0.5], out=[0.0])

    @unittest.skipUnless(respect.HAVE_NUMPY, "numpy not available")
    def test_numpy(self):
        import numpy as np
        wn = np.linspace(1000.0, 3000.0, 5)
        t = np.array([500.0, 800.0, 1200.0])
        b = respect.planck_wn_2d(wn, t)
        self.assertIsInstance(b, np.ndarray)
        self.assertEqual(b.shape, (3, 5))
        out = np.zeros((3, 5))
        r = respect.planck_wn_2d(wn, t, out=out)
        self.assertIs(r, out)
        self.assertTrue(np.array_equal(out, b))
        with self.assertRaises(TypeError):
            respect.planck_wn_2d(wn.astype(np.float32), t)
        with self.assertRaises(ValueError):
            respect.planck_wn_2d(np.linspace(1000, 3000, 10)[::2], t)
        with self.assertRaises(ValueError):
            respect.planck_wn_2d(wn, t, out=np.zeros((5, 3)))
        with self.assertRaises(ValueError):
            respect.planck_wn_2d(wn, t, out=np.zeros((3, 10))[:, ::2])
        with self.assertRaises(TypeError):
            respect.planck_wn_2d(wn, t, out=np.zeros((3, 5), dtype=np.float32))
        with self.assertRaises(respect.NonFiniteError):
            respect.planck_wn_2d(np.array([np.nan]), t, out=None)


if __name__ == "__main__":
    unittest.main()
