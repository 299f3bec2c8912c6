/* Core conventions: version, status messages, special functions and Planck
 * through the C ABI, with the bad-input cases of each entry point. */
#include "check.h"

int main(void) {
  char ver[32];
  double x[3] = {0.5, 1.0, 2.0};
  double out[6];
  double wn[2] = {1000.0, 2000.0};
  double temp[3] = {500.0, 1000.0, 1500.0};
  double bad[3];
  int s;

  /* version string agrees with the macros */
  snprintf(ver, sizeof ver, "%d.%d.%d", RESPECT_VERSION_MAJOR,
           RESPECT_VERSION_MINOR, RESPECT_VERSION_PATCH);
  CHECK(strcmp(ver, respect_version()) == 0);

  /* every status has its own message; unknown values are handled */
  for (s = 0; s <= 12; s++) CHECK(strcmp(respect_status_message(s), "unknown status") != 0);
  CHECK(strcmp(respect_status_message(-1), "unknown status") == 0);
  CHECK(strcmp(respect_status_message(9999), "unknown status") == 0);

  /* E_n scalar */
  CHECK_REL(respect_expn(1, 1.0), 0.21938393439552027368, 1e-15);
  CHECK_REL(respect_expn(2, 1.0), 0.14849550677592204792, 1e-15);
  CHECK(isnan(respect_expn(-1, 1.0)));
  CHECK(isnan(respect_expn(1, -1.0)));
  CHECK(isnan(respect_expn(1, NAN)));
  CHECK(isinf(respect_expn(1, 0.0)));
  CHECK(respect_expn(3, 0.0) == 0.5);

  /* E_n array */
  CHECK_STATUS(respect_expn_array(2, x, 3, out), RESPECT_OK);
  CHECK(out[1] == respect_expn(2, 1.0));
  fill_canary(out, 6);
  CHECK_STATUS(respect_expn_array(2, NULL, 3, out), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_expn_array(2, x, 3, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_expn_array(2, x, 0, out), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_expn_array(2, x, 3, (double *)x), RESPECT_ERR_OVERLAP);
  CHECK(untouched(out, 6));

  /* Planck */
  CHECK(isnan(respect_planck_wn(1000.0, 0.0)));
  CHECK(isnan(respect_planck_wn(-1.0, 1000.0)));
  CHECK(respect_planck_wn(1000.0, 1000.0) > 0.0);
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, temp, 3, out), RESPECT_OK);
  CHECK(out[5] == respect_planck_wn(2000.0, 1500.0));
  fill_canary(out, 6);
  CHECK_STATUS(respect_planck_wn_2d(NULL, 2, temp, 3, out), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, NULL, 3, out), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, temp, 3, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_planck_wn_2d(wn, 0, temp, 3, out), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, temp, 0, out), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_planck_wn_2d(wn, (size_t)-1, temp, 3, out), RESPECT_ERR_BAD_LENGTH);
  bad[0] = 500.0; bad[1] = NAN; bad[2] = 1000.0;
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, bad, 3, out), RESPECT_ERR_NON_FINITE);
  bad[1] = INFINITY;
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, bad, 3, out), RESPECT_ERR_NON_FINITE);
  bad[1] = -5.0;
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, bad, 3, out), RESPECT_ERR_DOMAIN);
  bad[1] = 0.0;
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, bad, 3, out), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_planck_wn_2d(wn, 2, temp, 3, (double *)temp), RESPECT_ERR_OVERLAP);
  CHECK_STATUS(respect_planck_wn_2d((const double *)((const char *)wn + 1), 1, temp, 3, out),
               RESPECT_ERR_MISALIGNED);
  CHECK(untouched(out, 6));

  /* Planck per wavelength (per micron) and dB/dT: reference values from mpmath
   * (50 digits; scripts/gen_reference.py constants) */
  CHECK_REL(respect_planck_wn(1000.0, 1000.0), 3704.0256137208544, 1e-15);
  CHECK_REL(respect_planck_wl(2.0, 1000.0),
            respect_planck_wn(5000.0, 1000.0) * 5000.0 * 5000.0 * 1e-4, 1e-14);
  CHECK_REL(respect_planck_wn_dt(2000.0, 1200.0),
            (respect_planck_wn(2000.0, 1200.001) - respect_planck_wn(2000.0, 1199.999)) / 0.002,
            1e-7);
  CHECK(respect_planck_wn(1e6, 1.0) == 0.0);          /* Wien limit: true zero, not NaN */
  CHECK(respect_planck_wn(480.0, 1.0) > 0.0);         /* subnormal-range values survive */
  CHECK(isnan(respect_planck_wl(0.0, 1000.0)));
  CHECK(isnan(respect_planck_wl(1.0, -1.0)));
  CHECK(isnan(respect_planck_wl(NAN, 1000.0)));
  CHECK(isnan(respect_planck_wn_dt(1000.0, 0.0)));
  CHECK(isnan(respect_planck_wn_dt(-1.0, 1000.0)));
  CHECK(isnan(respect_planck_wn_dt(1000.0, NAN)));

  /* 2-D dB/dT and per-wavelength grids, and their bad inputs */
  CHECK_STATUS(respect_planck_wn_dt_2d(wn, 2, temp, 3, out), RESPECT_OK);
  CHECK(out[4] == respect_planck_wn_dt(1000.0, 1500.0));
  CHECK_STATUS(respect_planck_wl_2d(wn, 2, temp, 3, out), RESPECT_OK); /* wl = 1000, 2000 um */
  CHECK(out[1] == respect_planck_wl(2000.0, 500.0));
  fill_canary(out, 6);
  CHECK_STATUS(respect_planck_wn_dt_2d(NULL, 2, temp, 3, out), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_planck_wn_dt_2d(wn, 2, temp, 3, NULL), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_planck_wn_dt_2d(wn, 0, temp, 3, out), RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_planck_wl_2d(wn, 2, NULL, 3, out), RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_planck_wl_2d(wn, 2, temp, 0, out), RESPECT_ERR_BAD_LENGTH);
  bad[0] = 500.0; bad[1] = NAN; bad[2] = 1000.0;
  CHECK_STATUS(respect_planck_wn_dt_2d(wn, 2, bad, 3, out), RESPECT_ERR_NON_FINITE);
  CHECK_STATUS(respect_planck_wl_2d(bad, 2, temp, 3, out), RESPECT_ERR_NON_FINITE);
  bad[1] = 0.0;
  CHECK_STATUS(respect_planck_wn_dt_2d(wn, 2, bad, 3, out), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_planck_wl_2d(bad, 2, temp, 3, out), RESPECT_ERR_DOMAIN); /* wl = 0 */
  bad[1] = -1.0;
  CHECK_STATUS(respect_planck_wl_2d(wn, 2, bad, 3, out), RESPECT_ERR_DOMAIN);
  CHECK_STATUS(respect_planck_wn_dt_2d(wn, 2, temp, 3, (double *)wn), RESPECT_ERR_OVERLAP);
  CHECK_STATUS(respect_planck_wl_2d(wn, 2, temp, 3, (double *)temp), RESPECT_ERR_OVERLAP);
  CHECK(untouched(out, 6));

  return check_report("test_core");
}
