/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsLinkSource (rs-link.h). The reader thread owns the port: it polls it,
 * decodes, converts, records, reconnects and pings. It shares with the
 * owner context only what is under `lock`: the pending samples, the health
 * figures, the state and a pending error. A 50 ms timer on the owner
 * context publishes them (signals and notifications happen there only).
 */
#include "rs-link.h"

#include <errno.h>
#include <fcntl.h>
#include <glib-unix.h>
#include <math.h>
#include <poll.h>
#include <string.h>
#include <unistd.h>

#include "rs-ingest.h"
#include "rs-recorder.h"
#include "rs-serial.h"
#include "rs-store.h"

G_DEFINE_QUARK(rs - link - error - quark, rs_link_error)

#define PUBLISH_MS 50
#define RETRY_MS 100
#define PING_MS 1000
#define WRONG_BAUD_US (3 * G_USEC_PER_SEC)
#define SILENT_US (5 * G_USEC_PER_SEC)
#define HISTORY 11 /* one counter snapshot per second: 10 s of rates */

typedef struct {
  gint64 mono_us;
  guint64 frames, bytes, lost;
} snapshot;

struct _RsLinkSource {
  GObject parent_instance;

  /* set before start, then read-only */
  char *path;
  guint baud;
  rs_axes axes;
  char axes_text[16];
  RsLocation location;
  GMainContext *owner;

  /* owner-context side */
  GSource *publish;
  RsSourceState state_pub; /* what was last notified */
  GError *error_pub;
  gint64 session_pub;
  double position_pub;
  RsLinkHealth health_pub;
  gint64 last_health_us;
  char *db_path;   /* of the recording, for read_range */
  RsStore *reader; /* opened on demand */

  /* reader thread */
  GThread *thread;
  int wake[2];
  gint stop;        /* atomic */
  RsSerial *serial; /* thread only */
  char *usb_serial; /* of the adapter, to find it again */
  rs_ingest ingest;
  gint64 mono_base; /* monotonic µs of the link start */
  gint64 connected_us, last_frame_us, last_byte_us, gap_start_us, next_retry_us;
  gint64 next_ping_us, last_snapshot_us;
  guint64 bytes_since_frame;
  gint64 noise_since_us; /* when bytes began arriving without a frame since */
  gboolean warned_baud, warned_silent;
  guint16 cmd_seq;
  guint32 ping_token;
  gint64 ping_sent_us[8];
  snapshot hist[HISTORY];
  guint hist_n;

  /* shared, under lock */
  GMutex lock;
  GArray *pending; /* rs_sample */
  RsSourceState state;
  GError *error; /* new error for the owner to publish */
  RsLinkHealth health;
  RsRecorder *recorder;
  gboolean recorder_failed;
  gint read_pace_ms; /* rs_link_source_set_read_pace (atomic: the reader reads it) */
  guint publish_ms;  /* rs_link_source_set_publish_interval */
  gint64 rec_t_offset, rec_host_offset; /* live → session times */
  rs_counters rec_base;                 /* counters at the recording start */
  GAsyncQueue *uplink;                  /* GBytes frames to send */
};

static void rs_link_source_iface_init(RsSourceInterface *iface);

G_DEFINE_FINAL_TYPE_WITH_CODE(RsLinkSource, rs_link_source, G_TYPE_OBJECT,
                              G_IMPLEMENT_INTERFACE(RS_TYPE_SOURCE, rs_link_source_iface_init))

/* ---- reader thread helpers (called with lock held) ---- */

static gint64 host_now(RsLinkSource *self) { return g_get_monotonic_time() - self->mono_base; }

static void set_error_locked(RsLinkSource *self, GError *err) {
  g_clear_error(&self->error);
  self->error = err;
}

