/*
 * The emission of one atmospheric column with respect:
 * Guillot (2010) temperature profile -> Planck source B(T, wn) -> optical
 * depth from a simple gray-plus-band mass opacity (dtau = kappa dp / g) ->
 * emergent intensity at Pyrat Bay's five angles and the hemispheric flux
 * (Gauss-Legendre and the angle-free E3 form).
 *
 * Checks (exit status 1 on failure):
 *  - isothermal limit: for T(p) = const, I(mu) = B(T) and F = pi B(T) (the
 *    LINEAR scheme is exact for a constant source) to 1e-10 relative;
 *  - the Guillot column: I lies between the smallest and largest B of the
 *    column, F(Gauss, 16) agrees with F(E3) to 1e-6 relative and the
 *    TRAPEZOID and LINEAR intensities agree to 1e-2;
 *  - a bad input (NaN temperature) is reported and leaves the output untouched.
 */
#include <math.h>
#include <stdio.h>

#include "respect.h"

#define NLAYERS 81
#define NWAVE 40
#define PI 3.14159265358979323846

static double pressure[NLAYERS], temp[NLAYERS], gravity[NLAYERS];
static double kappa[NLAYERS * NWAVE], tau[NLAYERS * NWAVE], bbody[NLAYERS * NWAVE];
static double wn[NWAVE], intens[RESPECT_PYRATBAY_NANGLES * NWAVE], intens2[RESPECT_PYRATBAY_NANGLES * NWAVE];
static double flux_gl[NWAVE], flux_e3[NWAVE];
static int32_t ideep[NWAVE];
static int failures = 0;

static void check(int ok, const char *what) {
    if (!ok) {
        failures++;
        fprintf(stderr, "FAILED: %s\n", what);
    }
}

static int ok(respect_status s, const char *what) {
    if (s != RESPECT_OK) {
        fprintf(stderr, "%s: %s\n", what, respect_status_message(s));
        failures++;
        return 0;
    }
    return 1;
}

/* tau, ideep, B and intensity/flux of the column for the current temp[] */
static int column(double *mu, double *wt) {
    if (!ok(respect_planck_wn_2d(wn, NWAVE, temp, NLAYERS, bbody), "planck"))
        return 0;
    if (!ok(respect_optical_depth_pressure(kappa, pressure, NLAYERS, NWAVE, gravity, 1, 0, INFINITY, tau, ideep),
            "optical depth"))
        return 0;
    if (!ok(respect_intensity(tau, bbody, NLAYERS, NWAVE, ideep, 0, mu, RESPECT_PYRATBAY_NANGLES,
                              RESPECT_RT_LINEAR, intens),
            "intensity"))
        return 0;
    if (!ok(respect_intensity(tau, bbody, NLAYERS, NWAVE, ideep, 0, mu, RESPECT_PYRATBAY_NANGLES,
                              RESPECT_RT_TRAPEZOID, intens2),
            "intensity (trapezoid)"))
        return 0;
    (void)wt;
    if (!ok(respect_flux_gauss(tau, bbody, NLAYERS, NWAVE, ideep, 0, 16, RESPECT_RT_LINEAR, flux_gl), "flux"))
        return 0;
    return ok(respect_flux_e3(tau, bbody, NLAYERS, NWAVE, ideep, 0, flux_e3), "flux E3");
}

