# SPDX-License-Identifier: GPL-3.0-or-later
# The rig firmware for the Arduino Uno (ATmega328P, 16 MHz), built with
# avr-gcc through custom targets, with the proto sources compiled in (the
# same files as proto's AVR objects, with the firmware's flags: the size
# flags below save ~1 KB of flash, which the 16 KB budget needs). The
# pure-logic files are also built for the host (fw_logic_dep) so that
# tests/firmware can test them.
fw_logic_sources = files(
  'batch.c',
  'cmd.c',
  'imu_block.c',
  'sched.c',
  'sensor_math.c',
  'textbuf.c',
  'txlink.c',
)
fw_avr_sources = files(
  'clock.c',
  'mag.c',
  'mpu6050.c',
  'rig_main.c',
  'sonar.c',
  'twi.c',
  'uart.c',
)
fw_inc = include_directories('.')

fw_logic_lib = static_library('fw_logic', fw_logic_sources,
  include_directories: fw_inc,
  dependencies: proto_dep,
)
fw_logic_dep = declare_dependency(link_with: fw_logic_lib,
  include_directories: fw_inc, dependencies: proto_dep)

fw_baud = get_option('rig_baud')
fw_version = meson.project_version().split('.')

if fw_found
  fw_cflags = ['-mmcu=atmega328p', '-DF_CPU=16000000UL',
    '-DRS_FW_MAJOR=' + fw_version[0], '-DRS_FW_MINOR=' + fw_version[1],
    '-DRS_FW_PATCH=' + fw_version[2],
    '-Os', '-std=gnu11', '-Wall', '-Wextra', '-Werror', '-Wshadow',
    '-Wstrict-prototypes', '-Wmissing-prototypes', '-Wno-unused-parameter',
    '-ffunction-sections', '-fdata-sections', '-mcall-prologues', '-mstrict-X',
    '-fshort-enums', '-fno-move-loop-invariants',
    '-I', meson.current_source_dir(), '-I', meson.project_source_root() / 'proto']
  fw_ldflags = ['-mmcu=atmega328p', '-Wl,--gc-sections', '-Wl,--relax']

  # simavr reads the MCU and clock from an .mmcu section (not flashed)
  simavr_avr_dep = dependency('simavr-avr', required: false)
  if simavr_avr_dep.found()
    fw_cflags += ['-DRS_SIMAVR_SECTION', '-I',
      simavr_avr_dep.get_variable(pkgconfig: 'includedir') / 'simavr' / 'avr']
    fw_ldflags += ['-Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000']
  endif

  # -flto: the proto library's encoders inline into their only callers
  # (about 1.4 KB less, what version 2's encoder needs)
  fw_cflags += ['-flto']
  fw_ldflags += ['-flto', '-Os', '-mcall-prologues']

  # the firmware as configured (rig_proto, rig_baud); one that sends
  # version 1 for the tests that need an old rig's frames; and a version 1
  # rig at 19200 baud, built for the benchmark that compares the versions'
  # data at rates version 1 cannot send at 9600 [proto, baud, by default]
  fw_variants = {
    'firmware': [get_option('rig_proto'), fw_baud, true],
    'firmware-v1': ['1', fw_baud, true],
    'firmware-v1-19200': ['1', '19200', false],
  }
  fw_elfs = {}
  foreach fw_name, fw_var : fw_variants
    fw_proto = fw_var[0]
    fw_objs = []
    foreach src : fw_logic_sources + fw_avr_sources + proto_sources
      fw_objs += custom_target(
        input: src,
        output: '@BASENAME@.' + fw_name + '.o',
        depfile: '@BASENAME@.' + fw_name + '.d',
        command: [avr_gcc, fw_cflags, '-DRS_FW_PROTO=' + fw_proto, '-DRS_BAUD=' + fw_var[1] + 'UL',
          '-MD', '-MF', '@DEPFILE@', '-c', '@INPUT@', '-o', '@OUTPUT@'],
      )
    endforeach
    fw_elfs += {fw_name: custom_target(fw_name + '.elf',
      input: fw_objs,
      output: fw_name + '.elf',
      command: [avr_gcc, fw_ldflags, '-o', '@OUTPUT@', '@INPUT@'],
      build_by_default: fw_var[2],
      # an installed rig-sim (and rigscope --sim) runs the configured one
      install: fw_name == 'firmware',
      install_dir: get_option('datadir') / 'rigscope',
    )}
  endforeach
  fw_elf = fw_elfs['firmware']
  fw_v1_elf = fw_elfs['firmware-v1']
  fw_v1_fast_elf = fw_elfs['firmware-v1-19200']
  firmware_elf = fw_elf # the name rig-sim (sim/meson.build) looks for
  fw_hex = custom_target('firmware.hex',
    input: fw_elf,
    output: 'firmware.hex',
    command: [avr_objcopy, '-O', 'ihex', '-j', '.text', '-j', '.data', '@INPUT@', '@OUTPUT@'],
    build_by_default: true,
    install: true,
    install_dir: get_option('datadir') / 'rigscope',
  )
  fw_size_script = files('fw-size.py')
  # printed on every build that relinks; also written to firmware-size.txt
  custom_target('firmware-size',
    input: fw_elf,
    output: 'firmware-size.txt',
    command: [find_program('python3'), fw_size_script, avr_size, '@INPUT@', '@OUTPUT@'],
    build_by_default: true,
    console: true,
  )
endif
