/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Where the protocol header is. meson puts proto/ on the include path; the
 * Arduino IDE only compiles the sketch folder and its src/ tree, so there
 * the proto sources are copied to src/proto/ (see README.md).
 */
#ifndef FW_PROTO_H
#define FW_PROTO_H
#if defined(ARDUINO)
#include "src/proto/rs_proto.h"
#else
#include "rs_proto.h"
#endif
#endif
