/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bytes in, timed frames out (see rs-ingest.h). */
#include "rs-ingest.h"

#include <string.h>

void rs_ingest_init(rs_ingest *in) {
  memset(in, 0, sizeof *in);
  rs_decoder_init(&in->dec, in->buf, (uint16_t)sizeof in->buf);
  rs_clock_init(&in->clock);
}

void rs_ingest_new_link(rs_ingest *in) {
  /* the old link's partial frame is gone; the new one is judged alone */
  in->dec.len = 0;
  in->dec.overflow = 0;
}

static int msg_rig_time(const rs_msg *m, uint32_t *t_us) {
  switch (m->type) {
  case RS_MSG_IMU: *t_us = m->u.imu.t_us; return 1;
  case RS_MSG_MAG: *t_us = m->u.mag.t_us; return 1;
  case RS_MSG_RANGE: *t_us = m->u.range.t_us; return 1;
  default: return 0; /* STATUS, TEXT, ACK: no rig time of their own */
  }
}

void rs_ingest_feed(rs_ingest *in, const uint8_t *data, size_t len, int64_t host_us, rs_frame_fn fn,
                    void *user_data) {
  while (len > 0) {
    rs_msg m;
    int got = 0;
    size_t used = rs_decoder_feed(&in->dec, data, len, &m, &got);
    data += used;
    len -= used;
    if (!got)
      continue;
    int restart = in->have_frame && in->dec.c.restarts != in->last_restarts;
    in->last_restarts = in->dec.c.restarts;
    in->have_frame = 1;
    if (restart)
      in->clock_restart = 1;
    /* without a host clock (an imported capture), time follows the rig and
     * a restart continues from the newest time seen */
    int64_t hint = host_us >= 0 ? host_us : rs_clock_now(&in->clock, 0);
    uint32_t raw;
    int64_t t;
    if (msg_rig_time(&m, &raw)) {
      t = rs_clock_map(&in->clock, raw, hint, in->clock_restart);
      in->clock_restart = 0;
    } else
      t = rs_clock_now(&in->clock, hint);
    rs_frame_event f = {
        .msg = &m,
        .t_us = t,
        .host_us = host_us >= 0 ? host_us : t,
        .restart = restart,
    };
    if (fn)
      fn(user_data, &f);
  }
}
