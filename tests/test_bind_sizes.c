/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bind: the binding helpers report what the headers say. gw_struct_size()
 * equals sizeof of every struct it names (bindings compare their mirrored
 * layouts with it at load time) and the constants-as-functions equal the
 * macros and tables of the headers.
 */
#include "gw_test.h"

#include <string.h>

#include <gyrowec/gyrowec.h>
#include <gyrowec/sim_io.h>

static void struct_sizes_equal_sizeof(void **state)
{
    (void)state;
    const size_t want[GW_STRUCT_COUNT] = {
        sizeof(gw_hull_params), sizeof(gw_radiation), sizeof(gw_gyro_params), sizeof(gw_pto_params),
        sizeof(gw_wave_component), sizeof(gw_wave), sizeof(gw_sim_params), sizeof(gw_sim_state),
        sizeof(gw_sim_energy), sizeof(gw_sim_loss_params), sizeof(gw_sim_power), sizeof(gw_control_params),
        sizeof(gw_hydro_load_params), sizeof(gw_radfit_params), sizeof(gw_radfit_quality),
        sizeof(gw_sea_params)};
    for (int id = 0; id < GW_STRUCT_COUNT; ++id) {
        size_t n = 0;
        gw_assert_ok(gw_struct_size(id, &n));
        assert_int_equal(n, want[id]);
    }
    size_t n = 7;
    gw_assert_status(gw_struct_size(GW_STRUCT_COUNT, &n), GW_ESIZE);
    gw_assert_status(gw_struct_size(-1, &n), GW_ESIZE);
    assert_int_equal(n, 7);
    gw_assert_status(gw_struct_size(0, NULL), GW_EINVAL);
}

static void constants_equal_macros(void **state)
{
    (void)state;
    int count = 0, lowest = 0;
#define COUNT_(code, value, msg) ++count; if ((value) < lowest) lowest = (value);
    GW_STATUS_TABLE(COUNT_)
#undef COUNT_
    assert_int_equal(gw_status_count(), count);
    /* codes are 0 .. -(count - 1), each with a name */
    assert_int_equal(lowest, -(count - 1));
    for (int c = 0; c > -count; --c) assert_string_not_equal(gw_status_name((gw_status)c), "GW_UNKNOWN");
    assert_string_equal(gw_status_name((gw_status)-count), "GW_UNKNOWN");
    assert_int_equal(gw_max_rad_order(), GW_MAX_RAD_ORDER);
    assert_int_equal(gw_sim_channel_count(), GW_SIM_CHANNEL_COUNT);
    const char *unit = NULL;
    assert_string_equal(gw_sim_channel_name(GW_SIM_CH_PTO_POWER, &unit), "pto_power");
    assert_string_equal(unit, "W");
    assert_string_equal(gw_sim_channel_name(GW_SIM_CH_T, NULL), "t");
    assert_null(gw_sim_channel_name(GW_SIM_CHANNEL_COUNT, &unit));
    assert_null(gw_sim_channel_name(-1, NULL));
    for (int c = 0; c < GW_SIM_CHANNEL_COUNT; ++c) {
        const char *u = NULL;
        assert_non_null(gw_sim_channel_name(c, &u));
        assert_non_null(u);
        const char *nm = NULL, *u2 = NULL;
        gw_assert_ok(gw_sim_get_channel(c, &nm, &u2));
        assert_ptr_equal(nm, gw_sim_channel_name(c, NULL));
        assert_ptr_equal(u2, u);
    }
    /* the getter grammar: out of range is GW_ESIZE and leaves the outputs alone */
    const char *keep = "keep", *ukeep = "ukeep";
    gw_assert_status(gw_sim_get_channel(GW_SIM_CHANNEL_COUNT, &keep, &ukeep), GW_ESIZE);
    gw_assert_status(gw_sim_get_channel(-1, &keep, &ukeep), GW_ESIZE);
    assert_string_equal(keep, "keep");
    assert_string_equal(ukeep, "ukeep");
    gw_assert_status(gw_sim_get_channel(0, NULL, &ukeep), GW_EINVAL);
    assert_string_equal(ukeep, "ukeep");
    gw_assert_ok(gw_sim_get_channel(GW_SIM_CH_PTO_POWER, &keep, NULL));
    assert_string_equal(keep, "pto_power");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(struct_sizes_equal_sizeof),
        cmocka_unit_test(constants_equal_macros),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
