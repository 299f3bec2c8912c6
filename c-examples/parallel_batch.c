/*
 * A batch of independent columns evaluated with OpenMP threads: each column
 * has its own Guillot profile (T_irr and kappa' vary), Planck source,
 * optical depth and Gauss-Legendre hemispheric flux. The kernels keep no
 * global state and take all scratch from the caller, so they are reentrant:
 * the threaded run must be bit-identical to a serial run (memcmp).
 *
 *   gcc -std=c99 -fopenmp parallel_batch.c $(pkg-config --cflags --libs respect) -lm
 *
 * Exit status 1 if any column fails or the two runs differ in any bit.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "respect.h"

#define NCOL 96
#define NLAYERS 61
#define NWAVE 32

static double pressure[NLAYERS], wn[NWAVE], kappa[NLAYERS * NWAVE];

/* One column: spectrum (NWAVE) and profile (NLAYERS); returns the status. */
static respect_status column(size_t c, double *spectrum, double *profile) {
    double params[6] = {-4.5, -0.8, -0.8, 0.5, 1200.0, 100.0};
    double bbody[NLAYERS * NWAVE], tau[NLAYERS * NWAVE], kap[NLAYERS * NWAVE];
    int32_t ideep[NWAVE];
    const double gravity = 2187.0;
    size_t i;
    respect_status s;
    params[0] += 0.02 * (double)(c % 7);        /* log10 kappa' */
    params[4] += 10.0 * (double)c;              /* T_irr */
    for (i = 0; i < NLAYERS * NWAVE; i++)       /* opacity scaled per column */
        kap[i] = kappa[i] * (1.0 + 0.01 * (double)(c % 5));
    s = respect_tp_guillot(pressure, NLAYERS, params, NULL, profile);
    if (s == RESPECT_OK) s = respect_planck_wn_2d(wn, NWAVE, profile, NLAYERS, bbody);
    if (s == RESPECT_OK)
        s = respect_optical_depth_pressure(kap, pressure, NLAYERS, NWAVE, &gravity, 1, 0, 10.0, tau, ideep);
    if (s == RESPECT_OK) s = respect_flux_gauss(tau, bbody, NLAYERS, NWAVE, ideep, 0, 8, RESPECT_RT_LINEAR, spectrum);
    return s;
}

int main(void) {
    static double serial[NCOL * NWAVE], threaded[NCOL * NWAVE];
    static double tserial[NCOL * NLAYERS], tthreaded[NCOL * NLAYERS];
    int status_serial = 0, status_threaded = 0, nthreads = 1;
    size_t l, w;
    long c;

    for (l = 0; l < NLAYERS; l++)
        pressure[l] = pow(10.0, -6.0 + 8.0 * (double)l / (NLAYERS - 1));
    for (w = 0; w < NWAVE; w++) {
        wn[w] = 1000.0 + 250.0 * (double)w;
        for (l = 0; l < NLAYERS; l++)
            kappa[l * NWAVE + w] = 0.005 + 0.5 * exp(-pow((wn[w] - 2300.0) / 300.0, 2.0));
    }

    for (c = 0; c < NCOL; c++)
        if (column((size_t)c, serial + c * NWAVE, tserial + c * NLAYERS) != RESPECT_OK)
            status_serial = 1;

    memset(threaded, 0, sizeof threaded);
#pragma omp parallel for schedule(dynamic, 1) reduction(| : status_threaded)
    for (c = 0; c < NCOL; c++)
        if (column((size_t)c, threaded + c * NWAVE, tthreaded + c * NLAYERS) != RESPECT_OK)
            status_threaded |= 1;
#ifdef _OPENMP
#pragma omp parallel
#pragma omp single
    nthreads = omp_get_num_threads();
#endif

    {
        int same_flux = memcmp(serial, threaded, sizeof serial) == 0;
        int same_temp = memcmp(tserial, tthreaded, sizeof tserial) == 0;
        size_t ndiff = 0;
        for (w = 0; w < NCOL * NWAVE; w++)
            ndiff += memcmp(&serial[w], &threaded[w], sizeof(double)) != 0;
        printf("%d columns x %d layers x %d wavenumbers on %d threads\n", NCOL, NLAYERS, NWAVE, nthreads);
        printf("column 0: T_top = %.3f K, F(%g cm-1) = %.10e; column %d: T_top = %.3f K, F = %.10e\n",
               tserial[0], wn[0], serial[0], NCOL - 1, tserial[(NCOL - 1) * NLAYERS],
               serial[(NCOL - 1) * NWAVE]);
        printf("serial vs threaded: flux %s, profiles %s (%zu of %d values differ)\n",
               same_flux ? "bit-identical" : "DIFFER", same_temp ? "bit-identical" : "DIFFER", ndiff,
               NCOL * NWAVE);
        if (status_serial || status_threaded) {
            fprintf(stderr, "parallel_batch: a column failed\n");
            return 1;
        }
        /* the columns really differ from each other (hotter -> brighter) */
        if (!(serial[(NCOL - 1) * NWAVE] > serial[0])) {
            fprintf(stderr, "parallel_batch: hotter column is not brighter\n");
            return 1;
        }
        if (!same_flux || !same_temp) return 1;
    }
    printf("parallel_batch: all checks passed\n");
    return 0;
}
