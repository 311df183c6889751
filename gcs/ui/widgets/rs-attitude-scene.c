/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-attitude-scene.h"

#include <math.h>
#include <string.h>

#define M(a, r, c) ((a)->m[(c) *4 + (r)])

void
rs_mat4_mul (const RsMat4 *a, const RsMat4 *b, RsMat4 *out)
{
  RsMat4 t;
  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++)
      {
        float s = 0;
        for (int k = 0; k < 4; k++)
          s += M (a, r, k) * M (b, k, c);
        M (&t, r, c) = s;
      }
  *out = t;
}

#define CAM_DIST 7.0f
#define CAM_PITCH_DEG 18.0f
#define CAM_FOV_DEG 40.0f

void
rs_scene_camera (float aspect, RsMat4 *view, RsMat4 *proj)
{
  /* GL world: x east, y up, z south (so north is -z) */
  float a = CAM_PITCH_DEG * (float) G_PI / 180.f;
  float eye[3] = { 0, CAM_DIST * sinf (a), CAM_DIST * cosf (a) };
  /* camera axes: right = +x, forward = towards the origin */
  float f[3] = { 0, -sinf (a), -cosf (a) };
  float r[3] = { 1, 0, 0 };
  float u[3] = { r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0] };
  memset (view, 0, sizeof *view);
  for (int c = 0; c < 3; c++)
    {
      M (view, 0, c) = r[c];
      M (view, 1, c) = u[c];
      M (view, 2, c) = -f[c];
    }
  M (view, 0, 3) = -(r[0] * eye[0] + r[1] * eye[1] + r[2] * eye[2]);
  M (view, 1, 3) = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
  M (view, 2, 3) = (f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2]);
  M (view, 3, 3) = 1;

  float n = 0.1f, fa = 100.f;
  float t = 1.f / tanf (CAM_FOV_DEG * (float) G_PI / 360.f);
  memset (proj, 0, sizeof *proj);
  M (proj, 0, 0) = t / MAX (aspect, 0.1f);
  M (proj, 1, 1) = t;
  M (proj, 2, 2) = (fa + n) / (n - fa);
  M (proj, 2, 3) = 2 * fa * n / (n - fa);
  M (proj, 3, 2) = -1;
}

void
rs_scene_corner_rays (float aspect, float eye[3], float rays[4][3])
{
  float a = CAM_PITCH_DEG * (float) G_PI / 180.f;
  eye[0] = 0;
  eye[1] = CAM_DIST * sinf (a);
  eye[2] = CAM_DIST * cosf (a);
  float f[3] = { 0, -sinf (a), -cosf (a) };
  float r[3] = { 1, 0, 0 };
  float u[3] = { 0, cosf (a), -sinf (a) };
  float ty = tanf (CAM_FOV_DEG * (float) G_PI / 360.f), tx = ty * MAX (aspect, 0.1f);
  static const float cx[4] = { -1, 1, -1, 1 }, cy[4] = { 1, 1, -1, -1 };
  for (int k = 0; k < 4; k++)
    for (int i = 0; i < 3; i++)
      rays[k][i] = f[i] + cx[k] * tx * r[i] + cy[k] * ty * u[i];
}

gboolean
rs_scene_project (const RsMat4 *view, const RsMat4 *proj, const float p[3], float *sx, float *sy,
                  float *depth)
{
  RsMat4 vp;
  rs_mat4_mul (proj, view, &vp);
  float c[4];
  for (int r = 0; r < 4; r++)
    c[r] = M (&vp, r, 0) * p[0] + M (&vp, r, 1) * p[1] + M (&vp, r, 2) * p[2] + M (&vp, r, 3);
  if (c[3] <= 1e-4f)
    return FALSE;
  *sx = 0.5f * (c[0] / c[3] + 1);
  *sy = 0.5f * (1 - c[1] / c[3]);
  if (depth)
    *depth = c[3];
  return TRUE;
}

float
rs_scene_horizon_y (const RsMat4 *view, const RsMat4 *proj)
{
  /* a point far to the north on the horizontal through the camera */
  float a = CAM_PITCH_DEG * (float) G_PI / 180.f;
  float far[3] = { 0, CAM_DIST * sinf (a), -1000.f };
  float sx, sy;
  if (!rs_scene_project (view, proj, far, &sx, &sy, NULL))
    return 0.5f;
  return sy;
}

