# SPDX-License-Identifier: GPL-3.0-or-later
# probe.elf: a small test firmware that exposes the bus and pins over the
# UART, so the emulated parts can be tested before (and apart from) the
# rig firmware.
avr_mcu_cflags = run_command('pkg-config', '--cflags', 'simavr-avr', check: true).stdout().strip().split()
probe_cflags = ['-mmcu=atmega328p', '-DF_CPU=16000000UL', '-Os', '-std=gnu99',
  '-Wall', '-Wextra', '-Werror'] + avr_mcu_cflags
probe_elf = custom_target('probe.elf',
  input: 'probe.c',
  output: 'probe.elf',
  command: [avr_gcc, probe_cflags, '-Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000',
    '@INPUT@', '-o', '@OUTPUT@'],
  build_by_default: true,
)
