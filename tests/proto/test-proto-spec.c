/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The test vectors of docs/protocol.md (section 10), read from the document
 * itself and run through proto: a frame vector's message must encode to
 * exactly its bytes and its bytes decode to exactly its message (a "frame
 * v2" in version 2; a "coarsened v2" vector's input encodes to its bytes,
 * which decode to its message); a refused vector must be refused with its
 * result; a stream vector must give its counters. Section 7.8's frame
 * sizes and section 8's worked budgets are checked too.
 * Usage: test-proto-spec docs/protocol.md
 */
#include <ctype.h>
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "proto-gen.h"
#include "rs_wire_private.h"

#define MAX_LINES 64
#define MAX_BYTES 512

typedef struct {
  char kind[16];   /* frame, refused, stream (coarsened: a coarsened frame) */
  uint8_t version; /* of a frame vector */
  char name[160];
  char bytes[4096], message[2048], input[2048], result[32], counters[512], waiting[32],
      settled[512];
  char stream[MAX_LINES][512];
  int nstream;
  int line; /* in the document, for messages */
} vector;

static int failures;

#define FAIL(v, ...)                                                                               \
  do {                                                                                             \
    fprintf(stderr, "docs/protocol.md:%d: vector '%s': ", (v)->line, (v)->name);                   \
    fprintf(stderr, __VA_ARGS__);                                                                  \
    fprintf(stderr, "\n");                                                                         \
    failures++;                                                                                    \
  } while (0)

/* ---- reading the document ---- */

static char *read_all(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) {
    fprintf(stderr, "%s: %s\n", path, strerror(errno));
    exit(1);
  }
  static char buf[1 << 20];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  return buf;
}

static void append(char *dst, size_t cap, const char *s) {
  size_t k = strlen(dst);
  snprintf(dst + k, cap - k, "%s%s", k ? " " : "", s);
}

/* copy with truncation (snprintf's "%s" on these draws a false warning
 * from GCC under the sanitizers) */
static void copy(char *dst, size_t cap, const char *src) {
  size_t n = strlen(src);
  if (n >= cap)
    n = cap - 1;
  memcpy(dst, src, n);
  dst[n] = '\0';
}

static char *trim(char *s) {
  while (isspace((unsigned char)*s))
    s++;
  size_t n = strlen(s);
  while (n > 0 && isspace((unsigned char)s[n - 1]))
    s[--n] = '\0';
  return s;
}

/* Split the ```vector blocks into vectors; returns how many. */
static int parse_doc(char *text, vector *out, int cap) {
  int n = 0, lineno = 0;
  vector *v = NULL;
  const char *key = NULL;
  for (char *line = text, *next; line && *line; line = next) {
    next = strchr(line, '\n');
    if (next)
      *next++ = '\0';
    lineno++;
    if (!v) {
      if (!strcmp(line, "```vector")) {
        CHECK(n < cap);
        v = &out[n++];
        memset(v, 0, sizeof *v);
        v->line = lineno;
        key = NULL;
      }
      continue;
    }
    if (!*line)
      continue;
    if (!strcmp(line, "```")) {
      v = NULL;
      continue;
    }
    if (isspace((unsigned char)line[0])) { /* continuation */
      CHECK(key != NULL);
      char *t = trim(line);
      if (!strcmp(key, "stream")) {
        CHECK(v->nstream < MAX_LINES);
        copy(v->stream[v->nstream++], sizeof v->stream[0], t);
      } else if (!strcmp(key, "bytes")) {
        append(v->bytes, sizeof v->bytes, t);
      } else if (!strcmp(key, "message")) {
        append(v->message, sizeof v->message, t);
      } else if (!strcmp(key, "input")) {
        append(v->input, sizeof v->input, t);
      } else {
        CHECK(!"continuation of a one-line key");
      }
      continue;
    }
    char *colon = strchr(line, ':');
    CHECK(colon != NULL);
    *colon = '\0';
    char *k = trim(line), *val = trim(colon + 1);
    if (!strcmp(k, "frame") || !strcmp(k, "frame v2") || !strcmp(k, "coarsened v2") ||
        !strcmp(k, "refused") || !strcmp(k, "stream")) {
      v->version = strstr(k, "v2") ? RS_PROTO_V2 : RS_PROTO_V1;
      copy(v->kind, sizeof v->kind,
           !strncmp(k, "frame", 5)       ? "frame"
           : !strncmp(k, "coarsened", 9) ? "coarsened"
                                         : k);
      copy(v->name, sizeof v->name, val);
      key = !strcmp(k, "stream") ? "stream" : NULL;
    } else if (!strcmp(k, "bytes")) {
      copy(v->bytes, sizeof v->bytes, val);
      key = "bytes";
    } else if (!strcmp(k, "message")) {
      copy(v->message, sizeof v->message, val);
      key = "message";
    } else if (!strcmp(k, "input")) {
      copy(v->input, sizeof v->input, val);
      key = "input";
    } else if (!strcmp(k, "result")) {
      copy(v->result, sizeof v->result, val);
    } else if (!strcmp(k, "counters")) {
      copy(v->counters, sizeof v->counters, val);
    } else if (!strcmp(k, "waiting")) {
      copy(v->waiting, sizeof v->waiting, val);
    } else if (!strcmp(k, "settled")) {
      copy(v->settled, sizeof v->settled, val);
    } else {
      fprintf(stderr, "docs/protocol.md: unknown vector key '%s'\n", k);
      exit(1);
    }
  }
  CHECK(v == NULL); /* every block closed */
  return n;
}

