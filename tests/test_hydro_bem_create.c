/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_bem_create (issue 21): a gw_bem from caller arrays. Round trip: every
 * getter returns exactly the arrays given (two bodies, non-symmetric and
 * cross-body blocks, two headings, names, fluid). Refusals leave *out
 * untouched. The whole-body MIMO fit from arrays equals the fit from the
 * loaded file the arrays were copied from (the shared WAMIT cylinder),
 * bit for bit: the same numbers in, the same model out. The provenance
 * getters on that file report what its banner states.
 */
#include "gw_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/bem.h>
#include <gyrowec/radfit.h>

#define NB 2
#define NM (6 * NB)
#define NF 6
#define NH 2

static double wf(int f) { return 0.25 + 0.35 * f; }
static double av(int i, int j, int f) { return 1000.0 * (1.0 + 0.1 * i + 0.013 * j) + 7.0 * f; }
static double bv(int i, int j, int f) { return 50.0 * (1.0 + 0.02 * i - 0.007 * j) + 0.3 * f; }

typedef struct data {
    double omega[NF], A[NF * NM * NM], B[NF * NM * NM], ainf[NM * NM], C[NB * 36];
    double heads[NH], xr[NH * NF * NM], xi[NH * NF * NM];
} data;

static void fill(data *d, gw_bem_arrays *a)
{
    for (int f = 0; f < NF; ++f) d->omega[f] = wf(f);
    for (int f = 0; f < NF; ++f)
        for (int i = 0; i < NM; ++i)
            for (int j = 0; j < NM; ++j) {
                d->A[(f * NM + i) * NM + j] = av(i, j, f);
                d->B[(f * NM + i) * NM + j] = bv(i, j, f);
            }
    for (int k = 0; k < NM * NM; ++k) d->ainf[k] = 0.9 * av(k / NM, k % NM, 0);
    for (int k = 0; k < NB * 36; ++k) d->C[k] = 1e4 * (k + 1);
    d->heads[0] = 0.0;
    d->heads[1] = 0.5;
    for (int k = 0; k < NH * NF * NM; ++k) {
        d->xr[k] = 3e3 + k;
        d->xi[k] = -1e3 + 2 * k;
    }
    static const char *const names[NB] = {"hull", "flap"};
    gw_bem_arrays_init(a);
    a->n_bodies = NB;
    a->n_frequencies = NF;
    a->omega = d->omega;
    a->added_mass = d->A;
    a->damping = d->B;
    a->a_inf = d->ainf;
    a->restoring = d->C;
    a->n_headings = NH;
    a->headings = d->heads;
    a->exc_re = d->xr;
    a->exc_im = d->xi;
    a->rho = 1025.0;
    a->g = 9.81;
    a->depth = INFINITY;
    a->body_names = names;
}

static void round_trip(void **state)
{
    (void)state;
    static data d;
    gw_bem_arrays a;
    fill(&d, &a);
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_create(&a, &b));
    assert_int_equal(gw_bem_bodies(b), NB);
    assert_int_equal(gw_bem_frequencies(b), NF);
    assert_int_equal(gw_bem_headings(b), NH);
    double w[NF], A[36 * NF], B[36 * NF], ai[36], C[36], xr[6 * NF], xi[6 * NF], beta;
    gw_assert_ok(gw_bem_get_omega(b, w));
    for (int f = 0; f < NF; ++f) assert_true(w[f] == d.omega[f]);
    for (int bi = 0; bi < NB; ++bi)
        for (int bj = 0; bj < NB; ++bj) {
            gw_assert_ok(gw_bem_get_radiation(b, (size_t)bi, (size_t)bj, A, B));
            gw_assert_ok(gw_bem_get_ainf(b, (size_t)bi, (size_t)bj, ai));
            for (int r = 0; r < 6; ++r)
                for (int c = 0; c < 6; ++c) {
                    int I = 6 * bi + r, J = 6 * bj + c;
                    assert_true(ai[6 * r + c] == d.ainf[I * NM + J]);
                    for (int f = 0; f < NF; ++f) {
                        assert_true(A[36 * f + 6 * r + c] == av(I, J, f));
                        assert_true(B[36 * f + 6 * r + c] == bv(I, J, f));
                    }
                }
        }
    for (int bb = 0; bb < NB; ++bb) {
        gw_assert_ok(gw_bem_get_restoring(b, (size_t)bb, C));
        for (int k = 0; k < 36; ++k) assert_true(C[k] == d.C[36 * bb + k]);
        for (int h = 0; h < NH; ++h) {
            gw_assert_ok(gw_bem_get_excitation(b, (size_t)bb, (size_t)h, xr, xi));
            for (int f = 0; f < NF; ++f)
                for (int q = 0; q < 6; ++q) {
                    assert_true(xr[6 * f + q] == d.xr[(h * NF + f) * NM + 6 * bb + q]);
                    assert_true(xi[6 * f + q] == d.xi[(h * NF + f) * NM + 6 * bb + q]);
                }
        }
    }
    gw_assert_ok(gw_bem_get_heading(b, 1, &beta));
    assert_true(beta == 0.5);
    double rho, g, depth;
    gw_assert_ok(gw_bem_get_fluid(b, &rho, &g, &depth));
    assert_true(rho == 1025.0 && g == 9.81 && isinf(depth));
    const char *s = NULL;
    gw_assert_ok(gw_bem_get_body_name(b, 1, &s));
    assert_string_equal(s, "flap");
    gw_assert_ok(gw_bem_get_format(b, &s));
    assert_string_equal(s, "arrays");
    int rs = -1;
    gw_assert_ok(gw_bem_get_rescaled(b, &rs, NULL));
    assert_int_equal(rs, 0);
    gw_assert_status(gw_bem_get_writer(b, &s, NULL), GW_ESTATE);
    gw_assert_status(gw_bem_get_solver(b, &s), GW_ESTATE);
    /* one pair as a gw_hydro: body 1 (0-based), (1, 5) at heading 0.5 rad */
    gw_hydro *h = NULL;
    gw_assert_ok(gw_bem_pair(b, 1, 1, 5, 0.5, &h));
    double w1, a1, b1, re1, im1;
    gw_assert_ok(gw_hydro_get(h, 3, &w1, &a1, &b1));
    assert_true(a1 == av(6, 10, 3) && b1 == bv(6, 10, 3));
    gw_assert_ok(gw_hydro_get_excitation(h, 3, &re1, &im1));
    assert_true(re1 == d.xr[(1 * NF + 3) * NM + 6]);
    gw_hydro_free(h);
    gw_bem_free(b);
}

