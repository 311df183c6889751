# SPDX-License-Identifier: GPL-3.0-or-later
# calib: magnetometer, accelerometer and gyro calibration with quality gates,
# tilt-compensated heading, and their JSON form. Plain C11 + libm, pure
# functions (no I/O, no globals); uses common/ for JSON and axis mapping,
# maths/ for the vectors, matrices and fits' linear algebra.
calib_sources = files(
  'rs_accel.c',
  'rs_calib.c',
  'rs_calib_input.c',
  'rs_calib_json.c',
  'rs_gyro.c',
  'rs_heading.c',
  'rs_mag_collect.c',
  'rs_mag_align.c',
  'rs_mag_fit.c',
  'rs_mag_quality.c',
  'rs_sphere_grid.c',
  'rs_still.c',
  'rs_wmm.c',
)
# the public headers, the umbrella first; anything else here is private
# (*_private.h) and stays inside the library (test lib-public-headers)
calib_public_headers = files(
  'rs_calibration.h',
  'rs_accel.h',
  'rs_calib.h',
  'rs_calib_input.h',
  'rs_calib_json.h',
  'rs_gyro.h',
  'rs_heading.h',
  'rs_mag.h',
  'rs_mag_align.h',
  'rs_sphere_grid.h',
  'rs_still.h',
  'rs_wmm.h',
)
calib_inc = include_directories('.')
calib_lib = static_library('rs_calib', calib_sources,
  # no -Wpedantic: passing double[3][3] to a const double[3][3] parameter is
  # fine in C23 and in GCC and Clang, but pedantic C11 flags it
  c_args: cc.get_supported_arguments(['-Wcast-align', '-Wvla']),
  dependencies: [common_dep, maths_dep, m_dep],
)
calib_dep = declare_dependency(link_with: calib_lib, include_directories: calib_inc,
  dependencies: [common_dep, maths_dep, m_dep])

# the World Magnetic Model's coefficients (public domain, data/README.md),
# read at run time from share/rigscope (or the source tree, uninstalled)
wmm_cof = files('data/WMM2025.COF')
install_data(wmm_cof, install_dir: get_option('datadir') / 'rigscope')
wmm_source_path = meson.current_source_dir() / 'data' / 'WMM2025.COF'
wmm_installed_path = get_option('prefix') / get_option('datadir') / 'rigscope' / 'WMM2025.COF'
