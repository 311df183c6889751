/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * RsStore: the session library, one SQLite file (rigscope.db).
 *
 * Location: rs_store_resolve_path(NULL) gives $RIGSCOPE_DB, else
 * $XDG_DATA_HOME/rigscope/rigscope.db (~/.local/share/...).
 *
 * The file is untrusted (it may come from anyone): it is opened in
 * defensive mode with trusted_schema off, no extension loading, and only
 * bound parameters. A file that is not ours, damaged, or from a newer
 * rigscope fails to open with an RS_STORE_ERROR that says so.
 *
 * Contents: sessions (start, end, port, baud, firmware version, notes, axis
 * mapping), accepted frames, typed sample tables in raw counts with rig and
 * host time, the raw received bytes in chunks (a newer decoder can decode
 * any session again), link events and counters, and calibrations.
 * README.md in this folder documents the schema.
 *
 * Threads: an RsStore is one connection; use it from one thread at a time.
 * Recording writes through its own connection on a writer thread
 * (rs-recorder.h), and WAL mode lets readers see committed data meanwhile.
 */
#pragma once

#include <gio/gio.h>

#include "rs-source.h"

G_BEGIN_DECLS

#define RS_STORE_SCHEMA_VERSION 3
/* The oldest version a read-only opening still reads as it is (2: before
 * the sessions' locations, which then read as unknown). */
#define RS_STORE_READ_COMPAT_VERSION 2
/* PRAGMA application_id of our files: "RIGS" */
#define RS_STORE_APPLICATION_ID 0x52494753

#define RS_STORE_ERROR (rs_store_error_quark())
GQuark rs_store_error_quark(void);

typedef enum {
  RS_STORE_ERROR_FOREIGN,   /* an SQLite file of another program */
  RS_STORE_ERROR_CORRUPT,   /* not a database, or damaged */
  RS_STORE_ERROR_NEWER,     /* written by a newer rigscope: upgrade */
  RS_STORE_ERROR_READ_ONLY, /* the file or its folder cannot be written */
  RS_STORE_ERROR_FULL,      /* disk full (or the size limit was reached) */
  RS_STORE_ERROR_NOT_FOUND, /* no such session / calibration / file */
  RS_STORE_ERROR_BUSY,      /* locked by another program for too long */
  RS_STORE_ERROR_INVALID,   /* a bad argument (e.g. an axis mapping) */
  RS_STORE_ERROR_FAILED     /* anything else; the message has SQLite's words */
} RsStoreError;

typedef enum {
  RS_STORE_OPEN_DEFAULT = 0,        /* read-write, create when missing */
  RS_STORE_OPEN_READ_ONLY = 1 << 0, /* never write; fail when missing */
  RS_STORE_OPEN_NO_CREATE = 1 << 1, /* read-write but fail when missing */
} RsStoreOpenFlags;

#define RS_TYPE_STORE (rs_store_get_type())
G_DECLARE_FINAL_TYPE(RsStore, rs_store, RS, STORE, GObject)

/* The library path to use: option if not NULL/empty, else $RIGSCOPE_DB,
 * else the XDG default. Free with g_free(). */
char *rs_store_resolve_path(const char *option);

/*
 * Open (and create or migrate) the library at path. Creates missing parent
 * folders when creating. Errors: RS_STORE_ERROR_* with a sentence naming
 * the file and what to do.
 */
RsStore *rs_store_open(const char *path, RsStoreOpenFlags flags, GError **error);
const char *rs_store_get_path(RsStore *self);
gboolean rs_store_is_read_only(RsStore *self);

/* ---- sessions ---------------------------------------------------------------- */

typedef struct {
  gint64 id;
  gint64 start_us;   /* host wall clock (Unix µs) at the session start */
  gint64 end_us;     /* 0 while recording, or when the recorder died */
  char *origin;      /* "live" or "import" */
  char *port;        /* path (live) or capture file (import) */
  char *usb_serial;  /* the adapter's USB serial number, or NULL */
  guint baud;        /* 0 when unknown */
  char *fw_version;  /* "1.2.3" from the first STATUS, or NULL */
  char *notes;       /* or NULL */
  char *axes;        /* axis mapping, "x,-y,-z" */
  double duration_s; /* newest rig time stored [s] */
  gint64 frames;     /* accepted frames stored */
  gint64 raw_bytes;  /* received bytes stored */
} RsSessionInfo;

void rs_session_info_free(RsSessionInfo *info);
G_DEFINE_AUTOPTR_CLEANUP_FUNC(RsSessionInfo, rs_session_info_free)

/* All sessions, oldest first: a GPtrArray of RsSessionInfo (it frees them). */
GPtrArray *rs_store_list_sessions(RsStore *self, GError **error);
/* The session a command-line argument names: its id ("3") or "last" (the
 * newest). Returns the id, or 0 with RS_STORE_ERROR_NOT_FOUND (no such
 * session) or RS_STORE_ERROR_INVALID (not a session number). */
gint64 rs_store_find_session(RsStore *self, const char *spec, GError **error);
/* One session, or NULL with RS_STORE_ERROR_NOT_FOUND. */
RsSessionInfo *rs_store_get_session(RsStore *self, gint64 id, GError **error);
gboolean rs_store_set_session_notes(RsStore *self, gint64 id, const char *notes, GError **error);
/* Change the axis mapping used when reading the session ("x,-y,-z"). */
gboolean rs_store_set_session_axes(RsStore *self, gint64 id, const char *axes, GError **error);
/* Remove a session and all it holds. RS_STORE_ERROR_BUSY while it is being
 * recorded; RS_STORE_ERROR_NOT_FOUND when there is no such session. */
