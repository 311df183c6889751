/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsSource: the one interface every consumer of samples uses (the GUI, the
 * model and calibration front ends, the CLI). Implemented by RsLinkSource
 * (live, rs-link.h) and RsReplaySource (a recorded session, rs-replay.h),
 * so a consumer works on either without knowing which.
 *
 * Threads: an RsSource is used from the thread whose main context was the
 * thread default when it was created (the "owner context", normally the
 * main thread). Every signal is emitted there; every function must be
 * called there.
 *
 * Delivery: samples come in batches through the "samples" signal, in time
 * order within a kind (across kinds, a live batch follows arrival order).
 * Live sources emit a batch about every 50 ms; a replay emits what falls in
 * each tick of its clock. Events (connections, gaps, recording) travel in
 * the same stream as RS_SAMPLE_EVENT samples.
 *
 * Errors that happen while running (port gone, disk full, wrong baud...)
 * set the "error" property (notify::error) to a GError whose message says
 * what to do; the source keeps running when it can (a live link retries, a
 * recording that hit a full disk stops recording but keeps the link).
 */
#pragma once

#include <glib-object.h>

#include "rs-sample.h"

G_BEGIN_DECLS

typedef enum {
  RS_SOURCE_STATE_IDLE = 0,     /* created, not started */
  RS_SOURCE_STATE_CONNECTING,   /* live: port open, no valid frame yet */
  RS_SOURCE_STATE_LIVE,         /* live: frames arriving */
  RS_SOURCE_STATE_RECONNECTING, /* live: port gone, retrying (session kept) */
  RS_SOURCE_STATE_REPLAYING,    /* replay: playing */
  RS_SOURCE_STATE_PAUSED,       /* replay: paused (after open, seek, step) */
  RS_SOURCE_STATE_ENDED         /* replay at its end; live stopped */
} RsSourceState;

GType rs_source_state_get_type(void);
#define RS_TYPE_SOURCE_STATE (rs_source_state_get_type())
/* "idle", "connecting", "live", "reconnecting", "replaying", "paused", "ended" */
const char *rs_source_state_name(RsSourceState s);

/* Link health of a live source (all zero with rtt_s NAN for a replay). */
typedef struct {
  double frames_per_s;  /* accepted frames per second, last 2 s */
  double bytes_per_s;   /* bytes received per second, last 2 s */
  double lost_pct;      /* lost / (accepted + lost) over the last 10 s, % */
  double rtt_s;         /* last PING → ACK round trip [s]; NAN: none yet */
  double since_frame_s; /* time since the last accepted frame [s] */
  double retry_in_s;    /* RECONNECTING: time to the next attempt [s] */
  guint64 bytes_in;     /* since the link was started */
  guint64 frames_ok;
  guint64 lost_frames;        /* missing from sequence gaps */
  guint64 integrity_failures; /* candidate frames rejected */
  guint64 restarts;           /* rig restarts seen */
  guint reconnects;           /* times the port came back */
  gboolean wrong_baud;        /* bytes arrive but no valid frame: check the baud */
  gboolean recording;         /* a session is being written */
  gint64 session;             /* its id, 0 when not recording */
} RsLinkHealth;

/* Called once per sample by the synchronous range reads; return FALSE to
 * stop early. The sample is valid only during the call. */
typedef gboolean (*RsSampleFunc)(const rs_sample *s, gpointer user_data);

#define RS_TYPE_SOURCE (rs_source_get_type())
G_DECLARE_INTERFACE(RsSource, rs_source, RS, SOURCE, GObject)

struct _RsSourceInterface {
  GTypeInterface parent_iface;

  /* all sources */
  RsSourceState (*get_state)(RsSource *self);
  const GError *(*get_error)(RsSource *self);
  gint64 (*get_session)(RsSource *self);
  gboolean (*read_range)(RsSource *self, double t0, double t1, guint kinds, RsSampleFunc fn,
                         gpointer user_data, GError **error);
  /* live (optional: the defaults say "not live") */
  gboolean (*get_health)(RsSource *self, RsLinkHealth *out);
  /* replay (optional: the defaults fail with G_IO_ERROR_NOT_SUPPORTED) */
  double (*get_position)(RsSource *self);
  double (*get_duration)(RsSource *self);
  double (*get_speed)(RsSource *self);
  gboolean (*seek)(RsSource *self, double t, GError **error);
  gboolean (*play)(RsSource *self, GError **error);
  gboolean (*pause)(RsSource *self, GError **error);
  gboolean (*set_speed)(RsSource *self, double speed, GError **error);
  guint (*step)(RsSource *self, int n);
};