/* ---- values ---- */

static size_t parse_hex(const char *s, uint8_t *out, size_t cap) {
  size_t n = 0;
  while (*s) {
    if (isspace((unsigned char)*s)) {
      s++;
      continue;
    }
    char *end;
    unsigned long b = strtoul(s, &end, 16);
    CHECK(end == s + 2 && b <= 0xFF && n < cap);
    out[n++] = (uint8_t)b;
    s = end;
  }
  return n;
}

static long long num(const char *s) {
  char *end;
  errno = 0;
  long long v = strtoll(s, &end, 0);
  if (errno || end == s || *end) {
    fprintf(stderr, "docs/protocol.md: '%s' is not a number\n", s);
    exit(1);
  }
  return v;
}

/* comma-separated numbers into out[], returns the count */
static int nums(const char *s, long long *out, int cap) {
  char buf[512];
  copy(buf, sizeof buf, s);
  int n = 0;
  for (char *t = strtok(buf, ","); t; t = strtok(NULL, ",")) {
    CHECK(n < cap);
    out[n++] = num(t);
  }
  return n;
}

static const char *const TYPE_NAMES[RS_MSG_TYPE_COUNT] = {"",       "IMU",  "MAG", "RANGE",
                                                          "STATUS", "TEXT", "CMD", "ACK"};

static void set_rates(rs_rates *r, const char *val) {
  long long v[7];
  CHECK(nums(val, v, 7) == 7);
  r->imu_n = (uint8_t)v[0];
  r->imu_k = (uint8_t)v[1];
  r->mag_period_ms = (uint8_t)v[2];
  r->mag_k = (uint8_t)v[3];
  r->range_period_ms = (uint8_t)v[4];
  r->range_k = (uint8_t)v[5];
  r->status_period_ds = (uint8_t)v[6];
}

