/* Concurrency from C: 8 pthreads call every entry point of respect.h at
 * once, each thread and round on its own inputs (a perturbation e in
 * [0, 0.05)) and in its own order; every result must be bit-identical to a
 * serial run of the same inputs (no global state; Monte Carlo draws depend
 * on the seed only).
 *
 * One KERNELS line per entry point: X(name, output doubles, body), where the
 * body sees the perturbation `e` and the flat output buffer `o` and returns a
 * status. tests/concurrency (every_header_function_is_in_the_c_table) fails
 * when a function of include/respect.h has no line here. */
#define _POSIX_C_SOURCE 200112L /* pthread_barrier_t under -std=c99 */
#include <pthread.h>
#include <stdint.h>

#include "check.h"

#define THREADS 8
#define ROUNDS 4
#define NOUT 64

static const double P5[5] = {1e-4, 1e-3, 1e-2, 1e-1, 1.0};
static const double TAU[8] = {0, 0, 1, 2, 2, 4, 3, 6};
static const double MU[2] = {1.0, 0.5};
static const double W[2] = {1.5, 1.6};
static const int32_t IDEEP[2] = {3, 3};
static const double COV1[9] = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4};
static const double PHI[3] = {0.0, 1.0, 2.0};
static const double NODES[3] = {0.2, 0.5, 0.9};
static const double PRESS4[4] = {0.01, 0.1, 1.0, 10.0};
static const double S17S[5] = {4e-5, 5e-5, 0.002, 3e-5, 0.004};
static const double S14S[3] = {1e-5, 1e-5, 3.0};
static const double PCT50[1] = {50.0};

/* dst = src * (1 + e) */
static const double *scaled(const double *src, size_t n, double e, double *dst) {
  size_t i;
  for (i = 0; i < n; i++) dst[i] = src[i] * (1.0 + e);
  return dst;
}
static const double *bb(double e, size_t n, double *dst) {
  size_t i;
  for (i = 0; i < n; i++) dst[i] = 5.0 + e * (double)i;
  return dst;
}
static const double *xi15(double *dst) {
  int i;
  for (i = 0; i < 15; i++) dst[i] = 2.0 * 3.141592653589793 * ((i + 1) / 16.0 - 0.5);
  return dst;
}
static const double *y15(double e, double *dst) {
  double xi[15];
  int i;
  xi15(xi);
  for (i = 0; i < 15; i++) dst[i] = 1.0 + (0.3 + e) * cos(xi[i]) - 0.1 * sin(2.0 * xi[i]);
  return dst;
}
static const double *fill(double v, size_t n, double *dst) {
  size_t i;
  for (i = 0; i < n; i++) dst[i] = v;
  return dst;
}
static const double *ext8(double e, double *dst) {
  static const double x[8] = {1, 2, 1, 2, 1, 2, 1, 2};
  return scaled(x, 8, e, dst);
}
static const double *phase15(double *dst) {
  int i;
  for (i = 0; i < 15; i++) dst[i] = (i + 1) / 16.0;
  return dst;
}
static const double *flux30(double e, double *dst) {
  double xi[15];
  int k;
  xi15(xi);
  for (k = 0; k < 30; k++) dst[k] = (1.0 + 0.1 * (k % 2)) * (4e-4 + (2.5e-4 + e * 1e-3) * cos(xi[k / 2]));
  return dst;
}

