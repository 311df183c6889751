/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-field-model.h"

#include <math.h>

G_DEFINE_QUARK(rs - field - error - quark, rs_field_error)

static rs_wmm_model model;
static GError *model_error;
static char *model_path;

static void pick_path(void) {
  const char *env = g_getenv("RIGSCOPE_WMM");
  if (env && *env)
    model_path = g_strdup(env);
  else if (g_file_test(RS_WMM_SOURCE_FILE, G_FILE_TEST_IS_REGULAR))
    model_path = g_strdup(RS_WMM_SOURCE_FILE);
  else
    model_path = g_strdup(RS_WMM_INSTALLED_FILE);
}

static void load(void) {
  pick_path();
  g_autofree char *text = NULL;
  gsize len = 0;
  g_autoptr(GError) e = NULL;
  if (!g_file_get_contents(model_path, &text, &len, &e)) {
    model_error = g_error_new(RS_FIELD_ERROR, RS_FIELD_ERROR_NO_MODEL,
                              "cannot read the World Magnetic Model's coefficients (%s): "
                              "install rigscope (meson install) or point $RIGSCOPE_WMM at a "
                              "WMM.COF file",
                              e->message);
    return;
  }
  rs_error err;
  if (!rs_wmm_parse(text, len, &model, &err))
    model_error = g_error_new(RS_FIELD_ERROR, RS_FIELD_ERROR_BAD_MODEL,
                              "%s is not a World Magnetic Model coefficient file: %s; "
                              "reinstall rigscope or point $RIGSCOPE_WMM at a WMM.COF file",
                              model_path, err.message);
}

const rs_wmm_model *rs_field_model_get(GError **error) {
  static gsize once = 0;
  if (g_once_init_enter(&once)) {
    load();
    g_once_init_leave(&once, 1);
  }
  if (model_error) {
    if (error)
      *error = g_error_copy(model_error);
    return NULL;
  }
  return &model;
}

gboolean rs_field_location_parse(const char *text, const char *what, rs_geo_location *out,
                                 GError **error) {
  rs_error err;
  if (!rs_geo_location_parse(text, out, &err)) {
    g_set_error(error, RS_FIELD_ERROR, RS_FIELD_ERROR_LOCATION, "%s: %s", what, err.message);
    return FALSE;
  }
  return TRUE;
}

gboolean rs_field_location_default(const char *option, rs_geo_location *out, gboolean *have,
                                   GError **error) {
  *have = FALSE;
  if (option) {
    if (!rs_field_location_parse(option, "--location", out, error))
      return FALSE;
    *have = TRUE;
    return TRUE;
  }
  const char *env = g_getenv("RIGSCOPE_LOCATION");
  if (!env || !*env)
    return TRUE;
  if (!rs_field_location_parse(env, "$RIGSCOPE_LOCATION", out, error))
    return FALSE;
  *have = TRUE;
  return TRUE;
}

double rs_field_decimal_year(gint64 unix_us) {
  g_autoptr(GDateTime) d = g_date_time_new_from_unix_utc(unix_us / G_USEC_PER_SEC);
  if (!d)
    return NAN;
  double secs = (double)(g_date_time_get_hour(d) * 3600 + g_date_time_get_minute(d) * 60 +
                         g_date_time_get_second(d)) +
                (double)(unix_us % G_USEC_PER_SEC) / G_USEC_PER_SEC;
  return rs_wmm_decimal_year(g_date_time_get_year(d), g_date_time_get_month(d),
                             g_date_time_get_day_of_month(d), fmin(secs / 86400, 0.999999));
}

gboolean rs_field_at(const rs_geo_location *where, gint64 unix_us, rs_wmm_field *out,
                     GError **error) {
  const rs_wmm_model *m = rs_field_model_get(error);
  if (!m)
    return FALSE;
  if (!rs_wmm_evaluate(m, where, rs_field_decimal_year(unix_us), out)) {
    g_set_error(error, RS_FIELD_ERROR, RS_FIELD_ERROR_LOCATION,
                "the location or the date is not a number");
    return FALSE;
  }
  return TRUE;
}
