/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Names of sample and event kinds. */
#include "rs-sample.h"

#include <string.h>

static const char *const kind_names[RS_SAMPLE_KIND_COUNT] = {"imu",    "mag",  "range",
                                                             "status", "text", "event"};

static const char *const event_names[RS_EVENT_KIND_MAX + 1] = {
    NULL,          "connected",         "disconnected",      "reconnected", "wrong-baud",
    "rig-restart", "recording-started", "recording-stopped", "store-error", "ack",
    "note"};

const char *rs_sample_kind_name(unsigned kind) {
  return kind < RS_SAMPLE_KIND_COUNT ? kind_names[kind] : "?";
}

const char *rs_event_kind_name(unsigned kind) {
  return kind >= 1 && kind <= RS_EVENT_KIND_MAX ? event_names[kind] : "?";
}

int rs_sample_kind_from_name(const char *name) {
  for (unsigned i = 0; name && i < RS_SAMPLE_KIND_COUNT; i++)
    if (!strcmp(name, kind_names[i]))
      return (int)i;
  return -1;
}

int rs_event_kind_from_name(const char *name) {
  for (unsigned i = 1; name && i <= RS_EVENT_KIND_MAX; i++)
    if (!strcmp(name, event_names[i]))
      return (int)i;
  return -1;
}
