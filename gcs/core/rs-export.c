/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rs-export.h: samples from the store's range read, rows through common/'s
 * CSV writer into a buffer flushed every 64 KiB to a temporary file that
 * is renamed over the target at the end.
 */
#include "rs-export.h"

#include <errno.h>
#include <fcntl.h>
#include <glib/gstdio.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rs_csv.h"

static const char *const layout_names[RS_EXPORT_LAYOUT_COUNT] = {"wide", "imu", "mag", "range",
                                                                 "events"};

const char *rs_export_layout_name(RsExportLayout layout) {
  return layout < RS_EXPORT_LAYOUT_COUNT ? layout_names[layout] : "wide";
}

gboolean rs_export_layout_parse(const char *name, RsExportLayout *out) {
  for (int i = 0; i < RS_EXPORT_LAYOUT_COUNT; i++)
    if (!g_strcmp0(name, layout_names[i])) {
      *out = (RsExportLayout)i;
      return TRUE;
    }
  return FALSE;
}

void rs_export_options_init(RsExportOptions *opts) {
  opts->layout = RS_EXPORT_WIDE;
  opts->from = -INFINITY;
  opts->to = INFINITY;
  opts->plain_names = FALSE;
}

typedef struct {
  RsExportLayout lay;
  FILE *out;
  rs_strbuf buf;
  rs_csv_writer w;
  gboolean has_mag;  /* wide: the session has magnetometer samples */
  gboolean have_mag; /* wide: one was seen */
  rs_sample mag;     /* the newest usable one */
  double range_m;    /* newest distance, NAN when none */
  RsExportSummary sum;
  double from, span; /* for progress */
  double reported;   /* the fraction last reported */
  RsExportProgressFunc progress;
  gpointer progress_data;
  GCancellable *cancellable;
  gboolean cancelled;
  int write_errno;
} export_ctx;

static void write_header(export_ctx *c, gboolean units) {
  /* calib and model read either spelling of the main columns; the others
   * always carry their unit */
  static const char *const wide[] = {"t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"};
  static const char *const wide_u[] = {"t_s",      "ax_m_s2",  "ay_m_s2", "az_m_s2", "gx_rad_s",
                                       "gy_rad_s", "gz_rad_s", "mx_uT",   "my_uT",   "mz_uT"};
  const char *const *base = units ? wide_u : wide;
  const char *names[24];
  size_t n = 0;
  switch (c->lay) {
  case RS_EXPORT_WIDE:
  case RS_EXPORT_IMU:
    for (int i = 0; i < 7; i++)
      names[n++] = base[i];
    if (c->lay == RS_EXPORT_WIDE && c->has_mag)
      for (int i = 7; i < 10; i++)
        names[n++] = base[i];
    names[n++] = "dt_s";
    names[n++] = "dthx_rad";
    names[n++] = "dthy_rad";
    names[n++] = "dthz_rad";
    names[n++] = "n";
    names[n++] = "held";
    if (c->lay == RS_EXPORT_WIDE) {
      if (c->has_mag)
        names[n++] = "mag_age_s";
      names[n++] = "range_m";
    }
    names[n++] = "host_t_s";
    break;
  case RS_EXPORT_MAG:
    names[n++] = base[0];
    names[n++] = base[7];
    names[n++] = base[8];
    names[n++] = base[9];
    names[n++] = "mx_raw";
    names[n++] = "my_raw";
    names[n++] = "mz_raw";
    names[n++] = "host_t_s";
    break;
  case RS_EXPORT_RANGE:
    names[n++] = base[0];
    names[n++] = "range_m";
    names[n++] = "echo_s";
    names[n++] = "temp_C";
    names[n++] = "no_echo";
    names[n++] = "no_sensor";
    names[n++] = "host_t_s";
    break;
  case RS_EXPORT_EVENTS:
  case RS_EXPORT_LAYOUT_COUNT:
    names[n++] = base[0];
    names[n++] = "host_t_s";
    names[n++] = "kind";
    names[n++] = "value";
    names[n++] = "text";
    break;
  }
  rs_csv_write_header(&c->w, names, n);
}

