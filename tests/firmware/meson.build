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

if fw_found
  # the Arduino IDE's build of the same sources (sketch folder + src/proto)
  test('firmware-arduino-layout', find_program('sh'),
    args: [files('arduino-layout.sh'), avr_gcc.full_path(), avr_size.full_path(),
      find_program('python3').full_path(), meson.project_source_root()],
    suite: ['firmware'], timeout: 120)
endif
