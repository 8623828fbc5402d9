/*
 * A minimal outside program: checks the loaded library's version against
 * the headers and exercises a host-tier call, through the installed
 * headers and library only.
 */
#include <gyrowec/gyrowec.h>

#include <stdio.h>

int main(void)
{
    if (gw_version_number() != GW_VERSION_NUMBER) {
        fprintf(stderr, "consumer: header %s but library %s\n", GW_VERSION_STRING, gw_version_string());
        return 1;
    }
    const double w[4] = {0.5, 1.0, 2.0, 4.0}, a[4] = {3, 2, 1.5, 1.2}, b[4] = {0.1, 0.5, 0.4, 0.2};
    gw_hydro *h = NULL;
    gw_status st = gw_hydro_create(4, w, a, b, &h);
    if (st != GW_OK || gw_hydro_size(h) != 4) {
        fprintf(stderr, "consumer: gw_hydro_create: %s\n", gw_strerror(st));
        return 1;
    }
    gw_hydro_free(h);
    printf("consumer: gyrowec %s OK\n", gw_version_string());
    return 0;
}
