# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope: the GTK 4 application. Widgets and pages go into a static
# library that the application and the tests in tests/ui link.
if gui_found
  ui_app_id = 'io.github.rigscope.Rigscope'
  # GTK 4.8 is Debian 12's: fail the build on anything newer
  ui_c_args = [
    '-DGDK_VERSION_MIN_REQUIRED=GDK_VERSION_4_8',
    '-DGDK_VERSION_MAX_ALLOWED=GDK_VERSION_4_8',
    '-DGLIB_VERSION_MIN_REQUIRED=GLIB_VERSION_2_74',
    '-DGLIB_VERSION_MAX_ALLOWED=GLIB_VERSION_2_74',
    '-DRS_APP_ID="' + ui_app_id + '"',
    '-DRIGSCOPE_VERSION="' + rs_version + '"',
  ]

  subdir('data')

  ui_widget_sources = files(
    'rs-attitude-feed.c',
    'rs-theme.c',
    'pages/rs-chart-toolbar.c',
    'pages/rs-live-page.c',
    'widgets/rs-attitude-scene.c',
    'widgets/rs-attitude-view.c',
    'widgets/rs-banner.c',
    'widgets/rs-compass.c',
    'widgets/rs-health-indicator.c',
    
    'widgets/rs-point-cloud.c',
    'widgets/rs-projection-plot.c',
    'widgets/rs-range-readout.c',
    'widgets/rs-render.c',
    'widgets/rs-chart-series.c',
    'widgets/rs-strip-chart.c',
    'widgets/rs-telemetry-view.c',
    'widgets/rs-time-axis.c',
    'widgets/rs-trace.c',
  )

  ui_deps = [gtk_dep, epoxy_dep, m_dep, core_dep, model_dep]
  ui_inc = include_directories('.', 'widgets', 'pages')

  rigscope_ui_lib = static_library('rigscope-ui',
    ui_widget_sources, ui_resources,
    c_args: ui_c_args,
    include_directories: ui_inc,
    dependencies: ui_deps,
  )
  rigscope_ui_dep = declare_dependency(
    link_with: rigscope_ui_lib,
    include_directories: ui_inc,
    dependencies: ui_deps,
    sources: ui_resources[1],
    compile_args: ui_c_args,
  )
endif
