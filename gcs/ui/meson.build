# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope: the GTK 4 application. Widgets and pages go into a static
# library that the application and the tests in tests/ui link.
if gui_found
  ui_app_id = 'io.github.rigscope.Rigscope'

  subdir('data')

  # GTK 4.8 is Debian 12's: fail the build on anything newer
  ui_c_args = [
    '-DGDK_VERSION_MIN_REQUIRED=GDK_VERSION_4_8',
    '-DGDK_VERSION_MAX_ALLOWED=GDK_VERSION_4_8',
    '-DGLIB_VERSION_MIN_REQUIRED=GLIB_VERSION_2_74',
    '-DGLIB_VERSION_MAX_ALLOWED=GLIB_VERSION_2_74',
    '-DRS_APP_ID="' + ui_app_id + '"',
    '-DRIGSCOPE_VERSION="' + rs_version + '"',
    # uninstalled runs find the schema and the helper programs here
    '-DRS_SCHEMA_BUILD_DIR="' + ui_schema_dir + '"',
    '-DRS_BUILD_ROOT="' + meson.project_build_root() + '"',
  ]

  ui_sources = files(
    'pages/rs-airframe-page.c',
    'pages/rs-calib-gates.c',
    'pages/rs-calib-page.c',
    'pages/rs-chart-toolbar.c',
    'pages/rs-fit-card.c',
    'pages/rs-live-page.c',
    'pages/rs-model-charts.c',
    'pages/rs-model-page.c',
    'pages/rs-replay-page.c',
    'pages/rs-session-list.c',
    'rs-application.c',
    'rs-calibration-set.c',
    'rs-flash-dialog.c',
    'rs-helpers.c',
    'rs-live-controller.c',
    'rs-preferences.c',
    'rs-radio-dialog.c',
    'rs-theme.c',
    'rs-window-link.c',
    'rs-window-rig.c',
    'rs-window.c',
    'widgets/rs-attitude-feed.c',
    'widgets/rs-attitude-scene.c',
    'widgets/rs-attitude-view.c',
    'widgets/rs-banner.c',
    'widgets/rs-chart-plot.c',
    'widgets/rs-chart-series.c',
    'widgets/rs-compass.c',
    'widgets/rs-fit-plot.c',
    'widgets/rs-health-indicator.c',
    'widgets/rs-point-cloud.c',
    'widgets/rs-projection-plot.c',
    'widgets/rs-range-readout.c',
    'widgets/rs-palette.c',
    'widgets/rs-render.c',
    'widgets/rs-strip-chart.c',
    'widgets/rs-strip-chart-draw.c',
    'widgets/rs-strip-chart-input.c',
    'widgets/rs-telemetry-view.c',
    'widgets/rs-time-axis.c',
    'widgets/rs-trace.c',
  )

  ui_deps = [gtk_dep, epoxy_dep, m_dep, core_dep, model_dep, calib_dep, common_dep, airframe_dep,
    field_model_dep, sim_scenarios_dep]
  ui_inc = include_directories('.', 'widgets', 'pages')

  rigscope_ui_lib = static_library('rigscope-ui',
    ui_sources, ui_resources[1],
    c_args: ui_c_args,
    include_directories: ui_inc,
    dependencies: ui_deps,
  )
  rigscope_ui_dep = declare_dependency(
    link_with: rigscope_ui_lib,
    include_directories: ui_inc,
    dependencies: ui_deps,
    # the resources go into each program: from a static library the linker
    # would drop them (nothing calls into them; a constructor registers them)
    sources: ui_resources,
    compile_args: ui_c_args,
  )

  rigscope_gui = executable('rigscope', 'main.c',
    dependencies: rigscope_ui_dep,
    install: true,
  )
endif
