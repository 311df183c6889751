/* SPDX-License-Identifier: GPL-3.0-or-later */
/* common: every public header of the text-format library in one include
 * (the list in common/meson.build). */
#pragma once

#include "rs_apc220.h"
#include "rs_axes.h"
#include "rs_csv.h"
#include "rs_error.h"
#include "rs_json.h"
#include "rs_num.h"
#include "rs_strbuf.h"
