# SPDX-License-Identifier: GPL-3.0-or-later
# maths: the one maths kit of the plain-C libraries: 3-vectors, 3x3
# matrices, quaternions (Hamilton, scalar first), small symmetric matrices
# and least squares (rs_maths.h). Plain C11 + libm, no I/O, no globals.
maths_sources = files(
  'rs_linalg.c',
  'rs_lsq.c',
  'rs_mat3.c',
  'rs_quat.c',
  'rs_vec3.c',
)
# the public headers, the umbrella first; anything else here is private
# (*_private.h) and stays inside the library (test lib-public-headers)
maths_public_headers = files(
  'rs_maths.h',
  'rs_angle.h',
  'rs_linalg.h',
  'rs_lsq.h',
  'rs_mat3.h',
  'rs_quat.h',
  'rs_vec3.h',
)
maths_inc = include_directories('.')
maths_lib = static_library('rs_maths', maths_sources,
  # no -Wpedantic: passing double[3][3] to a const double[3][3] parameter is
  # fine in C23 and in GCC and Clang, but pedantic C11 flags it
  c_args: cc.get_supported_arguments(['-Wcast-align', '-Wvla']),
  dependencies: m_dep,
)
maths_dep = declare_dependency(link_with: maths_lib, include_directories: maths_inc,
  dependencies: m_dep)
