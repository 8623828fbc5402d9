/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Helpers shared by the example programs (not part of the library):
 * the output folder, number parsing for options, and gnuplot detection.
 *
 * Output folder: `--out DIR` when given, else `<name>_out/` under the build
 * tree's examples folder (GW_EXAMPLES_OUT_BASE, set by examples/CMakeLists.txt),
 * never the current directory. Built outside CMake, the default is
 * `<name>_out/` below the current directory.
 */
#ifndef GW_EXAMPLE_H
#define GW_EXAMPLE_H

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifndef GW_EXAMPLES_OUT_BASE
#  define GW_EXAMPLES_OUT_BASE "."
#endif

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

/* 1 when gnuplot is on PATH. */
static inline int gwx_have_gnuplot(void)
{
    return system("command -v gnuplot >/dev/null 2>&1") == 0;
}

#endif /* GW_EXAMPLE_H */
