/* Emission through the C ABI: optical depth, intensity (both schemes), flux
 * (custom angles, Gauss-Legendre, Pyrat Bay's set, E3), cloud deck and
 * Jacobians, with the bad-input cases of each entry point. */
#include "check.h"

#define NL 4
#define NW 2
#define PI 3.14159265358979323846

int main(void) {
  double ext[NL * NW] = {1, 2, 1, 2, 1, 2, 1, 2};
  double alt[NL] = {3, 2, 1, 0};
  double tau[NL * NW], bb[NL * NW], bad[NL * NW];
  int32_t ideep[NW], bad_ideep[NW];
  double mu[2] = {1.0, 0.5}, w[5], pmu[5], gmu[3], gw[3];
  double out[2 * NW], f[NW], jac[2 * NL * NW], fj[NL * NW];
  double p[NL] = {0.01, 0.1, 1.0, 10.0};
  int32_t icloud = -1;
  size_t i;

  /* optical depth: trapezoid from the top, inclusive tau_max cut */
  CHECK_STATUS(respect_optical_depth(ext, alt, NL, NW, 0, 2.0, tau, ideep), RESPECT_OK);
  CHECK(tau[0] == 0.0 && tau[2] == 1.0 && tau[3] == 2.0 && tau[7] == 6.0);
  CHECK(ideep[0] == 2 && ideep[1] == 1);
  CHECK_STATUS(respect_optical_depth_pressure(ext, p, NL, NW, (const double[]){980.0}, 1, 0, 1e300, bad, bad_ideep), RESPECT_OK);
  CHECK(bad_ideep[0] == NL - 1);
  CHECK_REL(bad[2], 0.5 * 2.0 * 0.09e6 / 980.0, 1e-15);

  /* isothermal column: I = B for LINEAR, flux = pi B */
  for (i = 0; i < NL * NW; i++) bb[i] = 5.0;
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, mu, 2, RESPECT_RT_LINEAR, out), RESPECT_OK);
  for (i = 0; i < 2 * NW; i++) CHECK_REL(out[i], 5.0, 1e-13);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, ideep, 0, mu, 2, RESPECT_RT_TRAPEZOID, out), RESPECT_OK);
  CHECK_REL(out[1], 5.0, 1e-13); /* ideep = itop + 1: Pyrat Bay's one-layer case gives B */
  CHECK_STATUS(respect_pyratbay_angles(pmu, w), RESPECT_OK);
  CHECK(pmu[0] == 1.0 && RESPECT_PYRATBAY_NANGLES == 5);
  CHECK_STATUS(respect_flux(tau, bb, NL, NW, ideep, 0, pmu, w, 5, RESPECT_RT_LINEAR, f), RESPECT_OK);
  CHECK_REL(f[0], PI * 5.0, 1e-13);
  CHECK_STATUS(respect_flux_gauss(tau, bb, NL, NW, NULL, 0, 8, RESPECT_RT_LINEAR, f), RESPECT_OK);
  CHECK_REL(f[1], PI * 5.0, 1e-13);
  CHECK_STATUS(respect_flux_e3(tau, bb, NL, NW, ideep, 0, f), RESPECT_OK);
  CHECK_REL(f[0], PI * 5.0, 1e-13);
  CHECK_STATUS(respect_gauss_legendre_mu(3, gmu, gw), RESPECT_OK);
  CHECK_REL(gw[0] + gw[1] + gw[2], PI, 1e-15);
  CHECK(RESPECT_MAX_GAUSS_ORDER == 64);

  /* Jacobians: dI/dB sums to 1 over layers for an isothermal column (LINEAR) */
  CHECK_STATUS(respect_intensity_jacobian(tau, bb, NL, NW, NULL, 0, mu, 2, RESPECT_RT_LINEAR, NULL, jac), RESPECT_OK);
  CHECK_REL(jac[0] + jac[2] + jac[4] + jac[6], 1.0, 1e-14);
  CHECK_STATUS(respect_flux_jacobian(tau, bb, NL, NW, NULL, 0, pmu, w, 5, RESPECT_RT_LINEAR, bb, fj), RESPECT_OK);
  CHECK_REL(fj[1] + fj[3] + fj[5] + fj[7], 5.0 * PI, 1e-13);

  /* bad input: own status, outputs untouched */
  fill_canary(out, 2 * NW);
  fill_canary(f, NW);
  fill_canary(jac, 2 * NL * NW);
  CHECK_STATUS(respect_intensity(NULL, bb, NL, NW, NULL, 0, mu, 2, 0, out), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_intensity(tau, NULL, NL, NW, NULL, 0, mu, 2, 0, out), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, NULL, 2, 0, out), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, mu, 2, 0, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_intensity(tau, bb, 0, NW, NULL, 0, mu, 2, 0, out), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_intensity(tau, bb, NL, 0, NULL, 0, mu, 2, 0, out), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, mu, 0, 0, out), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, mu, 2, 2, out), RESPECT_ERR_BAD_OPTION);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, mu, 2, -1, out), RESPECT_ERR_BAD_OPTION);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, NL, mu, 2, 0, out), RESPECT_ERR_DOMAIN);
  bad_ideep[0] = NL; bad_ideep[1] = 1;
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, bad_ideep, 0, mu, 2, 0, out), RESPECT_ERR_DOMAIN);
  bad_ideep[0] = 0;
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, bad_ideep, 1, mu, 2, 0, out), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, (const double[]){1.0, 0.0}, 2, 0, out), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, (const double[]){1.5, 0.5}, 2, 0, out), RESPECT_ERR_DOMAIN);
  memcpy(bad, tau, sizeof bad);
  bad[4] = -1.0; /* decreasing with depth */
  CHECK_STATUS(respect_intensity(bad, bb, NL, NW, NULL, 0, mu, 2, 1, out), RESPECT_ERR_NOT_MONOTONIC);
  memcpy(bad, tau, sizeof bad);
  bad[0] = -1.0; /* negative at the top */
  CHECK_STATUS(respect_intensity(bad, bb, NL, NW, NULL, 0, mu, 2, 1, out), RESPECT_ERR_DOMAIN);
  bad[0] = NAN;
  CHECK_STATUS(respect_intensity(bad, bb, NL, NW, NULL, 0, mu, 2, 1, out), RESPECT_ERR_NON_FINITE);
  memcpy(bad, bb, sizeof bad);
  bad[3] = INFINITY;
  CHECK_STATUS(respect_intensity(tau, bad, NL, NW, NULL, 0, mu, 2, 1, out), RESPECT_ERR_NON_FINITE);
  CHECK_STATUS(respect_intensity(tau, bb, NL, NW, NULL, 0, mu, 2, 0, (double *)tau), RESPECT_ERR_OVERLAP);
  CHECK_STATUS(respect_flux_gauss(tau, bb, NL, NW, NULL, 0, 0, 1, f), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_flux_gauss(tau, bb, NL, NW, NULL, 0, 65, 1, f), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_flux_gauss(tau, bb, NL, NW, NULL, 0, 4, 9, f), RESPECT_ERR_BAD_OPTION);
  CHECK_STATUS(respect_flux(tau, bb, NL, NW, NULL, 0, pmu, NULL, 5, 1, f), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_flux_e3(tau, bb, NL, NW, NULL, NL, f), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_gauss_legendre_mu(0, gmu, gw), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_intensity_jacobian(tau, bb, NL, NW, NULL, 0, mu, 2, 1, bad, jac), RESPECT_ERR_NON_FINITE);
  CHECK(untouched(out, 2 * NW) && untouched(f, NW) && untouched(jac, 2 * NL * NW));

  fill_canary(tau, NL * NW);
  CHECK_STATUS(respect_optical_depth(NULL, alt, NL, NW, 0, 2.0, tau, ideep), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_optical_depth(ext, alt, NL, NW, 0, 2.0, tau, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_optical_depth(ext, alt, NL, NW, NL, 2.0, tau, ideep), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_optical_depth(ext, alt, 0, NW, 0, 2.0, tau, ideep), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_optical_depth(ext, (const double[]){3, 2, 2, 0}, NL, NW, 0, 2.0, tau, ideep), RESPECT_ERR_NOT_MONOTONIC);
  CHECK_STATUS(respect_optical_depth(ext, alt, NL, NW, 0, NAN, tau, ideep), RESPECT_ERR_NON_FINITE);
  CHECK(untouched(tau, NL * NW));

  /* cloud deck between layers 1 and 2 */
  CHECK_STATUS(respect_optical_depth(ext, alt, NL, NW, 0, 100.0, tau, ideep), RESPECT_OK);
  CHECK_STATUS(respect_cloud_deck(p, NL, NW, 0.55, tau, bb, ideep, &icloud), RESPECT_OK);
  CHECK(icloud == 2 && ideep[0] == 2 && ideep[1] == 2);
  CHECK_REL(tau[4], 1.5, 1e-15);
  CHECK_STATUS(respect_cloud_deck(p, NL, NW, 1e-3, tau, bb, ideep, &icloud), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_cloud_deck(p, NL, NW, 0.5, tau, bb, ideep, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK(icloud == 2);

  return check_report("test_emission");
}
