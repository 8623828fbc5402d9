/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The bad-point rule (lib/radfit/badpoints.c) on every shared BEM file the
 * tests, the bench and docs/radfit.md use: per pair (i <= j, the
 * symmetrised A and B over the whole file, as the MIMO fit's vf_sym and
 * the SISO fit see them) the dropped points are exactly those of the table
 * below (indices into the file's frequencies): the rule before v0.3 but for
 * 28 genuine points beside an isolated spike which that rule dropped with
 * it (959 of its 987 drops remain; none added), and the resolved-peak
 * exception fires on none of them (no "kept" line in the log). The fit
 * numbers documented in docs/radfit.md were remeasured with this set. The files' irregular frequencies (NEMOH at 10.36 rad/s, AQWA
 * near 10.3, the FPSO's above 1.27) are fitted by the local pole model as
 * unresolved (half-power bands of at most 0.63 spacings, under the rule's
 * one) and stay dropped. Skipped (exit 77) without ../shared/data.
 */
#include "gw_test.h"
#include "gw_mimo.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "radfit/radfit_internal.h"

typedef struct drops {
    const char *file;
    int i, j;         /* 1-based DOFs */
    size_t count;
    const char *idx;  /* the dropped indices, each followed by a space */
} drops;

/* generated 2026-12-24 (spike2) by running the rule below on every pair:
   the rule of v0.2 (lib/radfit/identify.c detect_bad, 987 points) but for
   the 28 points beside an isolated dropped spike that lie within the
   thresholds of the cubic leaving that spike out (docs/radfit.md, "Spikes
   and resolved peaks") */
static const drops expected[] = {
    /* hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc: 308 points */
    {"hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc", 2, 6, 3,
     "224 225 234 "},
    {"hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc", 6, 6, 40,
     "6 10 12 14 16 17 19 20 22 23 25 26 27 28 29 30 31 32 34 35 36 39 43 45 50 51 52 56 57 58 "
     "59 64 65 66 67 70 72 73 74 82 "},
    /* hydro/raw/wamit_numeric_fpso/fpso.1: 58 points */
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 1, 1, 4,
     "51 52 53 54 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 1, 3, 5,
     "35 36 37 39 40 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 2, 2, 6,
     "46 47 48 49 55 57 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 2, 6, 8,
     "45 46 47 48 49 50 51 52 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 3, 3, 7,
     "44 45 50 51 52 54 55 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 3, 5, 10,
     "33 34 35 36 37 38 39 41 42 43 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 4, 4, 5,
     "47 49 50 55 57 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 4, 6, 1,
     "30 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 5, 5, 8,
     "36 43 44 45 50 51 52 57 "},
    {"hydro/raw/wamit_numeric_fpso/fpso.1", 6, 6, 5,
     "47 50 51 55 57 "},
    /* hydro/raw/wamit_out_cylinder/cyl.out: 525 points */
    {"hydro/raw/wamit_out_cylinder/cyl.out", 6, 6, 25,
     "126 127 128 136 142 146 149 150 155 157 159 163 165 166 169 170 172 173 180 191 192 193 "
     "194 195 196 "},
    /* hydro/raw/aqwa_cylinder/cylinder.LIS: 50 points */
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 1, 2, 1,
     "47 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 1, 3, 6,
     "7 37 38 39 40 47 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 1, 4, 2,
     "32 47 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 1, 6, 1,
     "47 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 2, 3, 5,
     "36 37 38 39 40 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 2, 5, 2,
     "32 47 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 3, 3, 4,
     "46 47 48 49 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 3, 4, 4,
     "37 38 39 40 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 3, 5, 3,
     "38 39 47 "},
    {"hydro/raw/aqwa_cylinder/cylinder.LIS", 4, 5, 3,
     "30 32 47 "},
    /* hydro/raw/nemoh_v3_cylinder: 525 points */
    {"hydro/raw/nemoh_v3_cylinder", 1, 1, 10,
     "258 349 419 420 421 478 479 480 481 482 "},
    {"hydro/raw/nemoh_v3_cylinder", 1, 3, 2,
     "205 258 "},
    {"hydro/raw/nemoh_v3_cylinder", 1, 5, 4,
     "257 258 259 260 "},
    {"hydro/raw/nemoh_v3_cylinder", 2, 2, 10,
     "258 349 419 420 421 478 479 480 481 482 "},
    {"hydro/raw/nemoh_v3_cylinder", 2, 3, 139,
     "10 11 13 14 16 18 19 20 21 23 26 27 28 29 30 31 34 35 36 37 38 39 40 41 43 44 45 47 48 "
     "49 50 51 52 53 55 56 57 58 59 60 61 62 63 64 65 66 67 69 70 71 72 73 74 75 76 77 78 79 "
     "80 81 82 83 84 85 86 87 88 90 91 93 94 95 96 98 99 100 101 102 103 104 105 106 107 108 "
     "109 110 111 112 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 "
     "132 133 134 135 136 137 138 140 141 146 150 151 152 153 154 155 156 157 160 161 162 163 "
     "164 166 167 168 169 170 171 172 173 174 178 "},
    {"hydro/raw/nemoh_v3_cylinder", 2, 4, 4,
     "257 258 259 260 "},
    {"hydro/raw/nemoh_v3_cylinder", 3, 3, 202,
     "186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 206 207 208 "
     "209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 "
     "231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 "
     "253 254 255 256 257 258 259 260 261 262 301 302 303 304 305 306 307 308 309 310 311 312 "
     "313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 "
     "335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 389 390 391 392 393 394 "
     "395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 "
     "417 418 419 420 421 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 "
     "471 472 473 474 475 476 477 478 479 480 481 482 511 512 513 514 515 516 517 518 519 520 "
     "521 522 523 524 "},
    {"hydro/raw/nemoh_v3_cylinder", 3, 4, 136,
     "13 14 15 16 17 18 21 22 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 "
     "45 46 48 49 50 51 52 53 54 55 56 58 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 76 77 "
     "78 79 80 81 82 83 84 85 86 88 89 90 91 92 94 95 96 97 98 99 100 101 102 103 104 105 106 "
     "107 108 109 110 112 113 114 116 117 118 119 120 121 122 124 125 126 127 128 129 131 132 "
     "133 134 135 136 137 138 139 140 141 142 148 149 150 151 154 155 156 158 159 160 162 163 "
     "164 165 166 167 168 169 175 "},
    {"hydro/raw/nemoh_v3_cylinder", 3, 5, 23,
     "61 72 74 75 82 83 84 85 86 88 93 99 107 108 110 111 112 113 114 115 116 117 118 "},
    {"hydro/raw/nemoh_v3_cylinder", 3, 6, 90,
     "26 38 44 46 47 49 50 51 52 54 57 58 60 61 62 63 65 66 69 70 71 72 73 74 76 77 78 79 81 "
     "82 83 84 85 86 87 88 89 90 91 92 94 95 96 98 99 100 102 103 105 106 108 109 110 111 112 "
     "113 114 115 116 117 118 119 120 122 123 124 125 127 128 129 130 134 138 148 149 150 151 "
     "152 153 154 158 159 160 161 162 164 165 166 167 168 "},
    {"hydro/raw/nemoh_v3_cylinder", 4, 4, 40,
     "257 258 259 346 347 348 349 411 412 413 414 415 416 417 418 419 420 421 467 468 469 470 "
     "471 472 473 474 475 476 477 478 479 480 481 482 519 520 521 522 523 524 "},
    {"hydro/raw/nemoh_v3_cylinder", 4, 5, 14,
     "81 98 108 114 121 123 124 125 132 150 151 153 154 158 "},
    {"hydro/raw/nemoh_v3_cylinder", 5, 5, 40,
     "257 258 259 346 347 348 349 411 412 413 414 415 416 417 418 419 420 421 467 468 469 470 "
     "471 472 473 474 475 476 477 478 479 480 481 482 519 520 521 522 523 524 "},
    {"hydro/raw/nemoh_v3_cylinder", 6, 6, 31,
     "1 2 5 11 12 19 21 22 23 24 26 29 30 33 61 62 63 64 69 72 73 74 75 76 78 95 96 97 98 99 "
     "100 "},
    /* hydro/cylinder_aqwa.csv: 50 points */
    /* hydro/cylinder_nemoh.csv: 525 points */
    {"hydro/cylinder_nemoh.csv", 5, 5, 40,
     "257 258 259 346 347 348 349 411 412 413 414 415 416 417 418 419 420 421 467 468 469 470 "
     "471 472 473 474 475 476 477 478 479 480 481 482 519 520 521 522 523 524 "},
    /* hydro/cylinder_wamit.csv: 525 points */
    /* hydro/ellipsoid_capytaine.csv: 308 points */
    /* hydro/fpso_wamit.csv: 58 points */
    {"hydro/fpso_wamit.csv", 5, 5, 8,
     "36 43 44 45 50 51 52 57 "},
    /* hydro/s175_veres.csv: 36 points */
    /* hydro/tanker_wamit.csv: 58 points */
    {"hydro/tanker_wamit.csv", 5, 5, 8,
     "47 48 49 50 51 52 53 54 "},
};