/* An event: into the sample stream and the recording. */
static void emit_event_locked(RsLinkSource *self, guint kind, double value, const char *text) {
  gint64 h = host_now(self);
  gint64 t = rs_clock_now(&self->ingest.clock, h);
  rs_sample s;
  memset(&s, 0, sizeof s);
  s.kind = RS_SAMPLE_EVENT;
  s.t = t * 1e-6;
  s.host_t = h * 1e-6;
  s.u.event.kind = (uint16_t)kind;
  s.u.event.value = value;
  g_strlcpy(s.u.event.text, text ? text : "", sizeof s.u.event.text);
  g_array_append_val(self->pending, s);
  if (self->recorder && !self->recorder_failed)
    rs_recorder_push_event(self->recorder, kind, t - self->rec_t_offset, h - self->rec_host_offset,
                           value, text);
}

static void counters_minus(const rs_counters *a, const rs_counters *base, rs_counters *out) {
  *out = *a;
  out->bytes_in -= base->bytes_in;
  out->frames_ok -= base->frames_ok;
  out->integrity_failures -= base->integrity_failures;
  out->resyncs -= base->resyncs;
  out->bytes_discarded -= base->bytes_discarded;
  out->lost_frames -= base->lost_frames;
  out->restarts -= base->restarts;
  out->duplicates -= base->duplicates;
  for (int i = 0; i < RS_MSG_TYPE_COUNT; i++)
    out->per_type[i] -= base->per_type[i];
  for (int i = 0; i < RS_FRAME_RESULT_COUNT; i++)
    out->by_result[i] -= base->by_result[i];
}

static void push_counters_locked(RsLinkSource *self) {
  if (!self->recorder || self->recorder_failed)
    return;
  rs_counters c;
  counters_minus(&self->ingest.dec.c, &self->rec_base, &c);
  rs_recorder_push_counters(self->recorder, &c, host_now(self) - self->rec_host_offset,
                            self->health.rtt_s);
}

static void on_frame(void *user_data, const rs_frame_event *f) {
  RsLinkSource *self = user_data;
  const rs_msg *m = f->msg;
  gint64 now = g_get_monotonic_time();
  self->last_frame_us = now;
  self->bytes_since_frame = 0;
  if (self->warned_baud || self->state == RS_SOURCE_STATE_CONNECTING) {
    self->warned_baud = FALSE;
    self->state = RS_SOURCE_STATE_LIVE;
    self->health.wrong_baud = FALSE;
  }
  if (f->restart)
    emit_event_locked(self, RS_EVENT_RIG_RESTART, 0, "the rig restarted (sequence back to 0)");
  if (m->type == RS_MSG_ACK) {
    const rs_ack *a = &m->u.ack;
    if (a->cmd == RS_CMD_PING) {
      gint64 *sent = &self->ping_sent_us[a->token % G_N_ELEMENTS(self->ping_sent_us)];
      if (*sent > 0)
        self->health.rtt_s = (now - *sent) * 1e-6;
      *sent = 0; /* a duplicate ACK says nothing more */
    } else {
      static const char *const names[] = {"?", "ping", "set-rates", "reset-counters", "identify"};
      emit_event_locked(self, RS_EVENT_ACK, a->result,
                        a->cmd < G_N_ELEMENTS(names) ? names[a->cmd] : "?");
    }
  }
  rs_sample buf[RS_IMU_BLOCKS_MAX];
  size_t n =
      rs_convert_msg(m, f->t_us * 1e-6, f->host_us * 1e-6, &self->axes, buf, G_N_ELEMENTS(buf));
  g_array_append_vals(self->pending, buf, (guint)n);
  if (n > 0)
    self->health.since_frame_s = 0;
  if (self->recorder && !self->recorder_failed) {
    rs_frame_event g = *f;
    g.t_us -= self->rec_t_offset;
    g.host_us -= self->rec_host_offset;
    rs_recorder_push_frame(self->recorder, &g);
  }
}

static void send_frame(RsLinkSource *self, const rs_msg *m) {
  guint8 f[RS_FRAME_MAX];
  size_t len = rs_encode(m, f, sizeof f);
  if (len && self->serial)
    rs_serial_write(self->serial, f, len, 200, NULL);
}

