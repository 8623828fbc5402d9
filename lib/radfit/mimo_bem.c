/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_radfit_identify_body: the thin gw_bem front end of the MIMO radiation
 * fit. It reads one body's diagonal radiation block (all frequencies, 6x6)
 * and, when the file has it, its infinite-frequency added mass through the
 * bem.h getters only, and hands the arrays to gwi_radfit_mimo_fit (mimo.c).
 *
 * Built only when lib/hydro provides gw_bem (see CMakeLists.txt).
 */
#include "radfit/mimo_internal.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

gw_status gw_radfit_body_params_init(gw_radfit_body_params *bp)
{
    if (!bp)
        return GW_EINVAL;
    memset(bp, 0, sizeof(*bp));
    bp->struct_size = sizeof(*bp);
    bp->method = GW_RADFIT_PER_PAIR;
    return GW_OK;
}

gw_status gw_radfit_identify_body(const gw_bem *b, size_t body, unsigned dof_mask,
                                  const gw_radfit_params *p, gw_radfit_mimo **out)
{
    return gw_radfit_body_identify(b, body, dof_mask, p, NULL, out);
}

gw_status gw_radfit_body_identify(const gw_bem *b, size_t body, unsigned dof_mask,
                                  const gw_radfit_params *p, const gw_radfit_body_params *bp,
                                  gw_radfit_mimo **out)
{
    if (!b || !p || !out)
        return GW_EINVAL;
    gw_radfit_body_params bpi;
    (void)gw_radfit_body_params_init(&bpi);
    if (bp) {
        gw_status sb = gwi_struct_in(&bpi, sizeof bpi, bp, GWI_LAYOUT_SAME(gw_radfit_body_params));
        if (sb != GW_OK)
            return sb;
    }
    if (bpi.method != GW_RADFIT_PER_PAIR && bpi.method != GW_RADFIT_VECFIT)
        return GW_EINVAL;
    gwi_mimo_opts mo;
    gwi_mimo_opts_init(&mo);
    mo.method = bpi.method;
    if (body >= gw_bem_bodies(b))
        return GW_ESIZE; /* an index out of range (the getter grammar, issue 27) */
    size_t n = gw_bem_frequencies(b);
    if (n < GW_HYDRO_MIN_POINTS)
        return GW_ESIZE;
    if (n > ((size_t)-1) / (36 * sizeof(double)))
        return GW_ENOMEM;
    double *omega = malloc(sizeof(double) * n);
    double *am = malloc(sizeof(double) * 36 * n);
    double *dm = malloc(sizeof(double) * 36 * n);
    if (!omega || !am || !dm) {
        free(omega);
        free(am);
        free(dm);
        return GW_ENOMEM;
    }
    gw_status st = gw_bem_get_omega(b, omega);
    if (st == GW_OK)
        st = gw_bem_get_radiation(b, body, body, am, dm);
    double ainf[36];
    int has_ainf = 0;
    if (st == GW_OK) {
        gw_status sa = gw_bem_get_ainf(b, body, body, ainf);
        if (sa == GW_OK)
            has_ainf = 1;
        else if (sa != GW_ESTATE)
            st = sa;
    }
    if (st == GW_OK)
        st = gwi_radfit_mimo_fit(n, omega, am, dm, has_ainf ? ainf : NULL, dof_mask, p, &mo, out);
    free(omega);
    free(am);
    free(dm);
    return st;
}