/* clang-format off */
#define KERNELS(X) \
  X(status_message, 1, { o[0] = (double)strlen(respect_status_message((int)(e * 260.0) % 13)); return RESPECT_OK; }) \
  X(version, 1, { (void)e; o[0] = (double)strlen(respect_version()); return RESPECT_OK; }) \
  X(tp_guillot, 5, { const double p[6] = {-2.0, -1.0, 0.5, 0.3, 1200.0 * (1.0 + e), 100.0}; return respect_tp_guillot(P5, 5, p, NULL, o); }) \
  X(tp_guillot_jacobian, 35, { const double p[6] = {-2.0, -1.0, 0.5, 0.3, 1200.0, 100.0 + e}; double g[5]; return respect_tp_guillot_jacobian(P5, 5, p, fill(980.0 + e, 5, g), o, o + 5); }) \
  X(tp_madhu, 5, { const double p[6] = {-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0 + e}; return respect_tp_madhu(P5, 5, p, RESPECT_MADHU_SMOOTH, o); }) \
  X(tp_madhu_jacobian, 35, { const double p[6] = {-3.0, -4.0, 0.5, 1.0 + e, 0.5, 1000.0}; return respect_tp_madhu_jacobian(P5, 5, p, RESPECT_MADHU_SMOOTH, o, o + 5); }) \
  X(tp_isothermal, 5, { const double p[1] = {1500.0 + e}; return respect_tp_isothermal(P5, 5, p, o); }) \
  X(tp_isothermal_jacobian, 10, { const double p[1] = {1500.0}; double s[5]; return respect_tp_isothermal_jacobian(scaled(P5, 5, e, s), 5, p, o, o + 5); }) \
  X(disk_weights, 24, { const double ph[2] = {0.3 + e, 0.6}; return respect_disk_weights(8, 16, 4, NODES, 3, ph, 2, o); }) \
  X(disk_flux_nodes, 4, { const double ph[2] = {0.3, 0.6 + e}; double in[24]; size_t k; for (k = 0; k < 24; k++) in[k] = 1.0 + e * (double)k; return respect_disk_flux_nodes(8, 16, 4, NODES, 3, in, 2, ph, 2, o); }) \
  X(disk_flux_scratch_len, 1, { o[0] = (double)respect_disk_flux_scratch_len(8, 16, 4, 2 + (size_t)(e * 100.0), 2, 0); return RESPECT_OK; }) \
  X(disk_flux, 4, { double t[32], b[32], scratch[256]; const double ph[2] = {0.3 + e, 0.6}; size_t k, n = respect_disk_flux_scratch_len(8, 16, 4, 2, 2, 3); for (k = 0; k < 4; k++) scaled(TAU, 8, e, t + 8 * k); if (n > 256) return RESPECT_ERR_BAD_LENGTH; return respect_disk_flux(8, 16, 4, t, bb(e, 32, b), 4, 2, NULL, 0, RESPECT_RT_LINEAR, 3, ph, 2, scratch, n, o); }) \
  X(optical_depth, 10, { const double alt[4] = {3, 2, 1, 0}; double x[8]; int32_t id[2]; respect_status s = respect_optical_depth(ext8(e, x), alt, 4, 2, 0, 2.0, o, id); o[8] = id[0]; o[9] = id[1]; return s; }) \
  X(optical_depth_pressure, 10, { const double g[1] = {980.0}; double x[8]; int32_t id[2]; respect_status s = respect_optical_depth_pressure(ext8(e, x), PRESS4, 4, 2, g, 1, 0, 1e4, o, id); o[8] = id[0]; o[9] = id[1]; return s; }) \
  X(intensity, 4, { double t[8], b[8]; return respect_intensity(scaled(TAU, 8, e, t), bb(e, 8, b), 4, 2, IDEEP, 0, MU, 2, RESPECT_RT_LINEAR, o); }) \
  X(flux, 2, { double t[8], b[8]; return respect_flux(scaled(TAU, 8, e, t), bb(e, 8, b), 4, 2, IDEEP, 0, MU, W, 2, RESPECT_RT_TRAPEZOID, o); }) \
  X(flux_gauss, 2, { double t[8], b[8]; return respect_flux_gauss(scaled(TAU, 8, e, t), bb(e, 8, b), 4, 2, NULL, 0, 8, RESPECT_RT_LINEAR, o); }) \
  X(flux_e3, 2, { double t[8], b[8]; return respect_flux_e3(scaled(TAU, 8, e, t), bb(e, 8, b), 4, 2, NULL, 0, o); }) \
  X(gauss_legendre_mu, 16, { return respect_gauss_legendre_mu(4 + (size_t)(e * 80.0) % 5, o, o + 8); }) \
  X(pyratbay_angles, 10, { (void)e; return respect_pyratbay_angles(o, o + 5); }) \
  X(cloud_deck, 19, { int32_t id[2] = {3, 3}, ic[1] = {0}; respect_status s; scaled(TAU, 8, e, o); bb(e, 8, o + 8); s = respect_cloud_deck(PRESS4, 4, 2, 0.3 + e, o, o + 8, id, ic); o[16] = id[0] + 10 * id[1]; o[17] = ic[0]; return s; }) \
  X(intensity_jacobian, 16, { double t[8], b[8]; return respect_intensity_jacobian(scaled(TAU, 8, e, t), bb(e, 8, b), 4, 2, IDEEP, 0, MU, 2, RESPECT_RT_LINEAR, b, o); }) \
  X(flux_jacobian, 8, { double t[8], b[8]; return respect_flux_jacobian(scaled(TAU, 8, e, t), bb(e, 8, b), 4, 2, NULL, 0, MU, W, 2, RESPECT_RT_TRAPEZOID, NULL, o); }) \
  X(phase_curve, 3, { const double c[5] = {1.0, 0.2 + e, -0.1, 0.05, 0.03}; return respect_phase_curve(c, 2, PHI, 3, o); }) \
  X(longitude_map, 3, { const double c[5] = {1.0, 0.2, -0.1 + e, 0.05, 0.03}; return respect_longitude_map(c, 2, PHI, 3, o); }) \
  X(map_sigma, 3, { double c[9]; return respect_map_sigma(scaled(COV1, 9, e, c), 1, PHI, 3, o); }) \
  X(map_sigma_diag, 3, { const double s[3] = {0.01, 0.02 + e, 0.01}; return respect_map_sigma_diag(s, 1, PHI, 3, o); }) \
  X(map_difference, 9, { const double c[3] = {1.0, 0.1 + e, 0.0}; return respect_map_difference(c, COV1, 1, PHI, 3, o, o + 3, o + 6); }) \
  X(fourier_fit, 31, { double x[15], y[15], s[15]; return respect_fourier_fit(xi15(x), y15(e, y), fill(0.01, 15, s), 15, 2, o, o + 5, o + 30); }) \
  X(select_order, 3, { double x[15], y[15], s[15]; size_t best = 0; respect_status st = respect_select_order(xi15(x), y15(e, y), fill(0.01, 15, s), 15, 3, RESPECT_CRITERION_BIC, &best, o, o + 1); o[2] = (double)best; return st; }) \
  X(stevenson2014_to_fourier, 12, { const double p[3] = {4e-4, 2e-4, e}; return respect_stevenson2014_to_fourier(p, S14S, 0.813475, o, o + 3); }) \
  X(stevenson2017_to_fourier, 30, { const double p[5] = {2.3e-3, 1.9e-3, -0.02 + e, 2.0e-4, 0.01}; return respect_stevenson2017_to_fourier(p, S17S, 0.813475, 0.0, o, o + 5); }) \
  X(resolve_spectra, 8, { const double op[2] = {0.5, 0.0}; double ph[15], f[30], fe[30]; return respect_resolve_spectra(phase15(ph), 15, flux30(e, f), fill(5e-5, 30, fe), 2, 2, op, 2, o, o + 4); }) \
  X(map_minimum, 2, { const double c[5] = {1.0, 0.2, -0.1 + e, 0.05, 0.03}; return respect_map_minimum(c, 2, o, o + 1); }) \
  X(montecarlo_map, 6, { const double c[3] = {1.0, 0.1 + e, 0.0}; double scratch[400]; return respect_montecarlo_map(c, COV1, 1, 1, PHI, 2, 200, (uint64_t)(e * 1e6), PCT50, 1, scratch, 400, o, o + 2, o + 4); }) \
  X(nonnegative_fraction, 1, { const double c[3] = {0.01, 0.01 + e, 0.0}; return respect_nonnegative_fraction(c, COV1, 1, 1, 300, (uint64_t)(e * 1e6), o); }) \
  X(montecarlo_map_stevenson2017, 6, { const double p[5] = {2.3e-3, 1.9e-3, -0.02, 2.0e-4, 0.01 + e}; double scratch[400]; return respect_montecarlo_map_stevenson2017(p, S17S, 1, 0.813475, 0.0, PHI, 2, 200, 3, PCT50, 1, scratch, 400, o, o + 2, o + 4); }) \
  X(montecarlo_map_stevenson2014, 4, { const double p[3] = {4e-4, 2e-4 + e * 1e-3, 0.0}; return respect_montecarlo_map_stevenson2014(p, S14S, 1, 0.813475, PHI, 2, 200, 5, NULL, 0, NULL, 0, o, o + 2, NULL); }) \
  X(planck_wn, 1, { o[0] = respect_planck_wn(1000.0 + e, 1500.0); return RESPECT_OK; }) \
  X(planck_wn_dt, 1, { o[0] = respect_planck_wn_dt(1000.0 + e, 1500.0); return RESPECT_OK; }) \
  X(planck_wl, 1, { o[0] = respect_planck_wl(2.0 + e, 1500.0); return RESPECT_OK; }) \
  X(planck_wn_2d, 6, { const double wn[2] = {1000.0, 2000.0 + e}, t[3] = {1000.0, 1500.0, 2000.0 + e}; return respect_planck_wn_2d(wn, 2, t, 3, o); }) \
  X(planck_wn_dt_2d, 6, { const double wn[2] = {1000.0, 2000.0 + e}, t[3] = {1000.0, 1500.0, 2000.0 + e}; return respect_planck_wn_dt_2d(wn, 2, t, 3, o); }) \
  X(planck_wl_2d, 6, { const double wl[2] = {1.0, 10.0 + e}, t[3] = {1000.0, 1500.0 + e, 2000.0}; return respect_planck_wl_2d(wl, 2, t, 3, o); }) \
  X(expn, 1, { o[0] = respect_expn(2, 0.5 + e); return RESPECT_OK; }) \
  X(expn_array, 3, { const double x[3] = {0.5 + e, 1.0, 2.0}; return respect_expn_array(1 + (int32_t)(e * 100.0) % 3, x, 3, o); })
