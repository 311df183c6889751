/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A capture's frames re-encoded in another protocol version, for tests:
 * every message the decoder accepts is written again, in order, with its
 * seq. Exit 1 when a message does not come back exactly from the new
 * frame (version 2 coarsens only beyond its caps, which a rig at rest or
 * in ordinary motion never reaches).
 *   proto-transcode IN OUT VERSION
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_proto.h"

static int same(const rs_msg *a, const rs_msg *b) {
  uint8_t fa[RS_FRAME_MAX], fb[RS_FRAME_MAX];
  size_t na = rs_encode(a, fa, sizeof fa), nb = rs_encode(b, fb, sizeof fb);
  return na && na == nb && !memcmp(fa, fb, na);
}

int main(int argc, char **argv) {
  if (argc != 4 || (strcmp(argv[3], "1") && strcmp(argv[3], "2"))) {
    fprintf(stderr, "usage: proto-transcode IN OUT 1|2\n");
    return 2;
  }
  uint8_t version = (uint8_t)atoi(argv[3]);
  FILE *in = fopen(argv[1], "rb"), *out = fopen(argv[2], "wb");
  if (!in || !out) {
    fprintf(stderr, "proto-transcode: cannot open %s\n", in ? argv[2] : argv[1]);
    return 1;
  }
  static uint8_t dbuf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, dbuf, sizeof dbuf);
  uint8_t chunk[4096];
  size_t got_n, frames = 0, bytes_in = 0, bytes_out = 0, inexact = 0;
  while ((got_n = fread(chunk, 1, sizeof chunk, in)) > 0) {
    bytes_in += got_n;
    for (size_t at = 0; at < got_n;) {
      rs_msg m, back;
      int got;
      at += rs_decoder_feed(&d, chunk + at, got_n - at, &m, &got);
      if (!got)
        continue;
      uint8_t f[RS_FRAME_MAX];
      size_t n = rs_encode_v(&m, version, f, sizeof f);
      if (!n || rs_frame_decode(f, n - 1, &back) != RS_FRAME_OK) {
        fprintf(stderr, "proto-transcode: frame %zu does not encode in version %u\n", frames, version);
        return 1;
      }
      inexact += !same(&m, &back);
      if (fwrite(f, 1, n, out) != n) {
        fprintf(stderr, "proto-transcode: cannot write %s\n", argv[2]);
        return 1;
      }
      bytes_out += n;
      frames++;
    }
  }
  fclose(in);
  if (fclose(out)) {
    fprintf(stderr, "proto-transcode: cannot write %s\n", argv[2]);
    return 1;
  }
  printf("%zu frames, %zu bytes in, %zu bytes out in version %u, %zu not exact\n", frames, bytes_in,
         bytes_out, version, inexact);
  return inexact ? 1 : 0;
}