gboolean rs_store_delete_session(RsStore *self, gint64 id, GError **error);
/* TRUE while a recorder (in any process) is writing the session. */
gboolean rs_store_session_is_recording(RsStore *self, gint64 id);
/* An imported session holding exactly a capture of size bytes whose
 * SHA-256 is sha256 (lower-case hex): its id, or 0 when there is none
 * (error unset) or on an error (error set). */
gint64 rs_store_find_import(RsStore *self, gint64 size, const char *sha256, GError **error);

/* Where a session was recorded (rs-store-location.c). */
typedef struct {
  gboolean known;          /* FALSE: no location (then the rest is 0) */
  double lat_deg, lon_deg; /* geodetic, north and east positive */
  double height_m;         /* above the WGS84 ellipsoid */
} RsLocation;

/* A session's location (known FALSE when it has none, also in a version 2
 * library opened read-only); FALSE with RS_STORE_ERROR_NOT_FOUND when
 * there is no such session. */
gboolean rs_store_get_session_location(RsStore *self, gint64 id, RsLocation *out, GError **error);
/* Set (or with known FALSE clear) it; RS_STORE_ERROR_INVALID for a
 * latitude beyond 90, a longitude beyond 360 or a height beyond 1e8 m. */
gboolean rs_store_set_session_location(RsStore *self, gint64 id, const RsLocation *where,
                                       GError **error);

/* What `info` shows: from the stored frames, events and final counters. */
typedef struct {
  gint64 frames_per_type[RS_MSG_TYPE_COUNT]; /* stored frames by rs_msg_type */
  gint64 frames;                             /* all stored frames */
  gint64 lost_frames;                        /* from sequence gaps (decoder) */
  gint64 integrity_failures;                 /* rejected candidate frames (decoder) */
  gint64 bytes_in;                           /* bytes received */
  gint64 restarts;                           /* rig restarts seen during the session: the decoder's
                                                count (docs/protocol.md), or the restart events of a
                                                session that has no counters */
  gint64 samples[RS_SAMPLE_KIND_COUNT];      /* stored samples by kind */
  guint gaps;                                /* disconnections */
  guint gaps_unclosed;                       /* of which the port never came back */
  double gap_total_s;                        /* their total length [s] */
  double gap_max_s;
  guint wrong_baud_events;
  gint64 rig_frames_sent; /* last STATUS frames_sent (0: none) */
  gint64 rig_tx_dropped;  /* last STATUS tx_dropped */
} RsSessionStats;

gboolean rs_store_get_session_stats(RsStore *self, gint64 id, RsSessionStats *out, GError **error);

/*
 * Samples of a session with t0 <= t < t1 [s] of the kinds in the mask, in
 * time order (ties: imu, mag, range, status, text, event), converted with
 * the session's axis mapping. fn returns FALSE to stop (not an error).
 */
gboolean rs_store_read_samples(RsStore *self, gint64 session, double t0, double t1, guint kinds,
                               RsSampleFunc fn, gpointer user_data, GError **error);
/* The same into a GArray of rs_sample (free with g_array_unref). */
GArray *rs_store_read_samples_array(RsStore *self, gint64 session, double t0, double t1,
                                    guint kinds, GError **error);

/* The raw received bytes of a session in order, in chunks as received;
 * host_us is the session host time of the chunk. */
typedef gboolean (*RsRawFunc)(const guint8 *data, gsize len, gint64 host_us, gpointer user_data);
gboolean rs_store_read_raw(RsStore *self, gint64 session, RsRawFunc fn, gpointer user_data,
                           GError **error);

/* ---- calibrations ------------------------------------------------------------ */

typedef struct {
  gint64 id;
  char *kind;        /* "mag", "accel", "gyro", ... */
  char *json;        /* the calibration as its JSON text (calib/ documents it) */
  gint64 created_us; /* Unix µs */
  gint64 session;    /* session it was fitted on, 0 when none */
  gboolean accepted; /* passed its quality gates / accepted by the user */
} RsCalibration;

void rs_calibration_free(RsCalibration *c);
G_DEFINE_AUTOPTR_CLEANUP_FUNC(RsCalibration, rs_calibration_free)

/* Store a calibration; returns its id (> 0), or 0 with error set. The JSON
 * must be valid UTF-8 (it is stored as given). session 0: none. */
gint64 rs_store_add_calibration(RsStore *self, const char *kind, const char *json, gint64 session,
                                gboolean accepted, GError **error);
/* One by id, or NULL with RS_STORE_ERROR_NOT_FOUND. */
RsCalibration *rs_store_get_calibration(RsStore *self, gint64 id, GError **error);
/* The newest of a kind (only accepted ones when accepted_only), or NULL:
 * with error unset when there is none. */
RsCalibration *rs_store_latest_calibration(RsStore *self, const char *kind, gboolean accepted_only,
                                           GError **error);
/* All (kind NULL) or those of a kind, newest first: GPtrArray of RsCalibration. */
GPtrArray *rs_store_list_calibrations(RsStore *self, const char *kind, GError **error);
gboolean rs_store_set_calibration_accepted(RsStore *self, gint64 id, gboolean accepted,
                                           GError **error);

G_END_DECLS