/* clang-format on */

#define DEFINE(name, nout, ...) \
  static respect_status k_##name(double e, double *o) __VA_ARGS__
#define ROW(name, nout, ...) {#name, nout, k_##name},
KERNELS(DEFINE)

typedef struct {
  const char *name;
  int nout;
  respect_status (*body)(double, double *);
} kernel_t;
static const kernel_t TABLE[] = {KERNELS(ROW)};
#define NKERNEL ((int)(sizeof TABLE / sizeof TABLE[0]))

static double serial[THREADS][ROUNDS][NKERNEL][NOUT];
static double parallel[THREADS][ROUNDS][NKERNEL][NOUT];
static int status_bad[THREADS];
static pthread_barrier_t start;

static double perturbation(int t, int r) { return 0.05 * (t * ROUNDS + r) / (double)(THREADS * ROUNDS); }

static respect_status run(int k, double e, double *out) {
  memset(out, 0, NOUT * sizeof(double));
  return TABLE[k].body(e, out);
}

static void *worker(void *arg) {
  int t = (int)(intptr_t)arg, r, j;
  pthread_barrier_wait(&start);
  for (r = 0; r < ROUNDS; r++)
    for (j = 0; j < NKERNEL; j++) {
      /* every thread runs the kernels in a different order */
      int k = ((t % 2 == 1 ? NKERNEL - 1 - j : j) + 3 * t + r) % NKERNEL;
      if (run(k, perturbation(t, r), parallel[t][r][k]) != RESPECT_OK) status_bad[t]++;
    }
  return NULL;
}

