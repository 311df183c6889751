/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * APC-220 link model, in simulated time (no I/O, no simavr).
 *
 * Each end's radio takes bytes from its UART into a 256-byte buffer (a
 * byte that finds it full is dropped). The channel is shared (half
 * duplex): one packet on the air at a time. A radio starts a packet when
 * the channel is free and either its UART has been idle for idle_gap or
 * it holds pkt_max bytes; the packet carries up to pkt_max bytes plus
 * pkt_overhead bytes of preamble, sync, header and CRC, each byte 10 bits
 * at air_bps, and is followed by gap_s of silence. When both ends are
 * waiting the one that did not send last goes first. At the far end the
 * whole packet is checked and then output on that radio's UART at
 * uart_bps. Errors, applied to the bytes on the air: a dropout window
 * loses every packet that overlaps it; otherwise each byte is lost with
 * probability byte_loss, and each bit of the rest flips with probability
 * ber. Seeded: the same seed and inputs give the same losses.
 *
 * Every input byte's fate is tracked, so the link counts the frames
 * (proto frames, found by decoding the input stream) that arrive intact:
 * a frame is intact when the last byte received before it was a 0x00, its
 * content arrives unchanged and the next byte received after the content
 * is a 0x00 (its own delimiter, or a later one when that was lost) --
 * exactly the frames a decoder on the far side accepts.
 */
#ifndef SIM_RADIO_H
#define SIM_RADIO_H

#include <stdint.h>

#include "rs_proto.h"
#include "sim_rng.h"

enum { SIM_RADIO_DOWN = 0, SIM_RADIO_UP = 1 }; /* rig->ground, ground->rig */

typedef struct {
  int enabled; /* 0: a plain wire (bytes pass, no buffer, no errors) */
  double air_bps;
  double uart_bps;        /* the rig radio's UART (rig-sim: the firmware's rate) */
  double ground_uart_bps; /* the ground radio's UART; 0: the same as uart_bps */
  int silent;             /* 1: the radios do not hear each other (settings apart,
                             or one in configuration mode): packets are lost */
  int buf_cap;
  int pkt_max;
  int pkt_overhead;
  double idle_gap_s;
  double gap_s;
  double byte_loss;
  double ber;
  double dropout_every_s; /* 0: none */
  double dropout_len_s;
  double dropout_first_s; /* start of the first dropout */
} sim_radio_cfg;

typedef struct {
  uint64_t uart_in;  /* bytes from this end's UART */
  uint64_t overflow; /* dropped: buffer full */
  uint64_t packets;
  uint64_t air_bytes; /* payload bytes sent on the air */
  uint64_t lost;      /* random byte loss */
  uint64_t dropout_bytes, dropout_packets;
  uint64_t unheard_bytes, unheard_packets; /* sent while the link was silent */
  uint64_t corrupted;                      /* bytes with at least one flipped bit */
  uint64_t flipped_bits;
  uint64_t delivered; /* bytes out of the far radio's UART */
  /* frames */
  uint64_t frames_in, frames_intact, frames_damaged;
  uint64_t frames_span;         /* input frames from the first intact one to the
                                   last intact one, both included */
  uint32_t first_seq, last_seq; /* of the first and last intact frames */
  uint64_t per_type_in[RS_MSG_TYPE_COUNT], per_type_intact[RS_MSG_TYPE_COUNT];
  double peak_fill; /* buffer peak, bytes */
} sim_radio_stats;

#define SIM_RADIO_RING 8192u /* bytes whose fate is pending or unprocessed */
#define SIM_RADIO_DELIMS 4096u
#define SIM_RADIO_BUF_MAX 4096
#define SIM_RADIO_OUTQ 8192u

typedef struct {
  uint64_t idx;
  uint8_t valid, type;
  uint16_t seq;
} sim_radio_delim;

typedef struct {
  /* the radio's buffer: byte values and their input indices */
  uint8_t buf[SIM_RADIO_BUF_MAX];
  uint64_t bidx[SIM_RADIO_BUF_MAX];
  int head, count;
  double last_in_t;
  double full_t; /* when count reached pkt_max */
  /* frame tracking of the input stream */
  rs_decoder dec;
  uint8_t decbuf[RS_FRAME_INNER_MAX];
  uint8_t fate[SIM_RADIO_RING];  /* 0 unknown, 1 ok, 2 lost, 3 corrupted */
  uint8_t val[SIM_RADIO_RING];   /* the byte sent */
  uint8_t rxval[SIM_RADIO_RING]; /* the byte received, when corrupted */
  uint64_t next_in, next_proc;
  sim_radio_delim delim[SIM_RADIO_DELIMS];
  uint64_t delim_head, delim_tail;
  int cur_damaged, last_rx_zero, at_frame_start, clean_start;
  int pending; /* a clean frame whose delimiter was lost */
  sim_radio_delim pend;
  uint64_t pend_n;
  uint64_t valid_seen, first_valid_n, last_valid_n;
  int have_intact;
  /* output of the far radio's UART */
  double outq_t[SIM_RADIO_OUTQ];
  uint8_t outq_b[SIM_RADIO_OUTQ];
  uint32_t outq_head, outq_count;
  double out_busy_until;
  sim_radio_stats st;
} sim_radio_dir;

typedef struct {
  sim_radio_cfg cfg;
  sim_rng rng;
  sim_radio_dir d[2];
  int busy, cur_dir, last_dir;
  double cur_start, cur_end, chan_free_at;
  int cur_n;
  uint8_t cur_b[SIM_RADIO_BUF_MAX];
  uint64_t cur_idx[SIM_RADIO_BUF_MAX];
  double now;
  const char *error; /* set when an internal bound was exceeded */
} sim_radio;

void sim_radio_cfg_default(sim_radio_cfg *c);
/* Checks c; returns NULL or a message saying what is wrong. */
const char *sim_radio_cfg_check(const sim_radio_cfg *c);
void sim_radio_init(sim_radio *r, const sim_radio_cfg *cfg, uint64_t seed);
/* Run the link up to time t (s), non-decreasing. */
void sim_radio_advance(sim_radio *r, double t);
/* A byte from dir's source UART at time t. */
void sim_radio_input(sim_radio *r, int dir, double t, uint8_t byte);
/* Bytes the far end's UART has put out by time t; returns the count. */
int sim_radio_output(sim_radio *r, int dir, double t, uint8_t *out, int cap);
/* 1 while a dropout covers time t */
int sim_radio_in_dropout(const sim_radio_cfg *c, double t);
/* Average payload throughput (bytes/s) the air can carry one way when
 * packets are full. */
double sim_radio_capacity(const sim_radio_cfg *c);

#endif
