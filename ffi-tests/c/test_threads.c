/* Concurrency from C: 8 pthreads call the main entry points at once, each on
 * its own inputs (and several rounds in a different order per thread); every
 * result must be bit-identical to a serial run of the same inputs. */
#include <pthread.h>
#include <stdint.h>

#include "check.h"

#define THREADS 8
#define ROUNDS 4
#define NKERNEL 9
#define NOUT 32

static const double P5[5] = {1e-4, 1e-3, 1e-2, 1e-1, 1.0};
static const double MU[2] = {1.0, 0.5};
static const double PHI[3] = {0.0, 1.0, 2.0};
static const double COV1[9] = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4};

/* kernel k on perturbation e: outputs into out[NOUT] (unused tail zero) */
static respect_status kernel(int k, double e, double *out) {
  double tau[8] = {0, 0, 1, 2, 2, 4, 3, 6}, bb[8], xi[15], y[15], sg[15], wn[2] = {1000.0, 2000.0}, t[3];
  int i;
  memset(out, 0, NOUT * sizeof(double));
  for (i = 0; i < 8; i++) {
    tau[i] *= 1.0 + e;
    bb[i] = 5.0 + e * i;
  }
  switch (k) {
    case 0: {
      const double p[6] = {-2.0, -1.0, 0.5, 0.3, 1200.0 * (1.0 + e), 100.0};
      return respect_tp_guillot(P5, 5, p, NULL, out);
    }
    case 1: {
      const double p[6] = {-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0 + e};
      return respect_tp_madhu(P5, 5, p, RESPECT_MADHU_SMOOTH, out);
    }
    case 2:
      return respect_intensity(tau, bb, 4, 2, NULL, 0, MU, 2, RESPECT_RT_LINEAR, out);
    case 3:
      return respect_flux_gauss(tau, bb, 4, 2, NULL, 0, 8, RESPECT_RT_TRAPEZOID, out);
    case 4:
      for (i = 0; i < 3; i++) t[i] = 1000.0 + 500.0 * i + e;
      return respect_planck_wn_2d(wn, 2, t, 3, out);
    case 5: {
      const double c[5] = {1.0, 0.2 + e, -0.1, 0.05, 0.03};
      return respect_longitude_map(c, 2, PHI, 3, out);
    }
    case 6:
      for (i = 0; i < 15; i++) {
        xi[i] = 2.0 * 3.141592653589793 * ((i + 1) / 16.0 - 0.5);
        y[i] = 1.0 + (0.3 + e) * cos(xi[i]) - 0.1 * sin(2.0 * xi[i]);
        sg[i] = 0.01;
      }
      return respect_fourier_fit(xi, y, sg, 15, 2, out, out + 5, out + 30);
    case 7: {
      const double c[3] = {1.0, 0.1 + e, 0.0}, q[1] = {50.0};
      double scratch[400];
      return respect_montecarlo_map(c, COV1, 1, 1, PHI, 2, 200, (uint64_t)(e * 1e6), q, 1, scratch, 400, out, out + 2,
                                    out + 4);
    }
    default: {
      const double nodes[3] = {0.2, 0.5, 0.9}, ph[2] = {0.3 + e, 0.6};
      return respect_disk_weights(8, 16, 4, nodes, 3, ph, 2, out);
    }
  }
}

static double serial[THREADS][ROUNDS][NKERNEL][NOUT];
static double parallel[THREADS][ROUNDS][NKERNEL][NOUT];
static int status_bad[THREADS];

static double perturbation(int t, int r) { return 0.05 * (t * ROUNDS + r) / (double)(THREADS * ROUNDS); }

static void *worker(void *arg) {
  int t = (int)(intptr_t)arg, r, j;
  for (r = 0; r < ROUNDS; r++)
    for (j = 0; j < NKERNEL; j++) {
      int k = (j + t + r) % NKERNEL;
      if (kernel(k, perturbation(t, r), parallel[t][r][k]) != RESPECT_OK) status_bad[t]++;
    }
  return NULL;
}

int main(void) {
  pthread_t th[THREADS];
  int t, r, k;
  double probe[1];
  fill_canary(probe, 1); /* (check.h helpers, unused otherwise) */
  CHECK(untouched(probe, 1));
  for (t = 0; t < THREADS; t++)
    for (r = 0; r < ROUNDS; r++)
      for (k = 0; k < NKERNEL; k++) CHECK_STATUS(kernel(k, perturbation(t, r), serial[t][r][k]), RESPECT_OK);
  for (t = 0; t < THREADS; t++) CHECK(pthread_create(&th[t], NULL, worker, (void *)(intptr_t)t) == 0);
  for (t = 0; t < THREADS; t++) CHECK(pthread_join(th[t], NULL) == 0);
  for (t = 0; t < THREADS; t++) {
    CHECK(status_bad[t] == 0);
    for (r = 0; r < ROUNDS; r++)
      for (k = 0; k < NKERNEL; k++) CHECK(memcmp(serial[t][r][k], parallel[t][r][k], sizeof serial[t][r][k]) == 0);
  }
  return check_report("test_threads");
}
