# SPDX-License-Identifier: GPL-3.0-or-later
calib_tests = {
  'calib-grid': 'test-calib-grid.c',
  'calib-mag': 'test-calib-mag.c',
  'calib-collect': 'test-calib-collect.c',
  'calib-heading': 'test-calib-heading.c',
  'calib-imu': 'test-calib-imu.c',
  'calib-json': 'test-calib-json.c',
  'calib-input': 'test-calib-input.c',
  'calib-accuracy': 'test-calib-accuracy.c',
  'calib-align': 'test-calib-align.c',
  'calib-earth': 'test-calib-earth.c',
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

calib_gen = executable('calib-gen', 'calib-gen.c', dependencies: [maths_dep, m_dep])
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
  if core_found and is_variable('rig_sim') and is_variable('fw_elf')
    test('calib-location-sim', find_program('sh'),
      args: [files('cli-location-sim.sh'), rigscope_cli, rig_sim,
             meson.current_build_dir() / 'cli-location-scratch'],
      depends: fw_elf, suite: ['calib', 'cli'], timeout: 240)
    test('calib-align-sim', find_program('sh'),
      args: [files('cli-align-sim.sh'), rigscope_cli, rig_sim,
             meson.current_build_dir() / 'cli-align-scratch'],
      depends: fw_elf, suite: ['calib', 'cli'], timeout: 240)
  endif
endif

# the World Magnetic Model against its reference values (the project's own
# copies of the coefficients and the values: no ../shared needed)
test('calib-wmm', executable('test-calib-wmm', 'test-calib-wmm.c', dependencies: calib_dep),
  args: [wmm_cof, files('data/wmm2025_reference_values.csv')], suite: ['unit', 'calib'])
benchmark('calib-wmm-evaluate', executable('bench-wmm', 'bench-wmm.c', dependencies: calib_dep),
  args: [wmm_cof], suite: ['calib'])
if glib_dep.found()
  test('cli-field', find_program('sh'),
    args: [files('cli-field.sh'), rigscope_cli, meson.current_build_dir() / 'cli-field-scratch',
           files('data/wmm2025_reference_values.csv')],
    suite: ['calib', 'cli'])
endif