static void flush_buf(export_ctx *c, gboolean force) {
  if (!force && c->buf.len < 64 * 1024)
    return;
  errno = 0;
  if (c->buf.len && fwrite(c->buf.data, 1, c->buf.len, c->out) != c->buf.len && !c->write_errno)
    c->write_errno = errno ? errno : EIO;
  rs_strbuf_clear(&c->buf);
}

static void report(export_ctx *c, double t) {
  if (!c->progress)
    return;
  double f = c->span > 0 ? (t - c->from) / c->span : 1.0;
  f = CLAMP(f, 0.0, 1.0);
  if (f - c->reported < 0.01)
    return;
  c->reported = f;
  c->progress(f, c->sum.rows, c->progress_data);
}

static void imu_columns(export_ctx *c, const rs_sample *s, gboolean with_mag) {
  const rs_imu_sample *x = &s->u.imu;
  rs_csv_write_number(&c->w, s->t);
  for (int i = 0; i < 3; i++)
    rs_csv_write_number(&c->w, x->f[i]);
  for (int i = 0; i < 3; i++)
    rs_csv_write_number(&c->w, x->w[i]);
  if (with_mag)
    for (int i = 0; i < 3; i++)
      rs_csv_write_number(&c->w, c->mag.u.mag.b[i]);
  rs_csv_write_number(&c->w, x->dt);
  for (int i = 0; i < 3; i++)
    rs_csv_write_number(&c->w, x->dtheta[i]);
  rs_csv_write_number(&c->w, x->n);
  rs_csv_write_number(&c->w, x->held);
}

/* One sample into the buffer; TRUE when it made a row. */
static gboolean write_sample(export_ctx *c, const rs_sample *s) {
  switch (c->lay) {
  case RS_EXPORT_WIDE:
    if (s->kind == RS_SAMPLE_MAG) {
      if (s->u.mag.overflow)
        c->sum.skipped_overflow++;
      else {
        c->mag = *s;
        c->have_mag = TRUE;
      }
      return FALSE;
    }
    if (s->kind == RS_SAMPLE_RANGE) {
      c->range_m = s->u.range.distance;
      return FALSE;
    }
    if (s->kind != RS_SAMPLE_IMU)
      return FALSE;
    if (c->has_mag && !c->have_mag) {
      c->sum.skipped_before_mag++;
      return FALSE;
    }
    imu_columns(c, s, c->has_mag);
    if (c->has_mag)
      rs_csv_write_number(&c->w, s->t - c->mag.t);
    rs_csv_write_number(&c->w, c->range_m);
    rs_csv_write_number(&c->w, s->host_t);
    return TRUE;
  case RS_EXPORT_IMU:
    imu_columns(c, s, FALSE);
    rs_csv_write_number(&c->w, s->host_t);
    return TRUE;
  case RS_EXPORT_MAG:
    if (s->u.mag.overflow) {
      c->sum.skipped_overflow++;
      return FALSE;
    }
    rs_csv_write_number(&c->w, s->t);
    for (int i = 0; i < 3; i++)
      rs_csv_write_number(&c->w, s->u.mag.b[i]);
    for (int i = 0; i < 3; i++)
      rs_csv_write_number(&c->w, s->u.mag.raw[i]);
    rs_csv_write_number(&c->w, s->host_t);
    return TRUE;
  case RS_EXPORT_RANGE:
    rs_csv_write_number(&c->w, s->t);
    rs_csv_write_number(&c->w, s->u.range.distance);
    rs_csv_write_number(&c->w, s->u.range.echo);
    rs_csv_write_number(&c->w, s->u.range.temp_c);
    rs_csv_write_number(&c->w, s->u.range.no_echo);
    rs_csv_write_number(&c->w, s->u.range.no_sensor);
    rs_csv_write_number(&c->w, s->host_t);
    return TRUE;
  case RS_EXPORT_EVENTS:
  case RS_EXPORT_LAYOUT_COUNT:
    rs_csv_write_number(&c->w, s->t);
    rs_csv_write_number(&c->w, s->host_t);
    rs_csv_write_text(&c->w, rs_event_kind_name(s->u.event.kind));
    rs_csv_write_number(&c->w, s->u.event.value);
    rs_csv_write_text(&c->w, s->u.event.text);
    return TRUE;
  }
  return FALSE;
}

