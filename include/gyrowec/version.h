/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file version.h
 * @brief gyrowec version: the single source of the version number.
 *
 * CMake parses the three GW_VERSION_* lines below; keep their form.
 * Compile-time macros describe the headers a program was built with;
 * gw_version_number() and gw_version_string() describe the library that was
 * actually loaded, so a program can check the two agree.
 */
#ifndef GYROWEC_VERSION_H
#define GYROWEC_VERSION_H

#define GW_VERSION_MAJOR 0
#define GW_VERSION_MINOR 2
#define GW_VERSION_PATCH 0

/** major*10000 + minor*100 + patch, e.g. 0.1.0 -> 100. */
#define GW_VERSION_NUMBER (GW_VERSION_MAJOR * 10000 + GW_VERSION_MINOR * 100 + GW_VERSION_PATCH)

#define GW_VERSION_STR_(x) #x
#define GW_VERSION_STR(x) GW_VERSION_STR_(x)
/** "MAJOR.MINOR.PATCH" */
#define GW_VERSION_STRING \
    GW_VERSION_STR(GW_VERSION_MAJOR) "." GW_VERSION_STR(GW_VERSION_MINOR) "." GW_VERSION_STR(GW_VERSION_PATCH)

#endif /* GYROWEC_VERSION_H */
