/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Message payloads: serialising rs_msg to a frame body and back. */
#include <string.h>

#include "rs_wire_private.h"

#define I24_MIN (-8388608L)
#define I24_MAX 8388607L

static size_t imu_len(const rs_imu *m) {
  if (m->count < 1 || m->count > RS_IMU_BLOCKS_MAX || m->n == 0 || m->accel_fs > 3 ||
      m->gyro_fs > 3 || m->dlpf > 7 || m->held > 1)
    return 0;
  for (uint8_t b = 0; b < m->count; b++)
    for (uint8_t a = 0; a < 3; a++)
      if (m->block[b].gyr_sum[a] < I24_MIN || m->block[b].gyr_sum[a] > I24_MAX)
        return 0;
  return RS_IMU_HEAD_LEN + (size_t)m->count * RS_IMU_BLOCK_LEN;
}

static size_t mag_len(const rs_mag *m) {
  if (m->count < 1 || m->count > RS_MAG_SAMPLES_MAX || m->gain > 7 || m->rate > 7 ||
      m->overflow > 1 || m->chip > 1 || (m->chip == RS_MAG_CHIP_QMC5883L && m->gain > 1))
    return 0;
  return RS_MAG_HEAD_LEN + (size_t)m->count * RS_MAG_SAMPLE_LEN;
}

static size_t range_len(const rs_range *m) {
  if (m->count < 1 || m->count > RS_RANGE_SAMPLES_MAX)
    return 0;
  return RS_RANGE_HEAD_LEN + (size_t)m->count * RS_RANGE_SAMPLE_LEN;
}

static size_t cmd_len(uint8_t cmd) {
  switch (cmd) {
  case RS_CMD_PING: return 5;
  case RS_CMD_SET_RATES: return 1 + sizeof(rs_wire_rates);
  case RS_CMD_RESET_COUNTERS:
  case RS_CMD_IDENTIFY: return 1;
  default: return 0;
  }
}

size_t rs_payload_len(const rs_msg *msg) {
  switch (msg->type) {
  case RS_MSG_IMU: return imu_len(&msg->u.imu);
  case RS_MSG_MAG: return mag_len(&msg->u.mag);
  case RS_MSG_RANGE: return range_len(&msg->u.range);
  case RS_MSG_STATUS: return RS_STATUS_LEN;
  case RS_MSG_TEXT:
    return (msg->u.text.len >= 1 && msg->u.text.len <= RS_TEXT_MAX &&
            msg->u.text.level <= RS_TEXT_ERROR)
               ? 1u + msg->u.text.len
               : 0;
#ifndef RS_PROTO_TX_NO_CMD
  case RS_MSG_CMD: return cmd_len(msg->u.cmd.cmd);
#endif
  case RS_MSG_ACK: return RS_ACK_LEN;
  default: return 0;
  }
}

/* for CMD, and STATUS off the AVR (put_status copies the rates there) */
#ifndef RS_PROTO_TX_NO_CMD
static void put_rates(rs_wire_rates *w, const rs_rates *r) {
  w->imu_n = r->imu_n;
  w->imu_k = r->imu_k;
  w->mag_period_ms = r->mag_period_ms;
  w->mag_k = r->mag_k;
  w->range_period_ms = r->range_period_ms;
  w->range_k = r->range_k;
  w->status_period_ds = r->status_period_ds;
}
#endif

static void get_rates(rs_rates *r, const rs_wire_rates *w) {
  r->imu_n = w->imu_n;
  r->imu_k = w->imu_k;
  r->mag_period_ms = w->mag_period_ms;
  r->mag_k = w->mag_k;
  r->range_period_ms = w->range_period_ms;
  r->range_k = w->range_k;
  r->status_period_ds = w->status_period_ds;
}

