/**
 * @file gyrowec.h
 * @brief Umbrella header: everything public in gyrowec.
 *
 * Runtime-tier programs (firmware) may include only the runtime headers
 * (common.h, cummins.h, gyro.h, pto.h, wave.h, sim.h).
 */
#ifndef GYROWEC_GYROWEC_H
#define GYROWEC_GYROWEC_H

#include "version.h"
#include "common.h"
#include "cummins.h"
#include "gyro.h"
#include "pto.h"
#include "wave.h"
#include "sim.h"
#ifndef GW_BUILDING_RUNTIME
#include "hydro.h"
#include "radfit.h"
#include "sea.h"
#include "analysis.h"
#include "sweep.h"
#endif

#endif /* GYROWEC_GYROWEC_H */
