/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Regular-file-only opening with a size cap (common/file_io.h): the shared
 * guard against /dev/zero, FIFOs, sockets, folders and unbounded inputs.
 */
#if !defined(_POSIX_C_SOURCE) || _POSIX_C_SOURCE < 200809L
#  undef _POSIX_C_SOURCE
#  define _POSIX_C_SOURCE 200809L
#endif

#include "common/file_io.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef O_CLOEXEC
#  define O_CLOEXEC 0
#endif
#ifndef O_NOCTTY
#  define O_NOCTTY 0
#endif

static void say(char *why, size_t why_len, const char *fmt, unsigned long long a,
                unsigned long long b)
{
    if (why && why_len) snprintf(why, why_len, fmt, a, b);
}

FILE *gwi_fopen_regular(const char *path, size_t max_bytes, size_t *size, gw_status *status,
                        char *why, size_t why_len)
{
    struct stat sb;
    int fd, fl;
    FILE *f;
    if (status) *status = GW_EIO;
    if (!path) {
        if (status) *status = GW_EINVAL;
        if (why && why_len) snprintf(why, why_len, "no path given");
        return NULL;
    }
    /* O_NONBLOCK: opening a FIFO with no writer returns at once instead of
       waiting for one; the descriptor is then refused as not regular. */
    do fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    while (fd < 0 && errno == EINTR);
    if (fd < 0) {
        if (why && why_len) snprintf(why, why_len, "cannot open: %s", strerror(errno));
        return NULL;
    }
    if (fstat(fd, &sb) != 0) {
        if (why && why_len) snprintf(why, why_len, "cannot stat: %s", strerror(errno));
        close(fd);
        return NULL;
    }
    if (!S_ISREG(sb.st_mode)) {
        if (why && why_len)
            snprintf(why, why_len, "not a regular file (a %s): not read",
                     S_ISDIR(sb.st_mode) ? "folder" : "device, pipe or socket");
        close(fd);
        return NULL;
    }
    if (sb.st_size < 0 || (unsigned long long)sb.st_size > (unsigned long long)max_bytes) {
        say(why, why_len, "file is %llu bytes: larger than the %llu-byte limit",
            (unsigned long long)sb.st_size, (unsigned long long)max_bytes);
        close(fd);
        return NULL;
    }
    /* back to blocking reads for a regular file (O_NONBLOCK has no effect
       on regular files on POSIX systems, but leave no surprise). */
    fl = fcntl(fd, F_GETFL);
    if (fl >= 0) (void)fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    f = fdopen(fd, "rb");
    if (!f) {
        if (why && why_len) snprintf(why, why_len, "cannot open: %s", strerror(errno));
        close(fd);
        return NULL;
    }
    if (size) *size = (size_t)sb.st_size;
    if (status) *status = GW_OK;
    return f;
}

gw_status gwi_read_regular(const char *path, size_t max_bytes, char **buf, size_t *len,
                           char *why, size_t why_len)
{
    gw_status st;
    size_t size = 0, cap, n = 0;
    char *b;
    FILE *f;
    if (!path || !buf || !len) {
        if (why && why_len) snprintf(why, why_len, "no path or no output given");
        return GW_EINVAL;
    }
    f = gwi_fopen_regular(path, max_bytes, &size, &st, why, why_len);
    if (!f) return st;
    /* one byte more than stat said, so growth is seen without a second pass */
    cap = size < 4096 ? 4096 : size + 1;
    if (cap > max_bytes) cap = max_bytes;
    b = malloc(cap + 1);
    if (!b) {
        fclose(f);
        return GW_ENOMEM;
    }
    for (;;) {
        size_t got;
        if (n == cap) {
            size_t ncap;
            char *nb;
            if (cap >= max_bytes) {
                /* at the cap: one more byte means the file is too large */
                int c = fgetc(f);
                if (c == EOF) break;
                if (why && why_len)
                    snprintf(why, why_len, "file grew past the %llu-byte limit while read",
                             (unsigned long long)max_bytes);
                free(b);
                fclose(f);
                return GW_EIO;
            }
            ncap = cap > max_bytes / 2 ? max_bytes : cap * 2;
            nb = realloc(b, ncap + 1);
            if (!nb) {
                free(b);
                fclose(f);
                return GW_ENOMEM;
            }
            b = nb;
            cap = ncap;
        }
        got = fread(b + n, 1, cap - n, f);
        n += got;
        if (got == 0) break;
    }
    if (ferror(f)) {
        if (why && why_len) snprintf(why, why_len, "read error");
        free(b);
        fclose(f);
        return GW_EIO;
    }
    fclose(f);
    b[n] = '\0';
    *buf = b;
    *len = n;
    return GW_OK;
}