static void send_ping(RsLinkSource *self, gint64 now) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_CMD;
  m.seq = self->cmd_seq++;
  m.restart = m.seq < RS_RESTART_WINDOW;
  m.u.cmd.cmd = RS_CMD_PING;
  m.u.cmd.token = ++self->ping_token;
  self->ping_sent_us[m.u.cmd.token % G_N_ELEMENTS(self->ping_sent_us)] = now;
  send_frame(self, &m);
}

static void lost_port_locked(RsLinkSource *self, const char *why) {
  rs_serial_close(self->serial);
  self->serial = NULL;
  self->state = RS_SOURCE_STATE_RECONNECTING;
  self->gap_start_us = g_get_monotonic_time();
  self->next_retry_us = self->gap_start_us + RETRY_MS * 1000;
  rs_ingest_new_link(&self->ingest);
  emit_event_locked(self, RS_EVENT_DISCONNECTED, 0, why);
  set_error_locked(self, g_error_new(RS_LINK_ERROR, RS_LINK_ERROR_PORT_LOST,
                                     "%s went away (%s): reconnecting", self->path, why));
}

static void try_reconnect_locked(RsLinkSource *self, gint64 now) {
  self->next_retry_us = now + RETRY_MS * 1000;
  /* the same adapter, under whatever name it came back as */
  g_autofree char *found = rs_serial_find_by_usb_serial(self->usb_serial);
  const char *target = found ? found : self->path;
  RsSerial *s = rs_serial_reopen(target, self->baud, NULL);
  if (!s)
    return;
  self->serial = s;
  self->connected_us = now;
  self->last_byte_us = now;
  self->warned_silent = FALSE;
  self->warned_baud = FALSE;
  self->bytes_since_frame = 0;
  self->state = RS_SOURCE_STATE_CONNECTING;
  self->health.reconnects++;
  double gap = (now - self->gap_start_us) * 1e-6;
  char text[RS_EVENT_TEXT_MAX + 1];
  if (found && strcmp(found, self->path) != 0)
    g_snprintf(text, sizeof text, "%s (was %s)", found, self->path);
  else
    g_snprintf(text, sizeof text, "%s", target);
  emit_event_locked(self, RS_EVENT_RECONNECTED, gap, text);
  g_clear_error(&self->error);
}

/* Once per second: rates, wrong-baud and silence checks, counters. */
static void tick_locked(RsLinkSource *self, gint64 now) {
  const rs_counters *c = &self->ingest.dec.c;
  RsLinkHealth *h = &self->health;
  h->bytes_in = c->bytes_in;
  h->frames_ok = c->frames_ok;
  h->lost_frames = c->lost_frames;
  h->integrity_failures = c->integrity_failures;
  h->restarts = c->restarts;
  h->since_frame_s = self->last_frame_us ? (now - self->last_frame_us) * 1e-6 : INFINITY;
  h->retry_in_s = self->serial ? 0 : MAX(0, (self->next_retry_us - now) * 1e-6);
  if (now - self->last_snapshot_us >= G_USEC_PER_SEC || self->hist_n == 0) {
    self->last_snapshot_us = now;
    memmove(&self->hist[1], &self->hist[0], sizeof self->hist[0] * (HISTORY - 1));
    self->hist[0] = (snapshot){now, c->frames_ok, c->bytes_in, c->lost_frames};
    if (self->hist_n < HISTORY)
      self->hist_n++;
    guint i2 = MIN(self->hist_n - 1, 2u), i10 = self->hist_n - 1;
    double dt2 = (now - self->hist[i2].mono_us) * 1e-6;
    h->frames_per_s = dt2 > 0 ? (c->frames_ok - self->hist[i2].frames) / dt2 : 0;
    h->bytes_per_s = dt2 > 0 ? (c->bytes_in - self->hist[i2].bytes) / dt2 : 0;
    guint64 ok = c->frames_ok - self->hist[i10].frames,
            lost = c->lost_frames - self->hist[i10].lost;
    h->lost_pct = ok + lost > 0 ? 100.0 * lost / (ok + lost) : 0;
    push_counters_locked(self);
  }
  if (!self->serial)
    return;
  /* 3 s of bytes that make no frame: time the link was silent does not count
   * (a rig stopped for a while and back with noise is no wrong baud) */
  gint64 since = MAX(self->noise_since_us, self->connected_us);
  if (!self->warned_baud && self->bytes_since_frame >= 64 && now - since >= WRONG_BAUD_US) {
    self->warned_baud = TRUE;
    h->wrong_baud = TRUE;
    char text[RS_EVENT_TEXT_MAX + 1];
    g_snprintf(text, sizeof text,
               "bytes arrive at %u baud but no valid frame for 3 s: check the baud rate",
               self->baud);
    emit_event_locked(self, RS_EVENT_WRONG_BAUD, self->baud, text);
    set_error_locked(self, g_error_new(RS_LINK_ERROR, RS_LINK_ERROR_WRONG_BAUD,
                                       "%s: bytes arrive but no valid frame for 3 s at %u baud: "
                                       "check the baud rate (the rig's default is 9600; --baud)",
                                       self->path, self->baud));
  }
  if (!self->warned_silent && now - self->last_byte_us >= SILENT_US) {
    self->warned_silent = TRUE;
    set_error_locked(self, g_error_new(RS_LINK_ERROR, RS_LINK_ERROR_SILENT,
                                       "no byte from %s for 5 s: is the rig powered, and the "
                                       "radio on the same channel?",
                                       self->path));
  }
  if (now >= self->next_ping_us) {
    self->next_ping_us = now + PING_MS * 1000;
    send_ping(self, now);
  }
}

