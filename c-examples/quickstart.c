/* Quick start (C): a Guillot profile, Planck, optical depth and the flux of
 * one gray column. Shown verbatim in README.md ## Embedding. */
#include <math.h>
#include <stdio.h>
#include "respect.h"

#define NL 41
#define NW 3

int main(void) {
    double p[NL], temp[NL], bb[NL * NW], kappa[NL * NW], tau[NL * NW], flux[NW];
    const double wn[NW] = {1000.0, 2000.0, 4000.0}; /* cm-1 */
    const double params[6] = {-4.5, -0.8, -0.8, 0.5, 1500.0, 100.0}, g = 2187.0;
    int32_t ideep[NW];
    respect_status s;
    for (int i = 0; i < NL; i++) p[i] = pow(10.0, -6.0 + 8.0 * i / (NL - 1)); /* bar */
    for (int i = 0; i < NL * NW; i++) kappa[i] = 0.01;                         /* cm2 g-1 */

    s = respect_tp_guillot(p, NL, params, NULL, temp);
    if (s == RESPECT_OK) s = respect_planck_wn_2d(wn, NW, temp, NL, bb);
    if (s == RESPECT_OK) s = respect_optical_depth_pressure(kappa, p, NL, NW, &g, 1, 0, INFINITY, tau, ideep);
    if (s == RESPECT_OK) s = respect_flux_e3(tau, bb, NL, NW, ideep, 0, flux);
    if (s != RESPECT_OK) {
        fprintf(stderr, "respect: %s\n", respect_status_message(s));
        return 1;
    }
    printf("respect %s: F = %.4e %.4e %.4e erg s-1 cm-2 cm\n", respect_version(), flux[0], flux[1], flux[2]);
    return flux[0] > 0.0 ? 0 : 1;
}
