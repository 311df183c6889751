# SPDX-License-Identifier: GPL-3.0-or-later
calib_tests = {
  'calib-linalg': 'test-calib-linalg.c',
  'calib-grid': 'test-calib-grid.c',
  'calib-mag': 'test-calib-mag.c',
  'calib-collect': 'test-calib-collect.c',
  'calib-heading': 'test-calib-heading.c',
  'calib-imu': 'test-calib-imu.c',
  'calib-json': 'test-calib-json.c',
  'calib-accuracy': 'test-calib-accuracy.c',
}
foreach name, src : calib_tests
  exe = executable('test-' + name, src, dependencies: calib_dep)
  test(name, exe, suite: ['unit', 'calib'], timeout: 120)
endforeach

# the real MPU6050 + HMC5883L recordings (skipped when shared_data is absent)
test('calib-real', executable('test-calib-real', 'test-calib-real.c', dependencies: calib_dep),
  args: [shared_data / 'data'], suite: ['calib'], timeout: 120)

bench_calib = executable('bench-calib', 'bench-calib.c', dependencies: calib_dep)
benchmark('calib-ellipsoid-fit', bench_calib, suite: ['calib'], timeout: 120)

calib_gen = executable('calib-gen', 'calib-gen.c', dependencies: m_dep)
if glib_dep.found()
  cli_calib_args = [files('cli-calib.sh'), rigscope_cli, calib_gen,
    meson.current_build_dir() / 'cli-scratch', shared_data / 'data']
  cli_calib_depends = []
  if core_found
    cli_calib_args += fake_rig
    if is_variable('rig_sim') and is_variable('fw_elf')
      cli_calib_args += rig_sim
      cli_calib_depends += fw_elf
    endif
  endif
  test('calib-cli', find_program('sh'), args: cli_calib_args, depends: cli_calib_depends,
    suite: ['calib', 'cli'], timeout: 180)
endif
