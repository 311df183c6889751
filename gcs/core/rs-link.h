/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsLinkSource: the live link, an RsSource (rs-source.h).
 *
 * A reader thread polls the port, feeds the decoder, converts frames to
 * samples and hands them to the owner context in batches (about every
 * 50 ms); it also passes frames, raw bytes and events to the recorder when
 * recording. Reads never block the main loop.
 *
 * When the port disappears the link keeps its session: state RECONNECTING,
 * a DISCONNECTED event, retries every 100 ms to the same device (same USB
 * serial number under any name, else the same path), then RECONNECTED with
 * the gap length. It pings the rig once per second for the round-trip
 * time. Bytes without any valid frame for 3 s raise the wrong-baud hint.
 */
#pragma once

#include "rs-source.h"
#include "rs-convert.h"
#include "rs-store.h"

G_BEGIN_DECLS

#define RS_TYPE_LINK_SOURCE (rs_link_source_get_type())
G_DECLARE_FINAL_TYPE(RsLinkSource, rs_link_source, RS, LINK_SOURCE, GObject)

#define RS_LINK_BAUD_DEFAULT 9600u

/* Errors a running link reports through the "error" property (the port's
 * own errors at start are RS_SERIAL_ERRORs). */
#define RS_LINK_ERROR (rs_link_error_quark())
GQuark rs_link_error_quark(void);
typedef enum {
  RS_LINK_ERROR_WRONG_BAUD, /* bytes arrive, no valid frame for 3 s */
  RS_LINK_ERROR_SILENT,     /* the port is open but no byte came for 5 s */
  RS_LINK_ERROR_PORT_LOST,  /* the port went away: reconnecting */
} RsLinkError;

/* A link to the port at path (not opened yet). baud 0: 9600. */
RsLinkSource *rs_link_source_new(const char *path, guint baud);

/* The axis mapping applied to live samples and stored with recordings
 * ("x,-y,-z" by default). Call before start. FALSE when text is invalid. */
gboolean rs_link_source_set_axes(RsLinkSource *self, const char *text, GError **error);
/* Where the rig is: stored with the sessions recorded from now on (NULL or
 * known FALSE: none). */
void rs_link_source_set_location(RsLinkSource *self, const RsLocation *where);

/*
 * Open the port and start reading. Fails (RS_SERIAL_ERROR, with the action
 * to take) when the port cannot be opened now: missing, busy, permission.
 * After a successful start, later losses of the port are retried, not
 * reported as failures.
 */
gboolean rs_link_source_start(RsLinkSource *self, GError **error);
/* Read the port at most every ms milliseconds (at most 50; default 0:
 * whenever bytes come; may change while reading). A pty hands bytes over
 * as they come, a wake-up each (a thousand a second at 9600 bps, most of
 * an idle GUI's CPU); a display needs no finer than its batches (50 ms).
 * Received times and the round trip get up to ms coarser. */
void rs_link_source_set_read_pace(RsLinkSource *self, guint ms);
/* Hand the samples to the owner's context every ms milliseconds (10 to
 * 1000; default 50; may change while reading, from the owner's context):
 * slower while nothing shows them spares the owner wake-ups. */
void rs_link_source_set_publish_interval(RsLinkSource *self, guint ms);

/* Stop reading and close the port (stops a recording first). State ENDED. */
void rs_link_source_stop(RsLinkSource *self);

/*
 * Record into the library at db_path (see rs_store_resolve_path()) as a new
 * session; *session_id gets its id. Called before rs_link_source_start(),
 * the recording holds everything from the first byte and shares the link's
 * time base; called later, session times count from this call. Fails with RS_STORE_ERROR when the
 * library cannot be written. A recording that fails later (disk full) stops
 * by itself: "error" is set, a RECORDING_STOPPED event is emitted, what was
 * written is kept, and the link goes on.
 */
gboolean rs_link_source_start_recording(RsLinkSource *self, const char *db_path, const char *notes,
                                        gint64 *session_id, GError **error);
/* Flush and close the session (its end time is set). FALSE with error when
 * the recording had failed (the error says why); the data is kept. */
gboolean rs_link_source_stop_recording(RsLinkSource *self, GError **error);
gboolean rs_link_source_is_recording(RsLinkSource *self);

/* Send an uplink command (a CMD frame); the ACK comes back as an ACK event.
 * FALSE when the port is not open. */
gboolean rs_link_source_send_command(RsLinkSource *self, const rs_cmd *cmd, GError **error);

const char *rs_link_source_get_path(RsLinkSource *self);

G_END_DECLS
