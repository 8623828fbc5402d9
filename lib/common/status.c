/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Status messages and names, generated from GW_STATUS_TABLE in common.h so
 * that codes, names and messages are defined in exactly one place.
 */
#include <gyrowec/common.h>

const char *gw_strerror(gw_status s)
{
    switch (s) {
#define GW_STATUS_MSG_(code, value, msg) \
    case code:                           \
        return msg;
        GW_STATUS_TABLE(GW_STATUS_MSG_)
#undef GW_STATUS_MSG_
    }
    return "unknown status";
}

const char *gw_status_name(gw_status s)
{
    switch (s) {
#define GW_STATUS_NAME_(code, value, msg) \
    case code:                            \
        return #code;
        GW_STATUS_TABLE(GW_STATUS_NAME_)
#undef GW_STATUS_NAME_
    }
    return "GW_UNKNOWN";
}
