# SPDX-License-Identifier: GPL-3.0-or-later
# rig-sim: the emulated board (simavr + part models). The part models are
# plain C (sim_parts) so tests can drive them without simavr.
sim_parts_sources = files(
  'sim_apc220.c',
  'sim_hcsr04.c',
  'sim_hmc5883l.c',
  'sim_flight.c',
  'sim_i2c.c',
  'sim_ihex.c',
  'sim_mpu6050.c',
  'sim_qmc5883l.c',
  'sim_radio.c',
  'sim_rng.c',
  'sim_world.c',
)
# the flight scenario flies gcs/model's multicopter; vectors and
# quaternions from maths/
sim_parts_lib = static_library('sim_parts', sim_parts_sources,
  dependencies: [proto_dep, common_dep, maths_dep, model_dep, m_dep, sim_scenarios_dep])
sim_parts_dep = declare_dependency(link_with: sim_parts_lib,
  include_directories: include_directories('.'),
  dependencies: [proto_dep, common_dep, maths_dep, model_dep, m_dep, sim_scenarios_dep])

# the firmware rig-sim runs when no --firmware is given
if is_variable('fw_elf')
  rig_sim_default_fw = fw_elf.full_path()
else
  rig_sim_default_fw = meson.project_build_root() / 'firmware-arduino' / 'firmware.elf'
endif

if sim_found
  rig_sim = executable('rig-sim',
    'rig-sim.c', 'rig_opts.c', 'board.c', 'board_report.c', 'hostport.c',
    dependencies: [sim_parts_dep, simavr_dep, elf_dep, m_dep, dependency('threads')],
    c_args: ['-D_GNU_SOURCE', '-DRIG_SIM_DEFAULT_FIRMWARE="' + rig_sim_default_fw + '"',
             '-DRIG_SIM_INSTALLED_FIRMWARE="' + (get_option('prefix') / get_option('datadir') / 'rigscope' / 'firmware.elf') + '"'],
    link_args: ['-lutil'],
    install: true,
  )
  subdir('test-fw')
endif
