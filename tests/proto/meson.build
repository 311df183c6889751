# SPDX-License-Identifier: GPL-3.0-or-later
proto_tests = {
  'proto-codes': 'test-proto-codes.c',
  'proto-roundtrip': 'test-proto-roundtrip.c',
  'proto-corruption': 'test-proto-corruption.c',
  'proto-v2': 'test-proto-v2.c',
}
foreach name, src : proto_tests
  exe = executable('test-' + name, src, dependencies: proto_dep)
  test(name, exe, suite: ['unit', 'proto'], timeout: 300)
endforeach

# the test vectors of docs/protocol.md, read from the document
test('proto-spec', executable('test-proto-spec', 'test-proto-spec.c', dependencies: proto_dep),
  args: [files('../../docs/protocol.md')], suite: ['unit', 'proto'])

# --budget's air-rate table uses rig-sim's model of the APC-220
bench_proto = executable('bench-proto', 'bench-proto.c', dependencies: [proto_dep, sim_parts_dep])
benchmark('proto-decoder', bench_proto, suite: ['proto'], timeout: 120)
