/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs_angle: π and the one degree-to-radian factor every library uses, so
 * no file defines its own (angles are radians inside; degrees only at the
 * edges: x_deg * RS_DEG is radians, x_rad / RS_DEG is degrees).
 */
#pragma once

#ifndef RS_PI
#define RS_PI 3.14159265358979323846
#endif
#define RS_DEG (RS_PI / 180.0) /* multiply degrees by this to get radians */
