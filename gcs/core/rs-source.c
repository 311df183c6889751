/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The RsSource interface: signals, properties and defaults (rs-source.h). */
#include "rs-source.h"

#include <gio/gio.h>
#include <math.h>
#include <string.h>

GType rs_source_state_get_type(void) {
  static gsize type = 0;
  if (g_once_init_enter(&type)) {
    static const GEnumValue values[] = {
        {RS_SOURCE_STATE_IDLE, "RS_SOURCE_STATE_IDLE", "idle"},
        {RS_SOURCE_STATE_CONNECTING, "RS_SOURCE_STATE_CONNECTING", "connecting"},
        {RS_SOURCE_STATE_LIVE, "RS_SOURCE_STATE_LIVE", "live"},
        {RS_SOURCE_STATE_RECONNECTING, "RS_SOURCE_STATE_RECONNECTING", "reconnecting"},
        {RS_SOURCE_STATE_REPLAYING, "RS_SOURCE_STATE_REPLAYING", "replaying"},
        {RS_SOURCE_STATE_PAUSED, "RS_SOURCE_STATE_PAUSED", "paused"},
        {RS_SOURCE_STATE_ENDED, "RS_SOURCE_STATE_ENDED", "ended"},
        {0, NULL, NULL}};
    GType t = g_enum_register_static(g_intern_static_string("RsSourceState"), values);
    g_once_init_leave(&type, t);
  }
  return type;
}

const char *rs_source_state_name(RsSourceState s) {
  GEnumClass *klass = g_type_class_ref(RS_TYPE_SOURCE_STATE);
  GEnumValue *v = g_enum_get_value(klass, (gint)s);
  const char *name = v ? v->value_nick : "?";
  g_type_class_unref(klass);
  return name;
}

G_DEFINE_INTERFACE(RsSource, rs_source, G_TYPE_OBJECT)

enum { SIGNAL_SAMPLES, SIGNAL_HEALTH, N_SIGNALS };
static guint signals[N_SIGNALS];

static gboolean not_live(RsSource *self, RsLinkHealth *out) {
  memset(out, 0, sizeof *out);
  out->rtt_s = NAN;
  return FALSE;
}

static gboolean not_replay(GError **error) {
  g_set_error_literal(error, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED,
                      "a live link cannot seek, pause or change speed");
  return FALSE;
}

static double zero(RsSource *self) { return 0.0; }
static double one(RsSource *self) { return 1.0; }
static gboolean seek_default(RsSource *self, double t, GError **error) { return not_replay(error); }
static gboolean play_default(RsSource *self, GError **error) { return not_replay(error); }
static gboolean speed_default(RsSource *self, double s, GError **error) {
  return not_replay(error);
}
static guint step_default(RsSource *self, int n) { return 0; }
static gint64 session_default(RsSource *self) { return 0; }
static const GError *error_default(RsSource *self) { return NULL; }

