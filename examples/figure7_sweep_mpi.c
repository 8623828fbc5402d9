/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * figure7_sweep_mpi: the Figure 7 sweep of figure7_sweep (resonant
 * k = I_eps w^2, FULL model) sharded over MPI ranks. Each rank runs the
 * points with index % nranks == rank (gw_sweep_params.shard_index/count) on
 * its own threads; rank 0 combines the zero-filled result arrays with
 * MPI_Reduce(MPI_BOR) on MPI_BYTE (every entry is non-zero on exactly one
 * rank) and writes figure7_mpi.csv. The numbers are bit-identical to a
 * single-process run. libgyrowec does not link MPI; this file is the glue.
 *
 * Usage: mpiexec -n 2 figure7_sweep_mpi [--out DIR] [--full] [--threads N]  (see --help)
 * DIR defaults to figure7_sweep_mpi_out/ in the build tree (examples/gw_example.h).
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gw_example.h"

#define PI 3.14159265358979323846

/* rank 0's shard on stderr (every rank runs about as many points) */
static void progress(void *user, size_t done, size_t total)
{
    (void)user;
    if (done == total || done % 16 == 0)
        fprintf(stderr, "\rfigure7_sweep_mpi: rank 0: %zu/%zu points of its shard%s", done, total,
                done == total ? "\n" : "");
}

static void usage(FILE *f, const char *prog)
{
    fprintf(f,
            "usage: mpiexec -n NRANKS %s [--out DIR] [--full] [--threads N] [--quiet]\n"
            "The Figure 7 sweep of figure7_sweep (resonant k = I_eps w^2, FULL model) sharded over MPI ranks;\n"
            "rank 0 combines the shards (bit-identical to one process) and writes figure7_mpi.csv.\n"
            "  --out DIR     output folder, created by rank 0 if needed\n"
            "                (default: figure7_sweep_mpi_out/ in the build tree)\n"
            "  --full        40 c x 30 speeds, 200 s runs; default 12 x 8, 100 s runs\n"
            "  --threads N   worker threads per rank, 0..256 (default 1; 0 = online processors)\n"
            "  --quiet       no progress on stderr (default: rank 0 reports its shard's points)\n"
            "  --help        this text (exit 0)\n",
            prog);
}

int main(int argc, char **argv)
{
    int rank = 0, size = 1;
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const char *given = NULL;
    char out[4096];
    int full = 0, bad = 0, quiet = 0;
    unsigned threads = 1;
    for (int i = 1; i < argc && !bad; ++i) {
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        long l;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            if (rank == 0) usage(stdout, argv[0]);
            MPI_Finalize();
            return 0;
        } else if (!strcmp(argv[i], "--out") && v) given = v, ++i;
        else if (!strcmp(argv[i], "--full")) full = 1;
        else if (!strcmp(argv[i], "--quiet")) quiet = 1;
        else if (!strcmp(argv[i], "--threads") && !gwx_parse_long(v, 0, 256, &l)) threads = (unsigned)l, ++i;
        else {
            if (rank == 0) {
                fprintf(stderr, "figure7_sweep_mpi: bad option or value: %s\n", argv[i]);
                usage(stderr, argv[0]);
            }
            bad = 1;
        }
    }
    if (bad) {
        MPI_Finalize();
        return 2;
    }
    if (rank == 0 && gwx_out_dir("figure7_sweep_mpi", given, out, sizeof out)) MPI_Abort(MPI_COMM_WORLD, 1);
    const double omegas[4] = {1.5, 3.0, 4.31, 6.0};
    const size_t nc = full ? 40 : 12, ns = full ? 30 : 8;
    double cs[40], speeds[30];
    for (size_t i = 0; i < nc; ++i) cs[i] = 2.0 * pow(200.0, (double)i / (double)(nc - 1));
    for (size_t i = 0; i < ns; ++i) speeds[i] = (full ? 300.0 : 600.0) * (double)(i + 1) * 2 * PI / 60;

    gw_sweep_params p;
    static gw_sim_params sw_sim;
    static gw_hull_params sw_hull;
    static gw_gyro_params sw_gyro;
    static gw_pto_params sw_pto;
    if (gwx_paper_sweep(&p, &sw_sim, &sw_hull, &sw_gyro, &sw_pto) != 0)
        MPI_Abort(MPI_COMM_WORLD, 1);
    gw_wave_component comp[4];
    gw_wave waves[4];
    for (int i = 0; i < 4; ++i) {
        comp[i].amplitude = 9434.0, comp[i].omega = omegas[i], comp[i].phase = -PI / 2;
        waves[i].n = 1, waves[i].components = &comp[i];
    }
    p.waves = waves, p.n_waves = 4;
    p.speeds = speeds, p.n_speeds = ns;
    p.damping = cs, p.n_damping = nc;
    p.k_rule = GW_SWEEP_K_RESONANT;
    p.duration = full ? 200.0 : 100.0, p.window = full ? 100.0 : 40.0;
    p.threads = threads;
    p.shard_index = (size_t)rank, p.shard_count = (size_t)size;
    if (rank == 0 && !quiet) p.progress = progress;

    size_t n = 0;
    if (gw_sweep_check(&p, &n) != GW_OK) MPI_Abort(MPI_COMM_WORLD, 1);
    gw_sweep_result *mine = calloc(n, sizeof *mine), *all = calloc(n, sizeof *all);
    if (mine && n) mine[0].struct_size = sizeof *mine; /* the array's stride */
    if (!mine || !all) MPI_Abort(MPI_COMM_WORLD, 1);
    double t0 = MPI_Wtime();
    gw_status st = gw_sweep_run(&p, mine, n);
    if (st != GW_OK) {
        fprintf(stderr, "rank %d: %s\n", rank, gw_strerror(st));
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    MPI_Reduce(mine, all, (int)(n * sizeof *mine), MPI_BYTE, MPI_BOR, 0, MPI_COMM_WORLD);
    double t1 = MPI_Wtime();
    if (rank == 0) {
        char path[4200];
        snprintf(path, sizeof path, "%s/figure7_mpi.csv", out);
        FILE *csv = fopen(path, "w");
        if (!csv) MPI_Abort(MPI_COMM_WORLD, 1);
        fprintf(csv, "omega_rad_s,rpm,c_Nms_rad,k_Nm_rad,mean_power_W,rms_power_W,peak_power_W,"
                     "pitch_amp_deg,precession_amp_deg,status\n");
        for (size_t i = 0; i < n; ++i) {
            const gw_sweep_result *x = &all[i];
            fprintf(csv, "%.4f,%.1f,%.6g,%.6g,%.6g,%.6g,%.6g,%.5g,%.5g,%s\n", x->omega,
                    x->spin_speed * 60 / (2 * PI), x->damping, x->stiffness, x->mean_power,
                    x->rms_power, x->peak_power, x->pitch_amp * 180 / PI,
                    x->precession_amp * 180 / PI, gw_status_name(x->status));
        }
        fclose(csv);
        printf("%zu points on %d ranks in %.2f s -> %s\n", n, size, t1 - t0, path);
    }
    free(mine), free(all);
    MPI_Finalize();
    return 0;
}
