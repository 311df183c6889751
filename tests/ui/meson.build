# SPDX-License-Identifier: GPL-3.0-or-later
# The GUI's tests. Pure data structures run in the unit suite (also under
# the sanitizers); widget and page tests need GTK and run under Xvfb.
if glib_dep.found()
  test('ui-chart-series',
    executable('test-ui-chart-series', 'test-chart-series.c',
      meson.project_source_root() / 'gcs/ui/widgets/rs-chart-series.c',
      include_directories: include_directories('../../gcs/ui/widgets'),
      dependencies: [glib_dep, m_dep]),
    suite: ['unit', 'ui'])
endif
if gio_dep.found() and is_variable('model_dep')
  test('ui-model-charts',
    executable('test-ui-model-charts', 'test-model-charts.c',
      meson.project_source_root() / 'gcs/ui/pages/rs-model-charts.c',
      meson.project_source_root() / 'gcs/ui/widgets/rs-chart-series.c',
      include_directories: include_directories('../../gcs/ui/widgets', '../../gcs/ui/pages'),
      dependencies: [glib_dep, gio_dep, model_dep, m_dep]),
    suite: ['unit', 'ui'])
endif

# The widgets and the pages reach nothing above them (the application's
# theme, window or controller): no #include "../..." in either folder
test('ui-widgets-below', find_program('sh'), args: ['-c',
  'cd "$0" && ! grep -rn "#include \"\\.\\./" widgets pages',
  meson.project_source_root() / 'gcs/ui'], suite: ['ui'])

