/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsRecorder: writes one session. Frames, raw bytes, events and counters
 * are queued from any thread and taken by a writer thread, which appends
 * them to the recording's journal beside the library at least every
 * RS_RECORDER_COMMIT_MS (a crash or kill -9 loses at most that much) and
 * folds the journal into the library every RS_RECORDER_FOLD_MS through its
 * own connection, in short WAL transactions (so the file is never damaged,
 * readers see the session grow, and other recorders share the library).
 * A journal a dead recording left is folded in by the next rigscope that
 * opens the library (rs-journal-private.h).
 *
 * A write error (disk full, file gone read-only) stops the recorder: what
 * was written is kept (in the library, or in the journal until there is
 * room), later pushes are dropped, rs_recorder_failed() says what happened.
 *
 * The synchronous variant (rs_recorder_new_sync) writes on the caller's
 * thread in large transactions; `import` uses it.
 */
#pragma once

#include <gio/gio.h>

#include "rs-ingest.h"
#include "rs-sample.h"
#include "rs-store.h"

G_BEGIN_DECLS

#define RS_RECORDER_COMMIT_MS 50
#define RS_RECORDER_FOLD_MS 8000

typedef struct _RsRecorder RsRecorder;

typedef struct {
  const char *origin;     /* "live" or "import" */
  const char *port;       /* path or capture file */
  const char *usb_serial; /* or NULL */
  guint baud;
  const char *notes;          /* or NULL */
  const char *axes;           /* NULL: the default "x,-y,-z" */
  gint64 start_us;            /* Unix µs of the session start; 0: now */
  const RsLocation *location; /* where the rig is, or NULL (rs-store.h) */
} RsSessionParams;

/* Create the session in the library at db_path and start the writer thread. */
RsRecorder *rs_recorder_new(const char *db_path, const RsSessionParams *p, GError **error);
/* The same, writing on the caller's thread (no thread, no timer). */
RsRecorder *rs_recorder_new_sync(const char *db_path, const RsSessionParams *p, GError **error);

gint64 rs_recorder_get_session(RsRecorder *r);

/* Queue a frame (msg is copied) with its session times. */
void rs_recorder_push_frame(RsRecorder *r, const rs_frame_event *f);
/* Queue received bytes. */
void rs_recorder_push_raw(RsRecorder *r, const guint8 *data, gsize len, gint64 host_us);
/* Queue an event (rs_event_kind) at session times t_us / host_us. */
void rs_recorder_push_event(RsRecorder *r, guint kind, gint64 t_us, gint64 host_us, double value,
                            const char *text);
/* Queue a snapshot of the decoder counters (and the last round trip [s],
 * NAN when none). */
void rs_recorder_push_counters(RsRecorder *r, const rs_counters *c, gint64 host_us, double rtt_s);

/* TRUE when the recorder has stopped on a write error; *error gets a copy. */
gboolean rs_recorder_failed(RsRecorder *r, GError **error);

/* Write everything queued, close the session (end time, totals), join the
 * thread and free. FALSE with error when anything could not be written
 * (the committed part is kept). r is freed in every case. */
gboolean rs_recorder_finish(RsRecorder *r, GError **error);

/* For tests of the disk-full path: the environment variable
 * RIGSCOPE_DEBUG=max-pages=N (rs-debug.h) limits the recorder's connection to N pages
 * (PRAGMA max_page_count), as if the disk were full beyond them. */

G_END_DECLS
