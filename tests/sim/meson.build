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
  foreach c : ['mpu', 'mag-gy87', 'mag-direct', 'mag-qmc', 'mag-none', 'range', 'clone',
               'hang-hold', 'hang-silent', 'hang-timed', 'unplug']
    test('sim-probe-' + c, test_sim_probe, args: [rig_sim, probe_elf, c],
      suite: ['sim'], timeout: 60, depends: [rig_sim, probe_elf])
  endforeach
endif
