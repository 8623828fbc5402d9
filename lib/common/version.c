/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Version and build queries of the loaded library (libsodium practice: a
 * program can check the library it actually runs against).
 */
#include <gyrowec/common.h>

unsigned gw_version_number(void) { return (unsigned)GW_VERSION_NUMBER; }

const char *gw_version_string(void) { return GW_VERSION_STRING; }

size_t gw_real_size(void) { return sizeof(gw_real); }
