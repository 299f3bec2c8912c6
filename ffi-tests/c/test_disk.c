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
  return check_report("test_disk");
}
