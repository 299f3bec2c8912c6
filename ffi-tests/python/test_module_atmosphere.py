"""python/respect wrappers of the temperature profiles and their Jacobians,
against pure-Python formulas and finite differences; error paths."""
import math
import unittest

from _module_common import L, arr, close, e2, logspace, respect

P = logspace(-6.0, 2.0, 21)
GUILLOT = [-1.5, -0.8, -0.5, 0.3, 1400.0, 150.0]
MADHU = [-4.0, -2.0, 0.5, 0.6, 0.4, 1100.0]


def guillot_ref(p, th, g=1.0):
    kappa, g1, g2 = 10 ** th[0], 10 ** th[1], 10 ** th[2]
    alpha, tirr, tint = th[3], th[4], th[5]
    tau = kappa * p * 1e6 / g

    def xi(gam):
        x = gam * tau
        return 2.0 / 3.0 * (1 + (1 + (x / 2 - 1) * math.exp(-x)) / gam + gam * (1 - tau * tau / 2) * e2(x))
    return (0.75 * (tint ** 4 * (2.0 / 3.0 + tau) + tirr ** 4 * ((1 - alpha) * xi(g1) + alpha * xi(g2)))) ** 0.25


def madhu_ref(p, th, p0):
    c = math.log10(math.e)
    l1, l2, l3, a1, a2, t0 = th
    l0 = math.log10(p0)
    t1 = t0 + ((l1 - l0) / (a1 * c)) ** 2
    t2 = t1 - ((l1 - l2) / (a2 * c)) ** 2
    t3 = t2 + ((l3 - l2) / (a2 * c)) ** 2
    lp = math.log10(p)
    if lp < l1:
        return t0 + ((lp - l0) / (a1 * c)) ** 2
    if lp < l3:
        return t2 + ((lp - l2) / (a2 * c)) ** 2
    return t3