/* one field of a message; 0 when the name is not one of its type */
static int set_field(rs_msg *m, const char *key, const char *val) {
  long long x[8];
  if (!strcmp(key, "seq")) {
    m->seq = (uint16_t)num(val);
    return 1;
  }
  if (!strcmp(key, "restart")) {
    m->restart = (uint8_t)num(val);
    return 1;
  }
  switch (m->type) {
  case RS_MSG_IMU: {
    rs_imu *p = &m->u.imu;
    if (!strcmp(key, "acc")) {
      CHECK(p->count < RS_IMU_BLOCKS_MAX && nums(val, x, 3) == 3);
      for (int a = 0; a < 3; a++)
        p->block[p->count].acc[a] = (int16_t)x[a];
      p->count++;
      return 1;
    }
    if (!strcmp(key, "gyr")) {
      CHECK(p->count > 0 && nums(val, x, 3) == 3);
      for (int a = 0; a < 3; a++)
        p->block[p->count - 1].gyr_sum[a] = (int32_t)x[a];
      return 1;
    }
    long long v = num(val);
    if (!strcmp(key, "t_us"))
      p->t_us = (uint32_t)v;
    else if (!strcmp(key, "period_us"))
      p->period_us = (uint16_t)v;
    else if (!strcmp(key, "n"))
      p->n = (uint8_t)v;
    else if (!strcmp(key, "accel_fs"))
      p->accel_fs = (uint8_t)v;
    else if (!strcmp(key, "gyro_fs"))
      p->gyro_fs = (uint8_t)v;
    else if (!strcmp(key, "dlpf"))
      p->dlpf = (uint8_t)v;
    else if (!strcmp(key, "held"))
      p->held = (uint8_t)v;
    else
      return 0;
    return 1;
  }
  case RS_MSG_MAG: {
    rs_mag *p = &m->u.mag;
    if (!strcmp(key, "xyz")) {
      CHECK(p->count < RS_MAG_SAMPLES_MAX && nums(val, x, 3) == 3);
      for (int a = 0; a < 3; a++)
        p->xyz[p->count][a] = (int16_t)x[a];
      p->count++;
      return 1;
    }
    long long v = num(val);
    if (!strcmp(key, "t_us"))
      p->t_us = (uint32_t)v;
    else if (!strcmp(key, "period_ms"))
      p->period_ms = (uint8_t)v;
    else if (!strcmp(key, "gain"))
      p->gain = (uint8_t)v;
    else if (!strcmp(key, "rate"))
      p->rate = (uint8_t)v;
    else if (!strcmp(key, "overflow"))
      p->overflow = (uint8_t)v;
    else if (!strcmp(key, "chip"))
      p->chip = (uint8_t)v;
    else
      return 0;
    return 1;
  }
  case RS_MSG_RANGE: {
    rs_range *p = &m->u.range;
    if (!strcmp(key, "echo")) {
      int n = nums(val, x, RS_RANGE_SAMPLES_MAX);
      for (int i = 0; i < n; i++)
        p->echo_us[i] = (uint16_t)x[i];
      p->count = (uint8_t)n;
      return 1;
    }
    long long v = num(val);
    if (!strcmp(key, "t_us"))
      p->t_us = (uint32_t)v;
    else if (!strcmp(key, "period_ms"))
      p->period_ms = (uint8_t)v;
    else if (!strcmp(key, "temp_cC"))
      p->temp_cC = (int16_t)v;
    else if (!strcmp(key, "flags"))
      p->flags = (uint8_t)v;
    else
      return 0;
    return 1;
  }
  case RS_MSG_STATUS: {
    rs_status *p = &m->u.status;
    if (!strcmp(key, "fw")) {
      CHECK(nums(val, x, 3) == 3);
      p->fw_major = (uint8_t)x[0];
      p->fw_minor = (uint8_t)x[1];
      p->fw_patch = (uint8_t)x[2];
      return 1;
    }
    if (!strcmp(key, "rates")) {
      set_rates(&p->rates, val);
      return 1;
    }
    long long v = num(val);
    static const struct {
      const char *name;
      size_t off, size;
    } F[] = {
#define F_(f) {#f, offsetof(rs_status, f), sizeof(((rs_status *)0)->f)}
        F_(uptime_ms),     F_(frames_sent),    F_(sensors),     F_(mpu_whoami),     F_(mag_id),
        F_(accel_fs),      F_(gyro_fs),        F_(dlpf),        F_(mag_gain),       F_(mag_rate),
        F_(imu_period_us), F_(tx_dropped),     F_(twi_errors),  F_(twi_recoveries), F_(imu_held),
        F_(mag_overflows), F_(range_timeouts), F_(rx_frames),   F_(rx_bad),         F_(cpu_load_pm),
        F_(reset_cause),   F_(mpu_temp_cC),    F_(max_loop_us), F_(ring_peak),
#undef F_
    };
    for (size_t i = 0; i < sizeof F / sizeof *F; i++) {
      if (strcmp(key, F[i].name))
        continue;
      uint8_t *dst = (uint8_t *)p + F[i].off;
      if (F[i].size == 1) {
        uint8_t b = (uint8_t)v;
        memcpy(dst, &b, 1);
      } else if (F[i].size == 2) {
        uint16_t h = (uint16_t)v;
        memcpy(dst, &h, 2);
      } else {
        uint32_t w = (uint32_t)v;
        memcpy(dst, &w, 4);
      }
      return 1;
    }
    return 0;
  }
  case RS_MSG_TEXT: {
    rs_text *p = &m->u.text;
    if (!strcmp(key, "text")) {
      size_t n = strlen(val);
      CHECK(n <= RS_TEXT_MAX);
      memcpy(p->text, val, n);
      p->len = (uint8_t)n;
      return 1;
    }
    if (!strcmp(key, "level")) {
      p->level = (uint8_t)num(val);
      return 1;
    }
    return 0;
  }
  case RS_MSG_CMD: {
    rs_cmd *p = &m->u.cmd;
    if (!strcmp(key, "rates")) {
      set_rates(&p->rates, val);
      return 1;
    }
    if (!strcmp(key, "cmd"))
      p->cmd = (uint8_t)num(val);
    else if (!strcmp(key, "token"))
      p->token = (uint32_t)num(val);
    else
      return 0;
    return 1;
  }
  case RS_MSG_ACK: {
    rs_ack *p = &m->u.ack;
    long long v = num(val);
    if (!strcmp(key, "cmd_seq"))
      p->cmd_seq = (uint16_t)v;
    else if (!strcmp(key, "cmd"))
      p->cmd = (uint8_t)v;
    else if (!strcmp(key, "result"))
      p->result = (uint8_t)v;
    else if (!strcmp(key, "token"))
      p->token = (uint32_t)v;
    else
      return 0;
    return 1;
  }
  default: return 0;
  }
}

