/*
 * libFuzzer target for the hydro readers: the input is written to a file
 * named for the format under test (GW_FUZZ_NAME: fpso.1, cyl.out,
 * cylinder.AH1, cylinder.LIS, RadiationCoefficients.tec, x.nc) inside a
 * private directory, then loaded with gw_hydro_load. Any crash, leak or
 * sanitizer report is a bug; every return status is acceptable.
 */
#include <gyrowec/hydro.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef GW_FUZZ_NAME
#error "define GW_FUZZ_NAME"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void quiet(void *u, gw_status s, const char *m)
{
    (void)u;
    (void)s;
    (void)m;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char dir[256];
    static char path[512];
    if (!dir[0]) {
        const char *t = getenv("GW_FUZZ_DIR");
        snprintf(dir, sizeof dir, "%s/gwfuzz.%ld", t ? t : "/tmp", (long)getpid());
        char cmd[600];
        snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
        if (system(cmd) != 0) abort();
        snprintf(path, sizeof path, "%s/%s", dir, GW_FUZZ_NAME);
    }
    FILE *f = fopen(path, "wb");
    if (!f) return 0;
    if (size) fwrite(data, 1, size, f);
    fclose(f);
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    p.log = quiet;
    if (size > 0) p.heading = (data[0] & 1) ? 0.0 : p.heading;
    gw_hydro *h = NULL;
    if (gw_hydro_load(path, &p, &h) == GW_OK) {
        double w, a, b;
        if (gw_hydro_size(h) == 0 || gw_hydro_get(h, gw_hydro_size(h) - 1, &w, &a, &b) != GW_OK)
            abort();
        gw_hydro_free(h);
    } else if (h != NULL) {
        abort();
    }
    return 0;
}
