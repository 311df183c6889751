# SPDX-License-Identifier: GPL-3.0-or-later
# Core tests. Plain-C ones (no GLib) are in the unit suite too.
core_unit_tests = {
  'core-convert': 'test-convert.c',
  'core-ingest': 'test-ingest.c',
}
foreach name, src : core_unit_tests
  exe = executable('test-' + name, src, dependencies: core_pure_dep)
  test(name, exe, suite: ['unit', 'core'], timeout: 60)
endforeach

if core_found
  core_glib_tests = {
    'core-store': 'test-store.c',
    'core-replay': 'test-replay.c',
  }
  foreach name, src : core_glib_tests
    exe = executable('test-' + name, src, dependencies: core_dep)
    test(name, exe, suite: ['core'], timeout: 120,
      env: ['G_DEBUG=gc-friendly', 'MALLOC_CHECK_=2'])
  endforeach
endif

if core_found
  fake_rig = executable('fake-rig', 'fake-rig.c', dependencies: [glib_dep, proto_dep, m_dep])
endif