/* the head and the first count blocks */
static void put_imu(uint8_t *p, const rs_imu *m, uint8_t count) {
  rs_wire_imu_head *h = (rs_wire_imu_head *)p;
  rs_put32(h->t_us, m->t_us);
  rs_put16(h->period_us, m->period_us);
  h->n = m->n;
  h->cfg = (uint8_t)(m->accel_fs | (m->gyro_fs << 2) | (m->dlpf << 4) | (m->held << 7));
  rs_wire_imu_block *b = (rs_wire_imu_block *)(p + RS_IMU_HEAD_LEN);
  for (uint8_t i = 0; i < count; i++)
    for (uint8_t a = 0; a < 3; a++) {
      rs_put16(b[i].acc[a], (uint16_t)m->block[i].acc[a]);
      rs_put24(b[i].gyr_sum[a], m->block[i].gyr_sum[a]);
    }
}

static void put_mag(uint8_t *p, const rs_mag *m, uint8_t count) {
  rs_wire_mag_head *h = (rs_wire_mag_head *)p;
  rs_put32(h->t_us, m->t_us);
  h->period_ms = m->period_ms;
  h->cfg = (uint8_t)(m->gain | (m->rate << 3) | (m->overflow << 6) | (m->chip << 7));
  rs_wire_mag_sample *s = (rs_wire_mag_sample *)(p + RS_MAG_HEAD_LEN);
  for (uint8_t i = 0; i < count; i++)
    for (uint8_t a = 0; a < 3; a++)
      rs_put16(s[i].xyz[a], (uint16_t)m->xyz[i][a]);
}

static void put_range(uint8_t *p, const rs_range *m) {
  rs_wire_range_head *h = (rs_wire_range_head *)p;
  rs_put32(h->t_us, m->t_us);
  h->period_ms = m->period_ms;
  rs_put16(h->temp_cC, (uint16_t)m->temp_cC);
  h->flags = m->flags;
  for (uint8_t i = 0; i < m->count; i++)
    rs_put16(p + RS_RANGE_HEAD_LEN + 2u * i, m->echo_us[i]);
}

#if defined(__AVR__)
/* On the AVR (little-endian, byte-aligned) rs_status is laid out as the
 * wire's STATUS but for the two packed config bytes: two copies instead of
 * a store per field (about 350 B of the rig's flash). The asserts pin every
 * field of the two runs to its wire offset. */
#define ST_RUN1(f) (offsetof(rs_status, f) == offsetof(rs_wire_status, f))
#define ST_RUN2(f)                                                                                 \
  (offsetof(rs_status, f) - offsetof(rs_status, imu_period_us) ==                                  \
   offsetof(rs_wire_status, f) - offsetof(rs_wire_status, imu_period_us))
RS_STATIC_ASSERT(ST_RUN1(uptime_ms) && ST_RUN1(frames_sent) && offsetof(rs_status, fw_major) == 8 &&
                     offsetof(rs_status, fw_minor) == 9 && offsetof(rs_status, fw_patch) == 10 &&
                     ST_RUN1(sensors) && ST_RUN1(mpu_whoami) && ST_RUN1(mag_id) &&
                     offsetof(rs_status, accel_fs) == offsetof(rs_wire_status, imu_cfg),
                 avr_status_run1);
RS_STATIC_ASSERT(ST_RUN2(rates) && ST_RUN2(tx_dropped) && ST_RUN2(twi_errors) &&
                     ST_RUN2(twi_recoveries) && ST_RUN2(imu_held) && ST_RUN2(mag_overflows) &&
                     ST_RUN2(range_timeouts) && ST_RUN2(rx_frames) && ST_RUN2(rx_bad) &&
                     ST_RUN2(cpu_load_pm) && ST_RUN2(reset_cause) && ST_RUN2(mpu_temp_cC) &&
                     ST_RUN2(max_loop_us) && ST_RUN2(ring_peak) && sizeof(rs_rates) == 7 &&
                     sizeof(rs_status) - offsetof(rs_status, imu_period_us) ==
                         RS_STATUS_LEN - offsetof(rs_wire_status, imu_period_us),
                 avr_status_run2);
#endif

