"""Temperature profiles through ctypes (standard library only): values,
Jacobians against central differences, and each bad-input status with
outputs untouched."""
import math
import unittest

from respect_ctypes import (ERR_BAD_LENGTH, ERR_BAD_OPTION, ERR_DOMAIN,
                            ERR_NON_FINITE, ERR_NOT_MONOTONIC,
                            ERR_NULL_POINTER, ERR_OVERLAP, I32, OK, PD, SZ,
                            arr, canary, declare, untouched)

guillot = declare("respect_tp_guillot", I32, PD, SZ, PD, PD, PD)
guillot_jac = declare("respect_tp_guillot_jacobian", I32, PD, SZ, PD, PD, PD, PD)
madhu = declare("respect_tp_madhu", I32, PD, SZ, PD, I32, PD)
madhu_jac = declare("respect_tp_madhu_jacobian", I32, PD, SZ, PD, I32, PD, PD)
isothermal = declare("respect_tp_isothermal", I32, PD, SZ, PD, PD)
isothermal_jac = declare("respect_tp_isothermal_jacobian", I32, PD, SZ, PD, PD, PD)

N = 61
P = arr(10.0 ** (-8.0 + 10.0 * i / (N - 1)) for i in range(N))
GP = [-2.0, -1.0, 0.5, 0.3, 1200.0, 100.0]
MP = [-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0]


def profile(f, params, flag=None):
    out = canary(N)
    args = (P, N, arr(params)) + ((None,) if flag is None else (flag,)) + (out,)
    assert f(*args) == OK
    return list(out)


class TestAtmosphere(unittest.TestCase):
    def test_guillot_upper_atmosphere(self):
        q = list(GP)
        q[0] = -7.0
        t = profile(guillot, q)
        top = (0.5 * GP[5] ** 4 + 0.5 * GP[4] ** 4
               * (1 + 0.7 * 10 ** GP[1] + 0.3 * 10 ** GP[2])) ** 0.25
        self.assertAlmostEqual(t[0] / top, 1.0, delta=1e-7)

    def test_guillot_jacobian(self):
        t, jac = canary(N), canary(6 * N)
        self.assertEqual(guillot_jac(P, N, arr(GP), None, t, jac), OK)
        self.assertEqual(list(t), profile(guillot, GP))
        for j, h in ((0, 1e-4), (1, 1e-4), (3, 1e-5), (5, 1e-2)):
            up, dn = list(GP), list(GP)
            up[j] += h
            dn[j] -= h
            tp, tm = profile(guillot, up), profile(guillot, dn)
            for i in range(N):
                fd = (tp[i] - tm[i]) / (2 * h)
                self.assertLessEqual(abs(jac[6 * i + j] - fd), 1e-6 * abs(fd) + 1e-8 * t[i] / h)

    def test_madhu(self):
        raw = profile(madhu, MP, 0)
        self.assertEqual(raw[0], MP[5])
        self.assertEqual(raw[-1], raw[-2])
        smooth = profile(madhu, MP, 1)
        self.assertGreater(smooth[0], raw[0])
        t, jac = canary(N), canary(6 * N)
        self.assertEqual(madhu_jac(P, N, arr(MP), 1, t, jac), OK)
        self.assertEqual(list(t), smooth)
        for i in range(N):
            self.assertAlmostEqual(jac[6 * i + 5], 1.0, delta=1e-14)

    def test_isothermal(self):
        t = canary(N)
        self.assertEqual(isothermal(P, N, arr([1500.0]), t), OK)
        self.assertEqual(list(t), [1500.0] * N)
        jac = canary(N)
        self.assertEqual(isothermal_jac(P, N, arr([1500.0]), None, jac), OK)
        self.assertEqual(list(jac), [1.0] * N)

    def test_bad_input(self):
        t, jac = canary(N), canary(6 * N)
        g, m = arr(GP), arr(MP)

        def with_(base, i, v):
            q = list(base)
            q[i] = v
            return arr(q)

        bad_p = list(P)
        bad_p[3] = bad_p[5]
        nonmono = arr(bad_p)
        bad_p[3] = -1.0
        negative = arr(bad_p)
        bad_p[3] = math.nan
        nanp = arr(bad_p)
        cases = [
            (guillot(None, N, g, None, t), ERR_NULL_POINTER),
            (guillot(P, N, None, None, t), ERR_NULL_POINTER),
            (guillot(P, N, g, None, None), ERR_NULL_POINTER),
            (guillot(P, 0, g, None, t), ERR_BAD_LENGTH),
            (guillot(P, N, g, None, P), ERR_OVERLAP),
            (guillot(P, N, with_(GP, 1, math.nan), None, t), ERR_NON_FINITE),
            (guillot(P, N, with_(GP, 4, -1.0), None, t), ERR_DOMAIN),
            (guillot(P, N, with_(GP, 5, -1.0), None, t), ERR_DOMAIN),
            (guillot(P, N, with_(GP, 3, 1.5), None, t), ERR_DOMAIN),
            (guillot(nanp, N, g, None, t), ERR_NON_FINITE),
            (guillot(negative, N, g, None, t), ERR_DOMAIN),
            (guillot(nonmono, N, g, None, t), ERR_NOT_MONOTONIC),
            (guillot(P, N, g, arr([0.0] * N), t), ERR_DOMAIN),
            (guillot_jac(P, N, g, None, t, None), ERR_NULL_POINTER),
            (guillot_jac(P, N, with_(with_(GP, 4, 0.0), 5, 0.0), None, t, jac), ERR_DOMAIN),
            (madhu(None, N, m, 1, t), ERR_NULL_POINTER),
            (madhu(P, N, None, 1, t), ERR_NULL_POINTER),
            (madhu(P, 0, m, 0, t), ERR_BAD_LENGTH),
            (madhu(P, 1, m, 1, t), ERR_BAD_LENGTH),
            (madhu(P, N, m, 3, t), ERR_BAD_OPTION),
            (madhu(P, N, with_(MP, 0, 1.0), 1, t), ERR_DOMAIN),  # p1 > p3
            (madhu(P, N, with_(MP, 4, 0.0), 1, t), ERR_DOMAIN),
            (madhu(P, N, with_(MP, 2, math.inf), 0, t), ERR_NON_FINITE),
            (madhu(nonmono, N, m, 1, t), ERR_NOT_MONOTONIC),
            (madhu(negative, N, m, 0, t), ERR_DOMAIN),
            (madhu_jac(P, N, m, 1, t, None), ERR_NULL_POINTER),
            (madhu_jac(P, N, with_(MP, 0, 1.0), 0, t, jac), ERR_DOMAIN),
            (isothermal(P, N, arr([-5.0]), t), ERR_DOMAIN),
            (isothermal(P, N, arr([math.nan]), t), ERR_NON_FINITE),
            (isothermal(P, N, None, t), ERR_NULL_POINTER),
            (isothermal(P, 0, arr([1.0]), t), ERR_BAD_LENGTH),
        ]
        for i, (got, want) in enumerate(cases):
            self.assertEqual(got, want, f"case {i}")
        self.assertTrue(untouched(t))
        self.assertTrue(untouched(jac))


if __name__ == "__main__":
    unittest.main()