class TestProfiles(unittest.TestCase):
    def test_guillot_values(self):
        t = L(respect.tp_guillot(arr(P), arr(GUILLOT)))
        for p, v in zip(P, t):
            self.assertTrue(close(v, guillot_ref(p, GUILLOT), 1e-11), (p, v, guillot_ref(p, GUILLOT)))
        g = [2000.0] * len(P)
        tg = L(respect.tp_guillot(arr(P), arr(GUILLOT), gravity=arr(g)))
        for p, v in zip(P, tg):
            self.assertTrue(close(v, guillot_ref(p, GUILLOT, 2000.0), 1e-11))

    def test_guillot_jacobian_fd(self):
        t, jac = respect.tp_guillot_jacobian(arr(P), arr(GUILLOT))
        t, jac = L(t), L(jac)
        self.assertEqual(len(jac), len(P))
        self.assertEqual(len(jac[0]), 6)
        self.assertEqual(t, L(respect.tp_guillot(P, GUILLOT)))
        for j in range(6):
            h = 1e-6 * max(1.0, abs(GUILLOT[j]))
            up, dn = list(GUILLOT), list(GUILLOT)
            up[j] += h
            dn[j] -= h
            tu, td = L(respect.tp_guillot(P, up)), L(respect.tp_guillot(P, dn))
            for i in range(len(P)):
                fd = (tu[i] - td[i]) / (2 * h)
                self.assertTrue(close(jac[i][j], fd, 1e-5, 1e-6), (i, j, jac[i][j], fd))

    def test_madhu_values_and_smoothing(self):
        t = L(respect.tp_madhu(arr(P), arr(MADHU)))
        for p, v in zip(P, t):
            self.assertTrue(close(v, madhu_ref(p, MADHU, P[0]), 1e-12))
        ts = L(respect.tp_madhu(arr(P), arr(MADHU), smooth=True))
        self.assertNotEqual(ts, t)
        # smoothing preserves a constant profile deep down and stays within the raw range
        self.assertTrue(min(t) - 1e-9 <= min(ts) and max(ts) <= max(t) + 1e-9)
        self.assertEqual(ts, L(respect.tp_madhu(P, MADHU, smooth=respect.MADHU_SMOOTH)))

    def test_madhu_jacobian_fd(self):
        _, jac = respect.tp_madhu_jacobian(arr(P), arr(MADHU))
        jac = L(jac)
        for j in range(3, 6):  # a1, a2, T0 (the log-pressure knots are kinks on the grid)
            h = 1e-6 * abs(MADHU[j])
            up, dn = list(MADHU), list(MADHU)
            up[j] += h
            dn[j] -= h
            tu, td = L(respect.tp_madhu(P, up)), L(respect.tp_madhu(P, dn))
            for i in range(len(P)):
                fd = (tu[i] - td[i]) / (2 * h)
                self.assertTrue(close(jac[i][j], fd, 1e-5, 1e-6), (i, j))

    def test_isothermal(self):
        self.assertEqual(L(respect.tp_isothermal(arr(P), 1234.5)), [1234.5] * len(P))
        t, jac = respect.tp_isothermal_jacobian(arr(P), [900.0])
        self.assertEqual(L(t), [900.0] * len(P))
        self.assertEqual(L(jac), [[1.0]] * len(P))

    def test_errors(self):
        with self.assertRaises(ValueError):
            respect.tp_guillot(P, GUILLOT[:5])                  # wrong params length
        with self.assertRaises(ValueError):
            respect.tp_guillot(P, GUILLOT, gravity=[1.0, 2.0])  # mismatched gravity
        with self.assertRaises(respect.NotMonotonicError):
            respect.tp_guillot(list(reversed(P)), GUILLOT)
        with self.assertRaises(respect.NonFiniteError):
            respect.tp_guillot(P, GUILLOT[:5] + [math.nan])
        with self.assertRaises(respect.BadLengthError):
            respect.tp_guillot([], GUILLOT)
        with self.assertRaises(respect.DomainError):
            respect.tp_guillot_jacobian(P, GUILLOT[:4] + [0.0, 0.0])
        with self.assertRaises(respect.DomainError):
            respect.tp_madhu(P, [0.5, -2.0, -4.0, 0.6, 0.4, 1100.0])  # p1 > p3
        with self.assertRaises(respect.BadOptionError):
            respect.tp_madhu(P, MADHU, smooth=7)
        with self.assertRaises(respect.DomainError):
            respect.tp_isothermal(P, -5.0)
        with self.assertRaises(ValueError):
            respect.tp_isothermal(P, [1.0, 2.0])
        with self.assertRaises(TypeError):
            respect.tp_guillot("abc", GUILLOT)

    def test_every_status_has_its_exception(self):
        names = {1: "NullPointerError", 2: "BadLengthError", 3: "NonFiniteError", 4: "DomainError",
                 5: "NullspaceError", 6: "SingularError", 7: "PanicError", 8: "NotMonotonicError",
                 9: "NotPSDError", 10: "BadOptionError", 11: "MisalignedError", 12: "OverlapError"}
        for code, name in names.items():
            with self.assertRaises(getattr(respect, name)) as cm:
                respect._check(code)
            self.assertIsInstance(cm.exception, respect.RespectError)
            self.assertEqual(cm.exception.status, code)
            self.assertIn(respect.api.status_message(code).decode(), str(cm.exception))
        respect._check(0)

    @unittest.skipUnless(respect.HAVE_NUMPY, "numpy not available")
    def test_out_aliasing_an_input_is_rejected_not_copied(self):
        import numpy as np
        p = np.array(P)
        with self.assertRaises(respect.OverlapError):
            respect.tp_guillot(p, np.array(GUILLOT), out=p)
        self.assertEqual(p.tolist(), P)

    @unittest.skipUnless(respect.HAVE_NUMPY, "numpy not available")
    def test_numpy_paths(self):
        import numpy as np
        p = np.array(P)
        out = np.empty(len(P))
        r = respect.tp_guillot(p, np.array(GUILLOT), out=out)
        self.assertIs(r, out)
        jac = np.empty((len(P), 6))
        t, j = respect.tp_guillot_jacobian(p, np.array(GUILLOT), out=jac)
        self.assertIs(j, jac)
        with self.assertRaises(TypeError):
            respect.tp_guillot(p.astype(np.float32), np.array(GUILLOT))
        with self.assertRaises(ValueError):
            respect.tp_guillot(np.repeat(p, 2)[::2], np.array(GUILLOT))
        with self.assertRaises(ValueError):
            respect.tp_guillot(p, np.array(GUILLOT), out=np.empty(len(P) + 1))
        with self.assertRaises(ValueError):
            respect.tp_guillot_jacobian(p, np.array(GUILLOT), out=np.empty((6, len(P))))
        before = out.copy()
        with self.assertRaises(respect.NotMonotonicError):
            respect.tp_guillot(p[::-1].copy(), np.array(GUILLOT), out=out)
        self.assertTrue(np.array_equal(out, before))


if __name__ == "__main__":
    unittest.main()