static gpointer reader_thread(gpointer data) {
  RsLinkSource *self = data;
  guint8 buf[4096];
  gint64 next_read_us = 0;
  while (!g_atomic_int_get(&self->stop)) {
    gint64 rest = next_read_us - g_get_monotonic_time();
    if (rest > 0 && self->serial) {
      /* let bytes gather; a stop or a command still wakes it */
      struct pollfd w = {.fd = self->wake[0], .events = POLLIN};
      if (poll(&w, 1, (int)((rest + 999) / 1000)) > 0)
        next_read_us = 0;
      continue;
    }
    struct pollfd p[2] = {{.fd = self->wake[0], .events = POLLIN}, {.fd = -1}};
    int np = 1;
    if (self->serial) {
      p[1].fd = rs_serial_fd(self->serial);
      p[1].events = POLLIN;
      np = 2;
    }
    int timeout = self->serial ? 100 : RETRY_MS / 5;
    int r = poll(p, (nfds_t)np, timeout);
    if (r < 0 && errno != EINTR)
      break;
    if (p[0].revents & POLLIN) {
      guint8 junk[64];
      while (read(self->wake[0], junk, sizeof junk) > 0) {
      }
    }
    gint64 now = g_get_monotonic_time();
    g_mutex_lock(&self->lock);
    if (self->serial && np == 2 && p[1].revents) {
      GError *err = NULL;
      gssize n = 0;
      if (p[1].revents & POLLIN)
        n = rs_serial_read(self->serial, buf, sizeof buf, &err);
      if (n > 0) {
        next_read_us = now + (gint64)g_atomic_int_get(&self->read_pace_ms) * 1000;
        gint64 h = now - self->mono_base;
        /* the first bytes since a frame, or after a silence, start the
         * wrong-baud window */
        if (self->bytes_since_frame == 0 || now - self->last_byte_us >= G_USEC_PER_SEC) {
          self->noise_since_us = now;
          self->bytes_since_frame = 0;
        }
        self->last_byte_us = now;
        self->warned_silent = FALSE;
        self->bytes_since_frame += (guint64)n;
        if (self->recorder && !self->recorder_failed)
          rs_recorder_push_raw(self->recorder, buf, (gsize)n, h - self->rec_host_offset);
        rs_ingest_feed(&self->ingest, buf, (size_t)n, h, on_frame, self);
      } else if (n < 0 || (p[1].revents & (POLLHUP | POLLERR | POLLNVAL))) {
        lost_port_locked(self, err ? err->message : "hang-up");
      }
      g_clear_error(&err);
    }
    if (!self->serial && now >= self->next_retry_us)
      try_reconnect_locked(self, now);
    GBytes *out;
    while ((out = g_async_queue_try_pop(self->uplink))) {
      gsize len;
      const guint8 *d = g_bytes_get_data(out, &len);
      if (self->serial)
        rs_serial_write(self->serial, d, len, 200, NULL);
      g_bytes_unref(out);
    }
    tick_locked(self, now);
    if (self->recorder && !self->recorder_failed && rs_recorder_failed(self->recorder, NULL))
      self->recorder_failed = TRUE;
    g_mutex_unlock(&self->lock);
  }
  return NULL;
}

