/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Helpers shared by the example programs (not part of the library):
 * the output folder, number parsing for options, gnuplot detection, and
 * the paper's AUV (hull and sweep set-up) that several programs start from.
 *
 * Output folder: `--out DIR` when given, else `<name>_out/` under the build
 * tree's examples folder (GW_EXAMPLES_OUT_BASE, set by examples/CMakeLists.txt),
 * never the current directory. Built outside CMake, the default is
 * `<name>_out/` below the current directory.
 */
#ifndef GW_EXAMPLE_H
#define GW_EXAMPLE_H

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#if defined(__unix__) || defined(__APPLE__)
#  include <dlfcn.h>
#  define GWX_HAVE_DLOPEN 1
#endif

#include <gyrowec/gyrowec.h>

#ifndef GW_EXAMPLES_OUT_BASE
#  define GW_EXAMPLES_OUT_BASE "."
#endif

/* One BLAS thread, unless the user chose a count (OPENBLAS_NUM_THREADS,
 * GOTO_NUM_THREADS or OMP_NUM_THREADS set): the radiation fits' and the
 * designs' matrices are small, and OpenBLAS's extra threads only spin
 * (docs/user-guide.md section 4). The thread count is process-wide state,
 * which a program may set and the library must not: hence here. Looked up
 * at run time (openblas_set_num_threads), so that the examples link against
 * any BLAS; without OpenBLAS this does nothing. */
static inline void gwx_blas_one_thread(void)
{
#ifdef GWX_HAVE_DLOPEN
    if (getenv("OPENBLAS_NUM_THREADS") || getenv("GOTO_NUM_THREADS") || getenv("OMP_NUM_THREADS")) return;
    void *self = dlopen(NULL, RTLD_LAZY);
    if (!self) return;
    void *sym = dlsym(self, "openblas_set_num_threads");
    if (sym) {
        void (*set)(int);
        memcpy(&set, &sym, sizeof set); /* ISO C has no object-to-function pointer cast */
        set(1);
    }
    dlclose(self);
#endif
}

/* mkdir -p: 0 on success (the folder exists afterwards). */
static inline int gwx_mkdirs(const char *path)
{
    char tmp[4096];
    size_t n = strlen(path);
    struct stat st;
    if (n == 0 || n >= sizeof tmp) return -1;
    memcpy(tmp, path, n + 1);
    for (size_t i = 1; i <= n; ++i) {
        if (tmp[i] == '/' || tmp[i] == '\0') {
            char c = tmp[i];
            tmp[i] = '\0';
            if (mkdir(tmp, 0777) != 0 && errno != EEXIST) return -1;
            tmp[i] = c;
        }
    }
    return (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) ? 0 : -1;
}

/* mkdir -p of the folder of the file path `file` (nothing to do for a bare
 * name or a file in "/"): 0 on success, -1 (errno set) otherwise. */
static inline int gwx_mkdirs_for(const char *file)
{
    char dir[4096];
    const char *slash = strrchr(file, '/');
    size_t dl = slash ? (size_t)(slash - file) : 0;
    if (dl == 0) return 0;
    if (dl >= sizeof dir) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(dir, file, dl);
    dir[dl] = '\0';
    return gwx_mkdirs(dir);
}

/* The output folder of example `name` into buf (created); prints and returns
 * nonzero on failure. given: the --out argument or NULL. */
static inline int gwx_out_dir(const char *name, const char *given, char *buf, size_t cap)
{
    int n = given ? snprintf(buf, cap, "%s", given)
                  : snprintf(buf, cap, "%s/%s_out", GW_EXAMPLES_OUT_BASE, name);
    if (n <= 0 || (size_t)n >= cap) {
        fprintf(stderr, "%s: output path too long\n", name);
        return 1;
    }
    if (gwx_mkdirs(buf) != 0) {
        fprintf(stderr, "%s: cannot create the output folder %s: %s\n", name, buf, strerror(errno));
        return 1;
    }
    return 0;
}

/* printf into buf of cap bytes; prints "path too long" (with the start of
 * the text) and returns nonzero when it does not fit, so that a long --out
 * never writes a truncated path. Output paths and commands go through it. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static inline int gwx_fmt(char *buf, size_t cap, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsnprintf(buf, cap, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= cap) {
        fprintf(stderr, "path too long (%d bytes, room for %zu): %.60s...\n", n, cap ? cap - 1 : 0, buf);
        return 1;
    }
    return 0;
}

/* Parse a whole argument as a finite double in [lo, hi]; 0 on success. */
static inline int gwx_parse_double(const char *s, double lo, double hi, double *v)
{
    char *end = NULL;
    double x;
    if (!s || !*s) return -1;
    errno = 0;
    x = strtod(s, &end);
    if (errno || *end || !isfinite(x) || x < lo || x > hi) return -1;
    *v = x;
    return 0;
}

