/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The calibration wizard's 3D view: magnetometer samples as a point cloud
 * around a sphere whose regions light up as they are covered, turned by
 * dragging. Which regions exist and which are covered comes from calib's
 * coverage tracker; this only draws them.
 */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define RS_TYPE_POINT_CLOUD (rs_point_cloud_get_type ())
G_DECLARE_FINAL_TYPE (RsPointCloud, rs_point_cloud, RS, POINT_CLOUD, GtkWidget)

GtkWidget *rs_point_cloud_new (void);
void rs_point_cloud_clear (RsPointCloud *self);
/* A sample in any consistent unit (µT); drawn relative to the sphere. */
void rs_point_cloud_add (RsPointCloud *self, const double p[3]);
/* The sphere the samples should lie on (centre and radius in the points'
 * unit); radius <= 0 hides it. */
void rs_point_cloud_set_sphere (RsPointCloud *self, const double centre[3], double radius);
/* Coverage regions: n unit vectors (region centres, body frame) and
 * whether each is covered. Copied. */
void rs_point_cloud_set_coverage (RsPointCloud *self, guint n, const double (*centres)[3],
                                  const gboolean *covered);

G_END_DECLS
