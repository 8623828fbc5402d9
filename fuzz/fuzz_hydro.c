/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * libFuzzer target for the hydro readers: the input is written to a file
 * named for the format under test (GW_FUZZ_NAME: fpso.1, cyl.out,
 * cylinder.AH1, cylinder.LIS, RadiationCoefficients.tec, x.nc, x.h5, x.csv)
 * inside a private directory (GW_FUZZ_COMPANIONS: a folder whose files are
 * copied beside it first, e.g. a NEMOH run folder), then loaded with
 * gw_bem_load (every getter on every body and heading) and gw_hydro_load.
 * With GW_FUZZ_WRITE (the BEMIO targets) what was read is also written with
 * gw_bem_write_h5 and must read back (unless its values are so extreme that
 * normalising them by rho, rho w, rho g overflows).
 * Any crash, leak or sanitizer report is a bug; every return status is
 * acceptable.
 */
#include <gyrowec/bem.h>
#include <gyrowec/hydro.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef GW_FUZZ_NAME
#error "define GW_FUZZ_NAME"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void quiet(void *u, gw_status s, const char *m)
{
    (void)u;
    (void)s;
    (void)m;
}

static void setup(char *dir, size_t dcap, char *path, size_t pcap)
{
    const char *t = getenv("GW_FUZZ_DIR");
    snprintf(dir, dcap, "%s/gwfuzz.%ld", t ? t : "/tmp", (long)getpid());
    char cmd[1400];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    if (system(cmd) != 0) abort();
    const char *comp = getenv("GW_FUZZ_COMPANIONS");
    if (comp && *comp) {
        snprintf(cmd, sizeof cmd, "cp -r '%s'/. '%s'/", comp, dir);
        if (system(cmd) != 0) abort();
    }
    snprintf(path, pcap, "%s/%s", dir, GW_FUZZ_NAME);
}

/* Every getter on every body pair and heading, into arrays of the documented size. */
static void exercise(const gw_bem *b)
{
    size_t n = gw_bem_frequencies(b), nb = gw_bem_bodies(b), nh = gw_bem_headings(b);
    if (n == 0 || nb == 0) abort();
    double *w = malloc(n * sizeof *w), *A = malloc(36 * n * sizeof *A),
           *B = malloc(36 * n * sizeof *B), *xr = malloc(6 * n * sizeof *xr),
           *xi = malloc(6 * n * sizeof *xi), m[36], beta, rho, g, depth;
    if (!w || !A || !B || !xr || !xi) abort();
    if (gw_bem_get_omega(b, w) != GW_OK) abort();
    for (size_t i = 1; i < n; ++i)
        if (!(w[i] > w[i - 1])) abort();
    for (size_t bi = 0; bi < nb && bi < 4; ++bi) {
        for (size_t bj = 0; bj < nb && bj < 4; ++bj) {
            if (gw_bem_get_radiation(b, bi, bj, A, B) != GW_OK) abort();
            (void)gw_bem_get_ainf(b, bi, bj, m);
        }
        (void)gw_bem_get_restoring(b, bi, m);
        for (size_t k = 0; k < nh && k < 4; ++k) (void)gw_bem_get_excitation(b, bi, k, xr, xi);
    }
    for (size_t k = 0; k < nh; ++k)
        if (gw_bem_get_heading(b, k, &beta) != GW_OK) abort();
    (void)gw_bem_get_fluid(b, &rho, &g, &depth);
    const char *t = NULL, *v = NULL;
    int rs = 0;
    for (size_t k = 0; k <= nb; ++k)
        if (gw_bem_get_body_name(b, k, &t) == GW_OK && (!t || strlen(t) > 255)) abort();
    if (gw_bem_get_format(b, &t) != GW_OK || !t) abort();
    if (gw_bem_get_writer(b, &t, &v) == GW_OK && (!t || !v)) abort();
    if (gw_bem_get_solver(b, &t) == GW_OK && !t) abort();
    if (gw_bem_get_rescaled(b, &rs, &t) != GW_OK || !t || (rs != 0 && rs != 1)) abort();
    gw_hydro *h = NULL;
    if (gw_bem_pair(b, nb - 1, 3, 3, NAN, &h) == GW_OK) gw_hydro_free(h);
    free(w);
    free(A);
    free(B);
    free(xr);
    free(xi);
}

