/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gcs/core: every public header of the ground-station core in one include
 * (the list in gcs/core/meson.build; the plain-C part's headers first). */
#pragma once

#include "rs-convert.h"
#include "rs-ingest.h"
#include "rs-port-role.h"
#include "rs-sample.h"

#include "rs-debug.h"
#include "rs-export.h"
#include "rs-field-model.h"
#include "rs-flash.h"
#include "rs-link.h"
#include "rs-radio.h"
#include "rs-recorder.h"
#include "rs-replay.h"
#include "rs-serial.h"
#include "rs-session-input.h"
#include "rs-source.h"
#include "rs-store.h"
