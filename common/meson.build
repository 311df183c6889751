# SPDX-License-Identifier: GPL-3.0-or-later
# common: text formats shared by every layer above proto: CSV by header name,
# a small JSON reader and writer, the sensor axis mapping. Plain C11 + libc,
# no I/O of its own (callers hand it bytes and take bytes back).
common_sources = files(
  'rs_apc220.c',
  'rs_axes.c',
  'rs_error.c',
  'rs_csv_read.c',
  'rs_csv_write.c',
  'rs_json_read.c',
  'rs_json_write.c',
  'rs_num.c',
  'rs_strbuf.c',
)
# the public headers, the umbrella first; anything else here is private
# (*_private.h) and stays inside the library (test lib-public-headers)
common_public_headers = files(
  'rs_common.h',
  'rs_apc220.h',
  'rs_axes.h',
  'rs_csv.h',
  'rs_error.h',
  'rs_json.h',
  'rs_num.h',
  'rs_strbuf.h',
)
common_inc = include_directories('.')
common_lib = static_library('rs_common', common_sources,
  c_args: cc.get_supported_arguments(['-Wpedantic', '-Wcast-align', '-Wvla']),
  dependencies: m_dep,
)
common_dep = declare_dependency(link_with: common_lib, include_directories: common_inc,
  dependencies: m_dep)
