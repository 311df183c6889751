/* SPDX-License-Identifier: GPL-3.0-or-later */
/* calib: every public header of the calibration library in one include
 * (the list in calib/meson.build). */
#pragma once

#include "rs_accel.h"
#include "rs_calib.h"
#include "rs_calib_input.h"
#include "rs_calib_json.h"
#include "rs_gyro.h"
#include "rs_heading.h"
#include "rs_mag.h"
#include "rs_mag_align.h"
#include "rs_sphere_grid.h"
#include "rs_still.h"
#include "rs_wmm.h"
