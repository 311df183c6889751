# SPDX-License-Identifier: GPL-3.0-or-later
# Core tests. Plain-C ones (no GLib) are in the unit suite too.
gen_capture_lib = static_library('gen_capture', 'gen-capture.c', dependencies: [proto_dep, m_dep])
gen_capture = executable('gen-capture', 'gen-capture-tool.c', link_with: gen_capture_lib)

core_unit_tests = {
  'core-convert': 'test-convert.c',
  'core-ingest': 'test-ingest.c',
  'core-port-role': 'test-port-role.c',
}
foreach name, src : core_unit_tests
  exe = executable('test-' + name, src, dependencies: core_pure_dep)
  test(name, exe, suite: ['unit', 'core'], timeout: 60)
endforeach

if core_found
  core_glib_tests = {
    'core-debug': 'test-debug.c',
    'core-store': 'test-store.c',
    'core-store-location': 'test-store-location.c',
    'core-replay': 'test-replay.c',
    'core-export': 'test-export.c',
    'core-serial': 'test-serial.c',
    'core-flash-explain': 'test-flash-explain.c',
    'core-link-silence': 'test-link-silence.c',
    'core-restarts': 'test-restarts.c',
    'core-hostile-library': 'test-hostile-library.c',
  }
  foreach name, src : core_glib_tests
    exe = executable('test-' + name, src, dependencies: core_dep, link_with: gen_capture_lib)
    test(name, exe, suite: ['core'], timeout: 120,
      env: ['G_DEBUG=gc-friendly', 'MALLOC_CHECK_=2'])
  endforeach
endif


if core_found
  fake_rig = executable('fake-rig', 'fake-rig.c', dependencies: [glib_dep, proto_dep, m_dep])
  test_e2e = executable('test-core-e2e', 'test-e2e.c',
    link_with: gen_capture_lib,
    dependencies: [glib_dep, gio_dep, sqlite_dep, common_dep, proto_dep, m_dep])
  e2e_env = ['RS_CLI=' + rigscope_cli.full_path(), 'RS_FAKE_RIG=' + fake_rig.full_path()]
  e2e_deps = [rigscope_cli, fake_rig]
  # the emulated board's cases skip when meson does not build rig-sim and
  # the firmware (RS_RIG_SIM unset), and fail when it does and they are
  # not there
  if is_variable('rig_sim') and is_variable('fw_elf')
    e2e_env += ['RS_RIG_SIM=' + rig_sim.full_path(), 'RS_RIG_SIM_FIRMWARE=' + fw_elf.full_path()]
    e2e_deps += [rig_sim, fw_elf]
  endif
  test('core-e2e', test_e2e, suite: ['core'], timeout: 300, is_parallel: false,
    env: e2e_env, depends: e2e_deps)
endif

if core_found
  bench_core = executable('bench-core', 'bench-core.c', link_with: gen_capture_lib,
    dependencies: [core_dep, m_dep])
  benchmark('core-import-seek', bench_core, suite: ['core'], timeout: 600)
  bench_record_io = executable('bench-record-io', 'bench-record-io.c',
    dependencies: [core_dep])
  benchmark('core-record-io', bench_record_io, suite: ['core'], timeout: 120,
    env: e2e_env, depends: e2e_deps)
endif
