/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-radio.h"

#include <errno.h>
#include <poll.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>

#include "rs-serial.h"

G_DEFINE_QUARK(rs - radio - error - quark, rs_radio_error)

#define SET_SETTLE_US 50000 /* the datasheet's 10-50 ms around SET */
#define ANSWER_TIMEOUT_MS 1000
#define MANUAL_RETRY_MS 500

int rs_radio_set_line_from_name(const char *name) {
  if (!g_strcmp0(name, "manual"))
    return RS_RADIO_SET_MANUAL;
  if (!g_strcmp0(name, "rts"))
    return RS_RADIO_SET_RTS;
  if (!g_strcmp0(name, "dtr"))
    return RS_RADIO_SET_DTR;
  return -1;
}

typedef struct {
  const RsRadioOptions *o;
  RsSerial *s;
  char line[RS_APC220_LINE_MAX * 2];
  gsize len;
} session;

static void say(const session *x, const char *fmt, ...) G_GNUC_PRINTF(2, 3);
static void say(const session *x, const char *fmt, ...) {
  if (!x->o->notify)
    return;
  va_list ap;
  va_start(ap, fmt);
  g_autofree char *m = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  x->o->notify(m, x->o->user_data);
}

static gboolean cancelled(const session *x, GError **error) {
  if (x->o->cancellable && g_cancellable_is_cancelled(x->o->cancellable)) {
    g_set_error(error, RS_RADIO_ERROR, RS_RADIO_ERROR_CANCELLED, "cancelled");
    return TRUE;
  }
  return FALSE;
}

/* Drive SET through the modem line: asserted (low) or released. */
static gboolean set_line(session *x, gboolean low, GError **error) {
  if (x->o->set_line == RS_RADIO_SET_MANUAL)
    return TRUE;
  int bit = x->o->set_line == RS_RADIO_SET_RTS ? TIOCM_RTS : TIOCM_DTR;
  const char *name = x->o->set_line == RS_RADIO_SET_RTS ? "RTS" : "DTR";
  if (ioctl(rs_serial_fd(x->s), low ? TIOCMBIS : TIOCMBIC, &bit) != 0) {
    g_set_error(error, RS_RADIO_ERROR, RS_RADIO_ERROR_NO_LINES,
                "%s has no %s line to drive SET (%s): hold SET low by hand and use "
                "--set-line manual",
                x->o->port, name, g_strerror(errno));
    return FALSE;
  }
  g_usleep(SET_SETTLE_US);
  return TRUE;
}

/* The next PARA line within timeout_ms: 1 and *out set, 0 on timeout, -1
 * on error. Other lines and bytes (frames from the air before SET took
 * effect) are skipped. */
static int read_para(session *x, int timeout_ms, rs_apc220_settings *out, GError **error) {
  gint64 end = g_get_monotonic_time() + (gint64)timeout_ms * 1000;
  for (;;) {
    gint64 left = end - g_get_monotonic_time();
    if (left <= 0)
      return 0;
    if (cancelled(x, error))
      return -1;
    /* a tty read with nothing there may say "end of file": poll first */
    struct pollfd pf = {.fd = rs_serial_fd(x->s), .events = POLLIN};
    if (poll(&pf, 1, (int)MIN(left / 1000 + 1, 100)) <= 0 || !(pf.revents & (POLLIN | POLLHUP)))
      continue;
    guint8 buf[128];
    gssize n = rs_serial_read(x->s, buf, sizeof buf, error);
    if (n < 0)
      return -1;
    for (gssize i = 0; i < n; i++) {
      char c = (char)buf[i];
      if (c == '\n' || c == '\r') {
        x->line[x->len] = 0;
        const char *p = strstr(x->line, "PARA");
        gboolean ok = p && rs_apc220_parse_para(p, out);
        x->len = 0;
        if (ok)
          return 1;
        continue;
      }
      if (x->len + 1 >= sizeof x->line) /* binary noise: keep the tail */
        x->len = 0;
      x->line[x->len++] = c;
    }
  }
}

static gboolean send_line(session *x, const char *text, GError **error) {
  return rs_serial_write(x->s, (const guint8 *)text, strlen(text), 1000, error);
}

/* RD until the radio answers: once (SET driven by a line) or, SET held
 * by hand, every half second until wait_s is over. */
