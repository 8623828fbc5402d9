/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The getter grammar of the host tier (issue 27): every count
 * `gw_<module>_<thing>_count` and getter `gw_<module>_get_<thing>` returns a
 * status with the value in an out-parameter, an index out of range is
 * GW_ESIZE, a value the data does not have is GW_ESTATE, and outputs are
 * untouched on failure. Truth: the arrays the objects were built from (two
 * bodies, two headings, a known fluid), and the kept API.md / v0.2 aliases,
 * which must report the same values.
 */
#include "gw_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/bem.h>
#include <gyrowec/design.h>
#include <gyrowec/hydro.h>
#include <gyrowec/radfit.h>

#define NB 2
#define NM (6 * NB)
#define NF 5
#define NH 2

static const double sentinel = -12345.678;

typedef struct data {
    double omega[NF], A[NF * NM * NM], B[NF * NM * NM], ainf[NM * NM], C[NB * 36];
    double heads[NH], xr[NH * NF * NM], xi[NH * NF * NM];
} data;

static gw_bem *make_bem(data *d)
{
    gw_bem_arrays a;
    for (int f = 0; f < NF; ++f) d->omega[f] = 0.3 + 0.4 * f;
    for (int k = 0; k < NF * NM * NM; ++k) d->A[k] = 1000.0 + 0.5 * k, d->B[k] = 40.0 + 0.01 * k;
    for (int k = 0; k < NM * NM; ++k) d->ainf[k] = 900.0 + 0.25 * k;
    for (int k = 0; k < NB * 36; ++k) d->C[k] = 1e4 * (k + 1);
    d->heads[0] = 0.0, d->heads[1] = 0.75;
    for (int k = 0; k < NH * NF * NM; ++k) d->xr[k] = 3e3 + k, d->xi[k] = -1e3 + 2 * k;
    static const char *const names[NB] = {"hull", "flap"};
    gw_bem_arrays_init(&a);
    a.n_bodies = NB, a.n_frequencies = NF, a.omega = d->omega;
    a.added_mass = d->A, a.damping = d->B, a.a_inf = d->ainf, a.restoring = d->C;
    a.n_headings = NH, a.headings = d->heads, a.exc_re = d->xr, a.exc_im = d->xi;
    a.rho = 1025.0, a.g = 9.81, a.depth = INFINITY, a.body_names = names;
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_create(&a, &b));
    return b;
}

