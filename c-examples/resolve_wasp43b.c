/*
 * Longitudinally resolved spectra of WASP-43b from phase-resolved,
 * disk-integrated spectra (the ReSpect pipeline, Cubillos et al. 2021).
 *
 *   resolve_wasp43b spectra.csv [order]
 *
 * The CSV has the columns orbital_phase,wavelength_um,flux_ratio,
 * flux_ratio_err (lines starting with '#' are comments, the first other line
 * is the header), sorted by phase with the same wavelengths at every phase,
 * e.g. shared/data/wasp43b/stevenson2017_disk_spectra.csv. The program fits
 * a Fourier series of `order` (default 2) per wavelength with
 * respect_resolve_spectra and prints the resolved spectrum and its error at
 * 16 sub-observer longitudes (orbital phases 0, 1/16, ..., 15/16).
 *
 * Checks: every output is finite with a positive error, and the resolved
 * value at each wavelength equals respect_longitude_map of the
 * respect_fourier_fit coefficients (to 1e-12 relative). An unreadable or
 * malformed file gives a message on stderr and exit status 1.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "respect.h"

#define MAXPHASE 64
#define MAXWAVE 256
#define NOUT 16
#define PI 3.14159265358979323846

static double phase[MAXPHASE], wave[MAXWAVE];
static double flux[MAXPHASE * MAXWAVE], ferr[MAXPHASE * MAXWAVE];

static int fail(const char *path, long line, const char *what) {
    if (line > 0)
        fprintf(stderr, "resolve_wasp43b: %s:%ld: %s\n", path, line, what);
    else
        fprintf(stderr, "resolve_wasp43b: %s: %s\n", path, what);
    return 1;
}

/* Reads the CSV into phase/wave/flux/ferr; returns 0 on success. */
static int read_csv(const char *path, size_t *nphase, size_t *nwave) {
    FILE *f = fopen(path, "r");
    char buf[512];
    long line = 0;
    int header = 0;
    size_t np = 0, nw = 0, iw = 0;
    if (!f) {
        perror(path);
        return fail(path, 0, "cannot open the file");
    }
    while (fgets(buf, sizeof buf, f)) {
        double p, w, v, e;
        char extra;
        line++;
        if (!strchr(buf, '\n') && !feof(f)) {
            fclose(f);
            return fail(path, line, "line too long");
        }
        if (buf[0] == '#' || buf[strspn(buf, " \t\r\n")] == '\0')
            continue;
        if (!header) {
            if (strncmp(buf, "orbital_phase,wavelength_um,flux_ratio,flux_ratio_err", 53) != 0) {
                fclose(f);
                return fail(path, line,
                            "expected the header orbital_phase,wavelength_um,flux_ratio,flux_ratio_err");
            }
            header = 1;
            continue;
        }
        if (sscanf(buf, "%lf,%lf,%lf,%lf %c", &p, &w, &v, &e, &extra) != 4 || !isfinite(p) ||
            !isfinite(w) || !isfinite(v) || !isfinite(e)) {
            fclose(f);
            return fail(path, line, "expected four finite numbers separated by commas");
        }
        if (np == 0 || p != phase[np - 1]) { /* a new phase */
            if (np > 0 && iw != nw) {
                fclose(f);
                return fail(path, line, "a phase has fewer wavelengths than the first one");
            }
            if (np == MAXPHASE) {
                fclose(f);
                return fail(path, line, "too many phases");
            }
            phase[np++] = p;
            iw = 0;
        }
        if (np == 1) {
            if (nw == MAXWAVE) {
                fclose(f);
                return fail(path, line, "too many wavelengths");
            }
            wave[nw++] = w;
        } else if (iw >= nw || wave[iw] != w) {
            fclose(f);
            return fail(path, line, "wavelengths differ from those of the first phase");
        }
        flux[(np - 1) * MAXWAVE + iw] = v;
        ferr[(np - 1) * MAXWAVE + iw] = e;
        iw++;
    }
    fclose(f);
    if (!header || np == 0)
        return fail(path, 0, "no data rows");
    if (iw != nw)
        return fail(path, line, "the last phase has fewer wavelengths than the first one");
    *nphase = np;
    *nwave = nw;
    return 0;
}

