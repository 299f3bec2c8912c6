/* Disk integration through the C ABI: a uniform planet gives pi I; node
 * weights agree with the node-mode flux; bad input leaves outputs untouched. */
#include "check.h"

#define NSLICE 4
#define NNODE 3
#define NWAVE 2
#define NPHASE 3

int main(void) {
  const double pi = 3.14159265358979323846;
  double nodes[NNODE] = {0.2, 0.5, 0.9};
  double inodes[NSLICE * NNODE * NWAVE];
  double phase[NPHASE] = {0.0, 0.25, 0.5};
  double w[NPHASE * NSLICE * NNODE];
  double f[NPHASE * NWAVE];
  double bad[NPHASE];
  size_t i, p, k;

  for (i = 0; i < NSLICE * NNODE; i++) {
    inodes[i * NWAVE] = 1.0;
    inodes[i * NWAVE + 1] = 3.0;
  }
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, inodes, NWAVE, phase, NPHASE, f),
               RESPECT_OK);
  for (p = 0; p < NPHASE; p++) {
    CHECK_REL(f[p * NWAVE], pi, 1e-3);
    CHECK_REL(f[p * NWAVE + 1], 3.0 * pi, 1e-3);
  }
  CHECK_STATUS(respect_disk_weights(64, 128, NSLICE, nodes, NNODE, phase, NPHASE, w), RESPECT_OK);
  for (p = 0; p < NPHASE; p++) {
    double s = 0.0;
    for (k = 0; k < NSLICE * NNODE; k++) s += w[p * NSLICE * NNODE + k] * inodes[k * NWAVE + 1];
    CHECK_REL(s, f[p * NWAVE + 1], 1e-12);
  }

  fill_canary(f, NPHASE * NWAVE);
  fill_canary(w, NPHASE * NSLICE * NNODE);
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, NULL, NNODE, inodes, NWAVE, phase, NPHASE, f),
               RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, NULL, NWAVE, phase, NPHASE, f),
               RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, inodes, NWAVE, NULL, NPHASE, f),
               RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, inodes, NWAVE, phase, NPHASE, NULL),
               RESPECT_ERR_NULL_POINTER);
  CHECK_STATUS(respect_disk_flux_nodes(0, 128, NSLICE, nodes, NNODE, inodes, NWAVE, phase, NPHASE, f),
               RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, 0, nodes, NNODE, inodes, NWAVE, phase, NPHASE, f),
               RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_disk_flux_nodes(64, 100, NSLICE + 2, nodes, NNODE, inodes, 1, phase, NPHASE, f),
               RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, inodes, NWAVE, phase, 0, f),
               RESPECT_ERR_BAD_LENGTH);
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, inodes, (size_t)-1, phase, NPHASE, f),
               RESPECT_ERR_BAD_LENGTH);
  bad[0] = 0.1; bad[1] = 1.0; bad[2] = 0.3;
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, inodes, NWAVE, bad, NPHASE, f),
               RESPECT_ERR_DOMAIN);
  bad[1] = NAN;
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, inodes, NWAVE, bad, NPHASE, f),
               RESPECT_ERR_NON_FINITE);
  bad[0] = 0.5; bad[1] = 0.5; bad[2] = 0.9;
  CHECK_STATUS(respect_disk_weights(64, 128, NSLICE, bad, NNODE, phase, NPHASE, w), RESPECT_ERR_DOMAIN);
  inodes[3] = INFINITY;
  CHECK_STATUS(respect_disk_flux_nodes(64, 128, NSLICE, nodes, NNODE, inodes, NWAVE, phase, NPHASE, f),
               RESPECT_ERR_NON_FINITE);
  CHECK_STATUS(respect_disk_weights(64, 128, NSLICE, nodes, NNODE, phase, NPHASE, (double *)phase),
               RESPECT_ERR_OVERLAP);
  CHECK(untouched(f, NPHASE * NWAVE));
  CHECK(untouched(w, NPHASE * NSLICE * NNODE));
  /* columns: 4 isothermal opaque slices of 3 layers, 2 wavelengths */
  {
    double tau[NSLICE * 3 * NWAVE], bb[NSLICE * 3 * NWAVE], out[NPHASE * NWAVE];
    double scratch[4096];
    size_t nexact = respect_disk_flux_scratch_len(64, 128, NSLICE, NWAVE, NPHASE, 0);
    size_t nfast = respect_disk_flux_scratch_len(64, 128, NSLICE, NWAVE, NPHASE, 6);
    size_t l, s;
    for (s = 0; s < NSLICE; s++)
      for (l = 0; l < 3; l++)
        for (k = 0; k < NWAVE; k++) {
          tau[(s * 3 + l) * NWAVE + k] = l == 0 ? 0.0 : (l == 1 ? 1.0 : 60.0);
          bb[(s * 3 + l) * NWAVE + k] = 2.0 + (double)k;
        }
    CHECK(nexact > 0 && nexact <= 4096);
    CHECK(nfast == NSLICE * 6 * NWAVE);
    CHECK(respect_disk_flux_scratch_len(64, 100, 3, NWAVE, NPHASE, 0) == 0);
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, RESPECT_RT_LINEAR, 0, phase,
                                   NPHASE, scratch, nexact, out),
                 RESPECT_OK);
    for (p = 0; p < NPHASE; p++)
      for (k = 0; k < NWAVE; k++) CHECK_REL(out[p * NWAVE + k], pi * (2.0 + (double)k), 1e-3);
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, RESPECT_RT_TRAPEZOID, 6, phase,
                                   NPHASE, scratch, nfast, out),
                 RESPECT_OK);
    CHECK_REL(out[NWAVE + 1], 3.0 * pi, 1e-3);
    fill_canary(out, NPHASE * NWAVE);
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, 7, 6, phase, NPHASE, scratch,
                                   nfast, out),
                 RESPECT_ERR_BAD_OPTION);
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, RESPECT_RT_LINEAR, 6, phase,
                                   NPHASE, scratch, nfast - 1, out),
                 RESPECT_ERR_BAD_LENGTH);
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, RESPECT_RT_LINEAR, 65, phase,
                                   NPHASE, scratch, nfast, out),
                 RESPECT_ERR_DOMAIN);
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, NULL, bb, 3, NWAVE, NULL, 0, RESPECT_RT_LINEAR, 6, phase,
                                   NPHASE, scratch, nfast, out),
                 RESPECT_ERR_NULL_POINTER);
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, RESPECT_RT_LINEAR, 6, phase,
                                   NPHASE, NULL, nfast, out),
                 RESPECT_ERR_NULL_POINTER);
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, RESPECT_RT_LINEAR, 6, phase,
                                   NPHASE, scratch, nfast, scratch + 2),
                 RESPECT_ERR_OVERLAP);
    bb[5] = NAN;
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, RESPECT_RT_LINEAR, 6, phase,
                                   NPHASE, scratch, nfast, out),
                 RESPECT_ERR_NON_FINITE);
    bb[5] = 2.0;
    tau[NWAVE * 2] = 0.5; /* tau decreasing with depth in slice 0 */
    CHECK_STATUS(respect_disk_flux(64, 128, NSLICE, tau, bb, 3, NWAVE, NULL, 0, RESPECT_RT_LINEAR, 6, phase,
                                   NPHASE, scratch, nfast, out),
                 RESPECT_ERR_NOT_MONOTONIC);
    CHECK(untouched(out, NPHASE * NWAVE));
  }
  return check_report("test_disk");
}