int main(void) {
  pthread_t th[THREADS];
  int t, r, k;
  double probe[1];
  fill_canary(probe, 1); /* (check.h helpers, unused otherwise) */
  CHECK(untouched(probe, 1));
  for (k = 0; k < NKERNEL; k++) CHECK(TABLE[k].nout <= NOUT);
  for (t = 0; t < THREADS; t++)
    for (r = 0; r < ROUNDS; r++)
      for (k = 0; k < NKERNEL; k++) {
        respect_status s = run(k, perturbation(t, r), serial[t][r][k]);
        if (s != RESPECT_OK) fprintf(stderr, "respect_%s: status %d serially\n", TABLE[k].name, (int)s);
        CHECK_STATUS(s, RESPECT_OK);
      }
  CHECK(pthread_barrier_init(&start, NULL, THREADS) == 0);
  for (t = 0; t < THREADS; t++) CHECK(pthread_create(&th[t], NULL, worker, (void *)(intptr_t)t) == 0);
  for (t = 0; t < THREADS; t++) CHECK(pthread_join(th[t], NULL) == 0);
  pthread_barrier_destroy(&start);
  for (t = 0; t < THREADS; t++) {
    CHECK(status_bad[t] == 0);
    for (r = 0; r < ROUNDS; r++)
      for (k = 0; k < NKERNEL; k++)
        if (memcmp(serial[t][r][k], parallel[t][r][k], sizeof serial[t][r][k]) != 0) {
          check_failures++;
          fprintf(stderr, "respect_%s: thread %d round %d differs from the serial run\n", TABLE[k].name, t, r);
        }
  }
  printf("test_threads: %d entry points x %d threads x %d rounds\n", NKERNEL, THREADS, ROUNDS);
  return check_report("test_threads");
}
