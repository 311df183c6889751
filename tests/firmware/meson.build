# SPDX-License-Identifier: GPL-3.0-or-later
# The firmware's pure logic on the host, and its size budget.
fw_tests = {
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
