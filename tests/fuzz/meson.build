# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harnesses for every input surface, built with clang when it is
# present. The code under test is compiled again by clang with coverage
# and the sanitizers (meson's C compiler may be gcc), one object per
# source; each harness links the objects it needs. The suite runs each
# one briefly (run-fuzz.sh: a bounded number of runs from a fresh seed
# corpus) so it stays fast; RIGSCOPE_FUZZ_RUNS=0 RIGSCOPE_FUZZ_TIME=600
# meson test -C build --suite fuzz runs longer campaigns.
if fuzz_found
  src = meson.project_source_root()
  fuzz_cflags = ['-g', '-O1', '-std=gnu11', '-fsanitize=fuzzer-no-link,address,undefined',
    '-fno-sanitize-recover=all', '-DRIGSCOPE_VERSION="' + rs_version + '"']
  foreach d : ['proto', 'common', 'maths', 'calib', 'gcs/model', 'gcs/airframe', 'gcs/core',
               'tests/proto', 'tests/core', 'tests/common', 'tests/airframe']
    fuzz_cflags += ['-I', src / d]
  endforeach
  fuzz_libs = ['-lm']
  fuzz_groups = {
    'proto': proto_sources,
    'common': common_sources,
    'maths': maths_sources,
    'calib': calib_sources,
    'model': model_sources,
    'airframe': airframe_sources,
    'core_pure': core_pure_sources,
  }
  if core_found
    pkg_config = find_program('pkg-config')
    fuzz_pkgs = ['glib-2.0', 'gio-2.0', 'sqlite3', 'libserialport']
    fuzz_cflags += run_command(pkg_config, '--cflags', fuzz_pkgs, check: true).stdout().strip().split()
    fuzz_libs += run_command(pkg_config, '--libs', fuzz_pkgs, check: true).stdout().strip().split()
    fuzz_libs += ['-lpthread']
    fuzz_groups += {'core': core_sources, 'gen_capture': files('../core/gen-capture.c')}
  endif
  fuzz_objs = {}
  foreach group, sources : fuzz_groups
    objs = []
    foreach s : sources
      objs += custom_target(
        input: s,
        output: '@BASENAME@.fuzz.o',
        depfile: '@BASENAME@.fuzz.d', # headers: a changed struct rebuilds its users
        command: [clang, fuzz_cflags, '-MD', '-MF', '@DEPFILE@', '-c', '@INPUT@', '-o',
          '@OUTPUT@'],
      )
    endforeach
    fuzz_objs += {group: objs}
  endforeach

  # name: [harness, object groups, suite runs, max input length, seeds]
  text_groups = ['common', 'maths', 'calib', 'model', 'airframe']
  fuzz_targets = {
    'decoder': ['fuzz-decoder.c', ['proto'], 300000, 1024, ['seed-decoder']],
    'csv': ['fuzz-csv.c', ['common', 'maths', 'calib', 'model'], 40000, 4096, ['csv', 'motor-log']],
    'json': ['fuzz-json.c', ['common'], 150000, 4096, ['json', 'calib', 'airframe']],
    'calib': ['fuzz-calib.c', ['common', 'maths', 'calib'], 60000, 4096, ['calib']],
    'calib-readings': ['fuzz-calib-readings.c', ['common', 'maths', 'calib'], 3000, 16384,
      ['calib-readings']],
    'airframe': ['fuzz-airframe.c', text_groups, 40000, 4096, ['airframe']],
    'motor-log': ['fuzz-motor-log.c', text_groups, 4000, 16384, ['motor-log']],
  }
  if core_found
    core_groups = ['proto', 'common', 'maths', 'calib', 'model', 'core_pure', 'core']
    fuzz_targets += {
      'import': ['fuzz-import.c', core_groups, 1200, 8192, ['import']],
      'library': ['fuzz-library.c', core_groups + ['gen_capture'], 1000, 512, ['library']],
    }
  endif

  fuzz_seed = executable('fuzz-seed-corpus', 'fuzz-seed-corpus.c',
    dependencies: proto_dep, include_directories: include_directories('../proto'))
  fuzz_seeds = executable('fuzz-seeds', 'fuzz-seeds.c',
    link_with: gen_capture_lib,
    include_directories: include_directories('../common', '../airframe', '../core'),
    dependencies: [proto_dep, airframe_dep, calib_dep, model_dep, m_dep])
  run_fuzz = find_program('run-fuzz.sh')
  foreach name, t : fuzz_targets
    objs = []
    foreach g : t[1]
      objs += fuzz_objs[g]
    endforeach
    exe = custom_target('fuzz-' + name,
      input: [t[0]] + objs,
      output: 'fuzz-' + name,
      depfile: 'fuzz-' + name + '.d',
      command: [clang, fuzz_cflags, '-fsanitize=fuzzer,address,undefined', '-MD', '-MF',
        '@DEPFILE@', '@INPUT@', '-o', '@OUTPUT@', fuzz_libs],
      build_by_default: true,
    )
    seeds = []
    foreach s : t[4]
      seeds += s == 'seed-decoder' ? fuzz_seed.full_path() : fuzz_seeds.full_path() + ' ' + s
    endforeach
    # the inputs of past findings, run every time (regressions/NAME/)
    seeds += 'dir=' + meson.current_source_dir() / 'regressions' / name
    test(name == 'decoder' ? 'proto-fuzz' : 'fuzz-' + name, run_fuzz,
      args: [exe, meson.current_build_dir() / name, t[2].to_string(), t[3].to_string()] + seeds,
      depends: [fuzz_seed, fuzz_seeds],
      suite: name == 'decoder' ? ['proto', 'fuzz'] : ['fuzz'], timeout: 300)
  endforeach

  # run-fuzz.sh must turn a crash into a failure (libFuzzer exits 77: "skipped")
  fuzz_must_fail = custom_target('fuzz-must-fail',
    input: 'fuzz-must-fail.c',
    output: 'fuzz-must-fail',
    command: [clang, '-g', '-fsanitize=fuzzer', '@INPUT@', '-o', '@OUTPUT@'],
    build_by_default: true,
  )
  test('fuzz-crash-fails', find_program('fuzz-must-fail.sh'),
    args: [files('run-fuzz.sh'), fuzz_must_fail, meson.current_build_dir() / 'must-fail'],
    suite: ['fuzz'], timeout: 60)
endif
