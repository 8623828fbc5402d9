/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Hostile caller, issue 22: "GW_OK with a non-finite or meaningless result"
 * and "output written on failure". Every input here is finite and valid on
 * its own; the result overflows a double (or a combine callback hands back
 * NaN). Each call must return the documented status (GW_ENONFINITE) and
 * leave its outputs exactly as they were (a sentinel pattern is compared
 * byte for byte), or, where the library can compute the right answer
 * without overflow (scatter weights near DBL_MAX), return it.
 */
#include "gw_test.h"
#include "gw_body_fixture.h"
#include "gw_paper.h"

#include <gyrowec/analysis.h>
#include <gyrowec/body_analysis.h>
#include <gyrowec/design.h>
#include <gyrowec/pto.h>
#include <gyrowec/sea.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

/* k = I_eps w^2: w = 1e300 (or I = 1e300 and w = 1e5) overflows */
static void test_resonant_stiffness_overflow(void **st)
{
    (void)st;
    gw_gyro_params g;
    gw_paper_gyro(&g);
    gw_real k = (gw_real)-7.0;
    gw_assert_status(gw_pto_resonant_stiffness(&g, (gw_real)1e300, &k), GW_ENONFINITE);
    assert_true(k == (gw_real)-7.0);
    g.transverse_inertia = (gw_real)1e300;
    gw_assert_status(gw_pto_resonant_stiffness(&g, (gw_real)1e5, &k), GW_ENONFINITE);
    assert_true(k == (gw_real)-7.0);
    /* the truth in range: (I + I_gx) w^2 */
    gw_paper_gyro(&g);
    gw_assert_ok(gw_pto_resonant_stiffness(&g, (gw_real)2.0, &k));
    gw_assert_near(k, 4.0 * ((double)g.transverse_inertia + (double)g.gimbal_inertia[0]), 1e-12, 0);
}

/* H_max = sqrt(I_eps w |Z_h|^2 / X_h). I_eps = 1e300: v0.2 overflowed the
   intermediate |Z_h|^2 I_eps w and wrote Inf with GW_ENONFINITE; the bound
   itself (~1e154) is finite and now returned. Any failure leaves *h_max
   untouched. */
static void test_momentum_max_untouched(void **st)
{
    (void)st;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    double hm = -3.0, ok = 0.0, re = 0.0, im = 0.0;
    gw_assert_ok(gw_linear_momentum_max(&h, &g, 5.0, &ok));
    assert_true(isfinite(ok) && ok > 0.0);
    g.transverse_inertia = 1e300;
    gw_assert_ok(gw_linear_hull_impedance(&h, &g, 5.0, &re, &im));
    assert_true(im > 0.0);
    gw_assert_ok(gw_linear_momentum_max(&h, &g, 5.0, &hm));
    const double ieps = 1e300 + (double)g.gimbal_inertia[0];
    gw_assert_near(hm, sqrt(ieps * 5.0 / im) * hypot(re, im), 1e-12, 0);
    /* failures leave *h_max alone: a singular impedance, a bad omega */
    hm = -3.0;
    g.transverse_inertia = 1.7e308;
    h.inertia = (gw_real)1e290;
    assert_true(gw_linear_momentum_max(&h, &g, 1e10, &hm) != GW_OK);
    assert_true(hm == -3.0);
    gw_assert_status(gw_linear_momentum_max(&h, &g, -1.0, &hm), GW_EINVAL);
    assert_true(hm == -3.0);
}

static void body_setup(gw_body_params *b, gwt_rad *R, gw_gyro_params *g, gw_pto_params *p, gw_unit_params *u)
{
    gwt_hull(b, GW_DOF_ALL);
    gwt_radiation(R, 0);
    b->radiation = &R->r;
    gwt_gyro(g, GW_GYRO_LINEAR, GW_SPIN_HELD);
    gw_pto_params_init(p);
    p->stiffness = 15;
    p->damping = 40;
    gw_unit_params_init(u);
    u->gyro = g;
    u->pto = p;
}