static gboolean ask(session *x, rs_apc220_settings *out, GError **error) {
  gboolean manual = x->o->set_line == RS_RADIO_SET_MANUAL;
  guint wait_s = x->o->wait_s ? x->o->wait_s : 60;
  if (manual)
    say(x,
        "hold the radio's SET pin low (wire it to GND) now: waiting up to %u s for it to "
        "answer on %s",
        wait_s, x->o->port);
  gint64 end = g_get_monotonic_time() + (gint64)(manual ? wait_s : 2) * G_USEC_PER_SEC;
  for (;;) {
    if (!send_line(x, rs_apc220_read_command(), error))
      return FALSE;
    int r = read_para(x, manual ? MANUAL_RETRY_MS : ANSWER_TIMEOUT_MS, out, error);
    if (r != 0)
      return r > 0;
    if (g_get_monotonic_time() >= end)
      break;
  }
  if (manual)
    g_set_error(error, RS_RADIO_ERROR, RS_RADIO_ERROR_NO_ANSWER,
                "no APC-220 answered on %s within %u s: is SET held low, the module powered "
                "(EN high or open) and this the radio's adapter? ('rigscope-cli ports' names "
                "them)",
                x->o->port, wait_s);
  else
    g_set_error(error, RS_RADIO_ERROR, RS_RADIO_ERROR_NO_ANSWER,
                "no APC-220 answered on %s: is SET wired to the adapter's %s (else use "
                "--set-line manual and hold it low by hand) and the module powered?",
                x->o->port, x->o->set_line == RS_RADIO_SET_RTS ? "RTS" : "DTR");
  return FALSE;
}

static gboolean begin(session *x, const RsRadioOptions *o, GError **error) {
  memset(x, 0, sizeof *x);
  x->o = o;
  x->s = rs_serial_open(o->port, RS_APC220_CONFIG_BAUD, error);
  if (!x->s)
    return FALSE;
  if (!set_line(x, TRUE, error)) {
    rs_serial_close(x->s);
    return FALSE;
  }
  return TRUE;
}

static void end(session *x) {
  if (x->o->set_line == RS_RADIO_SET_MANUAL)
    say(x, "release SET now (back to high, or open): the radio uses its settings from then on");
  else
    set_line(x, FALSE, NULL);
  rs_serial_close(x->s);
}

gboolean rs_radio_read(const RsRadioOptions *o, rs_apc220_settings *out, GError **error) {
  session x;
  if (!begin(&x, o, error))
    return FALSE;
  gboolean ok = ask(&x, out, error);
  end(&x);
  return ok;
}

static void merge(rs_apc220_settings *s, const rs_apc220_settings *want, guint fields) {
  if (fields & RS_RADIO_FREQ)
    s->freq_khz = want->freq_khz;
  if (fields & RS_RADIO_AIR)
    s->air_bps = want->air_bps;
  if (fields & RS_RADIO_POWER)
    s->power = want->power;
  if (fields & RS_RADIO_UART)
    s->uart_baud = want->uart_baud;
  if (fields & RS_RADIO_PARITY)
    s->parity = want->parity;
}

gboolean rs_radio_write(const RsRadioOptions *o, const rs_apc220_settings *want, guint fields,
                        rs_apc220_settings *before, rs_apc220_settings *after, GError **error) {
  rs_error why;
  char cmd[RS_APC220_LINE_MAX];
  /* the given values, over a valid setting, before the radio is touched */
  rs_apc220_settings probe;
  rs_apc220_default(&probe);
  merge(&probe, want, fields);
  if (!rs_apc220_check(&probe, &why)) {
    g_set_error(error, RS_RADIO_ERROR, RS_RADIO_ERROR_BAD_VALUE, "%s: nothing was written",
                why.message);
    return FALSE;
  }
  session x;
  if (!begin(&x, o, error))
    return FALSE;
  rs_apc220_settings was, now, got;
  gboolean ok = ask(&x, &was, error);
  if (ok && before)
    *before = was;
  now = was;
  merge(&now, want, fields);
  rs_apc220_format_write(&now, cmd, sizeof cmd);
  int r = 0;
  if (ok) {
    ok = send_line(&x, cmd, error);
    r = ok ? read_para(&x, ANSWER_TIMEOUT_MS, &got, error) : -1;
    ok = r > 0;
    if (r == 0)
      g_set_error(error, RS_RADIO_ERROR, RS_RADIO_ERROR_NO_ANSWER,
                  "the radio on %s did not answer the write: its settings are unknown; read "
                  "them again",
                  o->port);
  }
  /* read back what it holds now */
  if (ok) {
    ok = send_line(&x, rs_apc220_read_command(), error) &&
         (r = read_para(&x, ANSWER_TIMEOUT_MS, &got, error)) > 0;
    if (r == 0)
      g_set_error(error, RS_RADIO_ERROR, RS_RADIO_ERROR_NO_ANSWER,
                  "the radio on %s did not answer when read back after the write", o->port);
  }
  if (ok && after)
    *after = got;
  if (ok && !rs_apc220_equal(&got, &now)) {
    char w[128], g[128];
    rs_apc220_describe(&now, w, sizeof w);
    rs_apc220_describe(&got, g, sizeof g);
    g_set_error(error, RS_RADIO_ERROR, RS_RADIO_ERROR_NOT_TAKEN,
                "the radio on %s did not take the settings: wrote %s, read back %s", o->port, w, g);
    ok = FALSE;
  }
  end(&x);
  return ok;
}
