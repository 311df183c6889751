/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Configuring an APC-220 radio through its USB adapter: the module's SET
 * pin low puts it in configuration mode (9600 8N1, RD / WR answered with
 * PARA, common/rs_apc220.h), high again applies what was written. SET is
 * driven by the adapter's RTS or DTR line when it is wired to one
 * (asserted = low), or held low by hand: then the radio is asked again
 * and again until it answers. Blocking calls, for the CLI or a GUI worker
 * thread.
 */
#pragma once

#include <gio/gio.h>

#include "rs_apc220.h"

G_BEGIN_DECLS

#define RS_RADIO_ERROR (rs_radio_error_quark())
GQuark rs_radio_error_quark(void);

typedef enum {
  RS_RADIO_ERROR_NO_ANSWER, /* nothing answered RD: SET not low, wrong port */
  RS_RADIO_ERROR_NO_LINES,  /* the port has no RTS/DTR (a pty): use manual */
  RS_RADIO_ERROR_BAD_VALUE, /* a setting out of range: nothing was written */
  RS_RADIO_ERROR_NOT_TAKEN, /* what was read back is not what was written */
  RS_RADIO_ERROR_CANCELLED
} RsRadioError;

typedef enum {
  RS_RADIO_SET_MANUAL = 0, /* SET held low by hand (a jumper to GND) */
  RS_RADIO_SET_RTS,        /* SET wired to the adapter's RTS */
  RS_RADIO_SET_DTR         /* ... to its DTR */
} RsRadioSetLine;

/* "manual", "rts", "dtr" -> the line; -1 for anything else */
int rs_radio_set_line_from_name(const char *name);

/* Progress messages for the user ("hold SET low now..."), from the calling
 * thread. */
typedef void (*RsRadioNotify)(const char *message, gpointer user_data);

typedef struct {
  const char *port;
  RsRadioSetLine set_line;
  guint wait_s;         /* manual: how long to wait for SET (default 60) */
  RsRadioNotify notify; /* or NULL */
  gpointer user_data;
  GCancellable *cancellable; /* or NULL */
} RsRadioOptions;

/* Reads the radio's settings into *out. */
gboolean rs_radio_read(const RsRadioOptions *o, rs_apc220_settings *out, GError **error);

/* Which settings rs_radio_write changes (the others stay as the radio has
 * them). */
enum {
  RS_RADIO_FREQ = 1 << 0,
  RS_RADIO_AIR = 1 << 1,
  RS_RADIO_POWER = 1 << 2,
  RS_RADIO_UART = 1 << 3,
  RS_RADIO_PARITY = 1 << 4,
  RS_RADIO_ALL = 0x1f
};

/* Reads the radio's settings (into *before, may be NULL), changes the
 * fields of want named by fields, writes them, reads them back and
 * compares (into *after, may be NULL). The given values are checked
 * before the port is opened (RS_RADIO_ERROR_BAD_VALUE: nothing written);
 * RS_RADIO_ERROR_NOT_TAKEN when the radio holds something else after. */
gboolean rs_radio_write(const RsRadioOptions *o, const rs_apc220_settings *want, guint fields,
                        rs_apc220_settings *before, rs_apc220_settings *after, GError **error);

G_END_DECLS
