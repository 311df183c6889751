/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The frame layer: desc | COBS(body) | trailer | 0x00.
 *
 * Why two length codes: a flipped bit can turn a data byte into a 0x00
 * delimiter, splitting a frame in two, or turn a delimiter into data,
 * merging two. The head of a split frame keeps its desc, the tail keeps
 * its trailer; each states the true length, which the fragment does not
 * have, and with distance-3 codes the remaining flipped bits of a 3-bit
 * error cannot forge another length. So fragments and merges are rejected
 * with certainty, not by the CRC's luck. Everything between the
 * delimiters other than the trailer's own bits is CRC-protected as it is
 * on the wire, so a flipped COBS code byte is caught like any other bit.
 */
#include "rs_wire_private.h"

#define MARK 0x80u
#define MIN_INNER (RS_DESC_LEN + RS_BODY_HEAD_LEN + 1u + RS_TRAILER_LEN)

size_t rs_frame_encode(const uint8_t *body, size_t body_len, uint8_t *out, size_t cap) {
  return rs_frame_encode_v(body, body_len, RS_PROTO_V1, out, cap);
}

size_t rs_frame_encode_v(const uint8_t *body, size_t body_len, uint8_t version, uint8_t *out,
                         size_t cap) {
  if (body_len < RS_BODY_HEAD_LEN || body_len > RS_BODY_MAX || version < 1 || version > 3)
    return 0;
  size_t n = body_len + 1u;
  size_t total = RS_DESC_LEN + n + RS_TRAILER_LEN + 1u;
  if (cap < total)
    return 0;
  if (rs_cobs_encode(body, body_len, out + RS_DESC_LEN) != n)
    return 0;
  uint16_t desc = rs_hamming14_encode((uint16_t)(n | ((unsigned)version << 8)));
  out[0] = (uint8_t)(MARK | (desc & 0x7Fu));
  out[1] = (uint8_t)(MARK | (desc >> 7));
  uint16_t crc = rs_crc16_update(RS_CRC16_INIT, out, RS_DESC_LEN + n);
  uint32_t t = crc | ((uint32_t)rs_hamming12_encode((uint8_t)n) << 16);
  uint8_t *tr = out + RS_DESC_LEN + n;
  for (uint8_t i = 0; i < RS_TRAILER_LEN; i++)
    tr[i] = (uint8_t)(MARK | ((t >> (7u * i)) & 0x7Fu));
  out[total - 1u] = 0;
  return total;
}

/* 1 and desc's information bits (n | version << 8) when it passes */
static int desc_info(const uint8_t *f, uint16_t *info) {
  return (f[0] & f[1] & MARK) &&
         rs_hamming14_check((uint16_t)((f[0] & 0x7Fu) | ((uint16_t)(f[1] & 0x7Fu) << 7)), info);
}

uint8_t rs_frame_version(const uint8_t *frame, size_t len) {
  uint16_t info;
  if (len < RS_DESC_LEN || !desc_info(frame, &info))
    return 0;
  return (uint8_t)(info >> 8);
}

/* Check the frame's codes; on success the COBS region is [2, 2 + *n) and
 * *version the frame's. */
static rs_frame_result check_frame(const uint8_t *f, size_t len, size_t *n, uint8_t *version) {
  if (len == 0)
    return RS_FRAME_EMPTY;
  if (len < MIN_INNER)
    return RS_FRAME_SHORT;
  uint16_t info;
  if (!desc_info(f, &info))
    return RS_FRAME_DESC;
  *version = (uint8_t)(info >> 8);
  if (*version != RS_PROTO_V1 && *version != RS_PROTO_V2)
    return RS_FRAME_VERSION;
  size_t cn = info & 0xFFu;
  if (len != RS_DESC_LEN + cn + RS_TRAILER_LEN)
    return RS_FRAME_LENGTH;
  const uint8_t *tr = f + RS_DESC_LEN + cn;
  uint32_t t = 0;
  for (uint8_t i = 0; i < RS_TRAILER_LEN; i++) {
    if (!(tr[i] & MARK))
      return RS_FRAME_TRAILER;
    t |= (uint32_t)(tr[i] & 0x7Fu) << (7u * i);
  }
  uint8_t tn;
  if (!rs_hamming12_check((uint16_t)(t >> 16), &tn))
    return RS_FRAME_TRAILER;
  if (tn != cn)
    return RS_FRAME_LENGTH;
  if (rs_crc16_update(RS_CRC16_INIT, f, RS_DESC_LEN + cn) != (uint16_t)t)
    return RS_FRAME_CRC;
  *n = cn;
  return RS_FRAME_OK;
}

/* Decodes in place: COBS output never overtakes its input. */
rs_frame_result rs_frame_decode_inplace(uint8_t *frame, size_t len, rs_msg *msg) {
  size_t n = 0;
  uint8_t version = 0;
  rs_frame_result r = check_frame(frame, len, &n, &version);
  if (r != RS_FRAME_OK)
    return r;
  int ok;
  uint8_t *body = frame + RS_DESC_LEN;
  size_t blen = rs_cobs_decode(body, n, body, &ok);
  if (!ok || blen + 1u != n)
    return RS_FRAME_COBS;
  return rs_body_decode(body, blen, version, msg);
}

rs_frame_result rs_frame_decode(const uint8_t *frame, size_t len, rs_msg *msg) {
  uint8_t copy[RS_FRAME_INNER_MAX];
  if (len > sizeof copy)
    return RS_FRAME_LENGTH;
  for (size_t i = 0; i < len; i++)
    copy[i] = frame[i];
  return rs_frame_decode_inplace(copy, len, msg);
}

const char *rs_frame_result_name(rs_frame_result r) {
  switch (r) {
  case RS_FRAME_OK: return "ok";
  case RS_FRAME_EMPTY: return "empty";
  case RS_FRAME_SHORT: return "too short";
  case RS_FRAME_DESC: return "bad descriptor";
  case RS_FRAME_VERSION: return "unknown protocol version";
  case RS_FRAME_LENGTH: return "length mismatch";
  case RS_FRAME_TRAILER: return "bad trailer";
  case RS_FRAME_CRC: return "checksum mismatch";
  case RS_FRAME_COBS: return "broken byte stuffing";
  case RS_FRAME_TYPE: return "unknown message type";
  case RS_FRAME_PAYLOAD: return "payload length wrong for its type";
  case RS_FRAME_RESULT_COUNT: break;
  }
  return "?";
}