static gboolean on_sample(const rs_sample *s, gpointer data) {
  export_ctx *c = data;
  if (c->cancellable && g_cancellable_is_cancelled(c->cancellable)) {
    c->cancelled = TRUE;
    return FALSE;
  }
  if (write_sample(c, s)) {
    rs_csv_end_row(&c->w);
    c->sum.rows++;
    flush_buf(c, FALSE);
  }
  report(c, s->t);
  return c->write_errno == 0;
}

/* The sentence for a failed write of path; in_place: the target itself
 * was being written (not a temporary file beside it). */
static void set_write_error(GError **error, const char *path, int err, gboolean in_place) {
  const char *hint =
      err == ENOSPC || err == EDQUOT ? "free some space on that disk or choose another folder"
      : err == EACCES || err == EPERM || err == EROFS ? "choose a folder you can write to"
      : err == ENOENT || err == ENOTDIR               ? "choose a folder that exists"
                                                      : "choose another file";
  g_set_error(error, G_IO_ERROR, g_io_error_from_errno(err), "Could not write %s: %s. %s: %s.",
              path, g_strerror(err),
              in_place ? "It may hold part of the export" : "Nothing was changed there", hint);
}

/* Where to write: the standard output (also when path names the file it
 * is), the target itself (a FIFO, a device, a pipe), or a new temporary
 * file beside it (*tmp_out set) renamed over *target_out, the file a
 * symbolic link leads to (the link is kept; /dev/fd/N's file is replaced
 * where it is, not in /dev). */
static FILE *open_output(const char *path, char **tmp_out, char **target_out, GError **error) {
  *tmp_out = NULL;
  *target_out = NULL;
  GStatBuf st, so;
  if (!strcmp(path, "-") || (g_stat(path, &st) == 0 && fstat(STDOUT_FILENO, &so) == 0 &&
                             st.st_dev == so.st_dev && st.st_ino == so.st_ino))
    return stdout;
  char *real = realpath(path, NULL);
  *target_out = g_strdup(real ? real : path);
  free(real);
  gboolean exists = g_stat(*target_out, &st) == 0;
  if ((exists && !S_ISREG(st.st_mode))) {
    FILE *f = fopen(path, "wb");
    if (!f)
      set_write_error(error, path, errno, FALSE);
    return f;
  }
  path = *target_out;
  g_autofree char *dir = g_path_get_dirname(path);
  g_autofree char *base = g_path_get_basename(path);
  g_autofree char *tmpl_name = g_strdup_printf(".%s.XXXXXX", base);
  char *tmpl = g_build_filename(dir, tmpl_name, NULL);
  int fd = g_mkstemp_full(tmpl, O_WRONLY, 0644);
  if (fd < 0) {
    set_write_error(error, path, errno, FALSE);
    g_free(tmpl);
    return NULL;
  }
  /* a replaced file keeps its permissions; mkstemp's 0600 would hide a new
   * one from other users, as a plain fopen would not */
  if (fchmod(fd, exists ? (st.st_mode & 07777) : 0644) != 0) {
    /* not fatal: the data are what matters */
  }
  FILE *f = fdopen(fd, "wb");
  if (!f) {
    set_write_error(error, path, errno, FALSE);
    close(fd);
    g_unlink(tmpl);
    g_free(tmpl);
    return NULL;
  }
  *tmp_out = tmpl;
  return f;
}