static void rs_source_default_init(RsSourceInterface *iface) {
  iface->get_health = not_live;
  iface->get_position = zero;
  iface->get_duration = zero;
  iface->get_speed = one;
  iface->seek = seek_default;
  iface->play = play_default;
  iface->pause = play_default;
  iface->set_speed = speed_default;
  iface->step = step_default;
  iface->get_session = session_default;
  iface->get_error = error_default;

  signals[SIGNAL_SAMPLES] =
      g_signal_new("samples", G_TYPE_FROM_INTERFACE(iface), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
                   G_TYPE_NONE, 2, G_TYPE_POINTER, G_TYPE_UINT);
  signals[SIGNAL_HEALTH] = g_signal_new("health", G_TYPE_FROM_INTERFACE(iface), G_SIGNAL_RUN_LAST,
                                        0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  g_object_interface_install_property(
      iface, g_param_spec_enum("state", "State", "What the source is doing", RS_TYPE_SOURCE_STATE,
                               RS_SOURCE_STATE_IDLE, G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));
  g_object_interface_install_property(
      iface, g_param_spec_boxed("error", "Error", "The last runtime error", G_TYPE_ERROR,
                                G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));
  g_object_interface_install_property(
      iface, g_param_spec_double("position", "Position", "Replay position [s]", -G_MAXDOUBLE,
                                 G_MAXDOUBLE, 0.0, G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));
  g_object_interface_install_property(
      iface, g_param_spec_double("duration", "Duration", "Session length [s]", 0.0, G_MAXDOUBLE,
                                 0.0, G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));
  g_object_interface_install_property(
      iface, g_param_spec_double("speed", "Speed", "Replay speed", 0.0, G_MAXDOUBLE, 1.0,
                                 G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));
  g_object_interface_install_property(
      iface, g_param_spec_int64("session", "Session", "Session id, 0 when none", 0, G_MAXINT64, 0,
                                G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));
}

#define IFACE(self) RS_SOURCE_GET_IFACE(self)

RsSourceState rs_source_get_state(RsSource *self) {
  g_return_val_if_fail(RS_IS_SOURCE(self), RS_SOURCE_STATE_IDLE);
  return IFACE(self)->get_state(self);
}

const GError *rs_source_get_error(RsSource *self) {
  g_return_val_if_fail(RS_IS_SOURCE(self), NULL);
  return IFACE(self)->get_error(self);
}

gint64 rs_source_get_session(RsSource *self) {
  g_return_val_if_fail(RS_IS_SOURCE(self), 0);
  return IFACE(self)->get_session(self);
}

gboolean rs_source_is_live(RsSource *self) {
  g_return_val_if_fail(RS_IS_SOURCE(self), FALSE);
  return IFACE(self)->get_health != not_live;
}

gboolean rs_source_get_health(RsSource *self, RsLinkHealth *out) {
  g_return_val_if_fail(RS_IS_SOURCE(self), FALSE);
  g_return_val_if_fail(out != NULL, FALSE);
  return IFACE(self)->get_health(self, out);
}

double rs_source_get_position(RsSource *self) {
  g_return_val_if_fail(RS_IS_SOURCE(self), 0.0);
  return IFACE(self)->get_position(self);
}

double rs_source_get_duration(RsSource *self) {
  g_return_val_if_fail(RS_IS_SOURCE(self), 0.0);
  return IFACE(self)->get_duration(self);
}

double rs_source_get_speed(RsSource *self) {
  g_return_val_if_fail(RS_IS_SOURCE(self), 1.0);
  return IFACE(self)->get_speed(self);
}

gboolean rs_source_seek(RsSource *self, double t, GError **error) {
  g_return_val_if_fail(RS_IS_SOURCE(self), FALSE);
  return IFACE(self)->seek(self, t, error);
}

gboolean rs_source_play(RsSource *self, GError **error) {
  g_return_val_if_fail(RS_IS_SOURCE(self), FALSE);
  return IFACE(self)->play(self, error);
}

gboolean rs_source_pause(RsSource *self, GError **error) {
  g_return_val_if_fail(RS_IS_SOURCE(self), FALSE);
  return IFACE(self)->pause(self, error);
}

gboolean rs_source_set_speed(RsSource *self, double speed, GError **error) {
  g_return_val_if_fail(RS_IS_SOURCE(self), FALSE);
  return IFACE(self)->set_speed(self, speed, error);
}

guint rs_source_step(RsSource *self, int n) {
  g_return_val_if_fail(RS_IS_SOURCE(self), 0);
  return IFACE(self)->step(self, n);
}

gboolean rs_source_read_range(RsSource *self, double t0, double t1, guint kinds, RsSampleFunc fn,
                              gpointer user_data, GError **error) {
  g_return_val_if_fail(RS_IS_SOURCE(self), FALSE);
  g_return_val_if_fail(fn != NULL, FALSE);
  return IFACE(self)->read_range(self, t0, t1, kinds, fn, user_data, error);
}

void rs_source_emit_samples(RsSource *self, const rs_sample *samples, guint n) {
  g_return_if_fail(RS_IS_SOURCE(self));
  if (n > 0)
    g_signal_emit(self, signals[SIGNAL_SAMPLES], 0, samples, n);
}

void rs_source_emit_health(RsSource *self) {
  g_return_if_fail(RS_IS_SOURCE(self));
  g_signal_emit(self, signals[SIGNAL_HEALTH], 0);
}

/* ---- the properties, for implementations ---- */

enum { PROP_0, PROP_STATE, PROP_ERROR, PROP_POSITION, PROP_DURATION, PROP_SPEED, PROP_SESSION };

static void source_get_property(GObject *obj, guint id, GValue *v, GParamSpec *ps) {
  RsSource *self = RS_SOURCE(obj);
  switch (id) {
  case PROP_STATE: g_value_set_enum(v, rs_source_get_state(self)); break;
  case PROP_ERROR: g_value_set_boxed(v, rs_source_get_error(self)); break;
  case PROP_POSITION: g_value_set_double(v, rs_source_get_position(self)); break;
  case PROP_DURATION: g_value_set_double(v, rs_source_get_duration(self)); break;
  case PROP_SPEED: g_value_set_double(v, rs_source_get_speed(self)); break;
  case PROP_SESSION: g_value_set_int64(v, rs_source_get_session(self)); break;
  default: G_OBJECT_WARN_INVALID_PROPERTY_ID(obj, id, ps);
  }
}

void rs_source_class_install_properties(GObjectClass *klass) {
  klass->get_property = source_get_property;
  g_object_class_override_property(klass, PROP_STATE, "state");
  g_object_class_override_property(klass, PROP_ERROR, "error");
  g_object_class_override_property(klass, PROP_POSITION, "position");
  g_object_class_override_property(klass, PROP_DURATION, "duration");
  g_object_class_override_property(klass, PROP_SPEED, "speed");
  g_object_class_override_property(klass, PROP_SESSION, "session");
}