/* ---- owner context ---- */

static void finish_recording(RsLinkSource *self, const char *why, GError **error);

static gboolean publish(gpointer data);

static void start_publishing(RsLinkSource *self) {
  self->publish = g_timeout_source_new(self->publish_ms);
  g_source_set_callback(self->publish, publish, self, NULL);
  g_source_set_name(self->publish, "rs-link publish");
  g_source_attach(self->publish, self->owner);
}

static gboolean publish(gpointer data) {
  RsLinkSource *self = data;
  g_autoptr(GArray) batch = NULL;
  GError *err = NULL;
  gboolean rec_failed;
  g_mutex_lock(&self->lock);
  if (self->pending->len > 0) {
    batch = self->pending;
    self->pending = g_array_sized_new(FALSE, FALSE, sizeof(rs_sample), 256);
  }
  RsSourceState state = self->state;
  err = self->error;
  self->error = NULL;
  self->health_pub = self->health;
  rec_failed = self->recorder_failed;
  double pos = rs_clock_now(&self->ingest.clock, 0) * 1e-6;
  g_mutex_unlock(&self->lock);

  g_object_ref(self);
  if (batch) {
    rs_source_emit_samples(RS_SOURCE(self), (const rs_sample *)(void *)batch->data, batch->len);
    self->position_pub = pos;
  }
  if (state != self->state_pub) {
    self->state_pub = state;
    g_object_notify(G_OBJECT(self), "state");
  }
  if (err) {
    g_clear_error(&self->error_pub);
    self->error_pub = err;
    g_object_notify(G_OBJECT(self), "error");
  }
  if (rec_failed) {
    GError *rec_err = NULL;
    finish_recording(self, "the recording failed", &rec_err);
    if (rec_err) {
      g_clear_error(&self->error_pub);
      self->error_pub = rec_err;
      g_object_notify(G_OBJECT(self), "error");
    }
  }
  gint64 now = g_get_monotonic_time();
  if (now - self->last_health_us >= G_USEC_PER_SEC) {
    self->last_health_us = now;
    rs_source_emit_health(RS_SOURCE(self));
  }
  g_object_unref(self);
  return G_SOURCE_CONTINUE;
}

gboolean rs_link_source_set_axes(RsLinkSource *self, const char *text, GError **error) {
  g_return_val_if_fail(RS_IS_LINK_SOURCE(self), FALSE);
  rs_axes a;
  if (!rs_axes_parse(text, &a, NULL)) {
    g_set_error(error, G_IO_ERROR, G_IO_ERROR_INVALID_ARGUMENT,
                "'%s' is not an axis mapping: write the body x, y, z axes as chip axes with "
                "signs, like x,-y,-z",
                text ? text : "");
    return FALSE;
  }
  g_mutex_lock(&self->lock);
  self->axes = a;
  rs_axes_format(&a, self->axes_text, sizeof self->axes_text);
  g_mutex_unlock(&self->lock);
  return TRUE;
}

