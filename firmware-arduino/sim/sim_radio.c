/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_radio.h"

#include <math.h>
#include <string.h>

void sim_radio_cfg_default(sim_radio_cfg *c) {
  memset(c, 0, sizeof *c);
  c->enabled = 1;
  c->air_bps = 9600;
  c->uart_bps = 9600;
  c->buf_cap = 256;
  c->pkt_max = 64;
  c->pkt_overhead = 8;
  c->idle_gap_s = 2 * 10.0 / 9600; /* two byte times of silence */
  c->gap_s = 0.001;
}

const char *sim_radio_cfg_check(const sim_radio_cfg *c) {
  if (!(c->air_bps >= 300 && c->air_bps <= 1e6))
    return "the air rate must be 300..1000000 bit/s";
  if (!(c->uart_bps >= 300 && c->uart_bps <= 1e6))
    return "the UART rate must be 300..1000000 bit/s";
  if (c->buf_cap < 1 || c->buf_cap > SIM_RADIO_BUF_MAX)
    return "the radio buffer must be 1..4096 bytes";
  if (c->pkt_max < 1 || c->pkt_max > c->buf_cap)
    return "the packet size must be 1..buffer size bytes";
  if (c->pkt_overhead < 0 || c->idle_gap_s < 0 || c->gap_s < 0)
    return "packet overhead and gaps cannot be negative";
  if (!(c->byte_loss >= 0 && c->byte_loss <= 1) || !(c->ber >= 0 && c->ber <= 1))
    return "byte loss and bit error rate are probabilities, 0..1";
  if (c->dropout_every_s < 0 || c->dropout_len_s < 0 ||
      (c->dropout_every_s > 0 && c->dropout_len_s <= 0))
    return "a dropout needs a period and a length, both positive";
  return NULL;
}

void sim_radio_init(sim_radio *r, const sim_radio_cfg *cfg, uint64_t seed) {
  memset(r, 0, sizeof *r);
  r->cfg = *cfg;
  if (r->cfg.dropout_every_s > 0 && r->cfg.dropout_first_s <= 0)
    r->cfg.dropout_first_s = r->cfg.dropout_every_s;
  sim_rng_seed(&r->rng, seed, 10);
  for (int i = 0; i < 2; i++) {
    sim_radio_dir *d = &r->d[i];
    rs_decoder_init(&d->dec, d->decbuf, sizeof d->decbuf);
    d->last_rx_zero = 1; /* the start of the stream acts as a delimiter */
    d->at_frame_start = 1;
    d->last_in_t = -1;
  }
  r->last_dir = SIM_RADIO_UP;
}

static double byte_time(double bps) { return 10.0 / bps; }

double sim_radio_capacity(const sim_radio_cfg *c) {
  return c->pkt_max / ((c->pkt_max + c->pkt_overhead) * byte_time(c->air_bps) + c->gap_s);
}

int sim_radio_in_dropout(const sim_radio_cfg *c, double t) {
  if (c->dropout_every_s <= 0 || t < c->dropout_first_s)
    return 0;
  double k = floor((t - c->dropout_first_s) / c->dropout_every_s);
  return t < c->dropout_first_s + k * c->dropout_every_s + c->dropout_len_s;
}

static int overlaps_dropout(const sim_radio_cfg *c, double a, double b) {
  if (c->dropout_every_s <= 0 || b < c->dropout_first_s)
    return 0;
  if (c->dropout_len_s >= c->dropout_every_s)
    return 1;
  double k = floor((b - c->dropout_first_s) / c->dropout_every_s);
  double start = c->dropout_first_s + k * c->dropout_every_s;
  return start + c->dropout_len_s > a;
}

/* ---- frame accounting ---------------------------------------------------- */

static void fail(sim_radio *r, const char *why) {
  if (!r->error)
    r->error = why;
}

static uint64_t track_input(sim_radio *r, sim_radio_dir *d, uint8_t byte) {
  uint64_t idx = d->next_in++;
  if (idx - d->next_proc >= SIM_RADIO_RING)
    fail(r, "radio model: too many bytes in flight");
  d->val[idx % SIM_RADIO_RING] = byte;
  d->fate[idx % SIM_RADIO_RING] = 0;
  rs_msg msg;
  int got = rs_decoder_push(&d->dec, byte, &msg);
  if (byte == 0) {
    if (d->delim_head - d->delim_tail >= SIM_RADIO_DELIMS)
      fail(r, "radio model: too many frames in flight");
    sim_radio_delim *e = &d->delim[d->delim_head++ % SIM_RADIO_DELIMS];
    e->idx = idx;
    e->valid = (uint8_t)got;
    e->type = got ? msg.type : 0;
    e->seq = got ? msg.seq : 0;
    if (got) {
      d->st.frames_in++;
      if (msg.type < RS_MSG_TYPE_COUNT)
        d->st.per_type_in[msg.type]++;
    }
  }
  return idx;
}

