/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The narrow internal interface other host modules (radfit) use to read a
 * gw_hydro without copying: borrowed pointers valid while h lives. The
 * object layout stays private to lib/hydro.
 */
#ifndef GW_HYDRO_VIEW_H
#define GW_HYDRO_VIEW_H

#include <stddef.h>
#include <gyrowec/hydro.h>

typedef struct gwi_hydro_view {
    size_t n;
    const double *omega, *added_mass, *damping; /* n each */
    int has_ainf;
    double a_inf;
} gwi_hydro_view;

/* Fill v from h (not NULL). Cannot fail. */
void gwi_hydro_view_of(const gw_hydro *h, gwi_hydro_view *v);

#endif /* GW_HYDRO_VIEW_H */