static void put_status(uint8_t *p, const rs_status *m) {
  rs_wire_status *w = (rs_wire_status *)p;
#if defined(__AVR__)
  memcpy(w, m, offsetof(rs_wire_status, imu_cfg));
  memcpy(w->imu_period_us, &m->imu_period_us,
         RS_STATUS_LEN - offsetof(rs_wire_status, imu_period_us));
#else
  rs_put32(w->uptime_ms, m->uptime_ms);
  rs_put32(w->frames_sent, m->frames_sent);
  w->fw[0] = m->fw_major;
  w->fw[1] = m->fw_minor;
  w->fw[2] = m->fw_patch;
  w->sensors = m->sensors;
  w->mpu_whoami = m->mpu_whoami;
  w->mag_id = m->mag_id;
  rs_put16(w->imu_period_us, m->imu_period_us);
  put_rates(&w->rates, &m->rates);
  rs_put16(w->tx_dropped, m->tx_dropped);
  rs_put16(w->twi_errors, m->twi_errors);
  rs_put16(w->twi_recoveries, m->twi_recoveries);
  rs_put16(w->imu_held, m->imu_held);
  rs_put16(w->mag_overflows, m->mag_overflows);
  rs_put16(w->range_timeouts, m->range_timeouts);
  rs_put16(w->rx_frames, m->rx_frames);
  rs_put16(w->rx_bad, m->rx_bad);
  rs_put16(w->cpu_load_pm, m->cpu_load_pm);
  w->reset_cause = m->reset_cause;
  rs_put16(w->mpu_temp_cC, (uint16_t)m->mpu_temp_cC);
  rs_put16(w->max_loop_us, m->max_loop_us);
  w->ring_peak = m->ring_peak;
#endif
  w->imu_cfg = (uint8_t)((m->accel_fs & 3u) | ((m->gyro_fs & 3u) << 2) | ((m->dlpf & 7u) << 4));
  w->mag_cfg = (uint8_t)((m->mag_gain & 7u) | ((m->mag_rate & 7u) << 3));
}

void rs_v1_put_payload(uint8_t *p, const rs_msg *msg, uint8_t first_only) {
  switch (msg->type) {
  case RS_MSG_IMU: put_imu(p, &msg->u.imu, first_only ? 1 : msg->u.imu.count); break;
  case RS_MSG_MAG: put_mag(p, &msg->u.mag, first_only ? 1 : msg->u.mag.count); break;
  case RS_MSG_RANGE: put_range(p, &msg->u.range); break;
  case RS_MSG_STATUS: put_status(p, &msg->u.status); break;
  case RS_MSG_TEXT:
    p[0] = msg->u.text.level;
    for (uint8_t i = 0; i < msg->u.text.len; i++)
      p[1 + i] = (uint8_t)msg->u.text.text[i];
    break;
#ifndef RS_PROTO_TX_NO_CMD
  case RS_MSG_CMD:
    p[0] = msg->u.cmd.cmd;
    if (msg->u.cmd.cmd == RS_CMD_PING)
      rs_put32(p + 1, msg->u.cmd.token);
    else if (msg->u.cmd.cmd == RS_CMD_SET_RATES)
      put_rates((rs_wire_rates *)(p + 1), &msg->u.cmd.rates);
    break;
#endif
  case RS_MSG_ACK: {
    rs_wire_ack *w = (rs_wire_ack *)p;
    rs_put16(w->cmd_seq, msg->u.ack.cmd_seq);
    w->cmd = msg->u.ack.cmd;
    w->result = msg->u.ack.result;
    rs_put32(w->token, msg->u.ack.token);
    break;
  }
  default: break;
  }
}

/* The body (type, seq, payload of plen bytes) goes at the end of out, to
 * be stuffed to the front: COBS output byte i lands at out + 2 + i, always
 * before input byte i at body + i once body >= out + 3, which the frame
 * overhead guarantees. NULL when plen is 0 (an invalid message) or out is
 * too small. */
