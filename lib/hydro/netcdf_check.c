/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Structural check of a classic NetCDF header (CDF-1, CDF-2 64-bit offset,
 * CDF-5) before the bytes are handed to libnetcdf. libnetcdf trusts the
 * counts and sizes in a header: a corrupted or hostile file can make it
 * allocate and walk gigantic dimension, attribute or variable lists (seen
 * with the fuzzer as a multi-second hang). This walks the header exactly as
 * the NetCDF classic format specification lays it out, checks every count,
 * length and offset against the buffer and sane limits, and says what is
 * wrong. HDF5-based (NetCDF-4) files are not checked here.
 */
#include "hydro_internal.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "netcdf_check.h"

#define NCK_MAX_DIMS 1024
#define NCK_MAX_ATTS 4096
#define NCK_MAX_VARS 4096
#define NCK_MAX_NAME 256
#define NCK_MAX_VAR_DIMS 64

typedef struct nck {
    const unsigned char *b;
    size_t len, pos;
    int version; /* 1, 2 or 5 */
    char *why;
    size_t whycap;
} nck;

static int fail(nck *c, const char *msg)
{
    snprintf(c->why, c->whycap, "NetCDF header, byte %zu: %s", c->pos, msg);
    return 0;
}

static int u32(nck *c, uint64_t *v)
{
    if (c->len - c->pos < 4) return fail(c, "truncated");
    const unsigned char *p = c->b + c->pos;
    *v = ((uint64_t)p[0] << 24) | ((uint64_t)p[1] << 16) | ((uint64_t)p[2] << 8) | p[3];
    c->pos += 4;
    return 1;
}

static int u64(nck *c, uint64_t *v)
{
    uint64_t hi, lo;
    if (!u32(c, &hi) || !u32(c, &lo)) return 0;
    *v = (hi << 32) | lo;
    return 1;
}

/* nelems / dim lengths / vsize: 4 bytes, 8 in CDF-5 */
static int count(nck *c, uint64_t *v) { return c->version == 5 ? u64(c, v) : u32(c, v); }

static int skip(nck *c, uint64_t n)
{
    uint64_t padded = (n + 3) & ~(uint64_t)3;
    if (padded < n || padded > c->len - c->pos) return fail(c, "length runs past the end of the file");
    c->pos += (size_t)padded;
    return 1;
}

static int name(nck *c)
{
    uint64_t n;
    if (!count(c, &n)) return 0;
    if (n == 0 || n > NCK_MAX_NAME) return fail(c, "name length out of range");
    return skip(c, n);
}

static int type_size(uint64_t t)
{
    switch (t) {
    case 1: case 2: case 7: return 1;  /* byte, char, ubyte */
    case 3: case 8: return 2;          /* short, ushort */
    case 4: case 5: case 9: return 4;  /* int, float, uint */
    case 6: case 10: case 11: return 8; /* double, int64, uint64 */
    default: return 0;
    }
}

/* list header: ABSENT (0, 0) or TAG nelems */
static int list(nck *c, uint64_t tag, uint64_t max, uint64_t *n)
{
    uint64_t t;
    if (!u32(c, &t) || !count(c, n)) return 0;
    if (t == 0 && *n == 0) return 1;
    if (t != tag) return fail(c, "unexpected list tag");
    if (*n > max) return fail(c, "too many entries in a list");
    return 1;
}

static int atts(nck *c)
{
    uint64_t n, i;
    if (!list(c, 0x0C, NCK_MAX_ATTS, &n)) return 0;
    for (i = 0; i < n; ++i) {
        uint64_t t, ne;
        int ts;
        if (!name(c) || !u32(c, &t) || !count(c, &ne)) return 0;
        ts = type_size(t);
        if (!ts || (c->version != 5 && t > 6)) return fail(c, "unknown attribute type");
        if (ne > (uint64_t)(c->len) / (uint64_t)ts) return fail(c, "attribute larger than the file");
        if (!skip(c, ne * (uint64_t)ts)) return 0;
    }
    return 1;
}

int gwi_netcdf_classic_check(const void *buf, size_t len, char *why, size_t whycap)
{
    nck c;
    uint64_t numrecs, ndims, nvars, i, dimlen[NCK_MAX_DIMS];
    int recdim = -1;
    c.b = (const unsigned char *)buf;
    c.len = len;
    c.pos = 0;
    c.why = why;
    c.whycap = whycap;
    if (len < 4 || memcmp(c.b, "CDF", 3) != 0) return fail(&c, "not a classic NetCDF file");
    c.version = c.b[3];
    if (c.version != 1 && c.version != 2 && c.version != 5) return fail(&c, "unknown format version");
    c.pos = 4;
    if (!(c.version == 5 ? u64(&c, &numrecs) : u32(&c, &numrecs))) return 0;
    if (numrecs != 0xFFFFFFFFu && numrecs > len) return fail(&c, "more records than the file can hold");
    if (!list(&c, 0x0A, NCK_MAX_DIMS, &ndims)) return 0;
    for (i = 0; i < ndims; ++i) {
        if (!name(&c) || !count(&c, &dimlen[i])) return 0;
        if (dimlen[i] == 0) {
            if (recdim >= 0) return fail(&c, "two record dimensions");
            recdim = (int)i;
        } else if (dimlen[i] > len) {
            return fail(&c, "dimension longer than the file");
        }
    }
    if (!atts(&c)) return 0;
    if (!list(&c, 0x0B, NCK_MAX_VARS, &nvars)) return 0;
    for (i = 0; i < nvars; ++i) {
        uint64_t nd, k, t, vsize, begin, bytes = 1;
        int ts, is_rec = 0;
        if (!name(&c) || !count(&c, &nd)) return 0;
        if (nd > NCK_MAX_VAR_DIMS) return fail(&c, "variable with too many dimensions");
        for (k = 0; k < nd; ++k) {
            uint64_t id;
            if (!count(&c, &id)) return 0;
            if (id >= ndims) return fail(&c, "variable refers to a dimension that does not exist");
            if ((int)id == recdim) {
                if (k != 0) return fail(&c, "record dimension not first");
                is_rec = 1;
            } else {
                bytes *= dimlen[id];
                if (bytes > len) return fail(&c, "variable larger than the file");
            }
        }
        if (!atts(&c) || !u32(&c, &t) || !count(&c, &vsize)) return 0;
        ts = type_size(t);
        if (!ts || (c.version != 5 && t > 6)) return fail(&c, "unknown variable type");
        if (!(c.version == 1 ? u32(&c, &begin) : u64(&c, &begin))) return 0;
        bytes *= (uint64_t)ts;
        if (bytes > len) return fail(&c, "variable larger than the file");
        if (!is_rec && (begin > len || bytes > len - begin))
            return fail(&c, "variable data outside the file");
    }
    return 1;
}
