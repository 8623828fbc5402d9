/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * A band of few points (issue #11.8): gw_radfit_identify must check sizes
 * before every LAPACK call, so LAPACK never prints (xerbla writes to
 * stdout/stderr on an illegal argument). stdout and stderr are redirected
 * to a file while fits on 4..14 points run at every order range; the file
 * must stay empty, and the fits either succeed or fail with a status.
 * The fit log after a successful passivity repair says "passive after
 * repair" (it said "NOT passive (... repaired)").
 */
#include "gw_test.h"

#include <gyrowec/hydro.h>
#include <gyrowec/radfit.h>

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* K(s) = s / (s^2 + 0.8 s + 1): A(w) = A_inf + Im K / w ... sampled directly */
static void sample(size_t n, double *w, double *a, double *b)
{
    for (size_t i = 0; i < n; ++i) {
        w[i] = 0.2 + 2.8 * (double)i / (double)(n - 1);
        double re = 1.0 - w[i] * w[i], im = 0.8 * w[i], d = re * re + im * im;
        /* K(iw) = iw / (1 - w^2 + 0.8 i w) */
        double kr = w[i] * im / d, ki = w[i] * re / d;
        b[i] = kr;
        a[i] = 2.0 + ki / w[i];
    }
}

static void no_lapack_output(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/radfit_smallband_stdio.txt", gw_test_tmp_dir());
    fflush(stdout);
    fflush(stderr);
    int save_out = dup(1), save_err = dup(2);
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    assert_true(save_out >= 0 && save_err >= 0 && fd >= 0);
    dup2(fd, 1);
    dup2(fd, 2);
    int fits = 0, ok = 0;
    for (size_t n = 4; n <= 14; ++n) {
        double w[14], a[14], b[14];
        sample(n, w, a, b);
        gw_hydro *h = NULL;
        if (gw_hydro_create(n, w, a, b, &h) != GW_OK) continue;
        gw_hydro_set_ainf(h, 2.0);
        for (int omax = 2; omax <= GW_MAX_RAD_ORDER; omax += 3)
            for (int mode = 0; mode < 3; ++mode) {
                gw_radfit_params p;
                gw_radfit_params_init(&p);
                p.order_max = omax;
                p.ainf_mode = mode == 0 ? GW_AINF_AUTO : mode == 1 ? GW_AINF_KNOWN : GW_AINF_ESTIMATE;
                gw_radfit *f = NULL;
                gw_status st = gw_radfit_identify(h, &p, &f);
                ++fits;
                if (st == GW_OK) ++ok;
                gw_radfit_free(f);
            }
        gw_hydro_free(h);
    }
    fflush(stdout);
    fflush(stderr);
    dup2(save_out, 1);
    dup2(save_err, 2);
    close(save_out);
    close(save_err);
    close(fd);
    struct stat sb;
    assert_int_equal(stat(path, &sb), 0);
    print_message("%d fits on 4..14 points, %d succeeded; %lld bytes printed\n", fits, ok,
                  (long long)sb.st_size);
    assert_int_equal(sb.st_size, 0);
    assert_true(ok > 0); /* the second-order function is found where the points allow */
}

/* FPSO pitch (the shared data): B55 has small negative dips, the higher
   orders need the passivity repair, and the accepted fit is passive. */
static void repair_is_logged_as_passive(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, "hydro/fpso_wamit.csv"));
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_load(path, NULL, &h));
    gw_radfit_params p;
    gw_radfit_params_init(&p);
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    p.log = gw_test_log_fn;
    p.log_user = &lg;
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_identify(h, &p, &f));
    gw_radfit_quality q = {.struct_size = sizeof q};
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    assert_true(q.passivity_margin >= 0.0);
    assert_true(gw_test_log_contains(&lg, "passive after repair"));
    assert_false(gw_test_log_contains(&lg, "NOT passive (the repair"));
    gw_radfit_free(f);
    gw_hydro_free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(no_lapack_output),
                                       cmocka_unit_test(repair_is_logged_as_passive)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
