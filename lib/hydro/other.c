/*
 * Placeholders for the BEM readers (WAMIT, NEMOH, AQWA, Capytaine): the
 * format is recognised and GW_EUNSUP returned with a message saying so,
 * until each reader lands (issue "Readers for WAMIT, NEMOH, AQWA and
 * Capytaine output").
 */
#include "readers.h"

gw_status gwi_read_other(gwi_reader *r, gwi_format fmt, const char *buf, size_t len, gw_hydro **out)
{
    (void)buf;
    (void)len;
    (void)out;
    gwi_reader_error(r, GW_EUNSUP, 0, 0, "%s files are recognised but not supported yet",
                     gwi_format_name(fmt));
    return GW_EUNSUP;
}

gw_status gwi_read_dir(gwi_reader *r, gw_hydro **out)
{
    (void)out;
    gwi_reader_error(r, GW_EUNSUP, 0, 0, "%s: reading a directory is not supported yet",
                     gwi_format_name(GWI_FMT_NEMOH_DIR));
    return GW_EUNSUP;
}
