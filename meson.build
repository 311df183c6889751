# SPDX-License-Identifier: GPL-3.0-or-later
project('rigscope', 'c',
  version: '0.1.0',
  license: 'GPL-3.0-or-later',
  meson_version: '>= 1.0',
  default_options: [
    'c_std=gnu11',
    'warning_level=2',
    'buildtype=debugoptimized',
  ],
)

cc = meson.get_compiler('c')

# The classes of warning that are bugs, not style: always errors.
add_project_arguments(cc.get_supported_arguments([
  '-Werror=implicit-function-declaration',
  '-Werror=implicit-int',
  '-Werror=return-type',
  '-Werror=incompatible-pointer-types',
  '-Werror=int-conversion',
  '-Werror=pointer-arith',
  '-Werror=init-self',
  '-Werror=format=2',
  '-Werror=missing-prototypes',
  '-Werror=strict-prototypes',
  '-Werror=shadow',
  '-Werror=vla',
  '-Werror=array-bounds',
  '-Werror=write-strings',
  '-Werror=uninitialized',
  '-Werror=maybe-uninitialized',
  '-Wno-missing-field-initializers',
  '-Wno-unused-parameter',
]), language: 'c')

m_dep = cc.find_library('m', required: false)
rs_version = meson.project_version()

# Optional parts: each is built when its dependencies are present.
avr_gcc = find_program('avr-gcc', required: get_option('firmware'))
avr_objcopy = find_program('avr-objcopy', required: get_option('firmware'))
avr_size = find_program('avr-size', required: get_option('firmware'))
fw_found = avr_gcc.found() and avr_objcopy.found() and avr_size.found()

simavr_dep = dependency('simavr', required: get_option('firmware'))
elf_dep = cc.find_library('elf', required: get_option('firmware'))
sim_found = simavr_dep.found() and elf_dep.found() and fw_found

glib_dep = dependency('glib-2.0', version: '>= 2.74', required: false)
gio_dep = dependency('gio-2.0', version: '>= 2.74', required: false)
sqlite_dep = dependency('sqlite3', version: '>= 3.37', required: false)
serialport_dep = dependency('libserialport', required: false)
core_found = glib_dep.found() and gio_dep.found() and sqlite_dep.found() and serialport_dep.found()

gtk_dep = dependency('gtk4', version: '>= 4.8', required: get_option('gui'))
epoxy_dep = dependency('epoxy', required: get_option('gui'))
gui_found = gtk_dep.found() and epoxy_dep.found() and core_found

clang = find_program('clang', required: get_option('fuzz'))
fuzz_found = clang.found()

shared_data = get_option('shared_data')
if shared_data == ''
  shared_data = meson.project_source_root() / '..' / 'shared'
endif

# the emulated rig's scenario list (a header alone): rig-sim's, and what
# rigscope checks --scenario against
sim_scenarios_dep = declare_dependency(
  include_directories: include_directories('firmware-arduino/sim/scenarios'))

subdir('proto')
subdir('common')
subdir('maths')
subdir('calib')
subdir('gcs')
subdir('firmware-arduino')
# rig-sim, after the firmware it runs (firmware-arduino/meson.build may
# include it itself)
if not is_variable('sim_parts_dep')
  subdir('firmware-arduino/sim')
endif
subdir('tests')

summary({
  'firmware (avr-gcc)': fw_found,
  'emulated board (simavr)': sim_found,
  'GUI (GTK 4)': gui_found,
  'ground station core (GLib, SQLite, libserialport)': core_found,
  'fuzzer (clang libFuzzer)': fuzz_found,
}, section: 'Parts')
