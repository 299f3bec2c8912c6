"""python/respect wrappers of Planck, optical depth, intensity, flux, cloud
deck and the emission Jacobians, against analytic columns and pure-Python
references; error paths."""
import math
import unittest

from _module_common import L, arr, close, logspace, planck, respect

NL, NW = 30, 4
P = logspace(-5.0, 2.0, NL)
WN = [1000.0, 2000.0, 3500.0, 5000.0]


def linear_column(a, b, tmax):
    """tau linear in layer index up to tmax, source B = a + b*tau: exact
    I(mu) = a + b mu (1 - exp(-T/mu)) (bottom emits B(T) e^(-T/mu))."""
    tau = [[tmax * k / (NL - 1)] * NW for k in range(NL)]
    bb = [[a[w] + b[w] * tau[k][w] for w in range(NW)] for k in range(NL)]
    return tau, bb


class TestEmission(unittest.TestCase):
    def test_planck(self):
        for wn in WN:
            for t in (300.0, 1500.0):
                self.assertTrue(close(respect.planck_wn(wn, t), planck(wn, t), 1e-13))
        b = L(respect.planck_wn_2d(arr(WN), arr([500.0, 900.0])))
        self.assertEqual(len(b), 2)
        self.assertTrue(all(close(b[1][w], planck(WN[w], 900.0), 1e-13) for w in range(NW)))

    def test_planck_wl_and_dt(self):
        from _module_common import C, H, KB
        for wl in (0.8, 1.4, 4.5, 20.0):
            for t in (300.0, 1500.0):
                lam = wl * 1e-4  # cm
                want = 2 * H * C * C / lam ** 5 / math.expm1(H * C / (lam * KB * t)) * 1e-4  # per micron
                self.assertTrue(close(respect.planck_wl(wl, t), want, 1e-13), (wl, t))
        for wn in WN:
            for t in (300.0, 1500.0):
                x = H * C * wn / (KB * t)
                want = planck(wn, t) * x * math.exp(x) / math.expm1(x) / t
                self.assertTrue(close(respect.planck_wn_dt(wn, t), want, 1e-12))
        temps = [500.0, 900.0]
        bl = L(respect.planck_wl_2d(arr([1.0, 2.0]), arr(temps)))
        self.assertEqual(bl[1][0], respect.planck_wl(1.0, 900.0))
        dt = L(respect.planck_wn_dt_2d(arr(WN), arr(temps)))
        self.assertEqual(dt[0][3], respect.planck_wn_dt(WN[3], 500.0))
        self.assertTrue(math.isnan(respect.planck_wl(-1.0, 300.0)))
        with self.assertRaises(respect.DomainError):
            respect.planck_wl_2d([0.0], [300.0])
        with self.assertRaises(respect.DomainError):
            respect.planck_wn_dt_2d([1000.0], [-3.0])
        with self.assertRaises(respect.BadLengthError):
            respect.planck_wn_dt_2d([], [300.0])

    def test_optical_depth_extinction(self):
        z = [1e8 * (1 - k / (NL - 1)) for k in range(NL)]  # decreasing altitude (cm)
        ext = [[1e-8 * (1 + w) * math.exp(k / 5) for w in range(NW)] for k in range(NL)]
        tau, ideep = respect.optical_depth(arr(ext), arr(z), itop=0, tau_max=5.0)
        tau, ideep = L(tau), L(ideep)
        for w in range(NW):
            acc, first = 0.0, NL - 1
            for k in range(1, NL):
                acc += 0.5 * (ext[k - 1][w] + ext[k][w]) * (z[k - 1] - z[k])
                if k <= ideep[w]:
                    self.assertTrue(close(tau[k][w], acc, 1e-12))
                if acc >= 5.0 and first == NL - 1:
                    first = k
            self.assertEqual(ideep[w], first)
            self.assertEqual(tau[0][w], 0.0)

    def test_optical_depth_pressure(self):
        kap = [[0.01 * (w + 1) for w in range(NW)] for _ in range(NL)]
        tau, ideep = respect.optical_depth_pressure(arr(kap), arr(P), 1000.0)
        tau = L(tau)
        for k in range(NL):
            for w in range(NW):
                want = 0.01 * (w + 1) * (P[k] - P[0]) * 1e6 / 1000.0
                self.assertTrue(close(tau[k][w], want, 1e-12, 1e-15))
        tau_g, _ = respect.optical_depth_pressure(kap, P, [1000.0] * NL)
        self.assertEqual(L(tau_g), tau)

    def test_intensity_linear_source_exact(self):
        a, b = [1.0, 2.0, 3.0, 4.0], [0.5, 0.1, 2.0, 0.0]
        tau, bb = linear_column(a, b, 8.0)
        mu = [1.0, 0.7, 0.3]
        i = L(respect.intensity(arr(tau), arr(bb), arr(mu), scheme="linear"))
        for j, m in enumerate(mu):
            for w in range(NW):
                want = a[w] + b[w] * m * (1 - math.exp(-8.0 / m))
                self.assertTrue(close(i[j][w], want, 1e-12), (j, w, i[j][w], want))
        it = L(respect.intensity(tau, bb, mu, scheme=respect.RT_TRAPEZOID))
        for j in range(len(mu)):
            for w in range(NW):  # the trapezoid (step dtau/mu) is close, exact only for a constant source
                self.assertTrue(close(it[j][w], i[j][w], 0.1 * (tau[1][0] / mu[j]) ** 2))
                if b[w] != 0.0:
                    self.assertNotEqual(it[j][w], i[j][w])
                else:
                    self.assertTrue(close(it[j][w], a[w], 1e-14))

    def test_angles_and_flux(self):
        mu, wt = respect.gauss_legendre_mu(6)
        mu, wt = L(mu), L(wt)
        self.assertTrue(close(sum(wt), math.pi, 1e-14))                    # I = 1
        self.assertTrue(close(sum(w * m for w, m in zip(wt, mu)), 2 * math.pi / 3, 1e-14))
        pmu, pwt = respect.pyratbay_angles()
        for m, deg in zip(L(pmu), (0, 20, 40, 60, 80)):
            self.assertTrue(close(m, math.cos(math.radians(deg)), 1e-15, 1e-16))
        a, b = [1.0, 2.0, 3.0, 4.0], [0.5, 0.1, 2.0, 0.0]
        tau, bb = linear_column(a, b, 60.0)  # effectively semi-infinite
        for w, f in enumerate(L(respect.flux_e3(arr(tau), arr(bb)))):
            self.assertTrue(close(f, math.pi * a[w] + 2 * math.pi * b[w] / 3, 1e-10))
        for w, f in enumerate(L(respect.flux_gauss(tau, bb, order=12, scheme="linear"))):
            self.assertTrue(close(f, math.pi * a[w] + 2 * math.pi * b[w] / 3, 1e-10))
        i = L(respect.intensity(tau, bb, mu, scheme="linear"))
        f = L(respect.flux(tau, bb, mu, wt, scheme="linear"))
        for w in range(NW):
            self.assertTrue(close(f[w], sum(wt[j] * i[j][w] for j in range(len(mu))), 1e-14))

    def test_ideep_and_itop(self):
        a, b = [1.0] * NW, [1.0] * NW
        tau, bb = linear_column(a, b, 8.0)
        full = L(respect.intensity(tau, bb, [1.0], scheme="linear"))
        cut = L(respect.intensity(tau, bb, [1.0], ideep=[NL - 1] * NW, scheme="linear"))
        self.assertEqual(full, cut)
        half = L(respect.intensity(tau, bb, [1.0], ideep=[NL // 2] * NW, scheme="linear"))
        t = tau[NL // 2][0]
        self.assertTrue(close(half[0][0], 1 + (1 - math.exp(-t)), 1e-12))

    def test_cloud_deck(self):
        tau = [[0.1 * k] * NW for k in range(NL)]
        bb = [[1.0 + k] * NW for k in range(NL)]
        ideep = [NL - 1] * NW
        pc = math.sqrt(P[10] * P[11])
        t2, b2, d2, icloud = respect.cloud_deck(arr(P), pc, arr(tau), arr(bb), arr(ideep, "int32") if respect.HAVE_NUMPY else ideep)
        self.assertEqual(icloud, 11)
        self.assertEqual(L(d2), [11] * NW)
        f = (pc - P[10]) / (P[11] - P[10])
        self.assertTrue(close(L(t2)[11][0], 0.1 * (10 + f), 1e-12))
        self.assertTrue(close(L(b2)[11][0], 11 + f, 1e-12))
        if not respect.HAVE_NUMPY:  # plain lists are copied, not modified
            self.assertEqual(bb[11][0], 12.0)
        with self.assertRaises(respect.DomainError):
            respect.cloud_deck(P, P[0] / 2, tau, bb, ideep)
        with self.assertRaises(ValueError):
            respect.cloud_deck(P, pc, tau, bb, ideep[:-1])
        with self.assertRaises(TypeError):
            respect.cloud_deck(P, pc, tau, bb, [1.5] * NW)

    def test_jacobians_fd(self):
        tau = [[0.2 * k * (1 + 0.3 * w) for w in range(NW)] for k in range(NL)]
        temp = [800.0 + 20 * k for k in range(NL)]
        bb = L(respect.planck_wn_2d(WN, temp))
        mu, wt = L(respect.pyratbay_angles()[0]), L(respect.pyratbay_angles()[1])
        ji = L(respect.intensity_jacobian(arr(tau), arr(bb), arr(mu)))
        jf = L(respect.flux_jacobian(arr(tau), arr(bb), arr(mu), arr(wt)))
        self.assertEqual((len(ji), len(ji[0]), len(ji[0][0])), (len(mu), NL, NW))
        for k in (0, 7, NL - 1):
            for w in range(NW):
                h = 1e-6 * bb[k][w]
                up = [row[:] for row in bb]
                dn = [row[:] for row in bb]
                up[k][w] += h
                dn[k][w] -= h
                iu, idn = L(respect.intensity(tau, up, mu)), L(respect.intensity(tau, dn, mu))
                for j in range(len(mu)):
                    fd = (iu[j][w] - idn[j][w]) / (2 * h)
                    # I is linear in B: the central difference is exact up to
                    # rounding, ~1e-16 I / h, i.e. 1e-10 of I/B in absolute terms
                    self.assertTrue(close(ji[j][k][w], fd, 1e-6, 1e-8), (j, k, w, ji[j][k][w], fd))
                fu, fdn = L(respect.flux(tau, up, mu, wt)), L(respect.flux(tau, dn, mu, wt))
                self.assertTrue(close(jf[k][w], (fu[w] - fdn[w]) / (2 * h), 1e-6, 1e-8))
        # dI/dT = dI/dB * dB/dT
        dbdt = [[2.0] * NW for _ in range(NL)]
        jt = L(respect.flux_jacobian(tau, bb, mu, wt, dbdt=dbdt))
        self.assertTrue(all(close(jt[k][w], 2 * jf[k][w], 1e-15) for k in range(NL) for w in range(NW)))
        jit = L(respect.intensity_jacobian(tau, bb, mu, dbdt=dbdt))
        self.assertTrue(close(jit[2][5][1], 2 * ji[2][5][1], 1e-15))
        # dF/dT_k with dbdt = planck_wn_dt_2d against a finite difference in T_k
        jft = L(respect.flux_jacobian(tau, bb, mu, wt, dbdt=respect.planck_wn_dt_2d(WN, temp)))
        k = 4
        up, dn = list(temp), list(temp)
        up[k] += 1e-3
        dn[k] -= 1e-3
        fu = L(respect.flux(tau, L(respect.planck_wn_2d(WN, up)), mu, wt))
        fd = L(respect.flux(tau, L(respect.planck_wn_2d(WN, dn)), mu, wt))
        for w in range(NW):
            self.assertTrue(close(jft[k][w], (fu[w] - fd[w]) / 2e-3, 1e-6, 1e-8))

    def test_errors(self):
        tau, bb = linear_column([1.0] * NW, [0.0] * NW, 5.0)
        with self.assertRaises(ValueError):
            respect.intensity(tau, bb[:-1], [1.0])                   # shape mismatch
        with self.assertRaises(ValueError):
            respect.intensity(tau, [r[:-1] for r in bb], [1.0])
        with self.assertRaises(ValueError):
            respect.flux(tau, bb, [1.0, 0.5], [1.0])                 # mu vs weights
        with self.assertRaises(ValueError):
            respect.intensity(tau, bb, [1.0], ideep=[0] * (NW + 1))
        with self.assertRaises(ValueError):
            respect.intensity(tau, bb, [1.0], scheme="simpson")
        with self.assertRaises(respect.BadOptionError):
            respect.intensity(tau, bb, [1.0], scheme=9)
        with self.assertRaises(respect.DomainError):
            respect.intensity(tau, bb, [0.0])
        with self.assertRaises(respect.DomainError):
            respect.flux_gauss(tau, bb, order=65)
        with self.assertRaises(respect.DomainError):
            respect.flux_gauss(tau, bb, order=0)
        bad = [r[:] for r in bb]
        bad[3][1] = math.inf
        with self.assertRaises(respect.NonFiniteError):
            respect.flux_e3(tau, bad)
        with self.assertRaises(respect.NotMonotonicError):
            respect.optical_depth([[1.0]] * 3, [1.0, 2.0, 3.0])
        with self.assertRaises(ValueError):
            respect.optical_depth([[1.0]] * 3, [3.0, 2.0])
        with self.assertRaises(ValueError):
            respect.optical_depth_pressure([[1.0]] * 3, [1.0, 2.0, 3.0], [1.0, 1.0])
        with self.assertRaises(respect.NonFiniteError):
            respect.planck_wn_2d([math.nan], [1000.0])
        with self.assertRaises(TypeError):
            respect.intensity(tau, bb, 1.0)

    @unittest.skipUnless(respect.HAVE_NUMPY, "numpy not available")
    def test_numpy_paths(self):
        import numpy as np
        tau, bb = (np.array(x) for x in linear_column([1.0] * NW, [1.0] * NW, 5.0))
        mu = np.array([1.0, 0.5])
        out = np.full((2, NW), -1.0)
        r = respect.intensity(tau, bb, mu, out=out)
        self.assertIs(r, out)
        ideep = np.full(NW, NL - 1, dtype=np.int32)
        self.assertTrue(np.array_equal(respect.intensity(tau, bb, mu, ideep=ideep), out))
        with self.assertRaises(TypeError):
            respect.intensity(tau, bb, mu, ideep=ideep.astype(np.int64))
        with self.assertRaises(TypeError):
            respect.intensity(tau.astype(np.float32), bb, mu)
        with self.assertRaises(ValueError):
            respect.intensity(np.asfortranarray(tau), bb, mu)
        with self.assertRaises(ValueError):
            respect.intensity(tau, bb, mu, out=np.empty((NW, 2)))
        with self.assertRaises(ValueError):
            respect.intensity(tau.ravel(), bb, mu)
        before = out.copy()
        with self.assertRaises(respect.DomainError):
            respect.intensity(tau, bb, np.array([1.0, -0.5]), out=out)
        self.assertTrue(np.array_equal(out, before))
        # cloud deck in place
        t2, b2, d2 = tau.copy(), bb.copy(), ideep.copy()
        rt, rb, rd, ic = respect.cloud_deck(np.array(P), P[10], t2, b2, d2)
        self.assertIs(rt, t2)
        self.assertIs(rd, d2)
        self.assertEqual(ic, 10)
        self.assertTrue(np.all(d2 == 10))


if __name__ == "__main__":
    unittest.main()