gboolean rs_export_csv(RsStore *store, gint64 session, const RsExportOptions *opts,
                       const char *path, RsExportProgressFunc progress, gpointer user_data,
                       GCancellable *cancellable, RsExportSummary *summary, GError **error) {
  g_return_val_if_fail(RS_IS_STORE(store), FALSE);
  g_return_val_if_fail(path && *path, FALSE);
  RsExportOptions defaults;
  if (!opts) {
    rs_export_options_init(&defaults);
    opts = &defaults;
  }
  if (summary)
    memset(summary, 0, sizeof *summary);
  double from = opts->from, to = opts->to;
  if (isnan(from) || isnan(to) || !(to > from)) {
    g_set_error(error, G_IO_ERROR, G_IO_ERROR_INVALID_ARGUMENT,
                "The time range to export is empty: its end (%g s) must come after its "
                "start (%g s)",
                to, from);
    return FALSE;
  }
  if (opts->layout >= RS_EXPORT_LAYOUT_COUNT) {
    g_set_error(error, G_IO_ERROR, G_IO_ERROR_INVALID_ARGUMENT,
                "Unknown export layout %d: use wide, imu, mag, range or events", opts->layout);
    return FALSE;
  }
  g_autoptr(RsSessionInfo) info = rs_store_get_session(store, session, error);
  RsSessionStats st;
  if (!info || !rs_store_get_session_stats(store, session, &st, error))
    return FALSE;
  if (g_cancellable_set_error_if_cancelled(cancellable, error))
    return FALSE;

  g_autofree char *tmp = NULL, *target = NULL;
  FILE *out = open_output(path, &tmp, &target, error);
  if (!out)
    return FALSE;
  export_ctx c = {
      .lay = opts->layout,
      .out = out,
      .buf = RS_STRBUF_INIT,
      .has_mag = st.samples[RS_SAMPLE_MAG] > 0,
      .range_m = NAN,
      .from = isfinite(from) ? MAX(from, 0) : 0,
      .progress = progress,
      .progress_data = user_data,
      .cancellable = cancellable,
  };
  c.span = (isfinite(to) ? MIN(to, info->duration_s) : info->duration_s) - c.from;
  rs_csv_writer_init(&c.w, &c.buf);
  write_header(&c, !opts->plain_names);
  static const guint masks[] = {[RS_EXPORT_WIDE] = RS_KIND(RS_SAMPLE_IMU) | RS_KIND(RS_SAMPLE_MAG) |
                                                   RS_KIND(RS_SAMPLE_RANGE),
                                [RS_EXPORT_IMU] = RS_KIND(RS_SAMPLE_IMU),
                                [RS_EXPORT_MAG] = RS_KIND(RS_SAMPLE_MAG),
                                [RS_EXPORT_RANGE] = RS_KIND(RS_SAMPLE_RANGE),
                                [RS_EXPORT_EVENTS] = RS_KIND(RS_SAMPLE_EVENT)};
  GError *read_error = NULL;
  gboolean read_ok =
      rs_store_read_samples(store, session, from, to, masks[c.lay], on_sample, &c, &read_error);
  if (!c.cancelled)
    flush_buf(&c, TRUE);
  rs_strbuf_free(&c.buf);
  if (out == stdout) {
    if (fflush(stdout) != 0 && !c.write_errno)
      c.write_errno = errno ? errno : EIO;
  } else if (fclose(out) != 0 && !c.write_errno)
    c.write_errno = errno ? errno : EIO;

  gboolean ok = FALSE;
  if (c.cancelled)
    g_set_error(error, G_IO_ERROR, G_IO_ERROR_CANCELLED, "Export cancelled: %s was left as it was",
                path);
  else if (!read_ok)
    g_propagate_error(error, g_steal_pointer(&read_error));
  else if (c.write_errno)
    set_write_error(error, path, c.write_errno, tmp == NULL);
  else if (tmp && g_rename(tmp, target) != 0)
    set_write_error(error, path, errno, FALSE);
  else
    ok = TRUE;
  g_clear_error(&read_error);
  if (!ok && tmp)
    g_unlink(tmp);
  if (ok && progress)
    progress(1.0, c.sum.rows, user_data);
  if (summary)
    *summary = c.sum;
  return ok;
}
