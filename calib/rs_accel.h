/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Accelerometer six-position calibration: the rig rests still on each of
 * its six faces in turn; the mean specific force on each face gives the
 * offset and the per-axis scale, so that |f_cal| = g on every face:
 *
 *     f_cal = diag(scale) · (f_raw − offset)
 *
 * Solved by Gauss-Newton on |diag(s)(mean_k − o)| − g over the six face
 * means, started from the per-axis (up + down) / 2 formula; the norm form
 * does not need the faces to be exactly axis-aligned.
 *
 * A wizard feeds readings one by one (rs_accel6_add) and shows which face
 * is detected, whether the rig is still and each face's progress; readings
 * count only while still (rs_still.h) and near a face.
 *
 * Faces are named by the body axis pointing down: at rest the specific
 * force along that axis is −g (level: f_z = −g).
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "rs_calib.h"
#include "rs_still.h"

typedef enum {
  RS_FACE_NOSE_DOWN = 0,  /* +x down: f_x = −g */
  RS_FACE_NOSE_UP = 1,    /* −x down: f_x = +g */
  RS_FACE_RIGHT_DOWN = 2, /* +y down */
  RS_FACE_LEFT_DOWN = 3,  /* −y down */
  RS_FACE_LEVEL = 4,      /* +z down: the normal attitude */
  RS_FACE_UPSIDE_DOWN = 5,
  RS_FACE_COUNT = 6
} rs_face;

/* "nose down", "level (top up)"...; an instruction for a wizard. */
const char *rs_face_name(rs_face f);
const char *rs_face_instruction(rs_face f);

typedef struct {
  const char *unit;          /* "g" or "m/s2" (default) - sets gravity below */
  double gravity;            /* |f| at rest in the input unit; 0: from unit */
  size_t samples_per_face;   /* still readings to average per face (default 100) */
  size_t window;             /* readings in the stillness window (default 20) */
  double still_tolerance;    /* per-axis std while still, input unit; 0: 1.5 % of g */
  double face_tolerance_deg; /* how far from an axis a face may be (default 25) */
  double gyro_tolerance;     /* per-axis gyro std while still, rad/s (default 0.02) */
} rs_accel6_config;

void rs_accel6_config_default(rs_accel6_config *c);

typedef struct {
  int face;        /* rs_face detected now, -1 when none (tilted between faces) */
  bool still;      /* the stillness window is full and still */
  bool counted;    /* this reading was added to its face */
  double progress; /* of the detected face, 0..1 */
  bool complete;   /* every face has its readings */
} rs_accel6_status;

typedef struct {
  rs_accel6_config cfg;
  double g, tol;
  rs_still acc, gyr;
  bool have_gyro;
  size_t count[RS_FACE_COUNT];
  double sum[RS_FACE_COUNT][3], sumsq[RS_FACE_COUNT][3];
} rs_accel6;

/* cfg NULL: defaults. */
void rs_accel6_init(rs_accel6 *c, const rs_accel6_config *cfg);
/* One reading of specific force f (body frame), with the gyro's rate w
 * [rad/s] when available (NULL otherwise) for a stricter stillness test. */
rs_accel6_status rs_accel6_add(rs_accel6 *c, const double f[3], const double w[3]);
/* Progress of a face, 0..1. */
double rs_accel6_progress(const rs_accel6 *c, rs_face f);

/* Fit from the faces collected. Fills out (kind accel, method "six-face",
 * reference = g) with reasons when a gate fails: a face missing, a face not
 * still, an implausible offset or scale. Returns out->accepted. */
bool rs_accel6_fit(const rs_accel6 *c, rs_calib *out);

/* Fit six given face means [6][3] (indexed by rs_face) directly. */
bool rs_accel6_solve(const double means[RS_FACE_COUNT][3], double g, double offset[3],
                     double scale[3]);
/* The same offset and per-axis scale from n readings at rest in any
 * orientations (|f_cal| = g for each), e.g. the pauses of a recording that
 * turned the rig every way; false when some axis never pointed both up and
 * down or the fit is undetermined. */
bool rs_accel_solve_poses(const double (*f)[3], size_t n, double g, double offset[3],
                          double scale[3]);