/* body-to-NED rotation matrix of a Hamilton quaternion, then NED to GL
 * world: x_gl = east, y_gl = -down, z_gl = -north */
static void
body_to_gl (const double q[4], float R[3][3])
{
  double w = q[0], x = q[1], y = q[2], z = q[3];
  double n = sqrt (w * w + x * x + y * y + z * z);
  if (n < 1e-9)
    w = 1, x = y = z = 0, n = 1;
  w /= n, x /= n, y /= n, z /= n;
  double ned[3][3] = {
    { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y) },
    { 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x) },
    { 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y) },
  };
  for (int c = 0; c < 3; c++)
    {
      R[0][c] = (float) ned[1][c];  /* east */
      R[1][c] = (float) -ned[2][c]; /* up */
      R[2][c] = (float) -ned[0][c]; /* south */
    }
}

static void
xform (float R[3][3], const float b[3], float out[3])
{
  for (int r = 0; r < 3; r++)
    out[r] = R[r][0] * b[0] + R[r][1] * b[1] + R[r][2] * b[2];
}

/* The six faces of a box centred at c with half sizes h (body frame). */
static guint
box (float R[3][3], const float c[3], const float h[3], const guint colour[6], RsSceneQuad *out)
{
  /* face k: axis k/2, sign +/- */
  for (int k = 0; k < 6; k++)
    {
      int ax = k / 2;
      float s = (k % 2) ? -1.f : 1.f;
      int u = (ax + 1) % 3, v = (ax + 2) % 3;
      static const float cu[4] = { -1, 1, 1, -1 }, cv[4] = { -1, -1, 1, 1 };
      for (int i = 0; i < 4; i++)
        {
          float b[3];
          b[ax] = c[ax] + s * h[ax];
          b[u] = c[u] + cu[i] * h[u];
          b[v] = c[v] + cv[i] * h[v] * s; /* keep the winding outward */
          xform (R, b, out[k].p[i]);
        }
      float nb[3] = { 0, 0, 0 };
      nb[ax] = s;
      xform (R, nb, out[k].normal);
      out[k].colour = colour[k];
    }
  return 6;
}

guint
rs_scene_rig (const double q[4], RsSceneQuad *out)
{
  float R[3][3];
  body_to_gl (q, R);
  guint n = 0;
  /* the board: 2 x 1.3 x 0.25, body z down so "top" is -z */
  static const guint body_c[6] = {
    RS_SCENE_BODY_FRONT,  RS_SCENE_BODY_SIDE, /* +x front, -x back */
    RS_SCENE_BODY_SIDE,   RS_SCENE_BODY_SIDE, /* +y, -y */
    RS_SCENE_BODY_BOTTOM, RS_SCENE_BODY_TOP,  /* +z (down), -z (up) */
  };
  n += box (R, (float[3]){ 0, 0, 0 }, (float[3]){ 1.0f, 0.65f, 0.125f }, body_c, out + n);
  /* axes as thin bars from the centre: x forward, y right, z down */
  static const guint ax_c[3] = { RS_SCENE_AXIS_X, RS_SCENE_AXIS_Y, RS_SCENE_AXIS_Z };
  static const float len[3] = { 1.7f, 1.3f, 1.0f };
  for (int a = 0; a < 3; a++)
    {
      float c[3] = { 0, 0, 0 }, h[3] = { 0.035f, 0.035f, 0.035f };
      c[a] = len[a] / 2;
      h[a] = len[a] / 2;
      guint col[6];
      for (int k = 0; k < 6; k++)
        col[k] = ax_c[a];
      n += box (R, c, h, col, out + n);
      /* a head at the tip */
      float tip[3] = { 0, 0, 0 }, th[3] = { 0.09f, 0.09f, 0.09f };
      tip[a] = len[a];
      th[a] = 0.12f;
      n += box (R, tip, th, col, out + n);
    }
  g_assert (n <= RS_SCENE_MAX_QUADS);
  return n;
}
