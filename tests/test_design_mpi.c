/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Site design with the time-domain refinement sharded over MPI ranks (run by
 * ctest as mpiexec -n 2): each rank runs gw_design_optimize with
 * shard_index = rank, shard_count = size and a combine callback doing
 * MPI_Allreduce(MPI_BOR) over the zero-filled sweep results; every rank must
 * return the same optimum, bit for bit, as the unsharded optimisation run on
 * one process; the same for a schedule refined per sea state (each rank
 * tunes its sea states, one combine at the end) with a free precession
 * limit setting. libgyrowec does not link MPI: this file is the glue.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <mpi.h>
#include <gyrowec/design.h>

#define PI 3.14159265358979323846

#if defined(__GNUC__)
__attribute__((visibility("default"), used)) const char *__asan_default_options(void);
__attribute__((visibility("default"), used)) const char *__asan_default_options(void)
{
    return "detect_leaks=0"; /* OpenMPI's own allocations (see test_sweep_mpi.c) */
}
#endif

static int g_rank, g_size;

static gw_status combine(void *user, void *buf, size_t bytes)
{
    (void)user;
    return MPI_Allreduce(MPI_IN_PLACE, buf, (int)bytes, MPI_BYTE, MPI_BOR, MPI_COMM_WORLD) == MPI_SUCCESS
               ? GW_OK
               : GW_EIO;
}

static gw_hull_params g_hull;
static gw_gyro_params g_gyro;

/* three sea states, the paper's hull and flywheel, 24 components */
static void problem(gw_design_scatter **s, gw_design_params *p)
{
    const double hs[3] = {0.5, 1.0, 1.0}, tp[3] = {1.5, 1.5, 2.0}, pr[3] = {0.5, 0.3, 0.2};
    gw_paper_hull(&g_hull);
    gw_paper_gyro(&g_gyro);
    gw_assert_ok(gw_design_scatter_create(3, hs, tp, pr, GW_DESIGN_PERIOD_TP, NULL, NULL, s));
    gw_assert_ok(gw_design_params_init(p));
    p->hull = &g_hull, p->gyro = &g_gyro, p->scatter = *s;
    p->excitation_flat = GW_PAPER_MOMENT;
    p->components = 24;
    p->speed_min = 150.0, p->speed_max = 300.0;
    p->precession_limit = 60.0 * PI / 180.0;
    p->refine = 1, p->refine_evals = 6;
    p->duration = 40.0, p->window = 30.0;
}

/* one run unsharded into one/s1, then this rank's shard into shard/s2 */
static void run_both(gw_design_params *p, gw_design_result *one, gw_design_sea *s1, gw_design_result *shard,
                     gw_design_sea *s2, int check_refusal)
{
    memset(one, 0, sizeof *one), memset(shard, 0, sizeof *shard);
    one->struct_size = shard->struct_size = sizeof *one;
    for (int i = 0; i < 3; ++i) s1[i].struct_size = s2[i].struct_size = sizeof s1[i];
    gw_assert_ok(gw_design_optimize(p, one, s1, 3));
    p->shard_index = (size_t)g_rank, p->shard_count = (size_t)g_size;
    /* a shard without a combine callback is refused */
    if (check_refusal && g_size > 1) gw_assert_status(gw_design_optimize(p, shard, s2, 3), GW_EINVAL);
    p->combine = combine;
    gw_assert_ok(gw_design_optimize(p, shard, s2, 3));
}

static void test_sharded_equals_unsharded(void **state)
{
    (void)state;
    gw_design_scatter *s = NULL;
    gw_design_params p;
    problem(&s, &p);
    p.threads = 1;
    gw_design_result one, shard;
    gw_design_sea s1[3], s2[3];
    run_both(&p, &one, s1, &shard, s2, 1);
    assert_int_equal(shard.refined, 1);
    assert_memory_equal(&one, &shard, sizeof one);
    for (int i = 0; i < 3; ++i) {
        assert_memory_equal(&s1[i].absorbed_power, &s2[i].absorbed_power, sizeof(double));
        assert_memory_equal(&s1[i].precession, &s2[i].precession, sizeof(double));
    }
    print_message("rank %d/%d: %.6g W (J %.4g, speed %.5g, k %.5g, c %.5g), %zu time-domain runs, identical\n",
                  g_rank, g_size, shard.mean_net_power, shard.spin_inertia, shard.spin_speed, shard.stiffness,
                  shard.damping, shard.evaluations_time);
    gw_design_scatter_free(s);
}

static void test_sharded_schedule_equals_unsharded(void **state)
{
    (void)state;
    gw_design_scatter *s = NULL;
    gw_design_params p;
    problem(&s, &p);
    p.pto_mode = GW_DESIGN_PTO_SCHEDULE;
    p.global_evals = 60, p.local_evals = 40;
    p.setting_min = 40.0 * PI / 180.0, p.setting_max = p.precession_limit;
    p.threads = 2;
    gw_design_result one, shard;
    gw_design_sea s1[3], s2[3];
    run_both(&p, &one, s1, &shard, s2, 0);
    assert_int_equal(shard.refined, 1);
    assert_memory_equal(&one, &shard, sizeof one);
    for (int i = 0; i < 3; ++i) {
        assert_memory_equal(&s1[i].stiffness, &s2[i].stiffness, sizeof(double));
        assert_memory_equal(&s1[i].damping, &s2[i].damping, sizeof(double));
        assert_memory_equal(&s1[i].setting, &s2[i].setting, sizeof(double));
        assert_memory_equal(&s1[i].net_power, &s2[i].net_power, sizeof(double));
        assert_true(s2[i].setting >= p.setting_min && s2[i].setting <= p.setting_max);
    }
    print_message("rank %d/%d: schedule %.6g W, %zu single-sea runs, identical\n", g_rank, g_size,
                  shard.mean_net_power, shard.evaluations_time);
    gw_design_scatter_free(s);
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    int rc = 0;
    if (gw_design_optimize(NULL, NULL, NULL, 0) == GW_EUNSUP) {
        if (g_rank == 0) printf("[  SKIP    ] gyrowec was built without NLopt\n");
        MPI_Finalize();
        return 77;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sharded_equals_unsharded),
        cmocka_unit_test(test_sharded_schedule_equals_unsharded),
    };
    rc = cmocka_run_group_tests(tests, NULL, NULL);
    MPI_Finalize();
    return rc;
}