/* a frame's verdict; n: its place among the input's frames (1, 2, ...) */
static void frame_done(sim_radio_dir *d, const sim_radio_delim *e, uint64_t n, int intact) {
  if (!intact) {
    d->st.frames_damaged++;
    return;
  }
  d->st.frames_intact++;
  if (e->type < RS_MSG_TYPE_COUNT)
    d->st.per_type_intact[e->type]++;
  if (!d->have_intact || n < d->first_valid_n) {
    d->have_intact = 1;
    d->first_valid_n = n;
    d->st.first_seq = e->seq;
  }
  if (n >= d->last_valid_n) {
    d->last_valid_n = n;
    d->st.last_seq = e->seq;
  }
  d->st.frames_span = d->last_valid_n - d->first_valid_n + 1;
}

/*
 * Bytes are decided out of order (an overflow drop is known at once, the
 * bytes ahead of it only when their packet lands): process them in order
 * as far as their fates are known, following what the far decoder sees.
 * A frame is accepted there when the last byte received before it was a
 * 0x00, its content arrived unchanged, and the next byte received after
 * the content is a 0x00 -- its own delimiter, or, when that was lost, a
 * later one (then the verdict waits for that byte).
 */
enum { FATE_OK = 1, FATE_LOST = 2, FATE_CORRUPT = 3 };

static void set_fate(sim_radio *r, sim_radio_dir *d, uint64_t idx, int fate, uint8_t rx) {
  d->fate[idx % SIM_RADIO_RING] = (uint8_t)fate;
  d->rxval[idx % SIM_RADIO_RING] = rx;
  while (d->next_proc < d->next_in) {
    uint32_t k = (uint32_t)(d->next_proc % SIM_RADIO_RING);
    uint8_t f = d->fate[k];
    if (!f)
      break;
    uint8_t got = f == FATE_OK ? d->val[k] : d->rxval[k];
    if (f != FATE_LOST && d->pending) {
      frame_done(d, &d->pend, d->pend_n, got == 0);
      d->pending = 0;
    }
    if (d->at_frame_start) {
      d->clean_start = d->last_rx_zero;
      d->at_frame_start = 0;
    }
    if (d->val[k] == 0) {
      if (d->delim_tail == d->delim_head ||
          d->delim[d->delim_tail % SIM_RADIO_DELIMS].idx != d->next_proc) {
        fail(r, "radio model: delimiter bookkeeping lost");
      } else {
        const sim_radio_delim *e = &d->delim[d->delim_tail++ % SIM_RADIO_DELIMS];
        if (e->valid) {
          uint64_t n = ++d->valid_seen;
          int content_ok = d->clean_start && !d->cur_damaged;
          if (content_ok && f == FATE_LOST) {
            d->pend = *e; /* decided by the next byte that arrives */
            d->pend_n = n;
            d->pending = 1;
          } else {
            frame_done(d, e, n, content_ok && f == FATE_OK);
          }
        }
      }
      d->cur_damaged = 0;
      d->at_frame_start = 1;
    } else if (f != FATE_OK) {
      d->cur_damaged = 1;
    }
    if (f != FATE_LOST)
      d->last_rx_zero = got == 0;
    d->fate[k] = 0;
    d->next_proc++;
  }
}

/* ---- the far end's UART ------------------------------------------------- */

static void deliver(sim_radio *r, sim_radio_dir *d, double t, uint8_t b) {
  if (d->outq_count >= SIM_RADIO_OUTQ) {
    fail(r, "radio model: output queue full");
    return;
  }
  uint32_t k = (d->outq_head + d->outq_count++) % SIM_RADIO_OUTQ;
  d->outq_t[k] = t;
  d->outq_b[k] = b;
  d->st.delivered++;
}

int sim_radio_output(sim_radio *r, int dir, double t, uint8_t *out, int cap) {
  sim_radio_dir *d = &r->d[dir];
  int n = 0;
  while (n < cap && d->outq_count > 0 && d->outq_t[d->outq_head] <= t) {
    out[n++] = d->outq_b[d->outq_head];
    d->outq_head = (d->outq_head + 1) % SIM_RADIO_OUTQ;
    d->outq_count--;
  }
  return n;
}

/* ---- the air -------------------------------------------------------------- */

