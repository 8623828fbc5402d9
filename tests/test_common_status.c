/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * common: the status table (codes fixed by API.md, names, messages) and the
 * version queries agree with the headers.
 */
#include "gw_test.h"

#include <string.h>
#include <gyrowec/gyrowec.h>

static void codes_are_the_contract(void **state)
{
    (void)state;
    /* API.md numbers: never renumbered. */
    assert_int_equal(GW_OK, 0);
    assert_int_equal(GW_EINVAL, -1);
    assert_int_equal(GW_ENONFINITE, -2);
    assert_int_equal(GW_ESIZE, -3);
    assert_int_equal(GW_ENOMEM, -4);
    assert_int_equal(GW_ESTATE, -5);
    assert_int_equal(GW_ESING, -6);
    assert_int_equal(GW_ENOCONV, -7);
    assert_int_equal(GW_EUNSTABLE, -8);
    assert_int_equal(GW_EIO, -9);
    assert_int_equal(GW_EPARSE, -10);
    assert_int_equal(GW_EUNSUP, -11);
    assert_int_equal(GW_ENOFEASIBLE, -12);
}

static void every_code_has_a_distinct_message_and_name(void **state)
{
    (void)state;
    const char *seen[13];
    for (int c = 0; c >= -12; --c) {
        const char *m = gw_strerror((gw_status)c);
        const char *n = gw_status_name((gw_status)c);
        assert_non_null(m);
        assert_non_null(n);
        assert_true(strlen(m) > 3);
        assert_true(strncmp(n, "GW_", 3) == 0);
        assert_string_not_equal(m, "unknown status");
        for (int k = 0; k < -c; ++k) assert_string_not_equal(seen[k], m);
        seen[-c] = m;
    }
    assert_string_equal(gw_status_name(GW_EPARSE), "GW_EPARSE");
    assert_string_equal(gw_status_name(GW_ENOFEASIBLE), "GW_ENOFEASIBLE");
    assert_string_equal(gw_status_name(GW_OK), "GW_OK");
}

static void unknown_codes_are_safe(void **state)
{
    (void)state;
    assert_string_equal(gw_strerror((gw_status)-999), "unknown status");
    assert_string_equal(gw_strerror((gw_status)42), "unknown status");
    assert_string_equal(gw_status_name((gw_status)-13), "GW_UNKNOWN"); /* the first code not yet appended */
}

static void version_of_loaded_library_matches_headers(void **state)
{
    (void)state;
    assert_int_equal(gw_version_number(), GW_VERSION_NUMBER);
    assert_string_equal(gw_version_string(), GW_VERSION_STRING);
    assert_int_equal(GW_VERSION_NUMBER, GW_VERSION_MAJOR * 10000 + GW_VERSION_MINOR * 100 + GW_VERSION_PATCH);
    assert_int_equal(gw_real_size(), sizeof(gw_real));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(codes_are_the_contract),
        cmocka_unit_test(every_code_has_a_distinct_message_and_name),
        cmocka_unit_test(unknown_codes_are_safe),
        cmocka_unit_test(version_of_loaded_library_matches_headers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
