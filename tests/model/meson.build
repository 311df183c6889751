# SPDX-License-Identifier: GPL-3.0-or-later
model_tests = {
  'model-lesson': 'test-model-lesson.c',
  'model-dynamics': 'test-model-dynamics.c',
  'model-estimators': 'test-model-estimators.c',
  'model-io': 'test-model-io.c',
  'model-recovery': 'test-model-recovery.c',
}
foreach name, src : model_tests
  exe = executable('test-' + name, src, dependencies: model_dep)
  test(name, exe, suite: ['unit', 'model'], timeout: 120)
endforeach

# the BROAD benchmark trials in the shared data (skipped without them)
zlib_dep = dependency('zlib')
broad_exe = executable('test-model-broad', 'test-model-broad.c',
  dependencies: [model_dep, zlib_dep])
test('model-broad', broad_exe, args: [shared_data / 'data' / 'broad'], suite: ['model'],
  timeout: 300)
# the twelve-trial table (ours causal and offline beside VQF's), with the
# estimators' CPU time per hour of 100 Hz data
benchmark('model-broad-table', broad_exe, args: ['--table', shared_data / 'data' / 'broad'],
  suite: ['model'], timeout: 300)

# accuracy against truth on emulated motions (rig-sim's world model for the
# tumble, the multicopter model for the flight)
emulated_exe = executable('test-model-emulated', 'test-model-emulated.c',
  dependencies: [model_dep, sim_parts_dep])
test('model-emulated', emulated_exe, suite: ['model'], timeout: 300)

bench_model = executable('bench-model', 'bench-model.c', dependencies: model_dep)
benchmark('model-estimators', bench_model, suite: ['model'], timeout: 120)

if glib_dep.found()
  test('model-cli', find_program('sh'), args: [files('cli-model.sh'), rigscope_cli],
    suite: ['model', 'cli'], timeout: 120)
endif

# the whole chain on the emulated board (needs rig-sim and the core)
if sim_found and core_found and glib_dep.found()
  test('model-rig-sim', find_program('sh'),
    args: [files('e2e-rig-sim.sh'), rig_sim, rigscope_cli],
    suite: ['model', 'sim'], timeout: 300, is_parallel: false)
  # the same chain with the rig sending version 1 and version 2 (and
  # version 2 at its nine-axis rates): the figures, version 2 no worse
  if is_variable('fw_v1_elf') and is_variable('proto_tool')
    benchmark('model-proto-versions', find_program('sh'),
      args: [files('proto-versions-accuracy.sh'), rig_sim, rigscope_cli, fw_v1_elf, fw_elf, proto_tool,
        fw_v1_fast_elf],
      suite: ['model', 'sim'], timeout: 1200, depends: [fw_v1_fast_elf])
  endif
endif