int main(void) {
    /* Guillot parameters [log10 kappa', log10 gamma1, log10 gamma2, alpha, T_irr, T_int] */
    const double params[6] = {-4.5, -0.8, -0.8, 0.5, 1500.0, 100.0};
    double mu[RESPECT_PYRATBAY_NANGLES], wt[RESPECT_PYRATBAY_NANGLES];
    size_t l, w, j;
    double worst = 0.0;

    for (l = 0; l < NLAYERS; l++) {
        pressure[l] = pow(10.0, -6.0 + 8.0 * (double)l / (NLAYERS - 1)); /* 1e-6 .. 100 bar */
        gravity[l] = 2187.0;                                               /* cm s-2 */
    }
    for (w = 0; w < NWAVE; w++) {
        wn[w] = 1000.0 + 200.0 * (double)w; /* 1000 .. 8800 cm-1 */
        for (l = 0; l < NLAYERS; l++)       /* gray 0.005 cm2/g plus a band near 2300 cm-1 */
            kappa[l * NWAVE + w] = 0.005 + 0.5 * exp(-pow((wn[w] - 2300.0) / 300.0, 2.0));
    }
    if (!ok(respect_pyratbay_angles(mu, wt), "angles"))
        return 1;

    /* 1. isothermal column: I = B, F = pi B */
    {
        const double t_iso = 1234.5;
        if (!ok(respect_tp_isothermal(pressure, NLAYERS, &t_iso, temp), "isothermal") || !column(mu, wt))
            return 1;
        for (w = 0; w < NWAVE; w++) {
            double b = respect_planck_wn(wn[w], t_iso);
            for (j = 0; j < RESPECT_PYRATBAY_NANGLES; j++)
                worst = fmax(worst, fabs(intens[j * NWAVE + w] / b - 1.0));
            worst = fmax(worst, fabs(flux_gl[w] / (PI * b) - 1.0));
            worst = fmax(worst, fabs(flux_e3[w] / (PI * b) - 1.0));
        }
        printf("isothermal %.1f K: max |I/B - 1|, |F/(pi B) - 1| = %.3e\n", t_iso, worst);
        check(worst < 1e-10, "isothermal limit");
    }

    /* 2. Guillot column */
    if (!ok(respect_tp_guillot(pressure, NLAYERS, params, gravity, temp), "guillot") || !column(mu, wt))
        return 1;
    printf("Guillot profile: T(%.0e bar) = %.1f K, T(%.0e bar) = %.1f K\n", pressure[0], temp[0],
           pressure[NLAYERS - 1], temp[NLAYERS - 1]);
    printf("# wn_cm-1  I(mu=1)  I(mu=%.3f)  F_gauss16  F_E3  (erg s-1 cm-2 [sr-1] cm)\n",
           mu[RESPECT_PYRATBAY_NANGLES - 1]);
    {
        double dev_f = 0.0, dev_s = 0.0;
        for (w = 0; w < NWAVE; w++) {
            double bmin = INFINITY, bmax = 0.0;
            for (l = 0; l < NLAYERS; l++) {
                bmin = fmin(bmin, bbody[l * NWAVE + w]);
                bmax = fmax(bmax, bbody[l * NWAVE + w]);
            }
            for (j = 0; j < RESPECT_PYRATBAY_NANGLES; j++) {
                double i = intens[j * NWAVE + w];
                check(i >= bmin * (1 - 1e-12) && i <= bmax * (1 + 1e-12), "I within [Bmin, Bmax]");
                dev_s = fmax(dev_s, fabs(intens2[j * NWAVE + w] / i - 1.0));
            }
            dev_f = fmax(dev_f, fabs(flux_gl[w] / flux_e3[w] - 1.0));
            printf("%8.1f  %.6e  %.6e  %.6e  %.6e\n", wn[w], intens[w],
                   intens[(RESPECT_PYRATBAY_NANGLES - 1) * NWAVE + w], flux_gl[w], flux_e3[w]);
        }
        printf("max |F_gauss16/F_E3 - 1| = %.3e, max |I_trapezoid/I_linear - 1| = %.3e\n", dev_f, dev_s);
        check(dev_f < 1e-6, "Gauss-Legendre vs E3 flux");
        check(dev_s < 1e-2, "trapezoid vs linear intensity");
    }

    /* 3. bad input: status, outputs untouched */
    {
        double before = bbody[0];
        temp[3] = NAN;
        check(respect_planck_wn_2d(wn, NWAVE, temp, NLAYERS, bbody) == RESPECT_ERR_NON_FINITE ||
                  respect_planck_wn_2d(wn, NWAVE, temp, NLAYERS, bbody) == RESPECT_ERR_DOMAIN,
              "NaN temperature reported");
        check(bbody[0] == before, "output untouched on error");
    }

    if (failures) {
        fprintf(stderr, "emission_column: %d checks failed\n", failures);
        return 1;
    }
    printf("emission_column: all checks passed\n");
    return 0;
}
