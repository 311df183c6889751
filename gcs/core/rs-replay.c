/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsReplaySource (rs-replay.h). The cursor is a rig time in µs plus how
 * many samples at exactly that time were already delivered, so stepping
 * never repeats or skips samples that share a timestamp. Playing reads
 * each tick's range [cursor, clock) straight from the store's time index.
 */
#include "rs-replay.h"

#include <gio/gio.h>
#include <math.h>
#include <string.h>

#define TICK_MS 20

struct _RsReplaySource {
  GObject parent_instance;
  RsStore *store;
  RsSessionInfo *info;
  gint64 duration_us;
  RsSourceState state;
  double speed;
  gint64 pos_us;                        /* cursor */
  guint skip;                           /* samples at pos_us already delivered */
  gint64 anchor_pos_us, anchor_mono_us; /* the clock: pos = anchor + (now - mono) · speed */
  GMainContext *owner;
  GSource *timer;
  GError *error;
};

static void rs_replay_source_iface_init(RsSourceInterface *iface);

G_DEFINE_FINAL_TYPE_WITH_CODE(RsReplaySource, rs_replay_source, G_TYPE_OBJECT,
                              G_IMPLEMENT_INTERFACE(RS_TYPE_SOURCE, rs_replay_source_iface_init))

/* µs of a time in s. A library may hold any time (a hostile file: a
 * session of 2^63 µs made this conversion undefined): clamped to ±2^62 µs,
 * which leaves room for the arithmetic on it. */
static gint64 us_of(double t) {
  const double lim = 4611686018427387904.0; /* 2^62 */
  double us = floor(t * 1e6 + 0.5);
  if (isnan(us))
    return 0;
  return us >= lim ? (gint64)lim : us <= -lim ? -(gint64)lim : (gint64)us;
}

typedef struct {
  GArray *out;
  gint64 at_us; /* skip the first `skip` samples with this time */
  guint skip;
  guint limit; /* stop after this many (0: no limit) */
} collect_ctx;

static gboolean collect(const rs_sample *s, gpointer data) {
  collect_ctx *c = data;
  if (c->skip > 0 && us_of(s->t) == c->at_us) {
    c->skip--;
    return TRUE;
  }
  c->skip = 0;
  g_array_append_vals(c->out, s, 1);
  return c->limit == 0 || c->out->len < c->limit;
}

static void set_error(RsReplaySource *self, GError *err) {
  g_clear_error(&self->error);
  self->error = err;
  g_object_notify(G_OBJECT(self), "error");
}

static void set_state(RsReplaySource *self, RsSourceState s) {
  if (self->state == s)
    return;
  self->state = s;
  g_object_notify(G_OBJECT(self), "state");
}

static void stop_timer(RsReplaySource *self) {
  if (self->timer) {
    g_source_destroy(self->timer);
    g_clear_pointer(&self->timer, g_source_unref);
  }
}

/* Deliver [cursor, to_us) (everything after the cursor when to_end) and
 * move the cursor there. */
static void deliver_until(RsReplaySource *self, gint64 to_us, gboolean to_end) {
  g_autoptr(GArray) batch = g_array_new(FALSE, FALSE, sizeof(rs_sample));
  collect_ctx c = {.out = batch, .at_us = self->pos_us, .skip = self->skip};
  GError *err = NULL;
  double t1 = to_end ? INFINITY : to_us * 1e-6;
  if (!rs_store_read_samples(self->store, self->info->id, self->pos_us * 1e-6, t1, RS_KINDS_ALL,
                             collect, &c, &err)) {
    set_error(self, err);
    return;
  }
  if (to_end) {
    self->pos_us = self->duration_us;
    /* what sits at the end was delivered */
    self->skip = 0;
    for (guint i = batch->len; i > 0; i--) {
      if (us_of(g_array_index(batch, rs_sample, i - 1).t) != self->pos_us)
        break;
      self->skip++;
    }
  } else {
    self->pos_us = to_us;
    self->skip = 0;
  }
  g_object_ref(self);
  rs_source_emit_samples(RS_SOURCE(self), (const rs_sample *)(void *)batch->data, batch->len);
  g_object_notify(G_OBJECT(self), "position");
  g_object_unref(self);
}

static gboolean tick(gpointer data) {
  RsReplaySource *self = data;
  gint64 now = g_get_monotonic_time();
  gint64 target = self->anchor_pos_us + (gint64)((now - self->anchor_mono_us) * self->speed);
  if (target >= self->duration_us) {
    deliver_until(self, self->duration_us, TRUE);
    g_clear_pointer(&self->timer, g_source_unref);
    set_state(self, RS_SOURCE_STATE_ENDED);
    return G_SOURCE_REMOVE;
  }
  if (target > self->pos_us)
    deliver_until(self, target, FALSE);
  return G_SOURCE_CONTINUE;
}