/* "TYPE key=value key="quoted text" ..." */
static int parse_message(const vector *v, const char *spec, rs_msg *m) {
  memset(m, 0, sizeof *m);
  const char *s = spec;
  char tok[512];
  int first = 1;
  while (*s) {
    while (*s == ' ')
      s++;
    if (!*s)
      break;
    size_t n = 0;
    int quoted = 0;
    while (*s && (quoted || *s != ' ')) {
      if (*s == '"') {
        quoted = !quoted;
        s++;
        continue;
      }
      CHECK(n + 1 < sizeof tok);
      tok[n++] = *s++;
    }
    tok[n] = '\0';
    if (first) {
      first = 0;
      for (uint8_t t = 1; t < RS_MSG_TYPE_COUNT; t++)
        if (!strcmp(tok, TYPE_NAMES[t]))
          m->type = t;
      if (!m->type) {
        FAIL(v, "unknown message type '%s'", tok);
        return 0;
      }
      continue;
    }
    char *eq = strchr(tok, '=');
    if (!eq) {
      FAIL(v, "'%s' is not key=value", tok);
      return 0;
    }
    *eq = '\0';
    if (!set_field(m, tok, eq + 1)) {
      FAIL(v, "%s has no field '%s'", TYPE_NAMES[m->type], tok);
      return 0;
    }
  }
  return !first;
}

static int known_cmd(const rs_msg *m) {
  return m->type != RS_MSG_CMD || (m->u.cmd.cmd >= RS_CMD_PING && m->u.cmd.cmd <= RS_CMD_IDENTIFY);
}

/* ---- the vectors ---- */

static const char *const RESULT_NAMES[RS_FRAME_RESULT_COUNT] = {
    "ok",      "empty", "short", "desc", "version", "length",
    "trailer", "crc",   "cobs",  "type", "payload"};