/* Parse a whole argument as an integer in [lo, hi]; 0 on success. */
static inline int gwx_parse_long(const char *s, long lo, long hi, long *v)
{
    char *end = NULL;
    long x;
    if (!s || !*s) return -1;
    errno = 0;
    x = strtol(s, &end, 10);
    if (errno || *end || x < lo || x > hi) return -1;
    *v = x;
    return 0;
}

/* An option's value, parsed whole: a finite number (gwx_arg_double), an
 * integer in [INT_MIN, INT_MAX] (gwx_arg_int) or in [0, max] (gwx_arg_uint).
 * On anything else ("abc", "30x", "-1" for a count) prints
 * "PROG: OPT wants ..., not 'S'" and returns nonzero: the caller exits 2.
 * Ranges beyond these are the program's or the library's to check. */
static inline int gwx_arg_double(const char *prog, const char *opt, const char *s, double *v)
{
    if (gwx_parse_double(s, -HUGE_VAL, HUGE_VAL, v) == 0) return 0;
    fprintf(stderr, "%s: %s wants a finite number, not '%s'\n", prog, opt, s ? s : "");
    return 1;
}

static inline int gwx_arg_int(const char *prog, const char *opt, const char *s, int *v)
{
    long x;
    if (gwx_parse_long(s, INT_MIN, INT_MAX, &x) == 0) {
        *v = (int)x;
        return 0;
    }
    fprintf(stderr, "%s: %s wants an integer, not '%s'\n", prog, opt, s ? s : "");
    return 1;
}

static inline int gwx_arg_uint(const char *prog, const char *opt, const char *s, unsigned max,
                               unsigned *v)
{
    long x;
    if (gwx_parse_long(s, 0, (long)max, &x) == 0) {
        *v = (unsigned)x;
        return 0;
    }
    fprintf(stderr, "%s: %s wants an integer in 0..%u, not '%s'\n", prog, opt, max, s ? s : "");
    return 1;
}

/* A table of number options: "--name VALUE" parsed whole into *v. */
typedef struct gwx_num_opt {
    const char *name;
    double *v;
} gwx_num_opt;

/* When argv[*i] is one of the n options of t and a value follows it: parses
 * it (gwx_arg_double) and steps *i past it. Returns 1 (parsed), 0 (not one
 * of them, or no value after it) or -1 (a bad value, printed: exit 2). */
static inline int gwx_num_option(const char *prog, const gwx_num_opt *t, size_t n, int argc, char **argv,
                                 int *i)
{
    for (size_t k = 0; k < n; ++k)
        if (*i + 1 < argc && strcmp(argv[*i], t[k].name) == 0) {
            *i += 1;
            return gwx_arg_double(prog, t[k].name, argv[*i], t[k].v) ? -1 : 1;
        }
    return 0;
}

/* 1 when gnuplot is on PATH. */
static inline int gwx_have_gnuplot(void)
{
    return system("command -v gnuplot >/dev/null 2>&1") == 0;
}


/*
 * The paper's AUV hull in pitch (data/paper, physics.md section 3): I55 =
 * 5418 kg m^2, A_inf = 4453.64 kg m^2 (reproduces the paper's 10.63 deg
 * without gyro), G = 176604 N m/rad and the radiation kernel
 * K(s) = (6.3731e4 s^3 + 1.4265e5 s^2 + 9.8207e4 s) /
 *        (s^4 + 8.1557 s^3 + 26.2967 s^2 + 51.6648 s + 34.5994).
 * h is initialised first. 0 on success, -1 if the kernel cannot be realised.
 */
static inline int gwx_paper_hull(gw_hull_params *h)
{
    const double num[4] = {6.3731e4, 1.4265e5, 9.8207e4, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    gw_radfit *fit = NULL;
    gw_status st;
    gw_hull_params_init(h);
    h->inertia = 5418.0, h->a_inf = 4453.64, h->restoring = 176604.0;
    if (gw_radfit_from_tf(4, num, den, h->a_inf, &fit) != GW_OK) return -1;
    st = gw_radfit_state_space(fit, &h->radiation);
    gw_radfit_free(fit);
    return st == GW_OK ? 0 : -1;
}

/*
 * A sweep over the paper's AUV: p initialised and pointed at the caller's
 * sim, hull, gyro and pto (all initialised; they must outlive p), the hull
 * as gwx_paper_hull, the gyro's J = 3.07 kg m^2 and I = 1.53 kg m^2 (spin
 * speed, model and the sweep's own fields are left to the caller).
 * 0 on success.
 */
static inline int gwx_paper_sweep(gw_sweep_params *p, gw_sim_params *sim, gw_hull_params *hull,
                                  gw_gyro_params *gyro, gw_pto_params *pto)
{
    gw_sweep_params_init(p);
    gw_sim_params_init(sim);
    gw_gyro_params_init(gyro);
    gw_pto_params_init(pto);
    p->sim = sim, p->hull = hull, p->gyro = gyro, p->pto = pto;
    if (gwx_paper_hull(hull) != 0) return -1;
    gyro->spin_inertia = 3.07, gyro->transverse_inertia = 1.53;
    return 0;
}

#endif /* GW_EXAMPLE_H */
