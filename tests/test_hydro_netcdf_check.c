/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * hydro: the classic-NetCDF header check that runs before libnetcdf sees a
 * file (libnetcdf trusts header counts; a fuzzed header made it hang). A
 * minimal valid header built here passes; each corruption is rejected with
 * its reason; the real Capytaine file passes; loading a corrupted file
 * returns GW_EPARSE.
 */
#include "gw_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/hydro.h>

#include "hydro/netcdf_check.h"

static size_t put32(unsigned char *b, size_t p, unsigned v)
{
    b[p] = (unsigned char)(v >> 24), b[p + 1] = (unsigned char)(v >> 16);
    b[p + 2] = (unsigned char)(v >> 8), b[p + 3] = (unsigned char)v;
    return p + 4;
}

/* CDF-1: one dimension x of length dimlen, one double variable v(x) */
static size_t make(unsigned char *b, unsigned dimlen, unsigned vsize_bytes, unsigned dimid, unsigned ndim_list)
{
    size_t p = 0;
    memcpy(b, "CDF\x01", 4);
    p = put32(b, 4, 0);                 /* numrecs */
    p = put32(b, p, 0x0A);              /* NC_DIMENSION */
    p = put32(b, p, ndim_list);
    p = put32(b, p, 1);                 /* name "x" */
    memcpy(b + p, "x\0\0\0", 4), p += 4;
    p = put32(b, p, dimlen);
    p = put32(b, p, 0), p = put32(b, p, 0); /* no global attributes */
    p = put32(b, p, 0x0B);              /* NC_VARIABLE */
    p = put32(b, p, 1);
    p = put32(b, p, 1);                 /* name "v" */
    memcpy(b + p, "v\0\0\0", 4), p += 4;
    p = put32(b, p, 1);                 /* one dimension */
    p = put32(b, p, dimid);
    p = put32(b, p, 0), p = put32(b, p, 0); /* no attributes */
    p = put32(b, p, 6);                 /* NC_DOUBLE */
    p = put32(b, p, vsize_bytes);
    size_t begin_at = p;
    p = put32(b, p, 0);                 /* begin, patched below */
    put32(b, begin_at, (unsigned)p);
    memset(b + p, 0, 8 * 4);            /* the data */
    return p + 8 * 4;
}

static void valid_header_passes_and_corruptions_fail(void **state)
{
    (void)state;
    unsigned char b[512];
    char why[256];
    size_t n = make(b, 4, 32, 0, 1);
    assert_int_equal(gwi_netcdf_classic_check(b, n, why, sizeof why), 1);

    n = make(b, 0x7fffffffu, 32, 0, 1);
    assert_int_equal(gwi_netcdf_classic_check(b, n, why, sizeof why), 0);
    assert_non_null(strstr(why, "dimension longer than the file"));

    n = make(b, 4, 32, 3, 1); /* dimid 3 of 1 dimension */
    assert_int_equal(gwi_netcdf_classic_check(b, n, why, sizeof why), 0);
    assert_non_null(strstr(why, "does not exist"));

    n = make(b, 4, 32, 0, 100000); /* absurd dimension count */
    assert_int_equal(gwi_netcdf_classic_check(b, n, why, sizeof why), 0);

    n = make(b, 12, 96, 0, 1); /* 96 bytes of data declared, 32 present */
    assert_int_equal(gwi_netcdf_classic_check(b, n, why, sizeof why), 0);
    assert_non_null(strstr(why, "larger than the file") || strstr(why, "outside the file"));

    n = make(b, 4, 32, 0, 1);
    for (size_t cut = 0; cut < n - 32; ++cut) /* every truncation of the header */
        assert_int_equal(gwi_netcdf_classic_check(b, cut, why, sizeof why), 0);
}

static void real_file_passes_and_corrupted_file_is_rejected(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path,
                                      "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc"));
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    static unsigned char buf[400000];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    char why[256];
    assert_int_equal(gwi_netcdf_classic_check(buf, n, why, sizeof why), 1);
    /* the first dimension's length (after magic, numrecs, tag, count, name) made huge */
    unsigned namelen = (unsigned)buf[16] << 24 | (unsigned)buf[17] << 16 | (unsigned)buf[18] << 8 | buf[19];
    size_t at = 20 + ((namelen + 3) & ~3u);
    put32(buf, at, 0x7ffffff0u);
    assert_int_equal(gwi_netcdf_classic_check(buf, n, why, sizeof why), 0);
    char out[1024];
    snprintf(out, sizeof out, "%s/corrupt_dim.nc", gw_test_tmp_dir());
    f = fopen(out, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(buf, 1, n, f), n);
    fclose(f);
    gw_hydro *h = NULL;
    gw_status st = gw_hydro_load(out, NULL, &h);
    assert_true(st == GW_EPARSE || st == GW_EUNSUP); /* EUNSUP when built without libnetcdf */
    assert_null(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(valid_header_passes_and_corruptions_fail),
        cmocka_unit_test(real_file_passes_and_corrupted_file_is_rejected),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
