# SPDX-License-Identifier: GPL-3.0-or-later
# Checks across the libraries: no exported symbol defined twice, the
# plain-C libraries' names under the rs_ prefix.
symbol_libs = [proto_lib, common_lib, calib_lib, model_lib, airframe_lib, core_pure_lib]
foreach v : ['core_lib', 'sim_parts_lib', 'fw_logic_lib', 'rigscope_ui_lib']
  if is_variable(v)
    symbol_libs += get_variable(v)
  endif
endforeach
test('lib-exported-symbols', find_program('exported-symbols.sh'), args: symbol_libs,
  suite: ['unit'])