/*
 * Signals (all on the owner context):
 *   "samples" (const rs_sample *samples, guint n_samples)
 *       A batch; the array is valid only during the emission.
 *   "health" (void)
 *       Live: about once per second, after the counters changed;
 *       read them with rs_source_get_health().
 * Properties (read-only, notify on change):
 *   "state"    RsSourceState
 *   "error"    GError (boxed), NULL when none
 *   "position" double, replay position [s] (live: newest rig time)
 *   "duration" double, replay session length [s] (live: 0)
 *   "speed"    double, replay speed (live: 1)
 *   "session"  gint64, the session replayed or being recorded (0: none)
 */

/* The current state. */
RsSourceState rs_source_get_state(RsSource *self);

/* The last runtime error, or NULL. Owned by the source: valid until the
 * next notify::error. */
const GError *rs_source_get_error(RsSource *self);

/* The session this source replays or records, 0 when none. */
gint64 rs_source_get_session(RsSource *self);

/* TRUE for a live link. */
gboolean rs_source_is_live(RsSource *self);

/* Live: fill *out and return TRUE. Replay: zero *out (rtt_s NAN) and
 * return FALSE. */
gboolean rs_source_get_health(RsSource *self, RsLinkHealth *out);

/*
 * Replay position and length [s] of rig time, and the playing speed. A live
 * source answers the newest rig time, 0 and 1.
 */
double rs_source_get_position(RsSource *self);
double rs_source_get_duration(RsSource *self);
double rs_source_get_speed(RsSource *self);

/*
 * Replay controls. seek() moves to time t (clamped to [0, duration]) and
 * keeps playing or paused as before; the next batch starts at t. play()
 * from ENDED restarts at 0. set_speed() accepts 0.1 to 50 (else
 * G_IO_ERROR_INVALID_ARGUMENT). Live sources fail with
 * G_IO_ERROR_NOT_SUPPORTED.
 */
gboolean rs_source_seek(RsSource *self, double t, GError **error);
gboolean rs_source_play(RsSource *self, GError **error);
gboolean rs_source_pause(RsSource *self, GError **error);
gboolean rs_source_set_speed(RsSource *self, double speed, GError **error);

/*
 * Replay: pause, then move n samples (of any kind) forward (n > 0) or back
 * (n < 0). Forward emits the samples passed over in one "samples" batch;
 * back emits the sample arrived at. The position becomes that sample's
 * time. Returns how many samples it moved (fewer at either end); live: 0.
 */
guint rs_source_step(RsSource *self, int n);

/*
 * Synchronous read for offline consumers (`calibrate --session N`, model
 * comparison, charts filling a window): calls fn for every sample of the
 * kinds in the mask (RS_KIND(...) bits) with t0 <= t < t1, in time order
 * across kinds (ties: imu, mag, range, status, text, event). Use -INFINITY
 * / INFINITY for everything. A replay reads its session; a live source
 * reads what its recording has committed so far (G_IO_ERROR_NOT_SUPPORTED
 * when not recording). Returns FALSE with error set on a store error;
 * stopping early through fn is not an error.
 */
gboolean rs_source_read_range(RsSource *self, double t0, double t1, guint kinds, RsSampleFunc fn,
                              gpointer user_data, GError **error);

/* For implementations: emit "samples" / "health". */
void rs_source_emit_samples(RsSource *self, const rs_sample *samples, guint n);
void rs_source_emit_health(RsSource *self);

/* For implementations, in class_init: override the interface's properties
 * on klass and answer them through the interface's getters (klass must
 * have no properties of its own; it still notifies their changes). */
void rs_source_class_install_properties(GObjectClass *klass);

G_END_DECLS