static uint8_t *body_at(const rs_msg *msg, size_t plen, uint8_t *out, size_t cap) {
  if (plen == 0 || RS_FRAME_SIZE(plen) > cap)
    return NULL;
  uint8_t *body = out + cap - (RS_BODY_HEAD_LEN + plen);
  body[0] = (uint8_t)((msg->type & RS_TYPE_MASK) | (msg->restart ? RS_TYPE_FLAG_RESTART : 0u));
  rs_put16(body + 1, msg->seq);
  return body;
}

size_t rs_encode(const rs_msg *msg, uint8_t *out, size_t cap) {
  size_t plen = rs_payload_len(msg);
  uint8_t *body = body_at(msg, plen, out, cap);
  if (!body)
    return 0;
  rs_v1_put_payload(body + RS_BODY_HEAD_LEN, msg, 0);
  return rs_frame_encode_v(body, RS_BODY_HEAD_LEN + plen, RS_PROTO_V1, out, cap);
}

/* Separate from version 1's entry point so that a rig that sends one
 * version links no code of the other. */
size_t rs_encode_v2(const rs_msg *msg, uint8_t *out, size_t cap) {
  /* version 1's length checks the fields; IMU and MAG get room for their
   * largest frame, as their length is known once written */
  size_t plen = rs_payload_len(msg);
  uint8_t coded = msg->type == RS_MSG_IMU || msg->type == RS_MSG_MAG;
  if (plen && coded)
    plen = rs_v2_frame_size_max(msg->type,
                                msg->type == RS_MSG_IMU ? msg->u.imu.count : msg->u.mag.count) -
           RS_FRAME_OVERHEAD;
  uint8_t *body = body_at(msg, plen, out, cap);
  if (!body)
    return 0;
  /* IMU and MAG: element 0 as in version 1, then the differences */
  rs_v1_put_payload(body + RS_BODY_HEAD_LEN, msg, coded);
  if (coded)
    plen = rs_v2_put(body + RS_BODY_HEAD_LEN, msg);
  return rs_frame_encode_v(body, RS_BODY_HEAD_LEN + plen, RS_PROTO_V2, out, cap);
}

size_t rs_encode_v(const rs_msg *msg, uint8_t version, uint8_t *out, size_t cap) {
  if (version == RS_PROTO_V2)
    return rs_encode_v2(msg, out, cap);
  return version == RS_PROTO_V1 ? rs_encode(msg, out, cap) : 0;
}

/* ---- decoding ---------------------------------------------------------- */

/* RS_PROTO_RX_CMD_ONLY (rs_proto.h): the rig decodes only commands. */

#ifndef RS_PROTO_RX_CMD_ONLY

/* How many elements of size each follow a head of head bytes in len:
 * 0 when they do not fill the payload exactly or there are none or more
 * than max. */
static uint8_t element_count(size_t len, size_t head, size_t size, size_t max) {
  if (len < head + size || (len - head) % size != 0 || (len - head) / size > max)
    return 0;
  return (uint8_t)((len - head) / size);
}

static rs_frame_result get_imu(const uint8_t *p, size_t len, rs_imu *m) {
  uint8_t count = element_count(len, RS_IMU_HEAD_LEN, RS_IMU_BLOCK_LEN, RS_IMU_BLOCKS_MAX);
  if (!count)
    return RS_FRAME_PAYLOAD;
  const rs_wire_imu_head *h = (const rs_wire_imu_head *)p;
  m->t_us = rs_get32(h->t_us);
  m->period_us = rs_get16(h->period_us);
  m->n = h->n;
  m->accel_fs = h->cfg & 3u;
  m->gyro_fs = (h->cfg >> 2) & 3u;
  m->dlpf = (h->cfg >> 4) & 7u;
  m->held = h->cfg >> 7;
  m->count = count;
  if (m->n == 0)
    return RS_FRAME_PAYLOAD;
  const rs_wire_imu_block *b = (const rs_wire_imu_block *)(p + RS_IMU_HEAD_LEN);
  for (uint8_t i = 0; i < m->count; i++)
    for (uint8_t a = 0; a < 3; a++) {
      m->block[i].acc[a] = (int16_t)rs_get16(b[i].acc[a]);
      m->block[i].gyr_sum[a] = rs_get24s(b[i].gyr_sum[a]);
    }
  return RS_FRAME_OK;
}

