/* C tests of the fourier entry points: values, the pipeline, Monte Carlo,
 * and every bad-input status with outputs untouched. */
#include "check.h"

#define PI 3.14159265358979323846

static void synth(double *phase, double *flux, double *err, size_t nw) {
  size_t i, j;
  for (i = 0; i < 15; i++) {
    double p = (double)(i + 1) / 16.0, xi = 2.0 * PI * (p - 0.5);
    phase[i] = p;
    for (j = 0; j < nw; j++) {
      double s = 1.0 + 0.1 * (double)j;
      flux[i * nw + j] = s * (4e-4 + 2.5e-4 * cos(xi) + 5e-5 * sin(xi) +
                              6e-5 * cos(2 * xi) - 2e-5 * sin(2 * xi));
      err[i * nw + j] = 5e-5;
    }
  }
}

int main(void) {
  double coef[5] = {1.0, 0.2, -0.1, 0.05, 0.03};
  double xi[3] = {0.0, 1.0, -2.0}, out[3], want;
  double cov[25], fc[5], chi2;
  double phase[15], flux[45], err[45], outp[2] = {0.5, 0.75};
  double res[6], rerr[6];
  double y[15], x15[15], sg[15];
  size_t i, best;

  CHECK_STATUS(respect_phase_curve(coef, 2, xi, 3, out), RESPECT_OK);
  want = 1.0 + 0.2 * cos(1.0) - 0.1 * sin(1.0) + 0.05 * cos(2.0) + 0.03 * sin(2.0);
  CHECK_REL(out[1], want, 1e-15);
  CHECK_STATUS(respect_longitude_map(coef, 2, xi, 3, out), RESPECT_OK);
  want = 1.0 + 4.0 / PI * (0.2 * cos(1.0) + 0.1 * sin(1.0)) + 3.0 * (0.05 * cos(2.0) - 0.03 * sin(2.0));
  CHECK_REL(out[1], want, 1e-14);

  /* fit: noiseless recovery */
  for (i = 0; i < 15; i++) {
    x15[i] = 2.0 * PI * ((double)(i + 1) / 16.0 - 0.5);
    sg[i] = 0.01;
  }
  CHECK_STATUS(respect_phase_curve(coef, 2, x15, 15, y), RESPECT_OK);
  CHECK_STATUS(respect_fourier_fit(x15, y, sg, 15, 2, fc, cov, &chi2), RESPECT_OK);
  for (i = 0; i < 5; i++) CHECK(fabs(fc[i] - coef[i]) < 1e-12);
  CHECK(chi2 < 1e-20);
  CHECK(cov[1] == cov[5]);
  CHECK_STATUS(respect_select_order(x15, y, sg, 15, 4, RESPECT_CRITERION_BIC, &best, NULL, NULL), RESPECT_OK);
  CHECK(best == 2);
  CHECK_STATUS(respect_select_order(x15, y, sg, 15, 4, 7, &best, NULL, NULL), RESPECT_ERR_BAD_OPTION);

  /* pipeline */
  synth(phase, flux, err, 3);
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 2, outp, 2, res, rerr), RESPECT_OK);
  want = 4e-4 + 4.0 / PI * 2.5e-4 + 3.0 * 6e-5; /* eclipse: phi = 0 */
  CHECK_REL(res[0], want, 1e-10);
  CHECK_REL(res[2], 1.2 * want, 1e-10);
  CHECK(rerr[0] > 0.0);

  /* pipeline bad input: own status, outputs untouched */
  fill_canary(res, 6);
  fill_canary(rerr, 6);
  CHECK_STATUS(respect_resolve_spectra(NULL, 15, flux, err, 3, 2, outp, 2, res, rerr), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_resolve_spectra(phase, 4, flux, err, 3, 2, outp, 2, res, rerr), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 0, 2, outp, 2, res, rerr), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 2, outp, 0, res, rerr), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 3, outp, 2, res, rerr), RESPECT_ERR_NULLSPACE);
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 2, outp, 2, res, res), RESPECT_ERR_OVERLAP);
  err[44] = 0.0;
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 2, outp, 2, res, rerr), RESPECT_ERR_DOMAIN);
  err[44] = -1.0;
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 2, outp, 2, res, rerr), RESPECT_ERR_DOMAIN);
  err[44] = NAN;
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 2, outp, 2, res, rerr), RESPECT_ERR_NON_FINITE);
  err[44] = 5e-5;
  flux[7] = INFINITY;
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 2, outp, 2, res, rerr), RESPECT_ERR_NON_FINITE);
  flux[7] = 1e-4;
  for (i = 0; i < 15; i++) phase[i] = 0.3;
  CHECK_STATUS(respect_resolve_spectra(phase, 15, flux, err, 3, 2, outp, 2, res, rerr), RESPECT_ERR_SINGULAR);
  CHECK(untouched(res, 6) && untouched(rerr, 6));

  /* covariance checks */
  {
    double bad[9] = {1, 2, 0, 2, 1, 0, 0, 0, 1}, asym[9] = {1, 0.5, 0, 0, 1, 0, 0, 0, 1};
    double c3[3] = {1.0, 0.1, 0.0}, phi[2] = {0.0, 1.0}, s2[2];
    double odd[7] = {1, 0, 0, 0, 0, 0.1, 0};
    fill_canary(s2, 2);
    CHECK_STATUS(respect_map_sigma(bad, 1, phi, 2, s2), RESPECT_ERR_NOT_PSD);
    CHECK_STATUS(respect_map_sigma(asym, 1, phi, 2, s2), RESPECT_ERR_NOT_PSD);
    CHECK_STATUS(respect_map_sigma(asym, 1, NULL, 2, s2), RESPECT_ERR_NULL_POINTER);
    CHECK_STATUS(respect_longitude_map(odd, 3, phi, 2, s2), RESPECT_ERR_NULLSPACE);
    CHECK(untouched(s2, 2));
    asym[3] = 0.5;
    CHECK_STATUS(respect_map_sigma(asym, 1, phi, 2, s2), RESPECT_OK);
    (void)c3;
  }

  /* Monte Carlo: mean and std of the map vs the exact propagation */
  {
    double c1[3] = {1.0, 0.1, 0.0}, v1[9] = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4};
    double phi[2] = {0.0, 1.5}, mean[2], sd[2], sig[2], q[1] = {50.0}, pc[2];
    double *scratch = (double *)malloc(sizeof(double) * 20000);
    double frac;
    CHECK(scratch != NULL);
    CHECK_STATUS(respect_montecarlo_map(c1, v1, 1, 1, phi, 2, 10000, 42u, q, 1, scratch, 20000, mean, sd, pc), RESPECT_OK);
    CHECK_STATUS(respect_map_sigma(v1, 1, phi, 2, sig), RESPECT_OK);
    CHECK_REL(sd[0], sig[0], 0.03);
    CHECK_REL(sd[1], sig[1], 0.03);
    CHECK(fabs(pc[0] - (1.0 + 0.4 / PI)) < 0.05 * sig[0]);
    fill_canary(mean, 2);
    CHECK_STATUS(respect_montecarlo_map(c1, v1, 1, 1, phi, 2, 10000, 42u, q, 1, scratch, 100, mean, sd, pc), RESPECT_ERR_BAD_LENGTH);
    CHECK(untouched(mean, 1));
    CHECK_STATUS(respect_nonnegative_fraction(c1, v1, 1, 1, 1000, 1u, &frac), RESPECT_OK);
    CHECK(frac == 1.0);
    free(scratch);
  }

  /* App. C and minimum */
  {
    double p[3] = {4e-4, 2e-4, 0.0}, s[3] = {1e-5, 1e-5, 3.0}, c[3], v[9], pm, jm;
    CHECK_STATUS(respect_stevenson2014_to_fourier(p, s, 0.813475, c, v), RESPECT_OK);
    CHECK_REL(c[1], 2e-4, 1e-15);
    CHECK_STATUS(respect_stevenson2014_to_fourier(p, s, -1.0, c, v), RESPECT_ERR_DOMAIN);
    CHECK_STATUS(respect_map_minimum(coef, 2, &pm, &jm), RESPECT_OK);
    CHECK(jm < 1.0);
  }
  /* Monte Carlo through the exact Stevenson et al. (2017) transform */
  {
    double p[5] = {2.3e-3, 1.9e-3, -0.02, 2.0e-4, 0.01}, s[5] = {4e-5, 5e-5, 0.002, 3e-5, 0.004};
    double c[5], v[25], phi[2] = {0.0, 1.0}, lin[2], mean[2], sd[2];
    CHECK_STATUS(respect_stevenson2017_to_fourier(p, s, 0.813475, 0.0, c, v), RESPECT_OK);
    CHECK_STATUS(respect_map_sigma(v, 2, phi, 2, lin), RESPECT_OK);
    CHECK_STATUS(respect_montecarlo_map_stevenson2017(p, s, 1, 0.813475, 0.0, phi, 2, 10000, 3u, NULL, 0, NULL, 0,
                                                      mean, sd, NULL),
                 RESPECT_OK);
    CHECK_REL(sd[0], lin[0], 0.03);
    CHECK_REL(sd[1], lin[1], 0.03);
    fill_canary(mean, 2);
    fill_canary(sd, 2);
    CHECK_STATUS(respect_montecarlo_map_stevenson2017(p, s, 1, -1.0, 0.0, phi, 2, 10000, 3u, NULL, 0, NULL, 0,
                                                      mean, sd, NULL),
                 RESPECT_ERR_DOMAIN);
    CHECK_STATUS(respect_montecarlo_map_stevenson2017(p, s, 1, 0.8, 0.0, phi, 2, 10000, 3u, NULL, 0, NULL, 0,
                                                      mean, mean, NULL),
                 RESPECT_ERR_OVERLAP);
    CHECK(untouched(mean, 2) && untouched(sd, 2));
  }
  return check_report("test_fourier");
}
