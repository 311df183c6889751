# SPDX-License-Identifier: GPL-3.0-or-later
# The emulated board: its part models (pure C, unit), then rig-sim running
# the probe firmware and the rig firmware (suite sim).
sim_unit_tests = {
  'sim-mpu6050': 'test-sim-mpu6050.c',
  'sim-mag': 'test-sim-mag.c',
  'sim-world': 'test-sim-world.c',
  'sim-radio': 'test-sim-radio.c',
}
foreach name, src : sim_unit_tests
  exe = executable('test-' + name, src, dependencies: sim_parts_dep)
  test(name, exe, suite: ['unit', 'sim'], timeout: 60)
endforeach

# rig-sim running the probe firmware: each part through simavr
if sim_found
  test_sim_probe = executable('test-sim-probe', 'test-sim-probe.c', dependencies: sim_parts_dep)
  foreach c : ['mpu', 'mag-gy87', 'mag-direct', 'mag-qmc', 'mag-none', 'range', 'clone', 'timer-flags',
               'hang-hold', 'hang-silent', 'hang-timed', 'unplug', 'unplug-every']
    test('sim-probe-' + c, test_sim_probe, args: [rig_sim, probe_elf, c],
      suite: ['sim'], timeout: 60, depends: [rig_sim, probe_elf])
  endforeach
endif

# rig-sim refuses bad input with a message and the documented status
if sim_found
  test('sim-cli-errors', find_program('sh'), args: ['-c',
    '"$0" --speed fast 2>&1 | grep -q "expected a number" && { "$0" --speed fast 2>/dev/null; [ $? -eq 2 ]; } && ' +
    '{ "$0" --firmware /nonexistent/fw.elf 2>&1 | grep -q "no firmware at"; } && ' +
    '{ "$0" --firmware /nonexistent/fw.elf 2>/dev/null; [ $? -eq 1 ]; } && ' +
    '{ "$0" --bogus 2>&1 | grep -q "unknown option"; } && ' +
    '{ "$0" --dropout-every 5 2>&1 | grep -q "go together"; } && ' +
    '"$0" --help | grep -q -- "--scenario"', rig_sim],
    suite: ['sim'])
endif

# rig-sim running the rig firmware (built with rig-sim: sim_found needs avr-gcc)
if sim_found
  if is_variable('fw_elf')
    sim_fw_path = fw_elf.full_path()
    sim_fw_deps = [rig_sim, fw_elf]
  else
    sim_fw_path = rig_sim_default_fw
    sim_fw_deps = [rig_sim]
  endif
  test('sim-parent-exit', find_program('sh'), args: [files('test-parent-exit.sh'), rig_sim, sim_fw_path],
    suite: ['sim'], timeout: 60, depends: sim_fw_deps)
  test_sim_fw = executable('test-sim-fw', 'test-sim-fw.c',
    dependencies: [sim_parts_dep, common_dep])
  foreach c : ['boot', 'values', 'yaw-sweep', 'flight', 'mag-none', 'mag-direct', 'mag-qmc',
               'range-none', 'range-far', 'hang-timed', 'hang-recover',
               'first-mag-sample', 'hang-flag']
    test('sim-fw-' + c, test_sim_fw, args: [rig_sim, sim_fw_path, c],
      suite: ['sim'], timeout: 90, depends: sim_fw_deps)
  endforeach
  test_sim_link = executable('test-sim-link', 'test-sim-link.c',
    dependencies: [sim_parts_dep, common_dep])
  foreach c : ['rates', 'link-errors', 'link-overflow', 'pty', 'nine-axis']
    test('sim-link-' + c, test_sim_link, args: [rig_sim, sim_fw_path, c],
      suite: ['sim'], timeout: 90, depends: sim_fw_deps)
  endforeach
  # a rig that sends protocol version 1 refuses version 2's rates; its
  # captures import and replay, and the same frames in version 2 import to
  # the same session
  if is_variable('fw_v1_elf') and core_found
    proto_tool = executable('proto-tool', 'proto-tool.c', dependencies: proto_dep)
    test('sim-proto-versions', find_program('sh'),
      args: [files('proto-versions.sh'), rig_sim, fw_v1_elf, fw_elf, rigscope_cli, proto_tool],
      suite: ['sim', 'cli'], timeout: 120, depends: [rig_sim, fw_v1_elf, fw_elf])
  endif
  if is_variable('fw_v1_elf')
    test('sim-link-nine-axis-v1', test_sim_link, args: [rig_sim, fw_v1_elf.full_path(), 'nine-axis-v1'],
      suite: ['sim'], timeout: 90, depends: [rig_sim, fw_v1_elf])
  endif
endif

# the APC-220's configuration through rigscope-cli radio, against rig-sim's
# emulated module (real time: about 20 s)
if sim_found and core_found and is_variable('rigscope_cli')
  test('radio-config', find_program('sh'),
    args: [files('radio-config.sh'), rig_sim, rigscope_cli],
    depends: sim_fw_deps + [rigscope_cli],
    suite: ['sim', 'cli'], timeout: 120)
endif

# flashing end to end: rigscope-cli flash through avrdude and Optiboot in
# rig-sim (real time: about a minute)
if sim_found and core_found and is_variable('rigscope_cli') and is_variable('fw_hex')
  test('flash-optiboot', find_program('sh'),
    args: [files('flash-optiboot.sh'), rig_sim, rigscope_cli, fw_hex,
      files('../../firmware-arduino/sim/build-optiboot.sh')],
    depends: [rig_sim, rigscope_cli, fw_hex],
    suite: ['sim', 'cli'], timeout: 240)
endif