static void reanchor(RsReplaySource *self) {
  self->anchor_pos_us = self->pos_us;
  self->anchor_mono_us = g_get_monotonic_time();
}

/* ---- RsSource ---- */

static RsSourceState get_state(RsSource *src) { return RS_REPLAY_SOURCE(src)->state; }
static const GError *get_error(RsSource *src) { return RS_REPLAY_SOURCE(src)->error; }
static gint64 get_session(RsSource *src) {
  RsReplaySource *self = RS_REPLAY_SOURCE(src);
  return self->info ? self->info->id : 0;
}
static double get_position(RsSource *src) { return RS_REPLAY_SOURCE(src)->pos_us * 1e-6; }
static double get_duration(RsSource *src) { return RS_REPLAY_SOURCE(src)->duration_us * 1e-6; }
static double get_speed(RsSource *src) { return RS_REPLAY_SOURCE(src)->speed; }

static gboolean seek(RsSource *src, double t, GError **error) {
  RsReplaySource *self = RS_REPLAY_SOURCE(src);
  if (isnan(t)) {
    g_set_error_literal(error, G_IO_ERROR, G_IO_ERROR_INVALID_ARGUMENT, "seek to NaN");
    return FALSE;
  }
  gint64 to = t <= 0 ? 0 : t >= self->duration_us * 1e-6 ? self->duration_us : us_of(t);
  self->pos_us = to;
  self->skip = 0;
  reanchor(self);
  if (self->state == RS_SOURCE_STATE_ENDED)
    set_state(self, RS_SOURCE_STATE_PAUSED);
  g_object_notify(G_OBJECT(self), "position");
  return TRUE;
}

static gboolean play(RsSource *src, GError **error) {
  RsReplaySource *self = RS_REPLAY_SOURCE(src);
  if (self->state == RS_SOURCE_STATE_REPLAYING)
    return TRUE;
  if (self->state == RS_SOURCE_STATE_ENDED || self->pos_us >= self->duration_us) {
    self->pos_us = 0;
    self->skip = 0;
    g_object_notify(G_OBJECT(self), "position");
  }
  reanchor(self);
  self->timer = g_timeout_source_new(TICK_MS);
  g_source_set_callback(self->timer, tick, self, NULL);
  g_source_set_name(self->timer, "rs-replay tick");
  g_source_attach(self->timer, self->owner);
  set_state(self, RS_SOURCE_STATE_REPLAYING);
  return TRUE;
}

static gboolean pause_(RsSource *src, GError **error) {
  RsReplaySource *self = RS_REPLAY_SOURCE(src);
  if (self->state != RS_SOURCE_STATE_REPLAYING)
    return TRUE;
  /* deliver what the clock has passed, then stop it */
  if (self->timer && tick(self) == G_SOURCE_CONTINUE)
    stop_timer(self);
  if (self->state == RS_SOURCE_STATE_REPLAYING)
    set_state(self, RS_SOURCE_STATE_PAUSED);
  return TRUE;
}

static gboolean set_speed(RsSource *src, double speed, GError **error) {
  RsReplaySource *self = RS_REPLAY_SOURCE(src);
  if (!(speed >= RS_REPLAY_SPEED_MIN - 1e-9 && speed <= RS_REPLAY_SPEED_MAX + 1e-9)) {
    g_set_error(error, G_IO_ERROR, G_IO_ERROR_INVALID_ARGUMENT,
                "a replay speed is between %.1f and %.0f (not %g)", RS_REPLAY_SPEED_MIN,
                RS_REPLAY_SPEED_MAX, speed);
    return FALSE;
  }
  if (self->state == RS_SOURCE_STATE_REPLAYING)
    tick(self);
  self->speed = speed;
  reanchor(self);
  g_object_notify(G_OBJECT(self), "speed");
  return TRUE;
}

static guint step_forward(RsReplaySource *self, guint n) {
  g_autoptr(GArray) batch = g_array_new(FALSE, FALSE, sizeof(rs_sample));
  collect_ctx c = {.out = batch, .at_us = self->pos_us, .skip = self->skip, .limit = n};
  GError *err = NULL;
  if (!rs_store_read_samples(self->store, self->info->id, self->pos_us * 1e-6, INFINITY,
                             RS_KINDS_ALL, collect, &c, &err)) {
    set_error(self, err);
    return 0;
  }
  if (batch->len == 0)
    return 0;
  gint64 last = us_of(g_array_index(batch, rs_sample, batch->len - 1).t);
  guint same = 0;
  for (guint i = batch->len; i > 0 && us_of(g_array_index(batch, rs_sample, i - 1).t) == last; i--)
    same++;
  self->skip = last == self->pos_us ? self->skip + same : same;
  self->pos_us = last;
  g_object_ref(self);
  rs_source_emit_samples(RS_SOURCE(self), (const rs_sample *)(void *)batch->data, batch->len);
  g_object_notify(G_OBJECT(self), "position");
  g_object_unref(self);
  return batch->len;
}