/* excitation 1e300 (finite): the power ~ |F|^2 overflows */
static void test_body_linear_overflow(void **st)
{
    (void)st;
    gw_body_params b;
    gwt_rad R;
    gw_gyro_params g;
    gw_pto_params p;
    gw_unit_params u;
    body_setup(&b, &R, &g, &p, &u);
    const double w = 1.5;
    double re[6] = {1, 0.4, 3, 0.8, 2, -0.5}, im[6] = {0.5, -0.3, 1, 0.2, -1.5, 0.6};
    gw_body_linear_result r, keep;
    memset(&r, 0x5a, sizeof r);
    r.struct_size = sizeof r;
    keep = r;
    gw_assert_ok(gw_body_linear_response(&b, &u, 1, w, re, im, &r)); /* sane input: fine */
    assert_true(r.mean_power > 0.0 && isfinite(r.mean_power));
    r = keep;
    for (int i = 0; i < 6; ++i) re[i] *= 1e300, im[i] *= 1e300;
    gw_assert_status(gw_body_linear_response(&b, &u, 1, w, re, im, &r), GW_ENONFINITE);
    assert_memory_equal(&r, &keep, sizeof r);

    /* the sea-power sum: the same through a one-component wave */
    gw_real om[1] = {(gw_real)w}, amp[6], ph[6];
    for (int i = 0; i < 6; ++i) amp[i] = (gw_real)1e300, ph[i] = (gw_real)(0.3 * i);
    gw_body_wave bw = {sizeof bw, 1, om, amp, ph};
    double up[1] = {-1.0}, pw = -2.0;
    gw_assert_status(gw_body_linear_sea_power(&b, &u, 1, &bw, up, &pw), GW_ENONFINITE);
    assert_true(up[0] == -1.0 && pw == -2.0);
    /* finite per component, but the sum of two components overflows */
    gw_real om2[2] = {(gw_real)1.5, (gw_real)1.6}, amp2[12], ph2[12];
    double one = 0.0;
    for (int i = 0; i < 6; ++i) amp[i] = (gw_real)1.0;
    bw.amplitude = amp;
    gw_assert_ok(gw_body_linear_sea_power(&b, &u, 1, &bw, NULL, &one)); /* P per unit |F|^2 */
    assert_true(one > 0.0);
    const double a = sqrt(0.75 * DBL_MAX / one); /* each component 0.75 DBL_MAX: the sum overflows */
    for (int i = 0; i < 12; ++i) amp2[i] = (gw_real)a, ph2[i] = (gw_real)0.0;
    gw_body_wave bw2 = {sizeof bw2, 2, om2, amp2, ph2};
    double p1 = 0.0;
    gw_body_wave b1 = {sizeof b1, 1, om2, amp2, ph2};
    gw_status s1 = gw_body_linear_sea_power(&b, &u, 1, &b1, NULL, &p1);
    if (s1 == GW_OK) { /* the first component alone is finite: then the sum must be refused */
        gw_body_wave b2 = {sizeof b2, 1, om2 + 1, amp2 + 6, ph2 + 6};
        double p2 = 0.0;
        if (gw_body_linear_sea_power(&b, &u, 1, &b2, NULL, &p2) == GW_OK && !isfinite(p1 + p2)) {
            pw = -2.0;
            gw_assert_status(gw_body_linear_sea_power(&b, &u, 1, &bw2, NULL, &pw), GW_ENONFINITE);
            assert_true(pw == -2.0);
        }
    }
}

/* gw_body_sea_wave: an RAO of 1.7e308 times a spectrum amplitude > 1
   overflows; the caller's arrays stay as they were (two passes) */
static void test_body_sea_wave_overflow(void **st)
{
    (void)st;
    enum { NF = 8, NC = 16 };
    double om[NF], re[NF * 6], im[NF * 6];
    for (int i = 0; i < NF; ++i) {
        om[i] = 0.2 + 0.5 * i;
        for (int d = 0; d < 6; ++d) re[6 * i + d] = 1000.0, im[6 * i + d] = 0.0;
    }
    gw_sea_params sea;
    gw_sea_params_init(&sea);
    sea.hs = 30.0, sea.tp = 8.0, sea.components = NC;
    sea.omega_min = 0.4, sea.omega_max = 3.5;
    gw_real wo[NC], ao[NC * 6], po[NC * 6];
    gw_body_wave bw, keep;
    memset(&bw, 0, sizeof bw);
    gw_assert_ok(gw_body_sea_wave(&sea, NF, om, re, im, wo, ao, po, NC, &bw));
    double amax = 0.0;
    for (int k = 0; k < NC; ++k) amax = fmax(amax, (double)ao[6 * k] / 1000.0);
    assert_true(amax > 1.0); /* some spectrum amplitude above 1 m: 1.7e308 x it overflows */
    for (int i = 0; i < NF * 6; ++i) re[i] = 1.7e308;
    memset(wo, 0x41, sizeof wo), memset(ao, 0x41, sizeof ao), memset(po, 0x41, sizeof po);
    memset(&bw, 0x41, sizeof bw);
    keep = bw;
    gw_real wk[NC], ak[NC * 6], pk[NC * 6];
    memcpy(wk, wo, sizeof wo), memcpy(ak, ao, sizeof ao), memcpy(pk, po, sizeof po);
    gw_assert_status(gw_body_sea_wave(&sea, NF, om, re, im, wo, ao, po, NC, &bw), GW_ENONFINITE);
    assert_memory_equal(wo, wk, sizeof wo);
    assert_memory_equal(ao, ak, sizeof ao);
    assert_memory_equal(po, pk, sizeof po);
    assert_memory_equal(&bw, &keep, sizeof bw);
}

