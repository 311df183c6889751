# SPDX-License-Identifier: GPL-3.0-or-later
# Checks across the libraries: no exported symbol defined twice, the
# plain-C libraries' names under the rs_ prefix.
symbol_libs = [proto_lib, common_lib, maths_lib, calib_lib, model_lib, airframe_lib, core_pure_lib]
foreach v : ['core_lib', 'field_model_lib', 'sim_parts_lib', 'fw_logic_lib', 'rigscope_ui_lib']
  if is_variable(v)
    symbol_libs += get_variable(v)
  endif
endforeach
test('lib-exported-symbols', find_program('exported-symbols.sh'), args: symbol_libs,
  suite: ['unit'])

# what `meson install` puts in place
install_want = []
if core_found
  install_want += ['bin/rigscope-cli', 'share/rigscope/WMM2025.COF']
endif
if sim_found
  install_want += ['bin/rig-sim', 'share/rigscope/firmware.elf', 'share/rigscope/firmware.hex']
endif
if gui_found
  install_want += ['bin/rigscope', 'share/applications/io.github.rigscope.Rigscope.desktop',
                   'share/metainfo/io.github.rigscope.Rigscope.metainfo.xml',
                   'share/icons/hicolor/scalable/apps/io.github.rigscope.Rigscope.svg',
                   'share/glib-2.0/schemas/io.github.rigscope.Rigscope.gschema.xml']
endif
if install_want.length() > 0
  test('install', find_program('install.sh'),
    args: [find_program('meson').full_path(), meson.project_build_root()] + install_want,
    suite: ['install'], timeout: 120)
endif

# configuring without the optional parts (firmware, GUI, fuzzing)
test('configure-variants', find_program('configure-variants.sh'),
  args: [find_program('meson').full_path(), meson.project_source_root()],
  suite: ['install'], timeout: 120)

# each library's public headers as its meson.build lists them; the rest
# private by name and not included from outside the library
public_header_args = [meson.project_source_root()]
foreach lib : [['_private.h', proto_public_headers], ['_private.h', common_public_headers],
               ['_private.h', maths_public_headers],
               ['_private.h', calib_public_headers], ['_private.h', model_public_headers],
               ['_private.h', airframe_public_headers], ['-private.h', core_public_headers]]
  public_header_args += ['--', lib[0]] + lib[1]
endforeach
test('lib-public-headers', find_program('public-headers.sh'), args: public_header_args,
  suite: ['unit'])
umbrella_deps = [airframe_dep, calib_dep, common_dep, maths_dep, model_dep, proto_dep]
umbrella_args = []
if core_found
  umbrella_deps += core_dep
  umbrella_args += '-DRS_TEST_CORE'
endif
test('lib-umbrellas', executable('test-umbrellas', 'test-umbrellas.c',
  dependencies: umbrella_deps, c_args: umbrella_args), suite: ['unit'])

# the sources as clang-format makes them (.clang-format, gcs/ui/.clang-format)
test('format', find_program('format.sh'), args: [meson.project_source_root()],
  suite: ['format'], timeout: 120)
