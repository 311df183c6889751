# SPDX-License-Identifier: GPL-3.0-or-later
# The firmware's pure logic on the host, and its size budget.
fw_tests = {
  'fw-imu-block': 'test-fw-imu-block.c',
  'fw-txlink': 'test-fw-txlink.c',
  'fw-cmd': 'test-fw-cmd.c',
  'fw-sensors': 'test-fw-sensors.c',
}
foreach name, src : fw_tests
  exe = executable('test-' + name, src, dependencies: fw_logic_dep)
  test(name, exe, suite: ['unit', 'firmware'], timeout: 60)
endforeach

if fw_found
  # the budget of issue 3: flash <= 16 KB, static RAM <= 1 KB
  test('firmware-size', find_program('python3'),
    args: [fw_size_script, avr_size.full_path(), fw_elf, '--check', '16384', '1024'],
    suite: ['firmware'], timeout: 30)
endif

# the Arduino IDE's build of the sketch folder with arduino-builder, its
# sizes beside meson's and its hex in rig-sim against meson's ELF
if fw_found and is_variable('rig_sim')
  fw_same_frames = executable('fw-same-frames', 'fw-same-frames.c',
    include_directories: include_directories('../sim'),
    dependencies: [proto_dep, common_dep])
  test('firmware-arduino-builder', find_program('sh'),
    args: [files('arduino-builder.sh'), meson.project_source_root(), avr_size.full_path(),
      find_program('python3').full_path(), fw_elf, rig_sim, fw_same_frames],
    depends: [fw_elf, rig_sim, fw_same_frames],
    suite: ['firmware'], timeout: 180)
endif
