# SPDX-License-Identifier: GPL-3.0-or-later
maths_tests = {
  'maths-quat': 'test-maths-quat.c',
  'maths-linalg': 'test-maths-linalg.c',
  'maths-lsq': 'test-maths-lsq.c',
}
foreach name, src : maths_tests
  exe = executable('test-' + name, src, dependencies: maths_dep)
  test(name, exe, suite: ['unit', 'maths'], timeout: 60)
endforeach
