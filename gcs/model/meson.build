# SPDX-License-Identifier: GPL-3.0-or-later
# gcs/model: the seeds' multicopter model, the attitude estimators and the
# comparison of recorded data against them. Plain C11 and libm, no GLib,
# no I/O; vectors and quaternions from maths/.
model_sources = files(
  'rs_airframe.c',
  'rs_airframe_json.c',
  'rs_multicopter.c',
  'rs_controller.c',
  'rs_flight.c',
  'rs_estimator.c',
  'rs_est_classic.c',
  'rs_est_robust.c',
  'rs_est_offline.c',
  'rs_compare.c',
  'rs_synth.c',
  'rs_model_io.c',
  'rs_model_run.c',
)
# the public headers, the umbrella first; anything else here is private
# (*_private.h) and stays inside the library (test lib-public-headers)
model_public_headers = files(
  'rs_model.h',
  'rs_airframe.h',
  'rs_compare.h',
  'rs_controller.h',
  'rs_estimator.h',
  'rs_flight.h',
  'rs_model_io.h',
  'rs_model_run.h',
  'rs_multicopter.h',
  'rs_synth.h',
)
model_inc = include_directories('.')
model_lib = static_library('rs_model', model_sources,
  dependencies: [calib_dep, common_dep, maths_dep, m_dep],
)
model_dep = declare_dependency(link_with: model_lib, include_directories: model_inc,
  dependencies: [calib_dep, common_dep, maths_dep, m_dep])
