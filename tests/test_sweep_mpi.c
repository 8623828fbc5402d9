/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * sweep under MPI (run by ctest as mpiexec -n 2): each rank computes its
 * shard (index % nranks == rank) of a FULL-model sweep with gw_sweep_run;
 * the shards are combined on rank 0 with MPI_Reduce(MPI_BOR) over the
 * zero-filled result arrays, and the result must equal, byte for byte, the
 * whole sweep computed on rank 0 alone. libgyrowec itself does not link MPI:
 * this file is the glue.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <mpi.h>
#include <gyrowec/sweep.h>

#define PI 3.14159265358979323846

static int g_rank, g_size;

/* OpenMPI keeps internal allocations until exit (from dlopen'ed components
 * LeakSanitizer cannot even name), so leak detection is off in this process
 * only; the library's own leaks are checked by test_sweep_grid under the same
 * sanitizer. This is the sanitizer's documented hook (unused without ASan). */
#if defined(__GNUC__)
__attribute__((visibility("default"), used)) const char *__asan_default_options(void);
__attribute__((visibility("default"), used)) const char *__asan_default_options(void)
{
    return "detect_leaks=0";
}
#endif

static gw_wave_component comp[2][1] = {{{9434.0, 3.0, -PI / 2}}, {{9434.0, 4.31, -PI / 2}}};
static gw_wave waves[2] = {{1, comp[0]}, {1, comp[1]}};
static const double speeds[3] = {120.0, 250.0, 400.0};
static const double cs[4] = {10.0, 40.0, 100.0, 250.0};

static gw_sweep_params make_sweep(void)
{
    gw_sweep_params p;
    gw_sweep_params_init(&p);
    static gw_sim_params sw_sim;
    static gw_hull_params sw_hull;
    static gw_gyro_params sw_gyro;
    static gw_pto_params sw_pto;
    gw_sim_params_init(&sw_sim);
    gw_hull_params_init(&sw_hull);
    gw_gyro_params_init(&sw_gyro);
    gw_pto_params_init(&sw_pto);
    p.sim = &sw_sim, p.hull = &sw_hull, p.gyro = &sw_gyro, p.pto = &sw_pto;
    gw_paper_hull_canonical(&sw_hull);
    sw_gyro.spin_inertia = 3.07;
    sw_gyro.transverse_inertia = 1.53;
    sw_gyro.model = GW_GYRO_FULL;
    p.waves = waves, p.n_waves = 2;
    p.speeds = speeds, p.n_speeds = 3;
    p.k_rule = GW_SWEEP_K_RESONANT;
    p.damping = cs, p.n_damping = 4;
    p.duration = 8.0, p.window = 4.0;
    p.threads = 1;
    return p;
}

static void shards_over_ranks_equal_the_whole_sweep(void **state)
{
    (void)state;
    gw_sweep_params p = make_sweep();
    size_t n = 0;
    gw_assert_ok(gw_sweep_check(&p, &n));
    assert_int_equal(n, 2 * 3 * 4);
    gw_sweep_result *mine = calloc(n, sizeof *mine);
    gw_sweep_result *all = calloc(n, sizeof *all);
    gw_sweep_result *ref = calloc(n, sizeof *ref);
    if (mine && all && ref && n) mine[0].struct_size = ref[0].struct_size = sizeof *mine;
    assert_true(mine && all && ref);
    p.shard_index = (size_t)g_rank;
    p.shard_count = (size_t)g_size;
    gw_status st = gw_sweep_run(&p, mine, n);
    /* collective before any assertion can stop one rank */
    int rc = MPI_Reduce(mine, all, (int)(n * sizeof *mine), MPI_BYTE, MPI_BOR, 0, MPI_COMM_WORLD);
    gw_assert_ok(st);
    assert_int_equal(rc, MPI_SUCCESS);
    if (g_rank == 0) {
        gw_sweep_params q = make_sweep();
        q.threads = 2;
        gw_assert_ok(gw_sweep_run(&q, ref, n));
        for (size_t i = 0; i < n; ++i) assert_int_equal(ref[i].status, GW_OK);
        assert_memory_equal(all, ref, n * sizeof *ref);
        print_message("%d ranks: %zu points identical to the single-process sweep\n", g_size, n);
    }
    free(mine), free(all), free(ref);
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(shards_over_ranks_equal_the_whole_sweep),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL), any = 0;
    MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return any;
}
