"""python/respect wrappers of the Fourier maps, fits, pipeline, Stevenson
conversions, Monte Carlo, map minimum and disk integration, against
pure-Python formulas; error paths."""
import math
import random
import unittest

from _module_common import L, arr, close, respect

COEF = [1.0, 0.3, 0.05, -0.04, 0.02]          # F0, C1, D1, C2, D2
def transfer(k):
    return math.pi / 4 if k == 1 else math.cos(k * math.pi / 2) / (1 - k * k)


def curve(coef, xi):
    n = (len(coef) - 1) // 2
    return coef[0] + sum(coef[2 * k - 1] * math.cos(k * xi) + coef[2 * k] * math.sin(k * xi) for k in range(1, n + 1))


def jmap(coef, phi):
    n = (len(coef) - 1) // 2
    return coef[0] + sum((coef[2 * k - 1] * math.cos(k * phi) - coef[2 * k] * math.sin(k * phi)) / transfer(k)
                         for k in range(1, n + 1))


XI = [2 * math.pi * (i / 15 - 0.5) for i in range(15)]
PHI = [2 * math.pi * i / 12 - math.pi for i in range(12)]


class TestFourier(unittest.TestCase):
    def test_transfer_factor_convention(self):
        # T_2 = 1/3 as documented; T_1 follows from the k=1 map of a pure cos
        j = L(respect.longitude_map([0.0, 1.0, 0.0], [0.0]))[0]
        self.assertTrue(close(1.0 / j, transfer(1), 1e-14), j)

    def test_phase_curve_and_map(self):
        f = L(respect.phase_curve(arr(COEF), arr(XI)))
        for x, v in zip(XI, f):
            self.assertTrue(close(v, curve(COEF, x), 1e-14, 1e-15))
        j = L(respect.longitude_map(arr(COEF), arr(PHI)))
        for p, v in zip(PHI, j):
            self.assertTrue(close(v, jmap(COEF, p), 1e-13, 1e-15))

    def test_sigmas_and_difference(self):
        sig = [0.01, 0.02, 0.03, 0.015, 0.005]
        sd = L(respect.map_sigma_diag(arr(sig), arr(PHI)))
        cov = [[sig[i] ** 2 if i == j else 0.0 for j in range(5)] for i in range(5)]
        sf = L(respect.map_sigma(arr(cov), arr(PHI)))
        for k, p in enumerate(PHI):
            # the map is linear in the coefficients: g_m = J(phi) of the m-th unit vector
            g = [jmap([1.0 if i == m else 0.0 for i in range(5)], p) for m in range(5)]
            want = math.sqrt(sum((g[i] * sig[i]) ** 2 for i in range(5)))
            self.assertTrue(close(sd[k], want, 1e-12))
            self.assertTrue(close(sf[k], want, 1e-12))
        d, s1, s2 = respect.map_difference(arr(COEF), arr(cov), arr(PHI))
        for k, p in enumerate(PHI):
            self.assertTrue(close(L(d)[k], jmap(COEF, p) - curve(COEF, -p), 1e-12, 1e-14))
            self.assertTrue(L(s1)[k] >= 0 and L(s2)[k] >= 0)
        with self.assertRaises(respect.NotPSDError):
            respect.map_sigma([[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]], PHI)

    def test_fit_and_select_order(self):
        rng = random.Random(7)
        y = [curve(COEF, x) for x in XI]
        coef, cov, chi2 = respect.fourier_fit(arr(XI), arr(y), arr([0.01] * 15), 2)
        for a, b in zip(L(coef), COEF):
            self.assertTrue(close(a, b, 1e-10, 1e-12))
        self.assertLess(chi2, 1e-16)
        self.assertEqual(len(L(cov)), 5)
        self.assertTrue(all(L(cov)[i][i] > 0 for i in range(5)))
        c1 = [1.0, 0.3, 0.05]
        y1 = [curve(c1, x) + rng.gauss(0, 0.001) for x in XI]
        best, bic, aic = respect.select_order(XI, y1, [0.001] * 15, 3)
        self.assertEqual(best, 1)
        _, _, chi = respect.fourier_fit(XI, y1, [0.001] * 15, 1)
        self.assertTrue(close(bic, chi + 3 * math.log(15), 1e-12))
        self.assertTrue(close(aic, chi + 2 * 3, 1e-12))

    def test_stevenson_conversions(self):
        period, t_e = 0.8135, 0.40675
        p14 = [1e-3, 4e-4, 10.0]
        coef, cov = respect.stevenson2014_to_fourier(arr(p14), arr([1e-5, 1e-5, 1.0]), period)
        for t in (0.0, 0.2, 0.5, 0.77):
            xi = 2 * math.pi * t / period  # t measured from eclipse
            want = p14[0] + p14[1] * math.cos(2 * math.pi / period * (t - p14[2] / 1440.0))
            self.assertTrue(close(curve(L(coef), xi), want, 1e-12))
        p17 = [2e-3, 5e-4, 0.45, 1e-4, 0.38]
        coef, cov = respect.stevenson2017_to_fourier(arr(p17), arr([1e-5] * 5), period, t_e)
        for t in (0.1, 0.3, 0.5, 0.9):
            xi = 2 * math.pi * (t - t_e) / period
            want = (p17[0] + p17[1] * math.cos(2 * math.pi / period * (t - p17[2]))
                    + p17[3] * math.cos(4 * math.pi / period * (t - p17[4])))
            self.assertTrue(close(curve(L(coef), xi), want, 1e-12))
        self.assertEqual(len(L(cov)), 5)
        with self.assertRaises(ValueError):
            respect.stevenson2017_to_fourier(p17[:4], [1e-5] * 4, period, t_e)

    def test_resolve_spectra(self):
        phase = [i / 15 + 0.02 for i in range(15)]
        nw = 3
        coefs = [[1.0 + w, 0.3, 0.05 * w] for w in range(nw)]
        flux = [[curve(coefs[w], 2 * math.pi * (p - 0.5)) for w in range(nw)] for p in phase]
        err = [[0.01] * nw for _ in phase]
        outp = [k / 8 for k in range(8)]
        res, rerr = respect.resolve_spectra(arr(phase), arr(flux), arr(err), 1, arr(outp))
        res, rerr = L(res), L(rerr)
        self.assertEqual((len(res), len(res[0])), (8, nw))
        for k, p in enumerate(outp):
            for w in range(nw):
                self.assertTrue(close(res[k][w], jmap(coefs[w], -2 * math.pi * (p - 0.5)), 1e-10, 1e-12))
                self.assertGreater(rerr[k][w], 0.0)
        with self.assertRaises(ValueError):
            respect.resolve_spectra(phase[:-1], flux, err, 1, outp)
        with self.assertRaises(ValueError):
            respect.resolve_spectra(phase, flux, err[:-1], 1, outp)
        with self.assertRaises(respect.NullspaceError):
            respect.resolve_spectra(phase, flux, err, 3, outp)
        with self.assertRaises(respect.BadLengthError):
            respect.resolve_spectra(phase, flux, err, 1, [])

    def test_map_minimum(self):
        phi_min, j_min = respect.map_minimum(arr(COEF))
        grid = [2 * math.pi * i / 20000 for i in range(20000)]
        jg = min(jmap(COEF, p) for p in grid)
        self.assertTrue(0.0 <= phi_min < 2 * math.pi)
        self.assertTrue(close(j_min, jmap(COEF, phi_min), 1e-13))
        self.assertTrue(j_min <= jg + 1e-15 and jg - j_min < 1e-7)
        with self.assertRaises(respect.NullspaceError):
            respect.longitude_map([1.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.0], PHI)

    def test_montecarlo(self):
        c = [[1.0, 0.2, 0.05], [0.5, 0.1, 0.0]]
        s = [0.01, 0.02, 0.005]
        cov = [[[s[i] ** 2 if i == j else 0.0 for j in range(3)] for i in range(3)]] * 2
        phi = [0.0, 1.0, 2.5]
        mean, sd, pct = respect.montecarlo_map(arr(c), arr(cov), arr(phi), 4000, 11, [50.0])
        mean2, _, _ = respect.montecarlo_map(c, cov, phi, 4000, 11, [50.0])
        self.assertEqual(L(mean), L(mean2))  # seeded: reproducible
        sig = [L(respect.map_sigma_diag(s, phi)) for _ in c]
        for w in range(2):
            jm = L(respect.longitude_map(c[w], phi))
            for k in range(3):
                self.assertLess(abs(L(mean)[k][w] - jm[k]), 5 * sig[w][k] / math.sqrt(4000))
                self.assertTrue(close(L(sd)[k][w], sig[w][k], 0.06))
                self.assertLess(abs(L(pct)[0][k][w] - jm[k]), 5 * sig[w][k] / math.sqrt(4000) * 1.3)
        m0, s0, p0 = respect.montecarlo_map(c, cov, phi, 100, 1)
        self.assertIsNone(p0)
        frac = L(respect.nonnegative_fraction(arr([[1.0, 0.1, 0.0], [-1.0, 0.1, 0.0]]), arr(cov), 500, 3))
        self.assertEqual(frac, [1.0, 0.0])
        with self.assertRaises(ValueError):
            respect.montecarlo_map(c, cov[:1], phi, 100, 1)
        with self.assertRaises(respect.NotPSDError):
            respect.montecarlo_map([[1.0, 0.0, 0.0]], [[[-1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]], phi, 10, 1)

    def test_montecarlo_stevenson(self):
        period, t_e = 0.8135, 0.40675
        p17 = [[2e-3, 5e-4, 0.45, 1e-4, 0.38]]
        s17 = [[1e-6, 1e-6, 1e-5, 1e-6, 1e-5]]
        phi = [0.0, 1.5]
        mean, sd, pct = respect.montecarlo_map_stevenson2017(arr(p17), arr(s17), period, t_e, arr(phi), 2000, 5, [16, 84])
        coef, _ = respect.stevenson2017_to_fourier(p17[0], s17[0], period, t_e)
        jm = L(respect.longitude_map(coef, phi))
        for k in range(2):
            self.assertLess(abs(L(mean)[k][0] - jm[k]), 5 * L(sd)[k][0] / math.sqrt(2000) + 1e-12)
            self.assertTrue(L(pct)[0][k][0] < L(mean)[k][0] < L(pct)[1][k][0])
        p14 = [[1e-3, 4e-4, 10.0]]
        mean, sd, _ = respect.montecarlo_map_stevenson2014(p14, [[1e-6, 1e-6, 0.5]], period, phi, 2000, 5)
        coef, _ = respect.stevenson2014_to_fourier(p14[0], [1e-6, 1e-6, 0.5], period)
        jm = L(respect.longitude_map(coef, phi))
        for k in range(2):
            self.assertLess(abs(L(mean)[k][0] - jm[k]), 5 * L(sd)[k][0] / math.sqrt(2000) + 1e-12)
        with self.assertRaises(ValueError):
            respect.montecarlo_map_stevenson2014(p17, s17, period, phi, 10, 1)

    def test_disk(self):
        nodes = [0.2, 0.6, 1.0]
        w = L(respect.disk_weights(4, arr(nodes), arr([0.5]), nlat=16, nlon=32))
        self.assertEqual((len(w), len(w[0]), len(w[0][0])), (1, 4, 3))
        # a uniform unit intensity: the disk-integrated flux is pi R^2 / R^2 ... = sum of weights
        total = sum(sum(r) for r in w[0])
        inodes = [[[1.0] for _ in nodes] for _ in range(4)]
        f = L(respect.disk_flux_nodes(4, nodes, arr(inodes), 1, [0.5], nlat=16, nlon=32))
        self.assertTrue(close(f[0][0], total, 1e-13))
        with self.assertRaises(ValueError):
            respect.disk_flux_nodes(4, nodes, [1.0] * 5, 1, [0.5])

    def test_disk_flux(self):
        # isothermal slices, LINEAR scheme: I = B at every mu, so F = pi B (uniform planet)
        nl, nw, ns = 6, 2, 4
        b = [1000.0, 2500.0]
        tau = [[[0.5 * k * (w + 1) for w in range(nw)] for k in range(nl)] for _ in range(ns)]
        bb = [[b[:] for _ in range(nl)] for _ in range(ns)]
        phase = [0.0, 0.25, 0.5]  # terminators on cell edges of the 16 x 32 grid
        for nnode in (0, 4):
            f = L(respect.disk_flux(arr(tau), arr(bb), arr(phase), scheme="linear", nnode=nnode,
                                    nlat=16, nlon=32))
            for p in range(3):
                for w in range(nw):
                    self.assertTrue(close(f[p][w], math.pi * b[w], 1e-12), (nnode, p, w, f[p][w]))
        # a hot dayside slice: brighter at eclipse (phase 0.5) than at transit
        bb[ns // 2] = [[2 * v for v in b] for _ in range(nl)]
        ideep = [[nl - 1] * nw for _ in range(ns)]
        f = L(respect.disk_flux(tau, bb, phase, ideep=ideep, scheme="linear", nlat=16, nlon=32))
        self.assertGreater(f[2][0], f[0][0])
        with self.assertRaises(ValueError):
            respect.disk_flux(tau, bb, phase, ideep=ideep[:-1])
        with self.assertRaises(respect.RespectError):
            respect.disk_flux(tau, bb, phase, nlat=16, nlon=30)  # nslice does not divide nlon
        with self.assertRaises(ValueError):
            respect.disk_flux(tau, [r[:-1] for r in bb], phase)

    def test_errors(self):
        with self.assertRaises(ValueError):
            respect.phase_curve([1.0, 2.0], XI)                  # even coefficient count
        with self.assertRaises(ValueError):
            respect.map_sigma([[1.0, 0.0], [0.0, 1.0]], PHI)
        with self.assertRaises(ValueError):
            respect.fourier_fit(XI, [1.0] * 14, [1.0] * 15, 1)
        with self.assertRaises(respect.DomainError):
            respect.fourier_fit(XI, [1.0] * 15, [0.0] * 15, 1)
        with self.assertRaises(respect.SingularError):
            respect.fourier_fit([0.3] * 15, [1.0] * 15, [1.0] * 15, 1)
        with self.assertRaises(respect.BadLengthError):
            respect.fourier_fit(XI[:2], [1.0] * 2, [1.0] * 2, 1)
        with self.assertRaises(ValueError):
            respect.select_order(XI, [1.0] * 15, [1.0] * 15, 2, criterion="dic")
        with self.assertRaises(respect.BadOptionError):
            respect.select_order(XI, [1.0] * 15, [1.0] * 15, 2, criterion=5)
        with self.assertRaises(respect.NonFiniteError):
            respect.phase_curve([1.0, math.nan, 0.0], XI)
        with self.assertRaises(TypeError):
            respect.phase_curve(None, XI)

    @unittest.skipUnless(respect.HAVE_NUMPY, "numpy not available")
    def test_numpy_paths(self):
        import numpy as np
        out = np.empty(len(PHI))
        r = respect.longitude_map(np.array(COEF), np.array(PHI), out=out)
        self.assertIs(r, out)
        res = np.empty((2, 1))
        e = np.empty((2, 1))
        phase = np.linspace(0.0, 0.9, 10)
        fl = np.ones((10, 1))
        a, b = respect.resolve_spectra(phase, fl, fl * 0.1, 1, np.array([0.25, 0.75]), out=res, err_out=e)
        self.assertIs(a, res)
        self.assertIs(b, e)
        with self.assertRaises(TypeError):
            respect.longitude_map(np.array(COEF, dtype=np.float32), np.array(PHI))
        with self.assertRaises(ValueError):
            respect.resolve_spectra(phase, np.asfortranarray(np.ones((10, 2))), np.ones((10, 2)), 1,
                                    np.array([0.5]))
        with self.assertRaises(ValueError):
            respect.resolve_spectra(phase, fl, fl * 0.1, 1, np.array([0.5]), out=np.empty((1, 2)))


if __name__ == "__main__":
    unittest.main()