static guint step_back(RsReplaySource *self, guint n) {
  /* the samples before the cursor: those with t < pos, then the first
   * `skip` at pos; widen the window until there are n of them */
  for (gint64 window = 1000000;; window *= 4) {
    gint64 from = self->pos_us - window;
    g_autoptr(GArray) got = g_array_new(FALSE, FALSE, sizeof(rs_sample));
    collect_ctx c = {.out = got};
    GError *err = NULL;
    if (!rs_store_read_samples(self->store, self->info->id, from * 1e-6, (self->pos_us + 1) * 1e-6,
                               RS_KINDS_ALL, collect, &c, &err)) {
      set_error(self, err);
      return 0;
    }
    /* drop the samples at pos not yet delivered */
    guint at_pos = 0;
    for (guint i = got->len; i > 0 && us_of(g_array_index(got, rs_sample, i - 1).t) == self->pos_us;
         i--)
      at_pos++;
    guint before = got->len - at_pos + MIN(self->skip, at_pos);
    /* "before" counts the delivered ones; the current sample is the last
     * of them, so moving back n lands on index before - 1 - n */
    if (before > n || from <= 0) {
      if (before <= 1)
        return 0;
      guint moved = MIN(n, before - 1);
      guint idx = before - 1 - moved;
      const rs_sample *s = &g_array_index(got, rs_sample, idx);
      gint64 t = us_of(s->t);
      guint same = 0;
      for (guint i = idx + 1; i > 0 && us_of(g_array_index(got, rs_sample, i - 1).t) == t; i--)
        same++;
      self->pos_us = t;
      self->skip = same;
      rs_sample copy = *s;
      g_object_ref(self);
      rs_source_emit_samples(RS_SOURCE(self), &copy, 1);
      g_object_notify(G_OBJECT(self), "position");
      g_object_unref(self);
      return moved;
    }
  }
}

static guint step(RsSource *src, int n) {
  RsReplaySource *self = RS_REPLAY_SOURCE(src);
  pause_(src, NULL);
  if (self->state == RS_SOURCE_STATE_ENDED)
    set_state(self, RS_SOURCE_STATE_PAUSED);
  if (n > 0)
    return step_forward(self, (guint)n);
  if (n < 0)
    return step_back(self, (guint)-n);
  return 0;
}

static gboolean read_range(RsSource *src, double t0, double t1, guint kinds, RsSampleFunc fn,
                           gpointer user_data, GError **error) {
  RsReplaySource *self = RS_REPLAY_SOURCE(src);
  return rs_store_read_samples(self->store, self->info->id, t0, t1, kinds, fn, user_data, error);
}

static void rs_replay_source_iface_init(RsSourceInterface *iface) {
  iface->get_state = get_state;
  iface->get_error = get_error;
  iface->get_session = get_session;
  iface->get_position = get_position;
  iface->get_duration = get_duration;
  iface->get_speed = get_speed;
  iface->seek = seek;
  iface->play = play;
  iface->pause = pause_;
  iface->set_speed = set_speed;
  iface->step = step;
  iface->read_range = read_range;
}

/* ---- GObject ---- */

static void rs_replay_source_dispose(GObject *obj) {
  RsReplaySource *self = RS_REPLAY_SOURCE(obj);
  stop_timer(self);
  g_clear_object(&self->store);
  G_OBJECT_CLASS(rs_replay_source_parent_class)->dispose(obj);
}

static void rs_replay_source_finalize(GObject *obj) {
  RsReplaySource *self = RS_REPLAY_SOURCE(obj);
  rs_session_info_free(self->info);
  g_clear_error(&self->error);
  g_main_context_unref(self->owner);
  G_OBJECT_CLASS(rs_replay_source_parent_class)->finalize(obj);
}

static void rs_replay_source_class_init(RsReplaySourceClass *klass) {
  GObjectClass *o = G_OBJECT_CLASS(klass);
  o->dispose = rs_replay_source_dispose;
  o->finalize = rs_replay_source_finalize;
  rs_source_class_install_properties(o);
}

static void rs_replay_source_init(RsReplaySource *self) {
  self->state = RS_SOURCE_STATE_PAUSED;
  self->speed = 1.0;
  self->owner = g_main_context_ref_thread_default();
}

RsReplaySource *rs_replay_source_new(RsStore *store, gint64 session, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(store), NULL);
  RsSessionInfo *info = rs_store_get_session(store, session, error);
  if (!info)
    return NULL;
  RsReplaySource *self = g_object_new(RS_TYPE_REPLAY_SOURCE, NULL);
  self->store = g_object_ref(store);
  self->info = info;
  self->duration_us = us_of(info->duration_s);
  return self;
}

const RsSessionInfo *rs_replay_source_get_info(RsReplaySource *self) {
  g_return_val_if_fail(RS_IS_REPLAY_SOURCE(self), NULL);
  return self->info;
}