static void run_frame(const vector *v, unsigned *types_seen) {
  uint8_t want[MAX_BYTES];
  size_t n = parse_hex(v->bytes, want, sizeof want);
  rs_msg expect, got, input;
  if (!parse_message(v, v->message, &expect))
    return;
  int coarsened = !strcmp(v->kind, "coarsened");
  if (coarsened && (!parse_message(v, v->input, &input) || msg_equal(&input, &expect))) {
    FAIL(v, "a coarsened vector needs an input other than its message");
    return;
  }
  if (n < 2 || want[n - 1] != 0) {
    FAIL(v, "the bytes must end with the delimiter 00");
    return;
  }
  if (rs_frame_version(want, n - 1) != v->version)
    FAIL(v, "the bytes are a version %u frame, not %u", rs_frame_version(want, n - 1), v->version);
  if (known_cmd(&expect)) {
    uint8_t f[RS_FRAME_MAX];
    size_t len = rs_encode_v(coarsened ? &input : &expect, v->version, f, sizeof f);
    if (len != n || memcmp(f, want, n) != 0) {
      FAIL(v, "the %s encodes to other bytes:", coarsened ? "input" : "message");
      for (size_t i = 0; i < len; i++)
        fprintf(stderr, " %02X", f[i]);
      fprintf(stderr, "\n");
    }
  }
  rs_frame_result r = rs_frame_decode(want, n - 1, &got);
  if (r != RS_FRAME_OK) {
    FAIL(v, "the bytes are refused: %s", rs_frame_result_name(r));
    return;
  }
  if (known_cmd(&expect)) {
    if (!msg_equal(&got, &expect))
      FAIL(v, "the bytes decode to another message");
  } else if (got.type != expect.type || got.seq != expect.seq || got.restart != expect.restart ||
             got.u.cmd.cmd != expect.u.cmd.cmd) {
    FAIL(v, "the bytes decode to another command");
  }
  /* and through the streaming decoder, in one go */
  static uint8_t buf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, buf, sizeof buf);
  int delivered = 0;
  for (size_t i = 0; i < n; i++)
    delivered += rs_decoder_push(&d, want[i], &got);
  if (delivered != 1 || d.c.integrity_failures != 0)
    FAIL(v, "the streaming decoder delivered %d messages", delivered);
  *types_seen |= 1u << expect.type;
}

static void run_refused(const vector *v, unsigned *results_seen) {
  uint8_t b[MAX_BYTES];
  size_t n = parse_hex(v->bytes, b, sizeof b);
  int want = -1;
  for (int r = 0; r < RS_FRAME_RESULT_COUNT; r++)
    if (!strcmp(v->result, RESULT_NAMES[r]))
      want = r;
  if (want < 0) {
    FAIL(v, "unknown result '%s'", v->result);
    return;
  }
  if (n < 1 || b[n - 1] != 0) {
    FAIL(v, "the bytes must end with the delimiter 00");
    return;
  }
  rs_msg m;
  rs_frame_result r = rs_frame_decode(b, n - 1, &m);
  if ((int)r != want)
    FAIL(v, "refused as '%s', not '%s'", RESULT_NAMES[r], v->result);
  static uint8_t buf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, buf, sizeof buf);
  int delivered = 0;
  for (size_t i = 0; i < n; i++)
    delivered += rs_decoder_push(&d, b[i], &m);
  if (delivered || d.c.integrity_failures != 1 || d.c.by_result[want] != 1)
    FAIL(v, "the streaming decoder did not refuse it as '%s'", v->result);
  *results_seen |= 1u << want;
}

/* "name=value ..." against the counters */
static void check_counters(const vector *v, const char *what, const char *spec,
                           const rs_counters *c) {
  char buf[512];
  copy(buf, sizeof buf, spec);
  static const struct {
    const char *name;
    size_t off;
  } C[] = {
#define C_(f) {#f, offsetof(rs_counters, f)}
      C_(bytes_in),        C_(frames_ok),   C_(integrity_failures), C_(resyncs),
      C_(bytes_discarded), C_(lost_frames), C_(restarts),           C_(duplicates),
#undef C_
  };
  for (char *t = strtok(buf, " "); t; t = strtok(NULL, " ")) {
    char *eq = strchr(t, '=');
    CHECK(eq != NULL);
    *eq = '\0';
    size_t i = 0;
    while (i < sizeof C / sizeof *C && strcmp(C[i].name, t))
      i++;
    if (i == sizeof C / sizeof *C) {
      FAIL(v, "unknown counter '%s'", t);
      continue;
    }
    uint32_t have;
    memcpy(&have, (const uint8_t *)c + C[i].off, sizeof have);
    long long want = num(eq + 1);
    if ((long long)have != want)
      FAIL(v, "%s: %s is %" PRIu32 ", the document says %lld", what, t, have, want);
  }
}