static const char *files[] = {
    "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc",
    "hydro/raw/wamit_numeric_fpso/fpso.1",
    "hydro/raw/wamit_out_cylinder/cyl.out",
    "hydro/raw/aqwa_cylinder/cylinder.LIS",
    "hydro/raw/nemoh_v3_cylinder",
    "hydro/cylinder_aqwa.csv",
    "hydro/cylinder_nemoh.csv",
    "hydro/cylinder_wamit.csv",
    "hydro/ellipsoid_capytaine.csv",
    "hydro/fpso_wamit.csv",
    "hydro/s175_veres.csv",
    "hydro/tanker_wamit.csv",
};

static const drops *find(const char *file, int i, int j)
{
    for (size_t k = 0; k < sizeof expected / sizeof expected[0]; ++k)
        if (strcmp(expected[k].file, file) == 0 && expected[k].i == i && expected[k].j == j)
            return &expected[k];
    return NULL;
}

/* a log callback counting the resolved-peak exception's lines (the
   gw_test_log text may be truncated for the pairs with many drops) */
static void count_kept(void *user, gw_status s, const char *msg)
{
    (void)s;
    if (strstr(msg, "radfit: kept"))
        ++*(int *)user;
}

/* the rule on pair (i, j) (0-based) of d: the dropped indices as a string,
   *kept the exception's log lines */
