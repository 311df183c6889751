/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "cli-location.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rs-field-model.h"
#include "rs_num.h"
#ifdef RS_HAVE_CORE
#include "cli-store.h"
#include "rs-store.h"
#endif

gboolean rs_cli_location_get(const char *option, rs_cli_location *out) {
  memset(out, 0, sizeof *out);
  g_autoptr(GError) error = NULL;
  if (!rs_field_location_default(option, &out->where, &out->have, &error)) {
    rs_cli_error("%s", error->message);
    return FALSE;
  }
  if (out->have)
    g_strlcpy(out->source, option ? "--location" : "$RIGSCOPE_LOCATION", sizeof out->source);
  return TRUE;
}

gboolean rs_cli_location_for_session(const char *option, void *store, gint64 session,
                                     rs_cli_location *out) {
  if (option || !store)
    return rs_cli_location_get(option, out);
  memset(out, 0, sizeof *out);
#ifdef RS_HAVE_CORE
  RsLocation l;
  g_autoptr(GError) error = NULL;
  if (!rs_store_get_session_location(store, session, &l, &error)) {
    rs_cli_error("%s", error->message);
    return FALSE;
  }
  if (l.known) {
    out->have = TRUE;
    out->where = (rs_geo_location){l.lat_deg, l.lon_deg, l.height_m};
    g_snprintf(out->source, sizeof out->source, "session %" G_GINT64_FORMAT, session);
    return TRUE;
  }
#endif
  return rs_cli_location_get(NULL, out);
}

double rs_cli_decimal_year(const char *s) {
  if (!s) {
    g_autoptr(GDateTime) now = g_date_time_new_now_utc();
    return rs_field_decimal_year(g_date_time_to_unix(now) * G_USEC_PER_SEC);
  }
  int y, m, d;
  char tail;
  if (strlen(s) == 10 && sscanf(s, "%4d-%2d-%2d%c", &y, &m, &d, &tail) == 3)
    return rs_wmm_decimal_year(y, m, d, 0);
  double v;
  if (rs_num_parse(s, strlen(s), &v) == RS_NUM_OK && v > 1900 && v < 2200)
    return v;
  return NAN;
}

gboolean rs_cli_field_at(const rs_cli_location *loc, double year, rs_wmm_field *out) {
  g_autoptr(GError) error = NULL;
  const rs_wmm_model *m = rs_field_model_get(&error);
  if (!m) {
    rs_cli_error("%s", error->message);
    return FALSE;
  }
  if (!rs_wmm_evaluate(m, &loc->where, year, out)) {
    rs_cli_error("the location or the date is not a number");
    return FALSE;
  }
  char warn[800];
  rs_wmm_flags_text(m, out, warn, sizeof warn);
  if (*warn)
    rs_cli_error("warning: %s", warn);
  return TRUE;
}

void rs_cli_field_describe(const rs_cli_location *loc, const rs_wmm_field *f, char *out,
                           gsize cap) {
  const rs_wmm_model *m = rs_field_model_get(NULL);
  char where[100];
  rs_geo_location_format(&loc->where, where, sizeof where);
  g_snprintf(out, cap, "%s at %s (%s), %.2f", m ? m->name : "WMM", where, loc->source,
             f->decimal_year);
}

gboolean rs_cli_location_of(const char *db, const char *spec, const char *option,
                            rs_cli_location *out, double *start_year) {
  *start_year = NAN;
  if (!spec)
    return rs_cli_location_get(option, out);
#ifdef RS_HAVE_CORE
  gint64 id;
  int rc;
  g_autoptr(RsStore) store = rs_cli_open_session(db, spec, RS_STORE_OPEN_READ_ONLY, &id, &rc);
  if (!store)
    return FALSE;
  g_autoptr(GError) error = NULL;
  g_autoptr(RsSessionInfo) info = rs_store_get_session(store, id, &error);
  if (info)
    *start_year = rs_field_decimal_year(info->start_us);
  return rs_cli_location_for_session(option, store, id, out);
#else
  (void)db;
  return rs_cli_location_get(option, out);
#endif
}
