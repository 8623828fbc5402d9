/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * struct_size rules of v0.2 across the modules (docs/user-guide.md section 6):
 * every input set refuses an unset, smaller, larger or unknown size with
 * GW_EINVAL; output structs get exactly the fields that fit in the caller's
 * struct_size (a prefix of the full result, nothing beyond it), including a
 * sweep result array whose stride is results[0].struct_size.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include <gyrowec/gyrowec.h>

#define PI 3.14159265358979323846

/* the sizes no released layout has */
#define BAD_SIZES(T) {0, 1, sizeof(T) - 1, sizeof(T) + 1, sizeof(T) + sizeof(double), (size_t)-1}

/* v: a valid set of type T; check accepts it and refuses every bad size */
#define CHECK_REFUSED(T, v, check)                                       \
    do {                                                                 \
        T v_ = (v);                                                      \
        const size_t bad_[] = BAD_SIZES(T);                              \
        gw_assert_ok(check(&v_));                                        \
        for (size_t i_ = 0; i_ < sizeof bad_ / sizeof bad_[0]; ++i_) {   \
            v_.struct_size = bad_[i_];                                   \
            gw_assert_status(check(&v_), GW_EINVAL);                     \
        }                                                                \
    } while (0)

static gw_status sweep_check1(const gw_sweep_params *p) { return gw_sweep_check(p, NULL); }

static void input_sizes_refused(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull_canonical(&h);
    gw_paper_gyro(&g);
    gw_pto_params pp;
    gw_pto_law pl;
    gw_sim_loss_params lp;
    gw_control_params cp;
    gw_sea_params sp0;
    gw_pto_params_init(&pp);
    gw_pto_law_init(&pl);
    gw_sim_loss_params_init(&lp);
    gw_control_params_init(&cp);
    gw_sea_params_init(&sp0);
    CHECK_REFUSED(gw_gyro_params, g, gw_gyro_params_check);
    CHECK_REFUSED(gw_hull_params, h, gw_hull_params_check);
    CHECK_REFUSED(gw_pto_params, pp, gw_pto_params_check);
    CHECK_REFUSED(gw_pto_law, pl, gw_pto_law_check);
    CHECK_REFUSED(gw_sim_loss_params, lp, gw_sim_loss_params_check);
    CHECK_REFUSED(gw_control_params, cp, gw_control_params_check);
    CHECK_REFUSED(gw_sea_params, sp0, gw_sea_params_check);
    /* gw_sweep_params: a complete sweep, then the bad sizes */
    gw_wave_component wc = gw_paper_component();
    gw_wave w = {1, &wc};
    gw_sweep_params sw;
    gw_sweep_params_init(&sw);
    sw.hull = &h, sw.gyro = &g, sw.waves = &w, sw.n_waves = 1;
    gw_assert_ok(sweep_check1(&sw));
    const size_t bad[] = BAD_SIZES(gw_sweep_params);
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        gw_sweep_params q = sw;
        q.struct_size = bad[i];
        gw_assert_status(sweep_check1(&q), GW_EINVAL);
    }
    /* a set inside a sweep is checked the same way */
    gw_hull_params hb = h;
    hb.struct_size = 0;
    sw.hull = &hb;
    gw_assert_status(sweep_check1(&sw), GW_EINVAL);
    /* a function that takes sets checks their sizes too */
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.struct_size = sizeof sp + 8;
    gw_sim *s = NULL;
    gw_assert_status(gw_sim_create(&sp, &h, &g, NULL, NULL, &s), GW_EINVAL);
    assert_null(s);
    gw_radfit *f = NULL;
    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    gw_assert_ok(gw_radfit_from_tf(4, num, den, 4453.64, &f));
    /* output: quality as a short struct */
    gw_radfit_quality q, q0;
    memset(&q, 0x6b, sizeof q);
    q.struct_size = offsetof(gw_radfit_quality, passivity_margin);
    q0 = q;
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    assert_true(isnan(q.r2_added_mass) && q.max_pole_real < 0); /* from_tf: no data */
    assert_memory_equal(&q.passivity_margin, &q0.passivity_margin,
                        sizeof q - offsetof(gw_radfit_quality, passivity_margin));
    q.struct_size = 0;
    gw_assert_status(gw_radfit_get_quality(f, &q), GW_EINVAL);
    gw_radfit_free(f);
}

static void outputs_get_what_fits(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_paper_hull_canonical(&h);
    gw_paper_gyro(&g);
    gw_pto_params_init(&p);
    p.stiffness = 28.42, p.damping = 40;
    /* a linear result mirror that stops after precession_amp */
    gw_linear_result full = {.struct_size = sizeof full}, part;
    gw_assert_ok(gw_linear_response(&h, &g, &p, 4.31, 9434, &full));
    memset(&part, 0x33, sizeof part);
    part.struct_size = offsetof(gw_linear_result, mean_power);
    gw_linear_result keep = part;
    gw_assert_ok(gw_linear_response(&h, &g, &p, 4.31, 9434, &part));
    assert_true(part.pitch_amp == full.pitch_amp && part.precession_amp == full.precession_amp);
    assert_memory_equal(&part.mean_power, &keep.mean_power, sizeof part - offsetof(gw_linear_result, mean_power));
    part.struct_size = sizeof(size_t) - 1;
    keep = part;
    gw_assert_status(gw_linear_response(&h, &g, &p, 4.31, 9434, &part), GW_EINVAL);
    assert_memory_equal(&part, &keep, sizeof part);

    /* a sweep into entries shorter than gw_sweep_result (stride = results[0].struct_size) */
    static gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_wave_component wc = gw_paper_component();
    gw_wave w = {1, &wc};
    const double cs[3] = {20, 40, 80};
    gw_sweep_params sw;
    gw_sweep_params_init(&sw);
    sw.sim = &sp, sw.hull = &h, sw.gyro = &g, sw.pto = &p;
    sw.waves = &w, sw.n_waves = 1, sw.damping = cs, sw.n_damping = 3;
    sw.duration = 3.0, sw.window = 1.0, sw.threads = 2;
    gw_sweep_result ref[3] = {{.struct_size = sizeof(gw_sweep_result)}};
    gw_assert_ok(gw_sweep_run(&sw, ref, 3));
    enum { STRIDE = offsetof(gw_sweep_result, peak_power) };
    static unsigned char buf[3 * STRIDE + 64];
    memset(buf, 0xa5, sizeof buf);
    const size_t stride = STRIDE;
    memcpy(buf, &stride, sizeof stride);
    gw_assert_ok(gw_sweep_run(&sw, (gw_sweep_result *)(void *)buf, 3));
    for (int i = 0; i < 3; ++i) {
        gw_sweep_result e;
        memset(&e, 0, sizeof e);
        memcpy(&e, buf + i * STRIDE, STRIDE);
        assert_true(e.struct_size == STRIDE && e.index == (size_t)i && e.damping == cs[i]);
        assert_true(e.mean_power == ref[i].mean_power && e.rms_power == ref[i].rms_power);
    }
    for (size_t k = 3 * STRIDE; k < sizeof buf; ++k) assert_int_equal(buf[k], 0xa5); /* nothing beyond */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(input_sizes_refused),
        cmocka_unit_test(outputs_get_what_fits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
