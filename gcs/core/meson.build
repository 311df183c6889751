# SPDX-License-Identifier: GPL-3.0-or-later
# gcs/core: the ground-station core. Two libraries:
#  - rs_core_pure: samples, raw -> SI conversion, ingest (plain C, no GLib);
#  - rs_core: GLib/GIO, SQLite, libserialport: the sample-source interface,
#    the link, the store, replay. README.md documents both.
# the public headers, the umbrella first (rs_core_pure's, rs_field_model's
# and rs_core's); anything else here is private (*-private.h) and stays
# inside the library (test lib-public-headers)
core_public_headers = files(
  'rs-core.h',
  'rs-convert.h',
  'rs-ingest.h',
  'rs-port-role.h',
  'rs-sample.h',
  'rs-debug.h',
  'rs-export.h',
  'rs-field-model.h',
  'rs-flash.h',
  'rs-link.h',
  'rs-radio.h',
  'rs-recorder.h',
  'rs-replay.h',
  'rs-serial.h',
  'rs-session-input.h',
  'rs-source.h',
  'rs-store.h',
)
core_inc = include_directories('.')

core_pure_sources = files('rs-sample.c', 'rs-convert.c', 'rs-ingest.c', 'rs-port-role.c')
core_pure_lib = static_library('rs_core_pure', core_pure_sources,
  dependencies: [proto_dep, common_dep, maths_dep, m_dep],
)
core_pure_dep = declare_dependency(link_with: core_pure_lib,
  include_directories: core_inc, dependencies: [proto_dep, common_dep, maths_dep, m_dep])

# the World Magnetic Model's file and the user's location (GLib only: the
# CLI has it without the rest of the core)
if glib_dep.found()
  field_model_lib = static_library('rs_field_model', files('rs-field-model.c'),
    dependencies: [calib_dep, glib_dep],
    c_args: ['-DRS_WMM_SOURCE_FILE="' + wmm_source_path + '"',
             '-DRS_WMM_INSTALLED_FILE="' + wmm_installed_path + '"'],
  )
  field_model_dep = declare_dependency(link_with: field_model_lib,
    include_directories: core_inc, dependencies: [calib_dep, glib_dep])
endif

if core_found
  core_sources = files(
    'rs-debug.c',
    'rs-export.c',
    'rs-export-async.c',
    'rs-flash.c',
    'rs-journal.c',
    'rs-link.c',
    'rs-radio.c',
    'rs-recorder.c',
    'rs-replay.c',
    'rs-serial.c',
    'rs-session-input.c',
    'rs-source.c',
    'rs-store-db.c',
    'rs-store-location.c',
    'rs-store-read.c',
    'rs-store-write.c',
    'rs-store.c',
  )
  core_lib = static_library('rs_core', core_sources,
    dependencies: [core_pure_dep, model_dep, glib_dep, gio_dep, sqlite_dep, serialport_dep],
    c_args: ['-DRIGSCOPE_VERSION="' + rs_version + '"',
      # the firmware rs_flash_default_hex() offers: the build tree's, else the installed
      '-DRS_FIRMWARE_BUILD_HEX="' + meson.project_build_root() / 'firmware-arduino' / 'firmware.hex' + '"',
      '-DRS_FIRMWARE_INSTALLED_HEX="' + get_option('prefix') / get_option('datadir') / 'rigscope' / 'firmware.hex' + '"'],
  )
  core_dep = declare_dependency(link_with: core_lib,
    dependencies: [core_pure_dep, model_dep, glib_dep, gio_dep, sqlite_dep, serialport_dep,
                   dependency('threads')])
endif