int main(int argc, char **argv) {
    size_t nphase = 0, nwave = 0, order = 2;
    static double fl[MAXPHASE * MAXWAVE], fe[MAXPHASE * MAXWAVE];
    static double res[NOUT * MAXWAVE], rerr[NOUT * MAXWAVE];
    double out_phase[NOUT];
    size_t i, j, k;
    respect_status s;
    int bad = 0;

    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: %s spectra.csv [order]\n", argv[0]);
        return 1;
    }
    if (argc == 3) {
        char *end;
        long o = strtol(argv[2], &end, 10);
        if (*end != '\0' || o < 0 || o > 2) {
            fprintf(stderr, "resolve_wasp43b: order must be 0, 1 or 2\n");
            return 1;
        }
        order = (size_t)o;
    }
    if (read_csv(argv[1], &nphase, &nwave) != 0)
        return 1;
    /* pack [nphase][nwave] contiguously */
    for (i = 0; i < nphase; i++)
        for (j = 0; j < nwave; j++) {
            fl[i * nwave + j] = flux[i * MAXWAVE + j];
            fe[i * nwave + j] = ferr[i * MAXWAVE + j];
        }
    for (k = 0; k < NOUT; k++)
        out_phase[k] = (double)k / NOUT;

    s = respect_resolve_spectra(phase, nphase, fl, fe, nwave, order, out_phase, NOUT, res, rerr);
    if (s != RESPECT_OK) {
        fprintf(stderr, "resolve_wasp43b: respect_resolve_spectra: %s\n", respect_status_message(s));
        return 1;
    }

    printf("# WASP-43b longitudinally resolved spectra, Fourier order %zu, %zu phases, %zu wavelengths\n",
           order, nphase, nwave);
    printf("# longitude_deg,wavelength_um,resolved,resolved_err\n");
    for (k = 0; k < NOUT; k++)
        for (j = 0; j < nwave; j++) {
            double lon = -360.0 * (out_phase[k] - 0.5);
            printf("%.2f,%.4f,%.6e,%.6e\n", lon, wave[j], res[k * nwave + j], rerr[k * nwave + j]);
            if (!isfinite(res[k * nwave + j]) || !(rerr[k * nwave + j] > 0.0)) bad++;
        }

    /* cross-check one wavelength at a time: fit + longitude map */
    for (j = 0; j < nwave; j++) {
        double xi[MAXPHASE], y[MAXPHASE], sg[MAXPHASE], coef[5], phi[NOUT], map[NOUT];
        for (i = 0; i < nphase; i++) {
            xi[i] = 2.0 * PI * (phase[i] - 0.5);
            y[i] = fl[i * nwave + j];
            sg[i] = fe[i * nwave + j];
        }
        for (k = 0; k < NOUT; k++)
            phi[k] = -2.0 * PI * (out_phase[k] - 0.5);
        s = respect_fourier_fit(xi, y, sg, nphase, order, coef, NULL, NULL);
        if (s == RESPECT_OK)
            s = respect_longitude_map(coef, order, phi, NOUT, map);
        if (s != RESPECT_OK) {
            fprintf(stderr, "cross-check: %s\n", respect_status_message(s));
            return 1;
        }
        for (k = 0; k < NOUT; k++) {
            double r = res[k * nwave + j];
            if (fabs(map[k] - r) > 1e-12 * fabs(r) + 1e-300) {
                fprintf(stderr, "mismatch at wavelength %g, phase %g: %.17g vs %.17g\n", wave[j],
                        out_phase[k], r, map[k]);
                bad++;
            }
        }
    }
    /* an invalid call leaves the outputs untouched and reports its status */
    {
        double r0 = res[0];
        s = respect_resolve_spectra(phase, nphase, fl, fe, nwave, 3, out_phase, NOUT, res, rerr);
        if (s == RESPECT_OK || res[0] != r0) bad++;
    }
    if (bad) {
        fprintf(stderr, "resolve_wasp43b: %d checks failed\n", bad);
        return 1;
    }
    printf("# resolve_wasp43b: all checks passed\n");
    return 0;
}