static void start_packet(sim_radio *r, int s, double ts) {
  sim_radio_dir *d = &r->d[s];
  int n = d->count < r->cfg.pkt_max ? d->count : r->cfg.pkt_max;
  for (int i = 0; i < n; i++) {
    r->cur_b[i] = d->buf[d->head];
    r->cur_idx[i] = d->bidx[d->head];
    d->head = (d->head + 1) % SIM_RADIO_BUF_MAX;
  }
  d->count -= n;
  if (d->count >= r->cfg.pkt_max)
    d->full_t = ts;
  r->cur_n = n;
  r->busy = 1;
  r->cur_dir = s;
  r->last_dir = s;
  r->cur_start = ts;
  r->cur_end = ts + (n + r->cfg.pkt_overhead) * byte_time(r->cfg.air_bps);
  d->st.packets++;
  d->st.air_bytes += (uint64_t)n;
}

static void end_packet(sim_radio *r) {
  sim_radio_dir *d = &r->d[r->cur_dir];
  r->busy = 0;
  r->chan_free_at = r->cur_end + r->cfg.gap_s;
  int dropped = overlaps_dropout(&r->cfg, r->cur_start, r->cur_end);
  if (r->cfg.silent)
    d->st.unheard_packets++;
  else if (dropped)
    d->st.dropout_packets++;
  for (int i = 0; i < r->cur_n; i++) {
    uint8_t b = r->cur_b[i];
    if (r->cfg.silent) {
      d->st.unheard_bytes++;
      set_fate(r, d, r->cur_idx[i], FATE_LOST, 0);
      continue;
    }
    if (dropped) {
      d->st.dropout_bytes++;
      set_fate(r, d, r->cur_idx[i], FATE_LOST, 0);
      continue;
    }
    if (sim_rng_chance(&r->rng, r->cfg.byte_loss)) {
      d->st.lost++;
      set_fate(r, d, r->cur_idx[i], FATE_LOST, 0);
      continue;
    }
    uint8_t v = b;
    if (r->cfg.ber > 0)
      for (int bit = 0; bit < 8; bit++)
        if (sim_rng_chance(&r->rng, r->cfg.ber)) {
          v ^= (uint8_t)(1u << bit);
          d->st.flipped_bits++;
        }
    if (v != b)
      d->st.corrupted++;
    double start = r->cur_end > d->out_busy_until ? r->cur_end : d->out_busy_until;
    double out_bps = r->cur_dir == SIM_RADIO_DOWN && r->cfg.ground_uart_bps > 0
                         ? r->cfg.ground_uart_bps
                         : r->cfg.uart_bps;
    d->out_busy_until = start + byte_time(out_bps);
    deliver(r, d, d->out_busy_until, v);
    set_fate(r, d, r->cur_idx[i], v == b ? FATE_OK : FATE_CORRUPT, v);
  }
}

void sim_radio_advance(sim_radio *r, double t) {
  if (t > r->now)
    r->now = t;
  if (!r->cfg.enabled)
    return;
  for (;;) {
    if (r->busy) {
      if (r->cur_end > t)
        return;
      end_packet(r);
      continue;
    }
    int best = -1;
    double best_ts = 0;
    for (int k = 0; k < 2; k++) {
      int s = k == 0 ? 1 - r->last_dir : r->last_dir; /* ties: the other end */
      const sim_radio_dir *d = &r->d[s];
      if (d->count == 0)
        continue;
      double ready = d->count >= r->cfg.pkt_max ? d->full_t : d->last_in_t + r->cfg.idle_gap_s;
      double ts = ready > r->chan_free_at ? ready : r->chan_free_at;
      if (best < 0 || ts < best_ts) {
        best = s;
        best_ts = ts;
      }
    }
    if (best < 0 || best_ts > t)
      return;
    start_packet(r, best, best_ts);
  }
}

void sim_radio_input(sim_radio *r, int dir, double t, uint8_t byte) {
  sim_radio_dir *d = &r->d[dir];
  sim_radio_advance(r, t);
  d->st.uart_in++;
  uint64_t idx = track_input(r, d, byte);
  if (!r->cfg.enabled) {
    deliver(r, d, t, byte);
    set_fate(r, d, idx, FATE_OK, byte);
    return;
  }
  d->last_in_t = t;
  if (d->count >= r->cfg.buf_cap) {
    d->st.overflow++;
    set_fate(r, d, idx, FATE_LOST, 0);
    return;
  }
  int k = (d->head + d->count) % SIM_RADIO_BUF_MAX;
  d->buf[k] = byte;
  d->bidx[k] = idx;
  d->count++;
  if (d->count > d->st.peak_fill)
    d->st.peak_fill = d->count;
  if (d->count == r->cfg.pkt_max)
    d->full_t = t;
  sim_radio_advance(r, t);
}