static rs_frame_result get_mag(const uint8_t *p, size_t len, rs_mag *m) {
  uint8_t count = element_count(len, RS_MAG_HEAD_LEN, RS_MAG_SAMPLE_LEN, RS_MAG_SAMPLES_MAX);
  if (!count)
    return RS_FRAME_PAYLOAD;
  const rs_wire_mag_head *h = (const rs_wire_mag_head *)p;
  m->t_us = rs_get32(h->t_us);
  m->period_ms = h->period_ms;
  m->gain = h->cfg & 7u;
  m->rate = (h->cfg >> 3) & 7u;
  m->overflow = (h->cfg >> 6) & 1u;
  m->chip = h->cfg >> 7;
  /* the QMC5883L has two ranges: other codes describe no scale */
  if (m->chip == RS_MAG_CHIP_QMC5883L && m->gain > 1)
    return RS_FRAME_PAYLOAD;
  m->count = count;
  const rs_wire_mag_sample *s = (const rs_wire_mag_sample *)(p + RS_MAG_HEAD_LEN);
  for (uint8_t i = 0; i < m->count; i++)
    for (uint8_t a = 0; a < 3; a++)
      m->xyz[i][a] = (int16_t)rs_get16(s[i].xyz[a]);
  return RS_FRAME_OK;
}

static rs_frame_result get_range(const uint8_t *p, size_t len, rs_range *m) {
  uint8_t count = element_count(len, RS_RANGE_HEAD_LEN, RS_RANGE_SAMPLE_LEN, RS_RANGE_SAMPLES_MAX);
  if (!count)
    return RS_FRAME_PAYLOAD;
  const rs_wire_range_head *h = (const rs_wire_range_head *)p;
  m->t_us = rs_get32(h->t_us);
  m->period_ms = h->period_ms;
  m->temp_cC = (int16_t)rs_get16(h->temp_cC);
  m->flags = h->flags;
  m->count = count;
  for (uint8_t i = 0; i < m->count; i++)
    m->echo_us[i] = rs_get16(p + RS_RANGE_HEAD_LEN + 2u * i);
  return RS_FRAME_OK;
}

static rs_frame_result get_status(const uint8_t *p, size_t len, rs_status *m) {
  if (len != RS_STATUS_LEN)
    return RS_FRAME_PAYLOAD;
  const rs_wire_status *w = (const rs_wire_status *)p;
  m->uptime_ms = rs_get32(w->uptime_ms);
  m->frames_sent = rs_get32(w->frames_sent);
  m->fw_major = w->fw[0];
  m->fw_minor = w->fw[1];
  m->fw_patch = w->fw[2];
  m->sensors = w->sensors;
  m->mpu_whoami = w->mpu_whoami;
  m->mag_id = w->mag_id;
  m->accel_fs = w->imu_cfg & 3u;
  m->gyro_fs = (w->imu_cfg >> 2) & 3u;
  m->dlpf = (w->imu_cfg >> 4) & 7u;
  m->mag_gain = w->mag_cfg & 7u;
  m->mag_rate = (w->mag_cfg >> 3) & 7u;
  m->imu_period_us = rs_get16(w->imu_period_us);
  get_rates(&m->rates, &w->rates);
  m->tx_dropped = rs_get16(w->tx_dropped);
  m->twi_errors = rs_get16(w->twi_errors);
  m->twi_recoveries = rs_get16(w->twi_recoveries);
  m->imu_held = rs_get16(w->imu_held);
  m->mag_overflows = rs_get16(w->mag_overflows);
  m->range_timeouts = rs_get16(w->range_timeouts);
  m->rx_frames = rs_get16(w->rx_frames);
  m->rx_bad = rs_get16(w->rx_bad);
  m->cpu_load_pm = rs_get16(w->cpu_load_pm);
  m->reset_cause = w->reset_cause;
  m->mpu_temp_cC = (int16_t)rs_get16(w->mpu_temp_cC);
  m->max_loop_us = rs_get16(w->max_loop_us);
  m->ring_peak = w->ring_peak;
  return RS_FRAME_OK;
}

