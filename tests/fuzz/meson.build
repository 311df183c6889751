# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harness for the decoder, built with clang when it is present;
# the suite runs it briefly from a generated seed corpus.
if fuzz_found
  fuzz_decoder = custom_target('fuzz-decoder',
    input: ['fuzz-decoder.c', proto_sources],
    output: 'fuzz-decoder',
    command: [clang, '-g', '-O1', '-fsanitize=fuzzer,address,undefined',
      '-fno-sanitize-recover=all',
      '-I', meson.project_source_root() / 'proto',
      '-I', meson.project_source_root() / 'tests' / 'proto',
      '@INPUT@', '-o', '@OUTPUT@'],
    build_by_default: true,
  )
  fuzz_seed = executable('fuzz-seed-corpus', 'fuzz-seed-corpus.c',
    include_directories: include_directories('../proto'),
    dependencies: proto_dep)
  test('proto-fuzz', find_program('run-fuzz.sh'),
    args: [fuzz_decoder, fuzz_seed, meson.current_build_dir() / 'corpus'],
    suite: ['proto', 'fuzz'], timeout: 300)
endif