static size_t pair_drops(const gwt_bem_data *d, int i, int j, char *out, size_t cap, int *kept)
{
    size_t n = d->n;
    double *A = malloc(sizeof(double) * n), *B = malloc(sizeof(double) * n);
    double *tmp = malloc(sizeof(double) * (3 * n + 16));
    unsigned char *keep = malloc(n);
    assert_true(A && B && tmp && keep);
    for (size_t q = 0; q < n; ++q) {
        A[q] = 0.5 * (d->A[q * 36 + (size_t)(i * 6 + j)] + d->A[q * 36 + (size_t)(j * 6 + i)]);
        B[q] = 0.5 * (d->B[q * 36 + (size_t)(i * 6 + j)] + d->B[q * 36 + (size_t)(j * 6 + i)]);
        keep[q] = 1;
    }
    gw_radfit_params p;
    gw_assert_ok(gw_radfit_params_init(&p));
    *kept = 0;
    p.log = count_kept;
    p.log_user = kept;
    size_t dr = gwi_radfit_bad_points(&p, i != j, n, d->omega, A, B, keep, tmp);
    size_t len = 0;
    out[0] = '\0';
    for (size_t q = 0; q < n; ++q)
        if (!keep[q]) {
            int w = snprintf(out + len, cap - len, "%zu ", q);
            assert_true(w > 0 && (size_t)w < cap - len);
            len += (size_t)w;
        }
    free(A);
    free(B);
    free(tmp);
    free(keep);
    return dr;
}

static void test_drops_unchanged(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    size_t pairs = 0, total = 0, files_read = 0;
    for (size_t f = 0; f < sizeof files / sizeof files[0]; ++f) {
        gwt_bem_data d;
        if (!gwt_bem_data_load(files[f], &d)) {
            /* only the NetCDF file needs an optional library */
            assert_non_null(strstr(files[f], ".nc"));
            print_message("  %s: this build reads no NetCDF: not checked\n", files[f]);
            continue;
        }
        files_read++;
        int csv = strstr(files[f], ".csv") != NULL;
        for (int i = 0; i < 6; ++i)
            for (int j = i; j < 6; ++j) {
                if (csv && (i != 4 || j != 4))
                    continue; /* a CSV file holds one pair, loaded as (5,5) */
                char got[4096];
                int kept = 0;
                size_t dr = pair_drops(&d, i, j, got, sizeof got, &kept);
                const drops *e = find(files[f], i + 1, j + 1);
                if (dr != (e ? e->count : 0) || strcmp(got, e ? e->idx : "") != 0)
                    print_message("  %s (%d,%d): dropped [%s], expected [%s]\n", files[f], i + 1,
                                  j + 1, got, e ? e->idx : "");
                assert_int_equal(dr, e ? e->count : 0);
                assert_string_equal(got, e ? e->idx : "");
                assert_int_equal(kept, 0);
                pairs++;
                total += dr;
            }
        gwt_bem_data_free(&d);
    }
    print_message("  %zu files, %zu pairs, %zu points dropped: as tabled\n", files_read, pairs,
                  total);
    assert_true(files_read + 1 >= sizeof files / sizeof files[0]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_drops_unchanged),
    };
    return gw_run_tests(tests);
}
