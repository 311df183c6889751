/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * What the attitude view shows, shared by its GL and cairo renderers: the
 * rig as a flat box with its body axes, seen from a camera fixed in the
 * earth frame south of the rig and a little above it, looking north, over
 * the horizon and a ground grid. Only the projection for drawing is here;
 * the attitude itself comes from the estimators.
 */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* column-major 4x4, as GL takes it */
typedef struct {
  float m[16];
} RsMat4;

/* One face of the scene: 4 corners in earth-frame (GL world) coordinates,
 * a colour index and the outward normal. */
typedef struct {
  float p[4][3];
  float normal[3];
  guint colour; /* RS_SCENE_* */
} RsSceneQuad;

enum {
  RS_SCENE_BODY_TOP,
  RS_SCENE_BODY_BOTTOM,
  RS_SCENE_BODY_SIDE,
  RS_SCENE_BODY_FRONT,
  RS_SCENE_AXIS_X,
  RS_SCENE_AXIS_Y,
  RS_SCENE_AXIS_Z,
  RS_SCENE_N_COLOURS
};

#define RS_SCENE_MAX_QUADS 48

/* Camera: looking north, 18 degrees down, from south of the rig. */
void rs_scene_camera (float aspect, RsMat4 *view, RsMat4 *proj);
/* The rig's quads in GL world coordinates for the body-to-NED rotation
 * q = (w, x, y, z); returns how many. */
guint rs_scene_rig (const double q[4], RsSceneQuad *out);
/* Screen position (0..1, y down) of a GL world point; FALSE behind the
 * camera. depth is larger farther away. */
gboolean rs_scene_project (const RsMat4 *view, const RsMat4 *proj, const float p[3], float *sx,
                           float *sy, float *depth);
/* Where the horizon is on screen (0..1 from the top): fixed, the camera
 * does not roll. */
float rs_scene_horizon_y (const RsMat4 *view, const RsMat4 *proj);
/* The camera position and the view rays through the screen's corners
 * (top-left, top-right, bottom-left, bottom-right) in GL world
 * coordinates, for drawing the sky and the ground per pixel. */
void rs_scene_corner_rays (float aspect, float eye[3], float rays[4][3]);
/* Height of the ground plane (GL world y). */
#define RS_SCENE_GROUND_Y (-1.6f)
void rs_mat4_mul (const RsMat4 *a, const RsMat4 *b, RsMat4 *out);

G_END_DECLS