static void run_stream(const vector *v) {
  static uint8_t buf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, buf, sizeof buf);
  if (v->nstream == 0 || !v->counters[0])
    FAIL(v, "a stream needs messages and counters");
  for (int i = 0; i < v->nstream; i++) {
    rs_msg m, got;
    if (!parse_message(v, v->stream[i], &m))
      return;
    uint8_t f[RS_FRAME_MAX];
    size_t n = rs_encode(&m, f, sizeof f);
    if (!n) {
      FAIL(v, "'%s' does not encode", v->stream[i]);
      return;
    }
    for (size_t k = 0; k < n; k++)
      (void)rs_decoder_push(&d, f[k], &got);
  }
  check_counters(v, "after the stream", v->counters, &d.c);
  if (v->waiting[0] && (long long)rs_decoder_lost_waiting(&d) != num(v->waiting))
    FAIL(v, "waiting is %" PRIu32 ", the document says %s", rs_decoder_lost_waiting(&d),
         v->waiting);
  rs_decoder_settle(&d);
  if (v->settled[0])
    check_counters(v, "settled", v->settled, &d.c);
  else if (rs_decoder_lost_waiting(&d) != 0)
    FAIL(v, "settling left a step waiting");
}

/* ---- the codes' equations as section 1 writes them ---- */

/* Lines "pJ = dA ^ dB ^ ...  (codeword bit N)" or "(h bit N)": the parity
 * masks of the two codes, in the order written. */
static int parse_equations(const char *text, uint16_t masks[8]) {
  int n = 0;
  for (const char *line = text; line && *line;
       line = strchr(line, '\n') ? strchr(line, '\n') + 1 : NULL) {
    if (line[0] != 'p' || !isdigit((unsigned char)line[1]) || strncmp(line + 2, " = d", 4))
      continue;
    uint16_t m = 0;
    const char *q = line + 5;
    while (*q == 'd' && isdigit((unsigned char)q[1])) {
      m = (uint16_t)(m | 1u << strtol(q + 1, NULL, 10));
      q = strstr(q, " ^ ");
      if (!q || q > strchr(line, '\n'))
        break;
      q += 3;
    }
    CHECK(n < 8);
    masks[n++] = m;
  }
  return n;
}

static unsigned parity(unsigned x) {
  unsigned p = 0;
  for (; x; x >>= 1)
    p ^= x & 1u;
  return p;
}

static void check_codes(const char *text) {
  uint16_t masks[8];
  CHECK(parse_equations(text, masks) == 8);
  for (unsigned i = 0; i < 1024; i++) {
    unsigned par = 0;
    for (int j = 0; j < 4; j++)
      par |= parity(i & masks[j]) << j;
    if ((unsigned)(rs_hamming14_encode((uint16_t)i) >> 10) != par) {
      fprintf(stderr, "section 1.1: the parity of 0x%03X is %X by the equations, %X by proto\n", i,
              par, (unsigned)(rs_hamming14_encode((uint16_t)i) >> 10));
      failures++;
      break;
    }
  }
  for (unsigned i = 0; i < 256; i++) {
    unsigned par = 0;
    for (int j = 0; j < 4; j++)
      par |= parity(i & masks[4 + j]) << j;
    if ((unsigned)(rs_hamming12_encode((uint8_t)i) >> 8) != par) {
      fprintf(stderr, "section 1.2: the parity of 0x%02X is %X by the equations, %X by proto\n", i,
              par, (unsigned)(rs_hamming12_encode((uint8_t)i) >> 8));
      failures++;
      break;
    }
  }
  /* the CRC's check value as stated */
  CHECK(strstr(text, "0x6F91") != NULL);
  CHECK(rs_crc16_update(RS_CRC16_INIT, (const uint8_t *)"123456789", 9) == 0x6F91);
}

