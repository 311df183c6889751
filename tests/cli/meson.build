# SPDX-License-Identifier: GPL-3.0-or-later
# rigscope-cli against hostile outputs, options and inputs (issue 13): each
# script takes the CLI, the generators and, with the core, a capture writer.
if glib_dep.found()
  cli_test_args = [rigscope_cli, calib_gen, af_testdata]
  if core_found
    cli_test_args += executable('cli-capture', 'cli-capture.c', link_with: gen_capture_lib)
  endif
  cli_tests = {
    'cli-outputs': 'cli-outputs.sh',
    'cli-options': 'cli-options.sh',
    'cli-messages': 'cli-messages.sh',
  }
  foreach name, script : cli_tests
    test(name, find_program('sh'), args: [files(script)] + cli_test_args,
      suite: ['cli'], timeout: 120)
  endforeach
endif
