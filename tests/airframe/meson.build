# SPDX-License-Identifier: GPL-3.0-or-later
airframe_test_inc = include_directories('../common')
airframe_tests = {
  'airframe-lsq': 'test-af-lsq.c',
  'airframe-fit': 'test-af-fit.c',
  'airframe-reject': 'test-af-reject.c',
  'airframe-inertia': 'test-af-inertia.c',
  'airframe-io': 'test-af-io.c',
}
foreach name, src : airframe_tests
  exe = executable('test-' + name, src, dependencies: airframe_dep,
    include_directories: airframe_test_inc)
  test(name, exe, suite: ['unit', 'airframe'], timeout: 60)
endforeach
