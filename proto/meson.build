# SPDX-License-Identifier: GPL-3.0-or-later
# proto: the frame format shared by the firmware and the ground station.
# C99, no heap, no stdio, no floating point; built for the host and, with
# avr-gcc, for the ATmega328P (the firmware links the same sources).
proto_sources = files(
  'rs_budget.c',
  'rs_cobs.c',
  'rs_codes.c',
  'rs_decoder.c',
  'rs_frame.c',
  'rs_msg.c',
  'rs_msg_v2.c',
)
# the public header (one: it is the umbrella); anything else here is
# private (*_private.h) and stays inside the library (test lib-public-headers)
proto_public_headers = files('rs_proto.h')
proto_inc = include_directories('.')
proto_warnings = cc.get_supported_arguments(['-Wpedantic', '-Wconversion', '-Wsign-conversion', '-Wcast-align', '-Werror'])

proto_lib = static_library('rs_proto', proto_sources,
  override_options: ['c_std=c99'],
  c_args: proto_warnings,
)
proto_dep = declare_dependency(link_with: proto_lib, include_directories: proto_inc)

# The same sources for the rig's MCU, warning-free (the firmware build uses
# its own flags; this proves the library alone builds for AVR).
avr_proto_cflags = ['-mmcu=atmega328p', '-std=c99', '-Os', '-Wall', '-Wextra',
  '-Wpedantic', '-Wconversion', '-Werror', '-ffunction-sections', '-fdata-sections']
proto_avr_objs = []
if fw_found
  foreach src : proto_sources
    proto_avr_objs += custom_target(
      input: src,
      output: '@BASENAME@.avr.o',
      command: [avr_gcc, avr_proto_cflags, '-I', meson.current_source_dir(), '-c', '@INPUT@', '-o', '@OUTPUT@'],
      build_by_default: true,
    )
  endforeach
  # the build fails on any warning; this checks the objects are AVR code
  test('proto-avr-build', find_program('sh'),
    args: ['-c', 'for o in "$@"; do avr-objdump -f "$o" | grep -q "architecture: avr:5" || { echo "$o is not ATmega328P code"; exit 1; }; done', 'sh', proto_avr_objs],
    suite: ['proto'])
endif
