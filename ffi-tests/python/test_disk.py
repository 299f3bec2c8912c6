"""Disk integration through the Python module (with and without numpy)."""
import math
import pathlib
import sys
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "python"))
import respect  # noqa: E402


class TestDisk(unittest.TestCase):
    nodes = [0.2, 0.5, 0.9]

    def test_uniform_planet(self):
        inodes = [[[2.0] for _ in self.nodes] for _ in range(4)]
        f = respect.disk_flux_nodes(4, self.nodes, inodes, 1, [0.0, 0.5], nlat=64, nlon=128)
        for row in f:
            self.assertAlmostEqual(row[0] / (2.0 * math.pi), 1.0, delta=1e-3)

    def test_weights_sum_to_flux(self):
        w = respect.disk_weights(4, self.nodes, [0.3])
        rows = w[0].tolist() if respect.HAVE_NUMPY else w[0]
        self.assertEqual(len(rows), 4)
        total = sum(v for s in rows for v in s)
        f = respect.disk_flux_nodes(4, self.nodes, [1.0] * 12, 1, [0.3])
        self.assertAlmostEqual(total, f[0][0], delta=1e-12)

    def test_bad_input(self):
        with self.assertRaises(respect.BadLengthError):
            respect.disk_weights(5, self.nodes, [0.3])
        with self.assertRaises(respect.DomainError):
            respect.disk_weights(4, self.nodes, [1.3])
        with self.assertRaises(respect.NonFiniteError):
            respect.disk_weights(4, self.nodes, [math.nan])
        with self.assertRaises(respect.DomainError):
            respect.disk_weights(4, [0.5, 0.5, 0.9], [0.3])
        with self.assertRaises(ValueError):
            respect.disk_flux_nodes(4, self.nodes, [1.0] * 11, 1, [0.3])


if __name__ == "__main__":
    unittest.main()
