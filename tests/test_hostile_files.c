/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Hostile caller, issue 22: "hangs". Every reader of the library opens its
 * file through gwi_fopen_regular / gwi_read_regular (lib/common/file_io.h):
 * a device (/dev/zero, which never ends), a FIFO (whose open blocks until a
 * writer comes), a folder or a file over the size cap is refused with
 * GW_EIO, a log line saying why, and the output untouched. An alarm turns
 * a hang into a failure instead of a stuck test.
 */
#include "gw_test.h"

#include "common/file_io.h"

#include <gyrowec/bem.h>
#include <gyrowec/design.h>
#include <gyrowec/hydro.h>

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char g_fifo[1024];

static int make_fifo(void **state)
{
    (void)state;
    snprintf(g_fifo, sizeof g_fifo, "%s/hostile_fifo_%ld", gw_test_tmp_dir(), (long)getpid());
    (void)unlink(g_fifo);
    return mkfifo(g_fifo, 0600);
}

static int drop_fifo(void **state)
{
    (void)state;
    return unlink(g_fifo);
}

static void test_shared_open(void **st)
{
    (void)st;
    char why[256], *buf = (char *)(void *)why;
    size_t len = 12345, size = 0;
    gw_status s = GW_OK;
    alarm(20);
    const char *bad[3] = {"/dev/zero", g_fifo, gw_test_tmp_dir()};
    for (int k = 0; k < 3; ++k) {
        why[0] = '\0';
        assert_null(gwi_fopen_regular(bad[k], GWI_TEXT_MAX_BYTES, &size, &s, why, sizeof why));
        gw_assert_status(s, GW_EIO);
        assert_non_null(strstr(why, "not a regular file"));
        gw_assert_status(gwi_read_regular(bad[k], GWI_TEXT_MAX_BYTES, &buf, &len, why, sizeof why), GW_EIO);
        assert_true(buf == (char *)(void *)why && len == 12345);
    }
    /* a regular file: read whole, NUL-terminated, NUL bytes inside kept */
    char path[1024];
    snprintf(path, sizeof path, "%s/hostile_regular.bin", gw_test_tmp_dir());
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    const char data[7] = {'a', 'b', '\0', 'c', '\n', 'd', 'e'};
    fwrite(data, 1, sizeof data, f);
    fclose(f);
    char *got = NULL;
    gw_assert_ok(gwi_read_regular(path, 64, &got, &len, why, sizeof why));
    assert_int_equal(len, 7);
    assert_memory_equal(got, data, 7);
    assert_int_equal(got[7], '\0');
    free(got);
    /* the cap: 7 bytes with a 6-byte cap refused, untouched outputs */
    buf = (char *)(void *)why, len = 12345;
    gw_assert_status(gwi_read_regular(path, 6, &buf, &len, why, sizeof why), GW_EIO);
    assert_non_null(strstr(why, "larger than the 6-byte limit"));
    assert_true(buf == (char *)(void *)why && len == 12345);
    FILE *g = gwi_fopen_regular(path, 7, &size, &s, why, sizeof why);
    assert_non_null(g);
    gw_assert_ok(s);
    assert_int_equal(size, 7);
    fclose(g);
    /* missing file, NULL path */
    assert_null(gwi_fopen_regular("/nonexistent/hostile", 10, NULL, &s, why, sizeof why));
    gw_assert_status(s, GW_EIO);
    assert_null(gwi_fopen_regular(NULL, 10, NULL, &s, NULL, 0));
    gw_assert_status(s, GW_EINVAL);
    remove(path);
    alarm(0);
}

/* the library's readers on the same paths */
static void test_readers_refuse(void **st)
{
    (void)st;
    alarm(20);
    const char *bad[3] = {"/dev/zero", g_fifo, "/dev/null"};
    for (int k = 0; k < 3; ++k) {
        gw_test_log lg;
        memset(&lg, 0, sizeof lg);
        gw_design_scatter *ss = (gw_design_scatter *)(void *)&lg, *s0 = ss;
        gw_assert_status(gw_design_scatter_load(bad[k], gw_test_log_fn, &lg, &ss), GW_EIO);
        assert_true(ss == s0);
        assert_true(gw_test_log_contains(&lg, "not a regular file"));

        gw_hydro_load_params p;
        gw_assert_ok(gw_hydro_load_params_init(&p));
        memset(&lg, 0, sizeof lg);
        p.log = gw_test_log_fn, p.log_user = &lg;
        gw_bem *b = (gw_bem *)(void *)&lg, *b0 = b;
        gw_assert_status(gw_bem_load(bad[k], &p, &b), GW_EIO);
        assert_true(b == b0);
        assert_true(gw_test_log_contains(&lg, "not a regular file"));
        gw_hydro *h = (gw_hydro *)(void *)&lg, *h0 = h;
        gw_assert_status(gw_hydro_load(bad[k], &p, &h), GW_EIO);
        assert_true(h == h0);
    }
    alarm(0);
}

/* a scatter CSV with a NUL byte is not text: GW_EPARSE, not a silent skip */
static void test_scatter_nul(void **st)
{
    (void)st;
    char path[1024];
    snprintf(path, sizeof path, "%s/hostile_scatter_nul.csv", gw_test_tmp_dir());
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs("hs,tp,p\n1,5,0.5\n", f);
    fputc('\0', f);
    fputs("2,6,0.5\n", f);
    fclose(f);
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    gw_design_scatter *s = NULL;
    gw_assert_status(gw_design_scatter_load(path, gw_test_log_fn, &lg, &s), GW_EPARSE);
    assert_null(s);
    assert_true(gw_test_log_contains(&lg, ":3: NUL byte"));
    remove(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shared_open),
        cmocka_unit_test(test_readers_refuse),
        cmocka_unit_test(test_scatter_nul),
    };
    return gw_test_exit_code(cmocka_run_group_tests(tests, make_fifo, drop_fifo));
}