if gui_found
  xvfb_run = find_program('xvfb-run', required: false)
  ui_test_env = environment({
    'GTK_A11Y': 'none',
    'GDK_BACKEND': 'x11',
    'LIBGL_ALWAYS_SOFTWARE': '1',
    'NO_AT_BRIDGE': '1',
    'GSETTINGS_BACKEND': 'memory',
    'GSETTINGS_SCHEMA_DIR': ui_schema_dir,
    'RS_TEST_SCREENSHOTS': meson.current_build_dir() / 'screenshots',
  })
  if is_variable('fake_rig')
    ui_test_env.set('RS_FAKE_RIG', fake_rig.full_path())
  endif
  if is_variable('rigscope_cli')
    ui_test_env.set('RS_CLI', rigscope_cli.full_path())
  endif
  # the emulated rig and the firmware it runs, for the tests that need them
  # (defined only when rig-sim is built: they fail, not skip, without them)
  if is_variable('rig_sim')
    ui_test_env.set('RS_RIG_SIM', rig_sim.full_path())
    ui_test_env.set('RS_RIG_SIM_FIRMWARE', rig_sim_default_fw)
    ui_sim_deps = [rig_sim]
    if is_variable('fw_elf')
      ui_sim_deps += fw_elf
    endif
  endif
  ui_test_env_no_gl = ui_test_env
  ui_test_env_no_gl.set('GDK_DEBUG', 'gl-disable')
  ui_test_util = static_library('ui-test-util', 'ui-test-util.c', 'ui-fixture.c',
    dependencies: rigscope_ui_dep)
  # suite ui-sanitize: the page and widget tests quick enough to run again
  # in the ASan/UBSan tree (./dev test); the window's and the emulated
  # rig's are too slow there
  ui_tests = {
    'ui-strip-chart': ['test-strip-chart.c', ['ui', 'ui-sanitize']],
    'ui-live-page': ['test-live-page.c', ['ui', 'ui-sanitize']],
    'ui-pages': ['test-pages.c', ['ui', 'ui-sanitize']],
    'ui-window': ['test-window.c', ['ui']],
  }
  if xvfb_run.found()
    foreach name, t : ui_tests
      exe = executable('test-' + name, t[0],
        link_with: ui_test_util, dependencies: rigscope_ui_dep)
      test(name, xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24', exe],
        env: ui_test_env, suite: t[1], timeout: 120)
    endforeach
    # the pointer moved by the X server (Xlib's warp): real motion events
    x11_dep = dependency('x11', required: false)
    if x11_dep.found()
      test('ui-chart-hover', xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24',
          executable('test-ui-chart-hover', 'test-chart-hover.c',
            link_with: ui_test_util, dependencies: [rigscope_ui_dep, x11_dep])],
        env: ui_test_env, suite: ['ui', 'ui-sanitize'], timeout: 60)
    endif
    if is_variable('rig_sim')
      test('ui-sim-calibrate', xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24',
          executable('test-ui-sim-calibrate', 'test-sim-calib.c',
            link_with: ui_test_util, dependencies: rigscope_ui_dep)],
        env: ui_test_env, suite: ['ui'], timeout: 180, depends: ui_sim_deps)
      test('ui-compass-motion', xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24',
          executable('test-ui-compass-motion', 'test-compass-motion.c',
            link_with: ui_test_util, dependencies: rigscope_ui_dep),
          rig_sim, rigscope_cli],
        env: ui_test_env, suite: ['ui'], timeout: 180, depends: ui_sim_deps)
      test('ui-radio-dialog', xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24',
          executable('test-ui-radio-dialog', 'test-radio-dialog.c',
            link_with: ui_test_util, dependencies: rigscope_ui_dep), rig_sim],
        env: ui_test_env, suite: ['ui'], timeout: 120, depends: ui_sim_deps)
      if is_variable('fw_hex')
        test('ui-flash-dialog', xvfb_run,
          args: ['-a', '-s', '-screen 0 1600x1200x24',
            executable('test-ui-flash-dialog', 'test-flash-dialog.c',
              link_with: ui_test_util, dependencies: rigscope_ui_dep), rig_sim, fw_hex,
            files('../../firmware-arduino/sim/build-optiboot.sh')],
          env: ui_test_env, suite: ['ui'], timeout: 180, depends: ui_sim_deps + [fw_hex])
      endif
      test('ui-options', xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24', files('test-options.sh'), rigscope_gui,
          rigscope_cli, rig_sim],
        env: ui_test_env, suite: ['ui'], timeout: 120, depends: ui_sim_deps)
      test('ui-sim-signals', xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24', files('test-sim-signals.sh'), rigscope_gui],
        env: ui_test_env, suite: ['ui'], timeout: 120, depends: ui_sim_deps)
      test('ui-sim', xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24', files('test-sim.sh'), rigscope_gui,
          meson.current_build_dir() / 'screenshots'],
        env: ui_test_env, suite: ['ui'], timeout: 120,
        depends: ui_sim_deps)
    endif
    ui_test_env_af = ui_test_env
    ui_test_env_af.set('RS_AF_TESTDATA', af_testdata.full_path())
    test('ui-airframe-page', xvfb_run,
      args: ['-a', '-s', '-screen 0 1600x1200x24',
        executable('test-ui-airframe-page', 'test-airframe-page.c',
          link_with: ui_test_util, dependencies: rigscope_ui_dep)],
      env: ui_test_env_af, suite: ['ui', 'ui-sanitize'], timeout: 120, depends: [af_testdata])
    # the same pages without GL: the cairo fallbacks
    test('ui-live-page-no-gl', xvfb_run,
      args: ['-a', '-s', '-screen 0 1600x1200x24',
        executable('test-ui-live-page-no-gl', 'test-live-page.c',
          link_with: ui_test_util, dependencies: rigscope_ui_dep)],
      env: ui_test_env_no_gl, suite: ['ui', 'ui-sanitize'], timeout: 120)
    bench_chart = executable('bench-ui-chart', 'bench-chart.c',
      link_with: ui_test_util, dependencies: rigscope_ui_dep)
    benchmark('ui-chart-frame-time', xvfb_run,
      args: ['-a', '-s', '-screen 0 1600x1200x24', bench_chart],
      env: ui_test_env, timeout: 300)
    ui_test_env_cairo = ui_test_env
    ui_test_env_cairo.set('GSK_RENDERER', 'cairo')
    benchmark('ui-chart-frame-time-cairo', xvfb_run,
      args: ['-a', '-s', '-screen 0 1600x1200x24', bench_chart],
      env: ui_test_env_cairo, timeout: 300)
    if is_variable('rig_sim')
      benchmark('ui-idle-cpu', xvfb_run,
        args: ['-a', '-s', '-screen 0 1600x1200x24',
          executable('bench-ui-idle-cpu', 'bench-idle-cpu.c',
            link_with: ui_test_util, dependencies: rigscope_ui_dep)],
        env: ui_test_env, timeout: 180, depends: ui_sim_deps)
    endif
    # a day-long session: generated, imported, opened, dragged, exported
    benchmark('ui-day-session', xvfb_run,
      args: ['-a', '-s', '-screen 0 1600x1200x24',
        executable('bench-ui-day', 'bench-day.c',
          link_with: ui_test_util, dependencies: rigscope_ui_dep),
        gen_capture, rigscope_cli],
      env: ui_test_env, timeout: 900)
    benchmark('ui-live-cpu', xvfb_run,
      args: ['-a', '-s', '-screen 0 1600x1200x24', files('bench-live-cpu.sh'), rigscope_gui],
      env: ui_test_env, timeout: 120)
  else
    message('xvfb-run not found: the GUI tests are skipped (install xvfb and xauth)')
  endif
endif
