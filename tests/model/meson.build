# SPDX-License-Identifier: GPL-3.0-or-later
model_tests = {
  'model-quat': 'test-model-quat.c',
  'model-lesson': 'test-model-lesson.c',
  'model-dynamics': 'test-model-dynamics.c',
}
foreach name, src : model_tests
  exe = executable('test-' + name, src, dependencies: model_dep)
  test(name, exe, suite: ['unit', 'model'], timeout: 120)
endforeach
