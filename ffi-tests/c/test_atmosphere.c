/* Temperature profiles through the C ABI: values against closed forms,
 * Jacobians against central differences, and every bad-input status with
 * outputs left untouched. */
#include "check.h"

#define N 61

static void grid(double *p, size_t n) {
  size_t i;
  for (i = 0; i < n; i++) p[i] = pow(10.0, -8.0 + 10.0 * (double)i / (double)(n - 1));
}

int main(void) {
  double p[N], g[N], t[N], t2[N], tp[N], tm[N], jac[6 * N], q[6], bad[N];
  const double gp[6] = {-2.0, -1.0, 0.5, 0.3, 1200.0, 100.0};
  const double mp[6] = {-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0};
  const double iso = 1500.0;
  size_t i, j;
  double k, g1, top;

  grid(p, N);
  for (i = 0; i < N; i++) g[i] = 2200.0;

  /* Guillot: the upper atmosphere is isothermal at T^4 = 1/2 T_int^4 + 1/2 T_irr^4 (1 + (1-a) g1 + a g2) */
  for (j = 0; j < 6; j++) q[j] = gp[j];
  q[0] = -7.0;
  CHECK_STATUS(respect_tp_guillot(p, N, q, NULL, t), RESPECT_OK);
  g1 = pow(10.0, gp[1]);
  top = pow(0.5 * pow(gp[5], 4) + 0.5 * pow(gp[4], 4) * (1.0 + 0.7 * g1 + 0.3 * pow(10.0, gp[2])), 0.25);
  k = pow(10.0, q[0]);
  CHECK(k * p[0] * 1e6 < 1e-8);
  CHECK_REL(t[0], top, 1e-7);
  CHECK_STATUS(respect_tp_guillot(p, N, gp, NULL, t), RESPECT_OK);
  /* gravity g = 2200 is kappa' / 2200 */
  q[0] = gp[0] - log10(2200.0);
  for (j = 1; j < 6; j++) q[j] = gp[j];
  CHECK_STATUS(respect_tp_guillot(p, N, gp, g, t2), RESPECT_OK);
  CHECK_STATUS(respect_tp_guillot(p, N, q, NULL, tp), RESPECT_OK);
  for (i = 0; i < N; i++) CHECK_REL(t2[i], tp[i], 1e-13);

  /* Guillot Jacobian: profile equals the profile call; d/dT_irr by central differences */
  CHECK_STATUS(respect_tp_guillot_jacobian(p, N, gp, NULL, t2, jac), RESPECT_OK);
  for (i = 0; i < N; i++) CHECK(t2[i] == t[i]);
  for (j = 0; j < 6; j++) q[j] = gp[j];
  q[4] = gp[4] + 0.01;
  respect_tp_guillot(p, N, q, NULL, tp);
  q[4] = gp[4] - 0.01;
  respect_tp_guillot(p, N, q, NULL, tm);
  for (i = 0; i < N; i++) CHECK_REL(jac[6 * i + 4], (tp[i] - tm[i]) / 0.02, 1e-6);
  CHECK_STATUS(respect_tp_guillot_jacobian(p, N, gp, g, NULL, jac), RESPECT_OK);

  /* Madhu raw: T0 at the top, isothermal below p3; smoothed: constant-preserving Jacobian */
  CHECK_STATUS(respect_tp_madhu(p, N, mp, RESPECT_MADHU_RAW, t), RESPECT_OK);
  CHECK(t[0] == mp[5]);
  CHECK(t[N - 1] == t[N - 2]);
  CHECK_STATUS(respect_tp_madhu(p, N, mp, RESPECT_MADHU_SMOOTH, t2), RESPECT_OK);
  CHECK(t2[0] > t[0]); /* the smoothing mixes in the warmer deeper layers */
  CHECK_STATUS(respect_tp_madhu_jacobian(p, N, mp, RESPECT_MADHU_SMOOTH, tp, jac), RESPECT_OK);
  for (i = 0; i < N; i++) {
    CHECK(tp[i] == t2[i]);
    CHECK_REL(jac[6 * i + 5], 1.0, 1e-14); /* dT/dT0 = 1, preserved by the normalised kernel */
  }
  CHECK_STATUS(respect_tp_madhu_jacobian(p, N, mp, RESPECT_MADHU_RAW, NULL, jac), RESPECT_OK);
  CHECK(jac[2] == 0.0 && jac[6 * (N - 1) + 2] > 0.0); /* dT/dlog p3 only in layer 3 */

  /* isothermal */
  CHECK_STATUS(respect_tp_isothermal(p, N, &iso, t), RESPECT_OK);
  CHECK(t[0] == 1500.0 && t[N - 1] == 1500.0);
  CHECK_STATUS(respect_tp_isothermal_jacobian(p, N, &iso, NULL, jac), RESPECT_OK);
  CHECK(jac[0] == 1.0 && jac[N - 1] == 1.0);

  /* bad input: each its own status, outputs untouched */
  fill_canary(t, N);
  fill_canary(jac, 6 * N);
  CHECK_STATUS(respect_tp_guillot(NULL, N, gp, NULL, t), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_guillot(p, N, NULL, NULL, t), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_guillot(p, N, gp, NULL, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_guillot(p, 0, gp, NULL, t), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_tp_guillot(p, N, gp, NULL, (double *)p), RESPECT_ERR_OVERLAP);
  for (j = 0; j < 6; j++) q[j] = gp[j];
  q[0] = NAN;
  CHECK_STATUS(respect_tp_guillot(p, N, q, NULL, t), RESPECT_ERR_NON_FINITE);
  q[0] = gp[0];
  q[4] = -1.0;
  CHECK_STATUS(respect_tp_guillot(p, N, q, NULL, t), RESPECT_ERR_DOMAIN);
  q[4] = gp[4];
  q[5] = -1.0;
  CHECK_STATUS(respect_tp_guillot(p, N, q, NULL, t), RESPECT_ERR_DOMAIN);
  q[5] = gp[5];
  q[3] = 1.5;
  CHECK_STATUS(respect_tp_guillot(p, N, q, NULL, t), RESPECT_ERR_DOMAIN);
  q[3] = -0.1;
  CHECK_STATUS(respect_tp_guillot_jacobian(p, N, q, NULL, t, jac), RESPECT_ERR_DOMAIN);
  q[3] = gp[3];
  q[4] = 0.0;
  q[5] = 0.0;
  CHECK_STATUS(respect_tp_guillot_jacobian(p, N, q, NULL, t, jac), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_tp_guillot_jacobian(p, N, gp, NULL, t, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_guillot_jacobian(p, N, gp, NULL, jac, jac), RESPECT_ERR_OVERLAP);
  for (i = 0; i < N; i++) bad[i] = p[i];
  bad[3] = INFINITY;
  CHECK_STATUS(respect_tp_guillot(bad, N, gp, NULL, t), RESPECT_ERR_NON_FINITE);
  bad[3] = -1.0;
  CHECK_STATUS(respect_tp_guillot(bad, N, gp, NULL, t), RESPECT_ERR_DOMAIN);
  bad[3] = 0.0;
  CHECK_STATUS(respect_tp_madhu(bad, N, mp, 1, t), RESPECT_ERR_DOMAIN);
  bad[3] = p[5];
  CHECK_STATUS(respect_tp_guillot(bad, N, gp, NULL, t), RESPECT_ERR_NOT_MONOTONIC);
  CHECK_STATUS(respect_tp_madhu(bad, N, mp, 0, t), RESPECT_ERR_NOT_MONOTONIC);
  CHECK_STATUS(respect_tp_isothermal(bad, N, &iso, t), RESPECT_ERR_NOT_MONOTONIC);
  g[7] = 0.0;
  CHECK_STATUS(respect_tp_guillot(p, N, gp, g, t), RESPECT_ERR_DOMAIN);
  g[7] = NAN;
  CHECK_STATUS(respect_tp_guillot(p, N, gp, g, t), RESPECT_ERR_NON_FINITE);

  CHECK_STATUS(respect_tp_madhu(NULL, N, mp, 1, t), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_madhu(p, N, NULL, 1, t), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_madhu(p, N, mp, 1, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_madhu(p, 0, mp, 0, t), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_tp_madhu(p, 1, mp, 1, t), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_tp_madhu(p, N, mp, 2, t), RESPECT_ERR_BAD_OPTION);
  CHECK_STATUS(respect_tp_madhu(p, N, mp, -1, t), RESPECT_ERR_BAD_OPTION);
  for (j = 0; j < 6; j++) q[j] = mp[j];
  q[0] = 1.0; /* p1 > p3 */
  CHECK_STATUS(respect_tp_madhu(p, N, q, 1, t), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_tp_madhu_jacobian(p, N, q, 1, t, jac), RESPECT_ERR_DOMAIN);
  q[0] = mp[0];
  q[5] = NAN;
  CHECK_STATUS(respect_tp_madhu(p, N, q, 0, t), RESPECT_ERR_NON_FINITE);
  q[5] = mp[5];
  q[3] = 0.0;
  CHECK_STATUS(respect_tp_madhu(p, N, q, 0, t), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_tp_madhu_jacobian(p, N, mp, 1, t, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_madhu_jacobian(p, N, mp, 1, jac, jac), RESPECT_ERR_OVERLAP);
  CHECK_STATUS(respect_tp_madhu_jacobian(p, N, mp, 7, t, jac), RESPECT_ERR_BAD_OPTION);

  CHECK_STATUS(respect_tp_isothermal(p, N, NULL, t), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_tp_isothermal(p, 0, &iso, t), RESPECT_ERR_BAD_LENGTH);
  q[0] = 0.0;
  CHECK_STATUS(respect_tp_isothermal(p, N, q, t), RESPECT_ERR_DOMAIN);
  q[0] = NAN;
  CHECK_STATUS(respect_tp_isothermal_jacobian(p, N, q, t, jac), RESPECT_ERR_NON_FINITE);
  CHECK(untouched(t, N));
  CHECK(untouched(jac, 6 * N));

  return check_report("test_atmosphere");
}