/* weights near DBL_MAX: the sum overflowed and every probability was 0 */
static void test_scatter_weights_overflow(void **st)
{
    (void)st;
    const double hs[3] = {1, 2, 3}, tp[3] = {5, 6, 7}, w[3] = {1e308, 1e308, 5e307};
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(3, hs, tp, w, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    double p, sum = 0.0;
    for (size_t i = 0; i < 3; ++i) {
        gw_assert_ok(gw_design_scatter_get(s, i, NULL, NULL, &p));
        gw_assert_near(p, i < 2 ? 0.4 : 0.2, 1e-15, 0);
        sum += p;
    }
    gw_assert_near(sum, 1.0, 1e-15, 0);
    gw_design_scatter_free(s);
    /* the same through the CSV reader */
    char path[1024];
    snprintf(path, sizeof path, "%s/hostile_scatter_big.csv", gw_test_tmp_dir());
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "hs,tp,p\n1,5,1e308\n2,6,1e308\n3,7,5e307\n");
    fclose(f);
    gw_assert_ok(gw_design_scatter_load(path, NULL, NULL, &s));
    gw_assert_ok(gw_design_scatter_get(s, 2, NULL, NULL, &p));
    gw_assert_near(p, 0.2, 1e-15, 0);
    gw_design_scatter_free(s);
    remove(path);
    /* subnormal weights keep their ratios */
    const double tiny[2] = {3e-320, 1e-320};
    gw_assert_ok(gw_design_scatter_create(2, hs, tp, tiny, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    gw_assert_ok(gw_design_scatter_get(s, 0, NULL, NULL, &p));
    gw_assert_near(p, 0.75, 1e-3, 0); /* subnormals carry few digits */
    gw_design_scatter_free(s);
}

/* a combine callback that hands back quiet NaNs: on a little-endian machine
   the int status fields read 0 = GW_OK, so the records say "fine" and carry
   NaN statistics. The design must refuse them and write nothing. */
static gw_status nan_combine(void *user, void *buf, size_t bytes)
{
    (void)user;
    const double q = NAN;
    for (size_t i = 0; i + sizeof q <= bytes; i += sizeof q) memcpy((unsigned char *)buf + i, &q, sizeof q);
    return GW_OK;
}

static void test_design_combine_nan(void **st)
{
    (void)st;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    const double w = GW_PAPER_OMEGA, hs[2] = {2.0, 1.0}, tp[2] = {2 * PI / w, 2 * PI / w}, pr[2] = {0.5, 0.5};
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(2, hs, tp, pr, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    gw_design_params p;
    gw_assert_ok(gw_design_params_init(&p));
    p.hull = &h, p.gyro = &g, p.scatter = s;
    p.sea_kind = GW_DESIGN_SEA_REGULAR;
    p.excitation_flat = GW_PAPER_MOMENT;
    p.duration = 20.0, p.window = 10.0;
    p.threads = 1;
    gw_linear_optimum o = {.struct_size = sizeof o};
    gw_assert_ok(gw_linear_optimize(&h, &g, w, GW_PAPER_MOMENT, INFINITY, &o));
    double k = o.k_resonant, c = o.c_tuned;
    gw_design_result r, keep;
    gw_design_sea seas[2], seas_keep[2];
    memset(&r, 0x6b, sizeof r);
    r.struct_size = sizeof r;
    keep = r;
    memset(seas, 0x6b, sizeof seas);
    for (int i = 0; i < 2; ++i) seas[i].struct_size = sizeof seas[i];
    memcpy(seas_keep, seas, sizeof seas);
    /* unsharded the same design evaluates */
    gw_assert_ok(gw_design_evaluate(&p, g.spin_inertia, g.spin_speed, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN, &r,
                                    seas, 2));
    assert_true(isfinite(r.mean_net_power));
    r = keep;
    memcpy(seas, seas_keep, sizeof seas);
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    p.log = gw_test_log_fn, p.log_user = &lg;
    p.shard_count = 2, p.shard_index = 0, p.combine = nan_combine;
    gw_assert_status(gw_design_evaluate(&p, g.spin_inertia, g.spin_speed, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN,
                                        &r, seas, 2),
                     GW_ENONFINITE);
    assert_memory_equal(&r, &keep, sizeof r);
    assert_memory_equal(seas, seas_keep, sizeof seas);
    assert_true(gw_test_log_contains(&lg, "combine"));
    gw_design_scatter_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resonant_stiffness_overflow),
        cmocka_unit_test(test_momentum_max_untouched),
        cmocka_unit_test(test_body_linear_overflow),
        cmocka_unit_test(test_body_sea_wave_overflow),
        cmocka_unit_test(test_scatter_weights_overflow),
        cmocka_unit_test(test_design_combine_nan),
    };
    return gw_run_tests(tests);
}