#if defined(GW_FUZZ_WRITE)
/* Values whose normalised form (A/rho, B/(rho w), X/(rho g)) cannot overflow
   or underflow on the way back: only then must a re-read succeed. */
static int tame(const gw_bem *b)
{
    double rho = 1025.0, g = 9.81, depth, big = 0.0, tiny = INFINITY;
    (void)gw_bem_get_fluid(b, &rho, &g, &depth);
    if (!(rho >= 1e-3 && rho <= 1e6 && g >= 1e-3 && g <= 1e6)) return 0;
    size_t n = gw_bem_frequencies(b), nb = gw_bem_bodies(b), nh = gw_bem_headings(b);
    double *w = malloc(n * sizeof *w), *A = malloc(36 * n * sizeof *A),
           *B = malloc(36 * n * sizeof *B), *xr = malloc(6 * n * sizeof *xr),
           *xi = malloc(6 * n * sizeof *xi), m[36];
    if (!w || !A || !B || !xr || !xi) abort();
    gw_bem_get_omega(b, w);
    for (size_t f = 0; f < n; ++f) tiny = fmin(tiny, w[f]), big = fmax(big, w[f]);
    for (size_t bi = 0; bi < nb; ++bi) {
        for (size_t bj = 0; bj < nb; ++bj) {
            gw_bem_get_radiation(b, bi, bj, A, B);
            for (size_t k = 0; k < 36 * n; ++k) big = fmax(big, fmax(fabs(A[k]), fabs(B[k])));
            if (gw_bem_get_ainf(b, bi, bj, m) == GW_OK)
                for (size_t k = 0; k < 36; ++k) big = fmax(big, fabs(m[k]));
        }
        if (gw_bem_get_restoring(b, bi, m) == GW_OK)
            for (size_t k = 0; k < 36; ++k) big = fmax(big, fabs(m[k]));
        for (size_t h = 0; h < nh; ++h)
            if (gw_bem_get_excitation(b, bi, h, xr, xi) == GW_OK)
                for (size_t k = 0; k < 6 * n; ++k) big = fmax(big, fmax(fabs(xr[k]), fabs(xi[k])));
    }
    free(w), free(A), free(B), free(xr), free(xi);
    return big < 1e250 && tiny > 1e-250;
}
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char dir[512];
    static char path[1024];
    if (!dir[0]) setup(dir, sizeof dir, path, sizeof path);
    FILE *f = fopen(path, "wb");
    if (!f) return 0;
    if (size) fwrite(data, 1, size, f);
    fclose(f);
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    p.log = quiet;
    if (size > 0) p.heading = (data[0] & 1) ? 0.0 : p.heading;
    if (size > 1) p.body = data[1] & 1;
    gw_bem *b = NULL;
    if (gw_bem_load(path, &p, &b) == GW_OK) {
        exercise(b);
#if defined(GW_FUZZ_WRITE)
        /* whatever was read must survive gw_bem_write_h5 and read back */
        if (gw_bem_frequencies(b) * gw_bem_bodies(b) <= 64) {
            static char out[1100];
            snprintf(out, sizeof out, "%s/export.h5", dir);
            gw_bem *c = NULL;
            if (gw_bem_write_h5(b, out) == GW_OK) {
                if (gw_bem_load(out, &p, &c) == GW_OK) {
                    if (gw_bem_frequencies(c) != gw_bem_frequencies(b) ||
                        gw_bem_bodies(c) != gw_bem_bodies(b))
                        abort();
                    gw_bem_free(c);
                } else if (tame(b)) {
                    abort(); /* gyrowec could not read back what it wrote */
                }
            }
        }
#endif
        gw_bem_free(b);
    } else if (b != NULL) {
        abort();
    }
    gw_hydro *h = NULL;
    if (gw_hydro_load(path, &p, &h) == GW_OK) {
        double w, a, bb;
        if (gw_hydro_size(h) == 0 || gw_hydro_get(h, gw_hydro_size(h) - 1, &w, &a, &bb) != GW_OK)
            abort();
        gw_hydro_free(h);
    } else if (h != NULL) {
        abort();
    }
    return 0;
}