static void bem_counts(void **state)
{
    (void)state;
    static data d;
    gw_bem *b = make_bem(&d);
    size_t n = 99;
    gw_assert_ok(gw_bem_body_count(b, &n));
    assert_int_equal(n, NB);
    assert_int_equal(n, gw_bem_bodies(b));
    gw_assert_ok(gw_bem_frequency_count(b, &n));
    assert_int_equal(n, NF);
    assert_int_equal(n, gw_bem_frequencies(b));
    gw_assert_ok(gw_bem_heading_count(b, &n));
    assert_int_equal(n, NH);
    assert_int_equal(n, gw_bem_headings(b));
    n = 99;
    gw_assert_status(gw_bem_body_count(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_bem_frequency_count(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_bem_heading_count(NULL, &n), GW_EINVAL);
    assert_int_equal(n, 99);
    gw_assert_status(gw_bem_body_count(b, NULL), GW_EINVAL);
    /* every index out of range is GW_ESIZE, outputs untouched */
    double v[36 * NF], beta = sentinel;
    v[0] = sentinel;
    gw_assert_status(gw_bem_get_heading(b, NH, &beta), GW_ESIZE);
    assert_true(beta == sentinel);
    gw_assert_status(gw_bem_get_radiation(b, NB, 0, v, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_radiation(b, 0, NB, v, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_ainf(b, 0, NB, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_restoring(b, NB, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_excitation(b, NB, 0, v, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_excitation(b, 0, NH, v, v), GW_ESIZE);
    const char *nm = "untouched";
    gw_assert_status(gw_bem_get_body_name(b, NB, &nm), GW_ESIZE);
    assert_string_equal(nm, "untouched");
    assert_true(v[0] == sentinel);
    gw_hydro *h = (gw_hydro *)&sentinel;
    gw_assert_status(gw_bem_pair(b, NB, 5, 5, NAN, &h), GW_ESIZE);
    gw_assert_status(gw_bem_pair(b, 0, 0, 5, NAN, &h), GW_ESIZE);
    gw_assert_status(gw_bem_pair(b, 0, 5, 7, NAN, &h), GW_ESIZE);
    assert_ptr_equal(h, (gw_hydro *)&sentinel);
    gw_bem_free(b);
}

static void hydro_from_bem(void **state)
{
    (void)state;
    static data d;
    gw_bem *b = make_bem(&d);
    gw_hydro *h = NULL;
    /* body 1, pair (5, 3) at heading 0.75 rad */
    gw_assert_ok(gw_bem_pair(b, 1, 5, 3, 0.75, &h));
    const size_t I = 6 + 4, J = 6 + 2;
    size_t n = 0;
    gw_assert_ok(gw_hydro_frequency_count(h, &n));
    assert_int_equal(n, NF);
    assert_int_equal(n, gw_hydro_size(h));
    for (size_t i = 0; i < NF; ++i) {
        double w, a, bb, w2, a2, b2;
        gw_assert_ok(gw_hydro_get_radiation(h, i, &w, &a, &bb));
        gw_assert_ok(gw_hydro_get(h, i, &w2, &a2, &b2));
        assert_true(w == d.omega[i] && w == w2);
        assert_true(a == d.A[(i * NM + I) * NM + J] && a == a2);
        assert_true(bb == d.B[(i * NM + I) * NM + J] && bb == b2);
    }
    double x = sentinel, y = sentinel, z;
    gw_assert_status(gw_hydro_get_radiation(h, NF, &x, &y, &z), GW_ESIZE);
    assert_true(x == sentinel && y == sentinel);
    gw_assert_ok(gw_hydro_get_ainf(h, &x));
    assert_true(x == d.ainf[I * NM + J]);
    assert_int_equal(gw_hydro_ainf(h, &y), 1);
    assert_true(x == y);
    gw_assert_ok(gw_hydro_get_restoring(h, &x));
    assert_true(x == d.C[36 + 4 * 6 + 2]);
    assert_int_equal(gw_hydro_restoring(h, &y), 1);
    assert_true(x == y);
    const char *fmt = NULL;
    gw_assert_ok(gw_hydro_get_source_format(h, &fmt));
    assert_string_equal(fmt, "arrays");
    assert_string_equal(fmt, gw_hydro_source_format(h));
    int di = 0, dj = 0, body = -1;
    gw_assert_ok(gw_hydro_get_dof_pair(h, &di, &dj, &body));
    assert_int_equal(di, 5);
    assert_int_equal(dj, 3);
    assert_int_equal(body, 1);
    gw_assert_ok(gw_hydro_get_dof_pair(h, NULL, NULL, NULL)); /* each output may be NULL */
    gw_assert_ok(gw_hydro_source_body_count(h, &n));
    assert_int_equal(n, NB);
    assert_int_equal(n, (size_t)gw_hydro_body_count(h));
    gw_assert_ok(gw_hydro_source_dof_count(h, &n));
    assert_int_equal(n, 6);
    assert_int_equal(n, (size_t)gw_hydro_dof_count(h));
    gw_assert_ok(gw_hydro_source_heading_count(h, &n));
    assert_int_equal(n, NH);
    assert_int_equal(n, gw_hydro_heading_count(h));
    gw_assert_ok(gw_hydro_get_excitation_heading(h, &x));
    assert_true(x == 0.75);
    double rho = 0, g = 0;
    gw_assert_ok(gw_hydro_get_fluid(h, &rho, &g));
    assert_true(rho == 1025.0 && g == 9.81);
    gw_assert_ok(gw_hydro_get_fluid(h, NULL, NULL));
    x = y = sentinel;
    gw_assert_status(gw_hydro_get_ainf_high_frequency(h, &x, &y), GW_ESTATE); /* arrays have none */
    assert_true(x == sentinel && y == sentinel);
    assert_int_equal(gw_hydro_ainf_high_frequency(h, NULL, NULL), 0);
    /* NULL handles and outputs */
    gw_assert_status(gw_hydro_frequency_count(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_hydro_frequency_count(h, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_get_ainf(h, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_get_restoring(NULL, &x), GW_EINVAL);
    gw_assert_status(gw_hydro_get_source_format(h, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_get_dof_pair(NULL, &di, &dj, &body), GW_EINVAL);
    gw_assert_status(gw_hydro_source_body_count(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_hydro_source_dof_count(h, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_source_heading_count(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_hydro_get_excitation_heading(h, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_get_fluid(NULL, &rho, &g), GW_EINVAL);
    gw_assert_status(gw_hydro_get_ainf_high_frequency(NULL, &x, &y), GW_EINVAL);
    gw_hydro_free(h);
    gw_bem_free(b);
}

/* a gw_hydro from arrays knows nothing of a source: GW_ESTATE, outputs untouched */
static void hydro_from_arrays(void **state)
{
    (void)state;
    const double w[4] = {0.5, 1.0, 1.5, 2.0}, a[4] = {10, 9, 8, 7}, b[4] = {1, 2, 3, 4};
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(4, w, a, b, &h));
    double x = sentinel, y = sentinel;
    size_t n = 99;
    gw_assert_status(gw_hydro_get_ainf(h, &x), GW_ESTATE);
    gw_assert_status(gw_hydro_get_restoring(h, &x), GW_ESTATE);
    gw_assert_status(gw_hydro_get_excitation_heading(h, &x), GW_ESTATE);
    gw_assert_status(gw_hydro_get_fluid(h, &x, &y), GW_ESTATE);
    assert_true(x == sentinel && y == sentinel);
    int di = -7;
    gw_assert_status(gw_hydro_get_dof_pair(h, &di, NULL, NULL), GW_ESTATE);
    assert_int_equal(di, -7);
    gw_assert_ok(gw_hydro_source_body_count(h, &n));
    assert_int_equal(n, 0); /* unknown */
    gw_assert_ok(gw_hydro_frequency_count(h, &n));
    assert_int_equal(n, 4);
    gw_assert_status(gw_hydro_get_heading(h, 0, &x), GW_ESIZE);
    gw_assert_status(gw_hydro_get_excitation(h, 4, &x, &y), GW_ESIZE);
    gw_assert_ok(gw_hydro_set_ainf(h, 12.5));
    gw_assert_ok(gw_hydro_get_ainf(h, &x));
    assert_true(x == 12.5);
    gw_hydro_free(h);
}

static void radfit_getters(void **state)
{
    (void)state;
    /* K(s) = 3 s / (s^2 + 0.4 s + 2): order 2, A_inf 17 */
    const double num[2] = {3.0, 0.0}, den[3] = {1.0, 0.4, 2.0};
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(2, num, den, 17.0, &f));
    size_t n = 99;
    double a = sentinel;
    gw_assert_ok(gw_radfit_get_order(f, &n));
    assert_int_equal(n, 2);
    assert_int_equal(n, gw_radfit_order(f));
    gw_assert_ok(gw_radfit_get_ainf(f, &a));
    assert_true(a == 17.0 && a == gw_radfit_ainf(f));
    n = 99, a = sentinel;
    gw_assert_status(gw_radfit_get_order(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_radfit_get_ainf(NULL, &a), GW_EINVAL);
    gw_assert_status(gw_radfit_get_order(f, NULL), GW_EINVAL);
    assert_int_equal(n, 99);
    assert_true(a == sentinel);
    gw_radfit_free(f);
}

static void scatter_getters(void **state)
{
    (void)state;
    const double hs[3] = {1.0, 2.0, 3.0}, tp[3] = {6.0, 8.0, 10.0}, wt[3] = {1.0, 2.0, 1.0};
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(3, hs, tp, wt, GW_DESIGN_PERIOD_TE, NULL, NULL, &s));
    size_t n = 0;
    gw_assert_ok(gw_design_scatter_count(s, &n));
    assert_int_equal(n, 3);
    assert_int_equal(n, gw_design_scatter_size(s));
    int kind = -5;
    gw_assert_ok(gw_design_scatter_get_period(s, &kind));
    assert_int_equal(kind, GW_DESIGN_PERIOD_TE);
    assert_int_equal(kind, gw_design_scatter_period(s));
    for (size_t i = 0; i < 3; ++i) {
        double h = 0, t = 0, p = 0, h2, t2, p2;
        gw_assert_ok(gw_design_scatter_get_bin(s, i, &h, &t, &p));
        gw_assert_ok(gw_design_scatter_get(s, i, &h2, &t2, &p2));
        assert_true(h == hs[i] && t == tp[i] && p == wt[i] / 4.0);
        assert_true(h == h2 && t == t2 && p == p2);
    }
    double h = sentinel;
    gw_assert_status(gw_design_scatter_get_bin(s, 3, &h, NULL, NULL), GW_ESIZE);
    assert_true(h == sentinel);
    n = 99, kind = -5;
    gw_assert_status(gw_design_scatter_count(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_design_scatter_get_period(NULL, &kind), GW_EINVAL);
    gw_assert_status(gw_design_scatter_get_period(s, NULL), GW_EINVAL);
    gw_assert_status(gw_design_scatter_get_bin(NULL, 0, &h, NULL, NULL), GW_EINVAL);
    assert_int_equal(n, 99);
    assert_int_equal(kind, -5);
    gw_design_scatter_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bem_counts),      cmocka_unit_test(hydro_from_bem), cmocka_unit_test(hydro_from_arrays),
        cmocka_unit_test(radfit_getters), cmocka_unit_test(scatter_getters),
    };
    return gw_run_tests(tests);
}
