/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gcs/airframe: every public header of the airframe tools in one include
 * (the list in gcs/airframe/meson.build). */
#pragma once

#include "rs_af_airframe.h"
#include "rs_af_inertia.h"
#include "rs_af_io.h"
#include "rs_af_motor.h"