rs_frame_result rs_v1_get_payload(const uint8_t *p, size_t len, rs_msg *msg) {
  return msg->type == RS_MSG_IMU ? get_imu(p, len, &msg->u.imu) : get_mag(p, len, &msg->u.mag);
}

#endif /* !RS_PROTO_RX_CMD_ONLY */

static rs_frame_result get_cmd(const uint8_t *p, size_t len, rs_cmd *m) {
  if (len < 1 || len > RS_CMD_MAX_LEN)
    return RS_FRAME_PAYLOAD;
  m->cmd = p[0];
  m->token = 0;
  size_t want = cmd_len(m->cmd);
  if (want && want != len)
    return RS_FRAME_PAYLOAD;
  if (m->cmd == RS_CMD_PING)
    m->token = rs_get32(p + 1);
  else if (m->cmd == RS_CMD_SET_RATES)
    get_rates(&m->rates, (const rs_wire_rates *)(p + 1));
  return RS_FRAME_OK;
}

rs_frame_result rs_body_decode(const uint8_t *body, size_t len, uint8_t version, rs_msg *msg) {
  if (len < RS_BODY_HEAD_LEN)
    return RS_FRAME_SHORT;
  uint8_t type = body[0] & RS_TYPE_MASK;
  if ((body[0] & 0x70u) || type == RS_MSG_NONE || type >= RS_MSG_TYPE_COUNT)
    return RS_FRAME_TYPE;
  (void)version; /* the rig decodes commands only: the same in every version */
  msg->type = type;
  msg->restart = (body[0] & RS_TYPE_FLAG_RESTART) ? 1u : 0u;
  msg->seq = rs_get16(body + 1);
  const uint8_t *p = body + RS_BODY_HEAD_LEN;
  size_t plen = len - RS_BODY_HEAD_LEN;
  switch (type) {
#ifndef RS_PROTO_RX_CMD_ONLY
  case RS_MSG_IMU:
    return version == RS_PROTO_V2 ? rs_v2_get(p, plen, msg) : get_imu(p, plen, &msg->u.imu);
  case RS_MSG_MAG:
    return version == RS_PROTO_V2 ? rs_v2_get(p, plen, msg) : get_mag(p, plen, &msg->u.mag);
  case RS_MSG_RANGE: return get_range(p, plen, &msg->u.range);
  case RS_MSG_STATUS: return get_status(p, plen, &msg->u.status);
  case RS_MSG_TEXT:
    if (plen < 2 || plen > 1u + RS_TEXT_MAX || p[0] > RS_TEXT_ERROR)
      return RS_FRAME_PAYLOAD;
    msg->u.text.level = p[0];
    msg->u.text.len = (uint8_t)(plen - 1u);
    for (uint8_t i = 0; i < msg->u.text.len; i++)
      msg->u.text.text[i] = (char)p[1 + i];
    return RS_FRAME_OK;
  case RS_MSG_ACK: {
    if (plen != RS_ACK_LEN)
      return RS_FRAME_PAYLOAD;
    const rs_wire_ack *w = (const rs_wire_ack *)p;
    msg->u.ack.cmd_seq = rs_get16(w->cmd_seq);
    msg->u.ack.cmd = w->cmd;
    msg->u.ack.result = w->result;
    msg->u.ack.token = rs_get32(w->token);
    return RS_FRAME_OK;
  }
#endif
  case RS_MSG_CMD: return get_cmd(p, plen, &msg->u.cmd);
  default: return RS_FRAME_TYPE;
  }
}
