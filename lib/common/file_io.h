/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Host tier: the one way the library, the FMUs and the examples open a file
 * for reading (lib/io/file_io.c). A path is read only when it names a regular
 * file (a symlink is followed to its target): a device (/dev/zero), a FIFO,
 * a socket or a folder is refused without blocking (the file is opened with
 * O_NONBLOCK and checked with fstat on the open descriptor, so no swap
 * between a check and the open can slip a FIFO in), and a size cap applies
 * both to the size stat reports and to the bytes actually read (a file that
 * grows while read is refused too).
 *
 * Not for the runtime tier (stdio, heap): GW_BUILDING_RUNTIME makes this
 * header an error. Every symbol is gwi_ and hidden. Programs outside
 * libgyrowec (the FMUs, the examples) compile lib/io/file_io.c into
 * themselves.
 */
#ifndef GW_COMMON_FILE_IO_H
#define GW_COMMON_FILE_IO_H

#ifdef GW_BUILDING_RUNTIME
#  error "common/file_io.h is host tier (stdio, heap): not for the runtime tier"
#endif

#include <stddef.h>
#include <stdio.h>
#include <gyrowec/common.h>

#if defined(__GNUC__)
#  define GWI_FILE_IO_HIDDEN __attribute__((visibility("hidden")))
#else
#  define GWI_FILE_IO_HIDDEN
#endif

/* Default size cap of a text input (scatter diagrams, CSV tables, FMU
   radiation files): 64 MiB. The BEM readers use their own (512 MiB). */
#define GWI_TEXT_MAX_BYTES ((size_t)64 * 1024 * 1024)

/*
 * Open path for reading ("rb" semantics, blocking reads) if it is a regular
 * file of at most max_bytes bytes. On success returns the stream and, when
 * size is not NULL, its size in bytes at open time. On failure returns NULL,
 * writes a reason (no path, no trailing newline: "not a regular file (a
 * device, pipe, socket or folder)", "file is N bytes: larger than the
 * M-byte limit", or strerror of the failing open) to why[why_len] when why
 * is not NULL, and sets *status (when not NULL) to GW_EIO (GW_EINVAL for a
 * NULL path). A reader must still stop at max_bytes: gwi_fread_capped does.
 */
GWI_FILE_IO_HIDDEN FILE *gwi_fopen_regular(const char *path, size_t max_bytes, size_t *size,
                                           gw_status *status, char *why, size_t why_len);

/*
 * The whole regular file path (at most max_bytes bytes) into a heap buffer
 * with a terminating NUL (the caller frees it); *len is the byte count (NUL
 * bytes inside the file are kept and counted). GW_OK; GW_EINVAL (NULL
 * argument); GW_EIO (not a regular file, too large, cannot open, read
 * error: why says which); GW_ENOMEM. *buf and *len are untouched on failure.
 */
GWI_FILE_IO_HIDDEN gw_status gwi_read_regular(const char *path, size_t max_bytes, char **buf,
                                              size_t *len, char *why, size_t why_len);

#endif /* GW_COMMON_FILE_IO_H */
