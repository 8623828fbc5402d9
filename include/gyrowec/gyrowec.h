/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file gyrowec.h
 * @brief Umbrella header: everything public in gyrowec.
 *
 * Runtime-tier programs (firmware) may include only the runtime headers
 * (common.h, cummins.h, gyro.h, pto.h, wave.h, sim.h, sim_io.h, control.h,
 * body.h, body_io.h). With
 * GW_USE_FLOAT (the float runtime, libgyrowec_f) this header includes only
 * those: the host tier is double only.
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
#include "sim_io.h"
#include "control.h"
#include "body.h"
#include "body_io.h"
#if !defined(GW_BUILDING_RUNTIME) && !defined(GW_USE_FLOAT)
#include "hydro.h"
#include "bem.h"
#include "radfit.h"
#include "decay.h"
#include "sea.h"
#include "analysis.h"
#include "body_analysis.h"
#include "sweep.h"
#include "design.h"
#endif

#endif /* GYROWEC_GYROWEC_H */
