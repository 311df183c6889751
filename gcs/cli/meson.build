# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope-cli: one file per subcommand; add yours to cli_sources and its
# entry to the table in main.c.
cli_sources = files('main.c', 'cli-util.c', 'cli-output.c', 'cli-checks.c',
  'cli-text.c')
cli_deps = [glib_dep, proto_dep]
cli_sources += files('cmd-fit.c', 'cmd-airframe.c')
cli_deps += airframe_dep
cli_sources += files('cmd-model.c')
cli_deps += model_dep
cli_args = []
# calibrate, heading (calib/'s fits and heading; the sensor CSV input they share)
cli_sources += files('cmd-calibrate.c', 'cmd-heading.c', 'calib-input.c')
cli_deps += calib_dep
# field (the World Magnetic Model; the core's loader of its file)
if glib_dep.found()
  cli_sources += files('cmd-field.c', 'cli-location.c')
  cli_deps += field_model_dep
endif

# gcs/core's subcommands
if core_found
  cli_sources += files('cli-store.c', 'cmd-delete.c', 'cmd-export.c', 'cmd-flash.c', 'cmd-import.c',
    'cmd-info.c', 'cmd-ports.c', 'cmd-radio.c', 'cmd-record.c', 'cmd-replay.c', 'cmd-sessions.c')
  cli_deps += core_dep
  cli_args += '-DRS_HAVE_CORE'
endif

if glib_dep.found()
  rigscope_cli = executable('rigscope-cli', cli_sources,
    dependencies: cli_deps,
    c_args: ['-DRIGSCOPE_VERSION="' + rs_version + '"'] + cli_args,
    install: true,
  )
  test('cli-usage', find_program('sh'),
    args: ['-c', '"$0" version | grep -q "protocol v2 (reads v1 to v2)" && ! "$0" nosuchcommand 2>/dev/null; [ $? -eq 0 ] && { "$0" nosuchcommand 2>/dev/null; [ $? -eq 2 ]; }', rigscope_cli],
    suite: ['cli'])
endif
