# SPDX-License-Identifier: GPL-3.0-or-later
airframe_test_inc = include_directories('../common')
airframe_tests = {
  'airframe-fit': 'test-af-fit.c',
  'airframe-reject': 'test-af-reject.c',
  'airframe-inertia': 'test-af-inertia.c',
  'airframe-io': 'test-af-io.c',
  'airframe-airframe': 'test-af-airframe.c',
}
foreach name, src : airframe_tests
  exe = executable('test-' + name, src, dependencies: airframe_dep,
    include_directories: airframe_test_inc)
  test(name, exe, suite: ['unit', 'airframe'], timeout: 60)
endforeach

# simulated motor-test logs and a parts file for the CLI tests (and for
# reproducing the recovered-vs-true table by hand: docs/airframe.md)
af_testdata = executable('af-testdata', 'af-testdata.c', dependencies: airframe_dep,
  include_directories: airframe_test_inc)

if glib_dep.found()
  test('airframe-cli', find_program('sh'),
    args: [files('cli-airframe.sh'), rigscope_cli, af_testdata],
    suite: ['airframe', 'cli'], timeout: 60)
endif
