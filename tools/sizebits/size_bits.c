/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Same bits at -Os and -O2 (tools/check-size-bits.sh): the runtime tier has
 * code that only a size build compiles (`__OPTIMIZE_SIZE__`: loops where a
 * speed build unrolls, shared out-of-line copies, one stage loop over a
 * tableau), each written to give the same results. A firmware builds with
 * -Os, the tests run the speed build, so this program runs the
 * Cortex-M4F count's cases (tools/m4count/m4_bench.c, compiled for the host
 * with empty markers) and three more, and prints the simulators' saved state
 * bytes as a hash every 50 steps and the final values in %a. The script links
 * it against a -O2 and a -Os build of the library, double and float, and
 * compares the outputs byte for byte (x86-64 SSE: no contraction, so the two
 * builds must agree exactly).
 */
#include <gyrowec/body.h>
#include <gyrowec/body_io.h>
#include <gyrowec/sim.h>
#include <gyrowec/sim_io.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#define main m4_bench_main
#include "../m4count/m4_bench.c"
#undef main

void gw_m4_begin(unsigned region) { (void)region; }
void gw_m4_end(unsigned region) { (void)region; }

static uint64_t fnv(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

static int sim_hash(const gw_sim *s, uint64_t *h)
{
    size_t n = 0;
    unsigned char *b;
    if (gw_sim_state_size(s, &n) != GW_OK || !(b = malloc(n))) return 1;
    if (gw_sim_save_state(s, b, n) != GW_OK) {
        free(b);
        return 1;
    }
    *h = fnv(b, n);
    free(b);
    return 0;
}

static int body_hash(const gw_body_sim *s, uint64_t *h)
{
    size_t n = 0;
    unsigned char *b;
    if (gw_body_sim_state_size(s, &n) != GW_OK || !(b = malloc(n))) return 1;
    if (gw_body_sim_save_state(s, b, n) != GW_OK) {
        free(b);
        return 1;
    }
    *h = fnv(b, n);
    free(b);
    return 0;
}

/* The paper case with a stop (limit), PTO damping, ratings (torque_max,
 * power_max; INFINITY: none) and a wave scale, stepped n times. */
static int sim_case(const char *name, gw_real damping, gw_real limit, gw_real tmax, gw_real pmax, gw_real scale,
                    int n)
{
    gw_sim *s = 0;
    gw_pto_law law;
    uint64_t h = 0;
    if (paper_sim(&s, damping, limit, scale, R_(INFINITY), 0)) {
        fprintf(stderr, "%s: the simulator was not created\n", name);
        return 1;
    }
    if (isfinite(tmax) || isfinite(pmax)) {
        gw_status st;
        gw_pto_law_init(&law);
        st = gw_sim_get_pto_law(s, &law);
        if (st != GW_OK) {
            fprintf(stderr, "%s: gw_sim_get_pto_law: %s\n", name, gw_status_name(st));
            return 1;
        }
        law.torque_max = tmax;
        law.power_max = pmax;
        if (gw_sim_set_pto_law(s, &law) != GW_OK) {
            fprintf(stderr, "%s: gw_sim_set_pto_law refused the rating\n", name);
            return 1;
        }
    }
    for (int i = 1; i <= n; ++i) {
        gw_status st = gw_sim_step(s, 1);
        if (st != GW_OK) {
            fprintf(stderr, "%s: gw_sim_step at step %d: %s\n", name, i, gw_status_name(st));
            return 1;
        }
        if (i % 50 == 0) {
            if (sim_hash(s, &h)) return 1;
            printf("%s %d %016llx\n", name, i, (unsigned long long)h);
        }
    }
    gw_sim_state x = {.struct_size = sizeof x};
    if (gw_sim_get_state(s, &x) != GW_OK) return 1;
    printf("%s final %a %a %a\n", name, (double)x.pitch, (double)x.precession, (double)x.pto_power);
    return 0;
}

int main(void)
{
    gw_body_sim *b = 0;
    uint64_t h = 0;
    int rc = m4_bench_main();
    printf("m4_bench rc %d switches %lu\n", rc, (unsigned long)m4_sat_switches);
    for (int i = 0; i < 5; ++i) printf("m4_result[%d] %a\n", i, (double)m4_result[i]);
    if (rc) return 1;
    if (sim_case("plain", R_(40.0), R_(INFINITY), R_(INFINITY), R_(INFINITY), R_(1.0), 1000) ||
        sim_case("stop_sat", R_(5.0), R_(0.5), R_(250.0), R_(600.0), R_(1.5), 1000) ||
        sim_case("nostop_tmax", R_(40.0), R_(INFINITY), R_(250.0), R_(INFINITY), R_(1.5), 1000) ||
        sim_case("nostop_both", R_(40.0), R_(INFINITY), R_(300.0), R_(800.0), R_(1.5), 1000))
        return 2;
    if (fw_body_case(&b) != GW_OK) return 3;
    for (int i = 1; i <= 500; ++i) {
        if (gw_body_sim_step(b, 1) != GW_OK) return 3;
        if (i % 50 == 0) {
            if (body_hash(b, &h)) return 3;
            printf("fw_body %d %016llx\n", i, (unsigned long long)h);
        }
    }
    /* the same body with its units' PTO rated from step 500: saturation
     * switches located without a stop (the body's stack path) */
    for (size_t u = 0; u < 2; ++u) {
        gw_pto_law law;
        gw_pto_law_init(&law);
        if (gw_body_sim_get_pto_law(b, u, &law) != GW_OK) return 4;
        law.torque_max = R_(20.0);
        if (gw_body_sim_set_pto_law(b, u, &law) != GW_OK) return 4;
    }
    for (int i = 501; i <= 1000; ++i) {
        if (gw_body_sim_step(b, 1) != GW_OK) return 4;
        if (i % 50 == 0) {
            if (body_hash(b, &h)) return 4;
            printf("fw_body_rated %d %016llx\n", i, (unsigned long long)h);
        }
    }
    gw_step_stats st = {.struct_size = sizeof st};
    if (gw_body_sim_get_stats(b, &st) != GW_OK) return 4;
    printf("fw_body_rated resubstepped for saturation: %llu\n", (unsigned long long)st.resubstepped_saturation);
    return 0;
}
