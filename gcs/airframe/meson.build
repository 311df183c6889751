# SPDX-License-Identifier: GPL-3.0-or-later
# airframe: propulsion parameters fitted from motor-test logs and the
# inertia of a multicopter from its measured parts (seed 003), written as
# the airframe file the model flies (docs/airframe.md). Plain C11 + libm,
# no GLib, no I/O: text in, text out; the least squares from maths/.
airframe_sources = files(
  'rs_af_airframe.c',
  'rs_af_csv.c',
  'rs_af_fit_steady.c',
  'rs_af_fit_step.c',
  'rs_af_fits.c',
  'rs_af_inertia.c',
  'rs_af_motor.c',
  'rs_af_parts.c',
)
# the public headers, the umbrella first; anything else here is private
# (*_private.h: rs_af_private.h) and stays inside the library (test
# lib-public-headers)
airframe_public_headers = files(
  'rs_af.h',
  'rs_af_airframe.h',
  'rs_af_inertia.h',
  'rs_af_io.h',
  'rs_af_motor.h',
)
airframe_inc = include_directories('.')
airframe_lib = static_library('rs_airframe_tools', airframe_sources,
  c_args: cc.get_supported_arguments(['-Wpedantic', '-Wcast-align', '-Wvla']),
  dependencies: [common_dep, maths_dep, model_dep, m_dep],
)
airframe_dep = declare_dependency(link_with: airframe_lib, include_directories: airframe_inc,
  dependencies: [common_dep, maths_dep, model_dep, m_dep])