gboolean rs_link_source_start(RsLinkSource *self, GError **error) {
  g_return_val_if_fail(RS_IS_LINK_SOURCE(self), FALSE);
  g_return_val_if_fail(self->thread == NULL, FALSE);
  RsSerial *s = rs_serial_open(self->path, self->baud, error);
  if (!s)
    return FALSE;
  if (!g_unix_open_pipe(self->wake, FD_CLOEXEC, error)) {
    rs_serial_close(s);
    return FALSE;
  }
  fcntl(self->wake[0], F_SETFL, O_NONBLOCK);
  fcntl(self->wake[1], F_SETFL, O_NONBLOCK);
  g_free(self->usb_serial);
  self->usb_serial = g_strdup(rs_serial_usb_serial(s));
  self->serial = s;
  rs_ingest_init(&self->ingest);
  if (!self->recorder)
    self->mono_base = g_get_monotonic_time();
  self->connected_us = self->last_byte_us = g_get_monotonic_time();
  self->next_ping_us = self->connected_us + 200 * 1000;
  self->state = RS_SOURCE_STATE_CONNECTING;
  self->health.rtt_s = NAN;
  g_atomic_int_set(&self->stop, 0);
  g_mutex_lock(&self->lock);
  emit_event_locked(self, RS_EVENT_CONNECTED, self->baud, self->path);
  g_mutex_unlock(&self->lock);
  self->thread = g_thread_new("rs-link", reader_thread, self);
  start_publishing(self);
  return TRUE;
}

void rs_link_source_set_read_pace(RsLinkSource *self, guint ms) {
  g_return_if_fail(RS_IS_LINK_SOURCE(self));
  g_atomic_int_set(&self->read_pace_ms, (gint)MIN(ms, 50u));
}

void rs_link_source_set_publish_interval(RsLinkSource *self, guint ms) {
  g_return_if_fail(RS_IS_LINK_SOURCE(self));
  ms = CLAMP(ms, 10u, 1000u);
  if (ms == self->publish_ms)
    return;
  self->publish_ms = ms;
  if (self->publish) {
    g_source_destroy(self->publish);
    g_clear_pointer(&self->publish, g_source_unref);
    start_publishing(self);
  }
}

static void wake_reader(RsLinkSource *self) {
  if (self->wake[1] >= 0) {
    guint8 b = 1;
    if (write(self->wake[1], &b, 1) < 0) {
      /* full pipe: the reader is awake anyway */
    }
  }
}

static void finish_recording(RsLinkSource *self, const char *why, GError **error) {
  g_mutex_lock(&self->lock);
  RsRecorder *r = self->recorder;
  if (r && !self->recorder_failed) {
    push_counters_locked(self);
    emit_event_locked(self, RS_EVENT_RECORDING_STOPPED, 0, why);
  } else if (r) {
    emit_event_locked(self, RS_EVENT_RECORDING_STOPPED, 0, why);
  }
  self->recorder = NULL;
  self->recorder_failed = FALSE;
  self->health.recording = FALSE;
  self->health.session = 0;
  g_mutex_unlock(&self->lock);
  if (!r)
    return;
  rs_recorder_finish(r, error);
  if (self->session_pub) {
    self->session_pub = 0;
    g_object_notify(G_OBJECT(self), "session");
  }
}

void rs_link_source_stop(RsLinkSource *self) {
  g_return_if_fail(RS_IS_LINK_SOURCE(self));
  if (!self->thread)
    return;
  finish_recording(self, "the link was stopped", NULL);
  g_atomic_int_set(&self->stop, 1);
  wake_reader(self);
  g_thread_join(self->thread);
  self->thread = NULL;
  rs_serial_close(self->serial);
  self->serial = NULL;
  close(self->wake[0]);
  close(self->wake[1]);
  self->wake[0] = self->wake[1] = -1;
  g_mutex_lock(&self->lock);
  self->state = RS_SOURCE_STATE_ENDED;
  g_mutex_unlock(&self->lock);
  publish(self); /* the last samples and the state */
  if (self->publish) {
    g_source_destroy(self->publish);
    g_clear_pointer(&self->publish, g_source_unref);
  }
}