/* ---- section 8: the worked budget and the field limits ---- */

static void check_rates(const char *text) {
  rs_rates r;
  rs_rates_default(&r);
  char want[64];
  uint32_t db = rs_rates_dbytes_per_s(&r, RS_IMU_PERIOD_US_DEFAULT);
  snprintf(want, sizeof want, "D = %u (", (unsigned)db);
  CHECK(strstr(text, want) != NULL);
  snprintf(want, sizeof want, "load %u · 1000 / 9600 = %u per mille", (unsigned)db,
           (unsigned)rs_rates_load_pm(&r, RS_IMU_PERIOD_US_DEFAULT, 9600));
  CHECK(strstr(text, want) != NULL);
  CHECK(rs_rates_load_pm(&r, RS_IMU_PERIOD_US_DEFAULT, 19200) == 387 &&
        strstr(text, "19200 bps is\n387") != NULL);
  /* the table's limits, each side of each edge */
  const struct {
    int field, value;
    uint8_t want;
  } edge[] = {{1, 8, RS_ACK_OK},           {1, 9, RS_ACK_BAD_ARGS},     {0, 0, RS_ACK_BAD_ARGS},
              {2, 12, RS_ACK_BAD_ARGS},    {2, 13, RS_ACK_OVER_BUDGET}, {2, 0, RS_ACK_OK},
              {3, 0, RS_ACK_BAD_ARGS},     {3, 9, RS_ACK_BAD_ARGS},     {4, 59, RS_ACK_BAD_ARGS},
              {4, 60, RS_ACK_OVER_BUDGET}, {4, 0, RS_ACK_OK},           {5, 9, RS_ACK_BAD_ARGS},
              {6, 0, RS_ACK_BAD_ARGS},     {6, 1, RS_ACK_OVER_BUDGET}};
  for (size_t i = 0; i < sizeof edge / sizeof *edge; i++) {
    rs_rates_default(&r);
    uint8_t *f[7] = {&r.imu_n,           &r.imu_k,   &r.mag_period_ms,   &r.mag_k,
                     &r.range_period_ms, &r.range_k, &r.status_period_ds};
    *f[edge[i].field] = (uint8_t)edge[i].value;
    if (edge[i].field == 1 && edge[i].value == 8)
      r.imu_n = 20; /* 8 blocks of 10 would be over the budget */
    uint8_t got = rs_rates_check(&r, RS_IMU_PERIOD_US_DEFAULT, 9600, RS_LINK_MAX_LOAD_PM);
    if (got != edge[i].want) {
      fprintf(stderr, "section 8: rate field %d = %d gives %u, not %u\n", edge[i].field,
              edge[i].value, got, edge[i].want);
      failures++;
    }
  }
}

/* ---- sections 7.8 and 8: version 2's largest frames and budgets ---- */

