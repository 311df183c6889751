/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Export a session, or a time range of it, to CSV in SI units with the
 * unit in every column name (t_s, ax_m_s2, gx_rad_s, mx_uT...; plain names
 * t, ax, gx, mx... on request), in the body frame (x forward, y right,
 * z down). The one CSV writer of sessions: `rigscope-cli export` and the
 * GUI's replay page both call it.
 *
 * Layouts (rows):
 *   wide    one row per IMU block with the newest magnetometer sample held
 *           beside it (rows before the first one are left out) and the
 *           newest range: the input of `calibrate` and `model` as it is
 *   imu     IMU blocks;  mag  magnetometer samples;  range  range samples;
 *   events  link events (gaps, restarts, wrong baud...)
 * Overflowed magnetometer samples are skipped (counted in the summary).
 *
 * The file appears whole or not at all: a regular file (or a new one) is
 * written beside its final name and renamed over it when complete, so a
 * failed or cancelled export leaves whatever was there untouched. "-" is
 * standard output; anything else that is not a regular file (a FIFO,
 * /dev/stdout) is written in place.
 *
 * Threads: rs_export_csv runs in the calling thread on the RsStore given,
 * which that thread must own for the time of the call; rs_export_async
 * runs it in a thread of its own (a GUI's way) and reports back in the
 * caller's main context.
 */
#pragma once

#include <gio/gio.h>

#include "rs-store.h"

G_BEGIN_DECLS

typedef enum {
  RS_EXPORT_WIDE,
  RS_EXPORT_IMU,
  RS_EXPORT_MAG,
  RS_EXPORT_RANGE,
  RS_EXPORT_EVENTS,
  RS_EXPORT_LAYOUT_COUNT
} RsExportLayout;

/* "wide", "imu", "mag", "range", "events"; and back (FALSE when unknown). */
const char *rs_export_layout_name(RsExportLayout layout);
gboolean rs_export_layout_parse(const char *name, RsExportLayout *out);

typedef struct {
  RsExportLayout layout;
  double from, to;      /* rig time [s], from <= t < to; ±INFINITY: the session's ends */
  gboolean plain_names; /* t, ax, ... instead of t_s, ax_m_s2, ... */
} RsExportOptions;

/* wide, the whole session, units in the names. */
void rs_export_options_init(RsExportOptions *opts);

typedef struct {
  guint64 rows;               /* data rows written */
  guint64 skipped_before_mag; /* wide: IMU rows before the first magnetometer sample */
  guint64 skipped_overflow;   /* overflowed magnetometer samples */
} RsExportSummary;

/* How far the export got: fraction 0..1 of the time range, rows written.
 * Called in the exporting thread (rs_export_async: in the caller's main
 * context), about every 1 % and once at the end with 1.0 when the export
 * succeeded. */
typedef void (*RsExportProgressFunc)(double fraction, guint64 rows, gpointer user_data);

/*
 * Export session to path. progress, cancellable and summary may be NULL.
 * Errors (each a sentence saying what to do): G_IO_ERROR_INVALID_ARGUMENT
 * for an empty or NaN range, G_IO_ERROR_CANCELLED when cancelled (nothing
 * written), other G_IO_ERROR codes for the file (permission, no folder,
 * disk full), RS_STORE_ERROR for the library.
 */
gboolean rs_export_csv(RsStore *store, gint64 session, const RsExportOptions *opts,
                       const char *path, RsExportProgressFunc progress, gpointer user_data,
                       GCancellable *cancellable, RsExportSummary *summary, GError **error);

/*
 * The same export in a GTask thread, on a read-only connection of its own
 * to the library at db_path (NULL: rs_store_resolve_path's default);
 * opts NULL: the defaults. progress (may be NULL) is called in the
 * thread-default main context of the caller, in order, never after
 * callback; progress_data must live until callback has run. callback runs
 * there too; it calls rs_export_finish. Cancelling cancellable stops the
 * export with G_IO_ERROR_CANCELLED and nothing written.
 */
void rs_export_async(const char *db_path, gint64 session, const RsExportOptions *opts,
                     const char *path, RsExportProgressFunc progress, gpointer progress_data,
                     GCancellable *cancellable, GAsyncReadyCallback callback, gpointer user_data);
/* TRUE with *summary (may be NULL) filled, or FALSE with rs_export_csv's
 * error, or the library's when it could not be opened. */
gboolean rs_export_finish(GAsyncResult *result, RsExportSummary *summary, GError **error);

G_END_DECLS
