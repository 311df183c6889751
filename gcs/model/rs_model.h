/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gcs/model: every public header of the model library in one include (the
 * list in gcs/model/meson.build). */
#pragma once

#include "rs_airframe.h"
#include "rs_compare.h"
#include "rs_controller.h"
#include "rs_estimator.h"
#include "rs_flight.h"
#include "rs_model_io.h"
#include "rs_model_run.h"
#include "rs_multicopter.h"
#include "rs_synth.h"
