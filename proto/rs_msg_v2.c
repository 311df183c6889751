/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Version 2 IMU and MAG payloads: a version 1 payload of element 0 alone,
 * then the other elements as differences from the element before, packed
 * in as few bits as the frame needs (docs/protocol.md, section 7, has the
 * layout and the reasons).
 *
 * Each channel (IMU: acc x, y, z, gyro sum x, y, z; MAG: x, y, z) gets a
 * code byte: its width w (bits per difference, at most the channel's cap)
 * and a shift s; a difference q stands for q << s. The sender takes the
 * smallest width that holds every difference exactly; only when even the
 * cap does not, it coarsens that channel by the smallest shift that fits,
 * so a frame never exceeds rs_v2_frame_size_max whatever the motion and a
 * rate setting's load is known before it is sent. Coarsening is closed
 * loop (each difference is taken from what the receiver will decode), and
 * for the gyro sums the rounding error is carried to the next block, so
 * their total over the frame - the rotation - is within 2^(s-1) LSB too.
 * Element 0 is always exact: a lost frame never spoils the next.
 */
#include "rs_wire_private.h"

#define I16_MAX 32767L
#define I24_MAX 8388607L

/* a channel's facts: element count, cap, kind */
typedef struct {
  uint8_t k;      /* elements */
  uint8_t cap;    /* widest difference, bits */
  uint8_t gyro;   /* an IMU gyro sum: int24, rounding error carried on */
  uint8_t escape; /* MAG: RS_MAG_OVERFLOW has a code of its own */
} channel;

static uint8_t count_of(const rs_msg *m) {
  return m->type == RS_MSG_IMU ? m->u.imu.count : m->u.mag.count;
}

static void channel_init(channel *ch, const rs_msg *m, uint8_t c) {
  uint8_t imu = m->type == RS_MSG_IMU;
  ch->k = count_of(m);
  ch->gyro = imu && c >= 3;
  ch->escape = !imu;
  ch->cap = !imu ? RS_V2_MAG_BITS_MAX : c < 3 ? RS_V2_ACC_BITS_MAX : RS_V2_GYR_BITS_MAX;
}

/* channel c's value of element i */
RS_NOINLINE static int32_t value(const rs_msg *m, uint8_t c, uint8_t i) {
  if (m->type == RS_MSG_MAG)
    return m->u.mag.xyz[i][c];
  const rs_imu_block *b = &m->u.imu.block[i];
  return c >= 3 ? b->gyr_sum[c - 3u] : b->acc[c];
}

static uint8_t is_escape(const channel *ch, int32_t v) {
  return ch->escape && v == RS_MAG_OVERFLOW;
}

/* the largest difference a width holds (-limit - 1 is the escape) */
RS_NOINLINE static int32_t limit_of(uint8_t w) { return w ? ((int32_t)1 << (w - 1u)) - 1 : 0; }

/* What the receiver decodes from a prediction and a code: saturated to
 * the field's range. */
RS_NOINLINE static int32_t reconstruct(uint8_t gyro, int32_t pred, int32_t q, uint8_t s) {
  int32_t v = pred + (int32_t)((uint32_t)q << s);
  int32_t hi = gyro ? I24_MAX : I16_MAX;
  if (v > hi)
    return hi;
  if (v < -hi - 1)
    return -hi - 1;
  return v;
}

/* v's low w bits (w <= 15) from bit pos, least significant first, into
 * zeroed bytes: three at most, none past the last bit */
RS_NOINLINE static void put_bits(uint8_t *p, uint16_t pos, uint32_t v, uint8_t w) {
  uint8_t *b = p + (pos >> 3), end = (uint8_t)((pos & 7u) + w);
  uint32_t x = (v & ((UINT32_C(1) << w) - 1u)) << (pos & 7u);
  b[0] = (uint8_t)(b[0] | (uint8_t)x);
  if (end > 8)
    b[1] = (uint8_t)(b[1] | (uint8_t)(x >> 8));
  if (end > 16)
    b[2] = (uint8_t)(b[2] | (uint8_t)(x >> 16));
}

/* the largest exact difference of a channel (an overflow mark leaves the
 * prediction); *esc set when it has a mark */
RS_NOINLINE static int32_t largest_step(const rs_msg *m, const channel *ch, uint8_t c,
                                        uint8_t *esc) {
  int32_t most = 0, pred = value(m, c, 0);
  for (uint8_t i = 1; i < ch->k; i++) {
    int32_t x = value(m, c, i), d = x - pred;
    if (is_escape(ch, x)) {
      *esc = 1;
      continue;
    }
    pred = x;
    if (d < 0)
      d = -d;
    if (d > most)
      most = d;
  }
  return most;
}

/* the running state of a channel's coding */
typedef struct {
  int32_t pred, carry, half;
  uint8_t s, gyro;
} coder;

/* the code of value x (not an overflow mark), as the receiver will decode
 * it: rounded to nearest, halves up (floor((d + half) / 2^s)) */
RS_NOINLINE static int32_t code_of(coder *k, int32_t x) {
  int32_t t = x + k->carry, q = t - k->pred + k->half;
  q = q >= 0 ? q >> k->s : ~(~q >> k->s);
  k->pred = reconstruct(k->gyro, k->pred, q, k->s);
  if (k->gyro)
    k->carry = t - k->pred;
  return q;
}

/*
 * Choose the channel's code (width | shift << 4), then write its
 * differences from bit pos of p: exact, or coarsened by s as the receiver
 * will decode them. Returns the position after them.
 * (A coarsened HMC5883L value never lands on the overflow mark: readings
 * are -2048..2047 and the error is at most 2^(s-1), s <= 5 there.)
 */
static uint16_t put_channel(const rs_msg *m, uint8_t c, uint8_t *code, uint8_t *p, uint16_t pos) {
  channel ch;
  channel_init(&ch, m, c);
  uint8_t w = 0, s = 0;
  int32_t most = largest_step(m, &ch, c, &w); /* w 1 after a mark: it needs a code */
  while (limit_of(w) < most)
    w++;
  if (w > ch.cap) {
    /* coarsened: at least w - cap; two steps of headroom for the rounding
     * carried along (no code then exceeds the cap) make it w - cap + 1 at
     * most */
    s = (uint8_t)(w - ch.cap);
    w = ch.cap;
    if (most > (limit_of(w) - 2) * ((int32_t)1 << s))
      s++;
  }
  *code = (uint8_t)(w | (s << 4));
  coder k = {value(m, c, 0), 0, s ? (int32_t)1 << (s - 1u) : 0, s, ch.gyro};
  for (uint8_t i = 1; i < ch.k; i++, pos = (uint16_t)(pos + w)) {
    int32_t x = value(m, c, i), q;
    if (is_escape(&ch, x)) /* the mark: the most negative code, the prediction stays */
      q = -limit_of(w) - 1;
    else if (!s) /* exact: the width holds every difference (and quick) */
      q = x - k.pred, k.pred = x;
    else
      q = code_of(&k, x);
    put_bits(p, pos, (uint32_t)q, w);
  }
  return pos;
}

static uint8_t channels_of(uint8_t type) { return type == RS_MSG_IMU ? RS_V2_IMU_CHANNELS : 3u; }

/* bytes before the differences: element 0 as in version 1, the count and
 * the codes */
static size_t fixed_len(uint8_t type, uint8_t count) {
  size_t n =
      type == RS_MSG_IMU ? RS_IMU_HEAD_LEN + RS_IMU_BLOCK_LEN : RS_MAG_HEAD_LEN + RS_MAG_SAMPLE_LEN;
  return n + 1u + (count >= 2 ? channels_of(type) : 0u);
}

static size_t bits_len(uint8_t count, uint16_t bits_per_element) {
  return ((size_t)(count - 1u) * bits_per_element + 7u) / 8u;
}

size_t rs_v2_frame_size_max(uint8_t type, uint8_t count) {
  uint16_t bits;
  if (type == RS_MSG_IMU && count >= 1 && count <= RS_IMU_BLOCKS_MAX)
    bits = 3u * (RS_V2_ACC_BITS_MAX + RS_V2_GYR_BITS_MAX);
  else if (type == RS_MSG_MAG && count >= 1 && count <= RS_MAG_SAMPLES_MAX)
    bits = 3u * RS_V2_MAG_BITS_MAX;
  else
    return 0;
  return RS_FRAME_SIZE(fixed_len(type, count) + bits_len(count, bits));
}

size_t rs_v2_put(uint8_t *p, const rs_msg *msg) {
  uint8_t nc = channels_of(msg->type), k = count_of(msg);
  size_t at = fixed_len(msg->type, 1) - 1u; /* after element 0 */
  size_t len = rs_v2_frame_size_max(msg->type, k) - RS_FRAME_OVERHEAD;
  for (size_t i = at; i < len; i++)
    p[i] = 0;
  p[at++] = (uint8_t)(k - 1u);
  if (k < 2)
    return at;
  uint16_t pos = 0;
  for (uint8_t c = 0; c < nc; c++)
    pos = put_channel(msg, c, p + at + c, p + at + nc, pos);
  return at + nc + (pos + 7u) / 8u;
}

#ifndef RS_PROTO_RX_CMD_ONLY

static uint32_t get_bits(const uint8_t *p, uint16_t pos, uint8_t w) {
  uint32_t v = 0;
  uint8_t got = 0;
  while (got < w) {
    uint8_t off = (uint8_t)(pos & 7u), take = (uint8_t)(8u - off);
    if (take > w - got)
      take = (uint8_t)(w - got);
    v |= (uint32_t)(((unsigned)p[pos >> 3] >> off) & ((1u << take) - 1u)) << got;
    pos = (uint16_t)(pos + take);
    got = (uint8_t)(got + take);
  }
  return v;
}

/* Decode a channel's differences into msg (element 0 and the count are
 * in place); 0 when refused. */
static int get_channel(const uint8_t *p, uint16_t *pos, rs_msg *msg, uint8_t c, uint8_t code) {
  channel ch;
  channel_init(&ch, msg, c);
  uint8_t w = code & 15u, s = code >> 4;
  if (w > ch.cap)
    return 0;
  int32_t lim = limit_of(w), pred = value(msg, c, 0);
  for (uint8_t i = 1; i < ch.k; i++) {
    uint32_t u = get_bits(p, *pos, w);
    *pos = (uint16_t)(*pos + w);
    if (w && (u >> (w - 1u))) /* negative: sign-extend */
      u |= ~((UINT32_C(1) << w) - 1u);
    int32_t q = (int32_t)u, v = RS_MAG_OVERFLOW;
    if (w && q == -lim - 1) {
      if (!ch.escape)
        return 0; /* the escape code is MAG's alone */
    } else {
      v = pred = reconstruct(ch.gyro, pred, q, s);
    }
    if (ch.escape)
      msg->u.mag.xyz[i][c] = (int16_t)v;
    else if (ch.gyro)
      msg->u.imu.block[i].gyr_sum[c - 3u] = v;
    else
      msg->u.imu.block[i].acc[c] = (int16_t)v;
  }
  return 1;
}

rs_frame_result rs_v2_get(const uint8_t *p, size_t len, rs_msg *msg) {
  uint8_t type = msg->type, nc = channels_of(type);
  size_t at = fixed_len(type, 1) - 1u;
  if (len <= at || (p[at] & 0xF8u))
    return RS_FRAME_PAYLOAD;
  uint8_t k = (uint8_t)(p[at] + 1u);
  size_t fixed = fixed_len(type, k);
  if (len < fixed)
    return RS_FRAME_PAYLOAD;
  const uint8_t *code = p + at + 1;
  uint16_t bits = 0;
  for (uint8_t c = 0; k >= 2 && c < nc; c++)
    bits = (uint16_t)(bits + (code[c] & 15u));
  if (len != fixed + bits_len(k, bits))
    return RS_FRAME_PAYLOAD;
  /* element 0 by version 1's rules (its head's refusals too) */
  rs_frame_result r = rs_v1_get_payload(p, at, msg);
  if (r != RS_FRAME_OK)
    return r;
  if (type == RS_MSG_IMU)
    msg->u.imu.count = k;
  else
    msg->u.mag.count = k;
  const uint8_t *d = p + fixed;
  uint16_t pos = 0;
  for (uint8_t c = 0; k >= 2 && c < nc; c++)
    if (!get_channel(d, &pos, msg, c, code[c]))
      return RS_FRAME_PAYLOAD;
  /* the padding to the byte boundary is zero */
  if ((pos & 7u) && (d[pos >> 3] >> (pos & 7u)))
    return RS_FRAME_PAYLOAD;
  return RS_FRAME_OK;
}

#endif /* !RS_PROTO_RX_CMD_ONLY */