static void refusals(void **state)
{
    (void)state;
    static data d;
    gw_bem_arrays a;
    fill(&d, &a);
    gw_bem *b = (gw_bem *)&d; /* a sentinel: must stay untouched */
    gw_bem *const sentinel = b;
    gw_assert_status(gw_bem_create(NULL, &b), GW_EINVAL);
    gw_assert_status(gw_bem_create(&a, NULL), GW_EINVAL);
    gw_assert_status(gw_bem_arrays_init(NULL), GW_EINVAL);
    gw_bem_arrays t = a;
    t.struct_size = 0;
    gw_assert_status(gw_bem_create(&t, &b), GW_EINVAL);
    t = a, t.n_frequencies = 3;
    gw_assert_status(gw_bem_create(&t, &b), GW_ESIZE);
    t = a, t.n_bodies = 0;
    gw_assert_status(gw_bem_create(&t, &b), GW_ESIZE);
    t = a, t.damping = NULL;
    gw_assert_status(gw_bem_create(&t, &b), GW_EINVAL);
    t = a, t.n_headings = 0;
    gw_assert_status(gw_bem_create(&t, &b), GW_EINVAL);
    t = a, t.rho = 0.0;
    gw_assert_status(gw_bem_create(&t, &b), GW_EINVAL);
    t = a, t.depth = -1.0;
    gw_assert_status(gw_bem_create(&t, &b), GW_EINVAL);
    double h2[NH] = {0.5, 0.5};
    t = a, t.headings = h2;
    gw_assert_status(gw_bem_create(&t, &b), GW_EINVAL);
    double keep = d.omega[2];
    d.omega[2] = d.omega[1];
    gw_assert_status(gw_bem_create(&a, &b), GW_EINVAL);
    d.omega[2] = keep;
    d.A[17] = NAN;
    gw_assert_status(gw_bem_create(&a, &b), GW_ENONFINITE);
    d.A[17] = 0.0;
    d.xi[5] = INFINITY;
    gw_assert_status(gw_bem_create(&a, &b), GW_ENONFINITE);
    assert_ptr_equal(b, sentinel);
}

/* Every array of a loaded file copied out with the getters. */
typedef struct copied {
    double *omega, *A, *B, *ainf, *C, *heads, *xr, *xi;
    gw_bem_arrays a;
} copied;