static void check_v2_sizes(const char *text) {
  for (uint8_t type = RS_MSG_IMU; type <= RS_MSG_MAG; type++) {
    char want[160];
    int n = snprintf(want, sizeof want, "= ");
    for (uint8_t k = 1; k <= 8; k++)
      n += snprintf(want + n, sizeof want - (size_t)n, "%s%zu", k > 1 ? ", " : "",
                    rs_v2_frame_size_max(type, k));
    if (!strstr(text, want)) {
      fprintf(stderr, "section 7.8: the %s sizes are '%s' by proto\n", TYPE_NAMES[type], want);
      failures++;
    }
  }
  rs_rates r;
  rs_rates_default(&r);
  char want[96];
  uint32_t db = rs_rates_dbytes_per_s_v(&r, RS_IMU_PERIOD_US_DEFAULT, RS_PROTO_V2);
  snprintf(want, sizeof want, "D = %u, load %u · 1000 / 9600 = %u per mille", (unsigned)db,
           (unsigned)db,
           (unsigned)rs_rates_load_pm_v(&r, RS_IMU_PERIOD_US_DEFAULT, 9600, RS_PROTO_V2));
  if (!strstr(text, want)) {
    fprintf(stderr, "section 8: version 2's defaults are '%s' by proto\n", want);
    failures++;
  }
  rs_rates nine = {.imu_n = 5, .imu_k = 8, .mag_period_ms = 25, .mag_k = 8, .status_period_ds = 50};
  db = rs_rates_dbytes_per_s_v(&nine, RS_IMU_PERIOD_US_DEFAULT, RS_PROTO_V2);
  snprintf(want, sizeof want, "D = %u, load %u · 1000 / 9600 = %u per mille: ok", (unsigned)db,
           (unsigned)db,
           (unsigned)rs_rates_load_pm_v(&nine, RS_IMU_PERIOD_US_DEFAULT, 9600, RS_PROTO_V2));
  CHECK(rs_rates_check_v(&nine, RS_IMU_PERIOD_US_DEFAULT, 9600, RS_LINK_MAX_LOAD_PM, RS_PROTO_V2) ==
        0);
  if (!strstr(text, want)) {
    fprintf(stderr, "section 8: the nine-axis setting is '%s' by proto\n", want);
    failures++;
  }
  uint32_t d1 = rs_rates_dbytes_per_s(&nine, RS_IMU_PERIOD_US_DEFAULT);
  snprintf(want, sizeof want, "version 1 gives %u %03u and %u\nper mille", (unsigned)(d1 / 1000),
           (unsigned)(d1 % 1000),
           (unsigned)rs_rates_load_pm(&nine, RS_IMU_PERIOD_US_DEFAULT, 9600));
  CHECK(rs_rates_check(&nine, RS_IMU_PERIOD_US_DEFAULT, 9600, RS_LINK_MAX_LOAD_PM) ==
        RS_ACK_OVER_BUDGET);
  if (!strstr(text, want)) {
    fprintf(stderr, "section 8: version 1's nine-axis load is '%s' by proto\n", want);
    failures++;
  }
}

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s docs/protocol.md\n", argv[0]);
    return 2;
  }
  char *text = read_all(argv[1]);
  check_codes(text);
  check_rates(text);
  check_v2_sizes(text);
  static vector vec[200];
  int n = parse_doc(text, vec, 200);
  int frames = 0, refused = 0, streams = 0, have_ping = 0, v2_frames = 0, coarse = 0;
  unsigned types_seen = 0, results_seen = 0;
  for (int i = 0; i < n; i++) {
    vector *v = &vec[i];
    if (!strcmp(v->kind, "frame") || !strcmp(v->kind, "coarsened")) {
      run_frame(v, &types_seen);
      frames++;
      v2_frames += v->version == RS_PROTO_V2;
      coarse += !strcmp(v->kind, "coarsened");
      have_ping |= !strcmp(v->name, "ping");
    } else if (!strcmp(v->kind, "refused")) {
      run_refused(v, &results_seen);
      refused++;
    } else if (!strcmp(v->kind, "stream")) {
      run_stream(v);
      streams++;
    } else {
      fprintf(stderr, "vector %d has no kind (frame, refused or stream)\n", i + 1);
      failures++;
    }
  }
  /* the document must keep covering every type and every refusal */
  for (uint8_t t = 1; t < RS_MSG_TYPE_COUNT; t++)
    if (!(types_seen & (1u << t))) {
      fprintf(stderr, "no frame vector of type %s\n", TYPE_NAMES[t]);
      failures++;
    }
  for (int r = RS_FRAME_SHORT; r < RS_FRAME_RESULT_COUNT; r++)
    if (!(results_seen & (1u << r))) {
      fprintf(stderr, "no refused vector for '%s'\n", RESULT_NAMES[r]);
      failures++;
    }
  CHECK(have_ping); /* the worked example of section 1.4 */
  CHECK(streams >= 10);
  CHECK(v2_frames >= 4 && coarse >= 1); /* version 2's IMU and MAG, exact and coarsened */
  printf("protocol.md: %d frame (%d of them version 2, %d coarsened), %d refused and %d stream "
         "vectors\n",
         frames, v2_frames, coarse, refused, streams);
  if (failures) {
    fprintf(stderr, "%d vector checks failed\n", failures);
    return 1;
  }
  return 0;
}
