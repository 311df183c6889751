# SPDX-License-Identifier: GPL-3.0-or-later
common_tests = {
  'common-error': 'test-error.c',
  'common-csv': 'test-csv.c',
  'common-json': 'test-json.c',
  'common-axes': 'test-axes.c',
  'common-apc220': 'test-apc220.c',
}
common_test_exes = {}
foreach name, src : common_tests
  exe = executable('test-' + name, src, dependencies: common_dep)
  common_test_exes += {name: exe}
  test(name, exe, suite: ['unit', 'common'], timeout: 60)
endforeach

# The same CSV checks under a comma-decimal locale (de_DE), compiled into a
# scratch directory because build machines rarely have it installed.
localedef = find_program('localedef', required: false)
if localedef.found()
  test('common-csv-locale', find_program('sh'),
    args: ['-c', 'd=$(mktemp -d) || exit 1; trap \'rm -rf "$d"\' EXIT; ' +
      '"$1" -i de_DE -f UTF-8 "$d/de_DE.UTF-8" >/dev/null 2>&1 || ' +
      '{ echo "cannot build the de_DE locale: skipped"; exit 77; }; LOCPATH="$d" RS_TEST_NEED_LOCALE=1 "$0"',
      common_test_exes['common-csv'], localedef.full_path()],
    suite: ['common'], timeout: 60)
endif