static void copy_out(const gw_bem *b, copied *c)
{
    size_t nb = gw_bem_bodies(b), nm = 6 * nb, n = gw_bem_frequencies(b), nh = gw_bem_headings(b);
    c->omega = malloc(n * sizeof(double));
    c->A = calloc(n * nm * nm, sizeof(double));
    c->B = calloc(n * nm * nm, sizeof(double));
    c->ainf = calloc(nm * nm, sizeof(double));
    c->C = calloc(36 * nb, sizeof(double));
    c->heads = calloc(nh + 1, sizeof(double));
    c->xr = calloc(nh * n * nm + 1, sizeof(double));
    c->xi = calloc(nh * n * nm + 1, sizeof(double));
    double *A = malloc(36 * n * sizeof(double)), *B = malloc(36 * n * sizeof(double)),
           *xr = malloc(6 * n * sizeof(double)), *xi = malloc(6 * n * sizeof(double)), blk[36];
    assert_true(c->omega && c->A && c->B && c->ainf && c->C && c->heads && c->xr && c->xi && A &&
                B && xr && xi);
    gw_assert_ok(gw_bem_get_omega(b, c->omega));
    int has_ainf = 1, has_c = 1;
    for (size_t bi = 0; bi < nb; ++bi)
        for (size_t bj = 0; bj < nb; ++bj) {
            gw_assert_ok(gw_bem_get_radiation(b, bi, bj, A, B));
            for (size_t f = 0; f < n; ++f)
                for (size_t k = 0; k < 36; ++k) {
                    size_t o = (f * nm + 6 * bi + k / 6) * nm + 6 * bj + k % 6;
                    c->A[o] = A[36 * f + k];
                    c->B[o] = B[36 * f + k];
                }
            if (gw_bem_get_ainf(b, bi, bj, blk) == GW_OK)
                for (size_t k = 0; k < 36; ++k) c->ainf[(6 * bi + k / 6) * nm + 6 * bj + k % 6] = blk[k];
            else has_ainf = 0;
        }
    for (size_t bb = 0; bb < nb; ++bb) {
        if (gw_bem_get_restoring(b, bb, c->C + 36 * bb) != GW_OK) has_c = 0;
        for (size_t h = 0; h < nh; ++h) {
            gw_assert_ok(gw_bem_get_excitation(b, bb, h, xr, xi));
            for (size_t f = 0; f < n; ++f)
                for (size_t q = 0; q < 6; ++q) {
                    c->xr[(h * n + f) * nm + 6 * bb + q] = xr[6 * f + q];
                    c->xi[(h * n + f) * nm + 6 * bb + q] = xi[6 * f + q];
                }
        }
    }
    for (size_t h = 0; h < nh; ++h) gw_assert_ok(gw_bem_get_heading(b, h, &c->heads[h]));
    gw_bem_arrays_init(&c->a);
    c->a.n_bodies = nb;
    c->a.n_frequencies = n;
    c->a.omega = c->omega;
    c->a.added_mass = c->A;
    c->a.damping = c->B;
    c->a.a_inf = has_ainf ? c->ainf : NULL;
    c->a.restoring = has_c ? c->C : NULL;
    c->a.n_headings = nh;
    c->a.headings = nh ? c->heads : NULL;
    c->a.exc_re = nh ? c->xr : NULL;
    c->a.exc_im = nh ? c->xi : NULL;
    gw_bem_get_fluid(b, &c->a.rho, &c->a.g, &c->a.depth);
    free(A);
    free(B);
    free(xr);
    free(xi);
}

static void copied_free(copied *c)
{
    free(c->omega);
    free(c->A);
    free(c->B);
    free(c->ainf);
    free(c->C);
    free(c->heads);
    free(c->xr);
    free(c->xi);
}

static void mimo_from_arrays(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, "hydro/raw/wamit_out_cylinder/cyl.out"));
    gw_bem *file = NULL, *arr = NULL;
    gw_assert_ok(gw_bem_load(path, NULL, &file));
    /* provenance of the WAMIT .out: its banner and geometry file */
    const char *s = NULL, *v = NULL;
    gw_assert_ok(gw_bem_get_writer(file, &s, &v));
    assert_string_equal(s, "WAMIT");
    assert_string_equal(v, "7.2(x64)");
    gw_assert_ok(gw_bem_get_body_name(file, 0, &s));
    assert_string_equal(s, "cyl.gdf");
    int rs = 0;
    gw_assert_ok(gw_bem_get_rescaled(file, &rs, &s));
    assert_int_equal(rs, 1);
    copied c;
    copy_out(file, &c);
    gw_assert_ok(gw_bem_create(&c.a, &arr));
    gw_radfit_params p;
    gw_radfit_params_init(&p);
    p.r2_min = 0.98;
    p.order_max = 10;
    gw_radfit_mimo *ff = NULL, *fa = NULL;
    gw_assert_ok(gw_radfit_identify_body(file, 0, GW_DOF_ALL, &p, &ff));
    gw_assert_ok(gw_radfit_identify_body(arr, 0, GW_DOF_ALL, &p, &fa));
    double m1, m2, a1[36], a2[36];
    gw_assert_ok(gw_radfit_mimo_margin(ff, &m1));
    gw_assert_ok(gw_radfit_mimo_margin(fa, &m2));
    assert_true(m1 == m2);
    gw_assert_ok(gw_radfit_mimo_ainf(ff, a1));
    gw_assert_ok(gw_radfit_mimo_ainf(fa, a2));
    for (int k = 0; k < 36; ++k) assert_true(a1[k] == a2[k]);
    for (int g = 0; g < 50; ++g) {
        double w = 0.05 * pow(400.0, g / 49.0), r1[36], i1[36], r2[36], i2[36];
        gw_assert_ok(gw_radfit_mimo_eval(ff, w, r1, i1));
        gw_assert_ok(gw_radfit_mimo_eval(fa, w, r2, i2));
        for (int k = 0; k < 36; ++k) assert_true(r1[k] == r2[k] && i1[k] == i2[k]);
    }
    gw_radfit_mimo_free(ff);
    gw_radfit_mimo_free(fa);
    gw_bem_free(arr);
    gw_bem_free(file);
    copied_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(round_trip), cmocka_unit_test(refusals),
                                       cmocka_unit_test(mimo_from_arrays)};
    return gw_run_tests(tests);
}