void rs_link_source_set_location(RsLinkSource *self, const RsLocation *where) {
  g_return_if_fail(RS_IS_LINK_SOURCE(self));
  if (where && where->known)
    self->location = *where;
  else
    memset(&self->location, 0, sizeof self->location);
}

gboolean rs_link_source_start_recording(RsLinkSource *self, const char *db_path, const char *notes,
                                        gint64 *session_id, GError **error) {
  g_return_val_if_fail(RS_IS_LINK_SOURCE(self), FALSE);
  if (self->recorder) {
    g_set_error_literal(error, G_IO_ERROR, G_IO_ERROR_EXISTS, "already recording");
    return FALSE;
  }
  g_autofree char *path = rs_store_resolve_path(db_path);
  RsSessionParams p = {
      .origin = "live",
      .port = self->path,
      .usb_serial = self->usb_serial,
      .baud = self->baud,
      .notes = notes,
      .axes = self->axes_text,
      .location = &self->location,
  };
  RsRecorder *r = rs_recorder_new(path, &p, error);
  if (!r)
    return FALSE;
  gint64 id = rs_recorder_get_session(r);
  g_mutex_lock(&self->lock);
  if (self->thread) {
    gint64 h = host_now(self);
    self->rec_host_offset = h;
    self->rec_t_offset = rs_clock_now(&self->ingest.clock, h);
    self->rec_base = self->ingest.dec.c;
  } else {
    /* before start: the session and the link share their time base,
     * which starts now */
    self->mono_base = g_get_monotonic_time();
    self->rec_host_offset = 0;
    self->rec_t_offset = 0;
    memset(&self->rec_base, 0, sizeof self->rec_base);
  }
  self->recorder = r;
  self->recorder_failed = FALSE;
  self->health.recording = TRUE;
  self->health.session = id;
  emit_event_locked(self, RS_EVENT_RECORDING_STARTED, (double)id, path);
  g_mutex_unlock(&self->lock);
  g_free(self->db_path);
  self->db_path = g_strdup(path);
  g_clear_object(&self->reader);
  self->session_pub = id;
  g_object_notify(G_OBJECT(self), "session");
  if (session_id)
    *session_id = id;
  return TRUE;
}

gboolean rs_link_source_stop_recording(RsLinkSource *self, GError **error) {
  g_return_val_if_fail(RS_IS_LINK_SOURCE(self), FALSE);
  GError *err = NULL;
  finish_recording(self, "stopped", &err);
  if (err) {
    g_propagate_error(error, err);
    return FALSE;
  }
  return TRUE;
}

gboolean rs_link_source_is_recording(RsLinkSource *self) {
  g_return_val_if_fail(RS_IS_LINK_SOURCE(self), FALSE);
  g_mutex_lock(&self->lock);
  gboolean r = self->recorder != NULL && !self->recorder_failed;
  g_mutex_unlock(&self->lock);
  return r;
}

gboolean rs_link_source_send_command(RsLinkSource *self, const rs_cmd *cmd, GError **error) {
  g_return_val_if_fail(RS_IS_LINK_SOURCE(self), FALSE);
  g_return_val_if_fail(cmd != NULL, FALSE);
  if (!self->thread) {
    g_set_error_literal(error, G_IO_ERROR, G_IO_ERROR_NOT_CONNECTED, "the link is not started");
    return FALSE;
  }
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_CMD;
  m.u.cmd = *cmd;
  g_mutex_lock(&self->lock);
  m.seq = self->cmd_seq++;
  gboolean connected = self->serial != NULL;
  g_mutex_unlock(&self->lock);
  m.restart = m.seq < RS_RESTART_WINDOW;
  guint8 f[RS_FRAME_MAX];
  size_t len = rs_encode(&m, f, sizeof f);
  if (!len) {
    g_set_error_literal(error, G_IO_ERROR, G_IO_ERROR_INVALID_ARGUMENT, "invalid command");
    return FALSE;
  }
  if (!connected) {
    g_set_error(error, G_IO_ERROR, G_IO_ERROR_NOT_CONNECTED,
                "%s is not connected (reconnecting): try again", self->path);
    return FALSE;
  }
  g_async_queue_push(self->uplink, g_bytes_new(f, len));
  wake_reader(self);
  return TRUE;
}

const char *rs_link_source_get_path(RsLinkSource *self) { return self->path; }

/* ---- RsSource ---- */

static RsSourceState get_state(RsSource *src) { return RS_LINK_SOURCE(src)->state_pub; }
static const GError *get_error(RsSource *src) { return RS_LINK_SOURCE(src)->error_pub; }
static gint64 get_session(RsSource *src) { return RS_LINK_SOURCE(src)->session_pub; }
static double get_position(RsSource *src) { return RS_LINK_SOURCE(src)->position_pub; }

static gboolean get_health(RsSource *src, RsLinkHealth *out) {
  *out = RS_LINK_SOURCE(src)->health_pub;
  return TRUE;
}

static gboolean read_range(RsSource *src, double t0, double t1, guint kinds, RsSampleFunc fn,
                           gpointer user_data, GError **error) {
  RsLinkSource *self = RS_LINK_SOURCE(src);
  if (!self->session_pub || !self->db_path) {
    g_set_error_literal(error, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED,
                        "the link is not recording: start a recording to read back its samples");
    return FALSE;
  }
  if (!self->reader)
    self->reader = rs_store_open(self->db_path, RS_STORE_OPEN_READ_ONLY, error);
  if (!self->reader)
    return FALSE;
  return rs_store_read_samples(self->reader, self->session_pub, t0, t1, kinds, fn, user_data,
                               error);
}

static void rs_link_source_iface_init(RsSourceInterface *iface) {
  iface->get_state = get_state;
  iface->get_error = get_error;
  iface->get_session = get_session;
  iface->get_position = get_position;
  iface->get_health = get_health;
  iface->read_range = read_range;
}

static void rs_link_source_dispose(GObject *obj) {
  RsLinkSource *self = RS_LINK_SOURCE(obj);
  rs_link_source_stop(self);
  g_clear_object(&self->reader);
  G_OBJECT_CLASS(rs_link_source_parent_class)->dispose(obj);
}

static void rs_link_source_finalize(GObject *obj) {
  RsLinkSource *self = RS_LINK_SOURCE(obj);
  g_free(self->path);
  g_free(self->usb_serial);
  g_free(self->db_path);
  g_clear_error(&self->error);
  g_clear_error(&self->error_pub);
  g_array_unref(self->pending);
  g_async_queue_unref(self->uplink);
  g_main_context_unref(self->owner);
  g_mutex_clear(&self->lock);
  G_OBJECT_CLASS(rs_link_source_parent_class)->finalize(obj);
}

static void rs_link_source_class_init(RsLinkSourceClass *klass) {
  GObjectClass *o = G_OBJECT_CLASS(klass);
  o->dispose = rs_link_source_dispose;
  o->finalize = rs_link_source_finalize;
  rs_source_class_install_properties(o);
}

static void rs_link_source_init(RsLinkSource *self) {
  g_mutex_init(&self->lock);
  self->pending = g_array_sized_new(FALSE, FALSE, sizeof(rs_sample), 256);
  self->uplink = g_async_queue_new_full((GDestroyNotify)g_bytes_unref);
  self->owner = g_main_context_ref_thread_default();
  self->publish_ms = PUBLISH_MS;
  self->wake[0] = self->wake[1] = -1;
  rs_axes_default(&self->axes);
  rs_axes_format(&self->axes, self->axes_text, sizeof self->axes_text);
  self->health.rtt_s = NAN;
}

RsLinkSource *rs_link_source_new(const char *path, guint baud) {
  g_return_val_if_fail(path != NULL, NULL);
  RsLinkSource *self = g_object_new(RS_TYPE_LINK_SOURCE, NULL);
  self->path = g_strdup(path);
  self->baud = baud ? baud : RS_LINK_BAUD_DEFAULT;
  return self;
}
