/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rs-flash.h"

#include <poll.h>
#include <stdio.h>
#include <string.h>

#include "rs-serial.h"
#include "rs_proto.h"

G_DEFINE_QUARK(rs - flash - error - quark, rs_flash_error)

#ifndef RIGSCOPE_VERSION
#define RIGSCOPE_VERSION "0.0.0"
#endif
#define UNO_FLASH_MAX 32256u  /* 32 KB less Optiboot's 512 bytes */
#define BOOT_BAUD "115200"    /* the Uno's Optiboot */
#define IDENTIFY_TIMEOUT_S 10 /* boot (Optiboot's wait after the reset) and answer */

const char *rs_flash_default_hex(void) {
#ifdef RS_FIRMWARE_BUILD_HEX
  if (g_file_test(RS_FIRMWARE_BUILD_HEX, G_FILE_TEST_IS_REGULAR))
    return RS_FIRMWARE_BUILD_HEX;
#endif
#ifdef RS_FIRMWARE_INSTALLED_HEX
  if (g_file_test(RS_FIRMWARE_INSTALLED_HEX, G_FILE_TEST_IS_REGULAR))
    return RS_FIRMWARE_INSTALLED_HEX;
#endif
  return NULL;
}

static void progress(const RsFlashOptions *o, RsFlashStage st, double f, const char *fmt, ...)
    G_GNUC_PRINTF(4, 5);
static void progress(const RsFlashOptions *o, RsFlashStage st, double f, const char *fmt, ...) {
  if (!o->progress)
    return;
  va_list ap;
  va_start(ap, fmt);
  g_autofree char *m = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  o->progress(st, f, m, o->user_data);
}

/* ---- what avrdude said ------------------------------------------------------ */

static gboolean has(const char *s, const char *needle) { return strstr(s, needle) != NULL; }

gboolean rs_flash_explain(const char *out, int status, const char *port, GError **error) {
  const char *sig = strstr(out, "evice signature = 0x");
  if (has(out, "cannot open port") && (has(out, "No such file") || has(out, "No such device")))
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_NO_PORT,
                "there is no port %s: is the Uno plugged in? ('rigscope-cli ports' lists the "
                "ports; an Uno is 2341:0043, a CH340 clone 1a86:7523)",
                port);
  else if (has(out, "cannot open port") && has(out, "Permission denied"))
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_PERMISSION,
                "permission denied on %s: serial ports belong to the dialout group; join it "
                "with 'sudo usermod -aG dialout %s', then log out and in again (or restart)",
                port, g_get_user_name());
  else if (has(out, "cannot open port") && has(out, "busy"))
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_BUSY,
                "%s is busy: another program has it open (rigscope connected to it? "
                "disconnect first; 'fuser %s' shows which)",
                port, port);
  else if (has(out, "expected signature for") || has(out, "differs in signature") ||
           has(out, "Invalid device signature")) {
    char got[16] = "?";
    if (sig)
      g_strlcpy(got, sig + strlen("evice signature = "), 9);
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_WRONG_BOARD,
                "the board on %s is not an Arduino Uno (ATmega328P, signature 0x1e950f): it "
                "says %s. This firmware is for the Uno; check the board and the port",
                port, got);
  } else if (has(out, "verification mismatch") || has(out, "verification error"))
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_VERIFY,
                "verification failed: the Uno's flash does not hold what was written (%s). "
                "Flash again; if it fails at the same place the chip's flash may be worn",
                port);
  else if (has(out, "not in sync") || has(out, "programmer is not responding") ||
           has(out, "unable to open programmer"))
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_NO_BOARD,
                "no bootloader answered on %s: is it the Uno's own port (not the radio's "
                "adapter)? Is the APC-220 off D0/D1? If the board does not reset by itself, "
                "press its reset button just as flashing starts",
                port);
  else if (has(out, "out of range") || has(out, "read from file") || has(out, "invalid record") ||
           has(out, "checksum"))
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_BAD_HEX,
                "avrdude could not use the firmware file: %s", out);
  else if (status != 0 || !has(out, "verified")) {
    /* avrdude's last error line, in its own words */
    g_auto(GStrv) lines = g_strsplit(out, "\n", -1);
    const char *last = "avrdude failed";
    for (char **l = lines; *l; l++)
      if (has(*l, "error"))
        last = *l;
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_FAILED, "flashing %s failed: %s", port, last);
  } else
    return TRUE;
  return FALSE;
}

/* ---- running avrdude --------------------------------------------------------- */

/* The firmware file before avrdude sees it: there, Intel hex, fits the Uno. */
static gboolean check_hex(const char *hex, GError **error) {
  g_autofree char *text = NULL;
  gsize len = 0;
  g_autoptr(GError) e = NULL;
  if (!g_file_get_contents(hex, &text, &len, &e)) {
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_BAD_HEX, "cannot read the firmware %s: %s",
                hex, e->message);
    return FALSE;
  }
  if (len == 0 || text[0] != ':') {
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_BAD_HEX,
                "%s is not an Intel hex file (firmware.hex, as the build makes it)", hex);
    return FALSE;
  }
  /* the highest address a data record reaches (type 00; 02/04 extend it) */
  guint32 base = 0, end = 0;
  g_auto(GStrv) lines = g_strsplit(text, "\n", -1);
  for (char **l = lines; *l; l++) {
    unsigned n, addr, type;
    if (sscanf(*l, ":%2x%4x%2x", &n, &addr, &type) != 3)
      continue;
    if (type == 0 && base + addr + n > end)
      end = base + addr + n;
    else if (type == 2 || type == 4) {
      unsigned hi;
      if (sscanf(*l + 9, "%4x", &hi) == 1)
        base = type == 2 ? hi << 4 : hi << 16;
    }
  }
  if (end > UNO_FLASH_MAX) {
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_BAD_HEX,
                "%s reaches %u bytes, more than the Uno's %u beside its bootloader", hex, end,
                UNO_FLASH_MAX);
    return FALSE;
  }
  return TRUE;
}

/* avrdude's progress bars ("Writing | ####... | 100%", 50 marks) to
 * fractions: writing is the first half, verifying the second. */
typedef struct {
  const RsFlashOptions *o;
  GString *all;
  RsFlashStage stage;
  int marks;
  gboolean in_bar;
} bar_state;

static void feed(bar_state *b, const char *s, gsize n) {
  g_string_append_len(b->all, s, (gssize)n);
  for (gsize i = 0; i < n; i++) {
    char c = s[i];
    if (c == '\n') {
      b->in_bar = FALSE;
      continue;
    }
    if (c == '|' && !b->in_bar) {
      /* "Writing |" or "Reading |" at the end of what came so far */
      const char *line = strrchr(b->all->str, '\n');
      line = line ? line + 1 : b->all->str;
      if (strstr(line, "Writing"))
        b->stage = RS_FLASH_STAGE_WRITE;
      else if (strstr(line, "Reading") && strstr(b->all->str, "verifying"))
        b->stage = RS_FLASH_STAGE_VERIFY;
      else
        continue;
      b->in_bar = TRUE;
      b->marks = 0;
      continue;
    }
    if (b->in_bar && c == '#') {
      b->marks++;
      double part = b->marks / 50.0;
      if (b->stage == RS_FLASH_STAGE_WRITE)
        progress(b->o, b->stage, 0.05 + 0.55 * part, "writing %d %%", b->marks * 2);
      else
        progress(b->o, b->stage, 0.6 + 0.3 * part, "verifying %d %%", b->marks * 2);
    }
  }
}

static gboolean run_avrdude(const RsFlashOptions *o, const char *hex, GError **error) {
  g_autofree char *target = g_strdup_printf("flash:w:%s:i", hex);
  const char *argv[] = {o->avrdude ? o->avrdude : "avrdude",
                        "-p",
                        "m328p",
                        "-c",
                        "arduino",
                        "-P",
                        o->port,
                        "-b",
                        BOOT_BAUD,
                        "-x",
                        "attempts=3",
                        "-D",
                        "-U",
                        target,
                        NULL};
  g_autoptr(GError) e = NULL;
  g_autoptr(GSubprocess) p =
      g_subprocess_newv(argv, G_SUBPROCESS_FLAGS_STDERR_MERGE | G_SUBPROCESS_FLAGS_STDOUT_PIPE, &e);
  if (!p) {
    if (g_error_matches(e, G_SPAWN_ERROR, G_SPAWN_ERROR_NOENT))
      g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_NO_AVRDUDE,
                  "avrdude is not installed: install it ('sudo apt install avrdude') and "
                  "flash again");
    else
      g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_FAILED, "cannot run avrdude: %s",
                  e->message);
    return FALSE;
  }
  progress(o, RS_FLASH_STAGE_CONNECT, 0.02, "reaching the bootloader on %s at %s baud", o->port,
           BOOT_BAUD);
  bar_state b = {.o = o, .all = g_string_new(NULL), .stage = RS_FLASH_STAGE_CONNECT};
  GInputStream *in = g_subprocess_get_stdout_pipe(p);
  char buf[512];
  gssize n;
  while ((n = g_input_stream_read(in, buf, sizeof buf, o->cancellable, NULL)) > 0)
    feed(&b, buf, (gsize)n);
  if (o->cancellable && g_cancellable_is_cancelled(o->cancellable)) {
    g_subprocess_force_exit(p);
    g_subprocess_wait(p, NULL, NULL);
    g_string_free(b.all, TRUE);
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_CANCELLED,
                "cancelled: the Uno may hold part of the firmware; flash it again");
    return FALSE;
  }
  g_subprocess_wait(p, NULL, NULL);
  int status = g_subprocess_get_if_exited(p) ? g_subprocess_get_exit_status(p) : -1;
  gboolean ok = rs_flash_explain(b.all->str, status, o->port, error);
  g_string_free(b.all, TRUE);
  return ok;
}

/* ---- the new firmware's identity ---------------------------------------------- */

static gboolean send_identify(RsSerial *s, guint16 seq) {
  rs_msg m;
  memset(&m, 0, sizeof m);
  m.type = RS_MSG_CMD;
  m.seq = seq;
  m.restart = seq < RS_RESTART_WINDOW;
  m.u.cmd.cmd = RS_CMD_IDENTIFY;
  guint8 f[RS_FRAME_MAX];
  size_t len = rs_encode(&m, f, sizeof f);
  return len && rs_serial_write(s, f, len, 500, NULL);
}

/* Opening the port resets the Uno (its DTR): Optiboot waits a second,
 * then the firmware boots; IDENTIFY is sent every second until a TEXT
 * naming the firmware comes back. */
static gboolean identify(const RsFlashOptions *o, char **answer, GError **error) {
  guint baud = o->link_baud ? o->link_baud : 9600;
  const char *want = o->expect_version ? o->expect_version : RIGSCOPE_VERSION;
  progress(o, RS_FLASH_STAGE_IDENTIFY, 0.92, "asking the new firmware who it is (%u baud)", baud);
  g_autoptr(GError) e = NULL;
  g_autoptr(RsSerial) s = NULL;
  /* the port comes back a moment after avrdude closed it */
  for (int i = 0; i < 20 && !(s = rs_serial_open(o->port, baud, i == 19 ? &e : NULL)); i++)
    g_usleep(100000);
  if (!s) {
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_NO_ANSWER,
                "flashed and verified, but %s could not be opened again: %s", o->port,
                e ? e->message : "?");
    return FALSE;
  }
  static guint8 dbuf[RS_FRAME_INNER_MAX];
  rs_decoder d;
  rs_decoder_init(&d, dbuf, sizeof dbuf);
  gint64 end = g_get_monotonic_time() + IDENTIFY_TIMEOUT_S * G_USEC_PER_SEC, next = 0;
  guint16 seq = 0;
  char other[RS_TEXT_MAX + 1] = "";
  while (g_get_monotonic_time() < end) {
    if (o->cancellable && g_cancellable_is_cancelled(o->cancellable)) {
      g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_CANCELLED, "cancelled");
      return FALSE;
    }
    if (g_get_monotonic_time() >= next) {
      send_identify(s, seq++);
      next = g_get_monotonic_time() + G_USEC_PER_SEC;
    }
    struct pollfd pf = {.fd = rs_serial_fd(s), .events = POLLIN};
    if (poll(&pf, 1, 100) <= 0 || !(pf.revents & POLLIN))
      continue;
    guint8 buf[256];
    gssize n = rs_serial_read(s, buf, sizeof buf, NULL);
    for (gssize off = 0; n > 0 && off < n;) {
      rs_msg m;
      int got = 0;
      off += (gssize)rs_decoder_feed(&d, buf + off, (size_t)(n - off), &m, &got);
      if (!got || m.type != RS_MSG_TEXT)
        continue;
      char t[RS_TEXT_MAX + 1];
      memcpy(t, m.u.text.text, m.u.text.len);
      t[m.u.text.len] = 0;
      if (strncmp(t, "rigscope-fw ", 12) != 0 || !strstr(t, " m328p "))
        continue; /* the boot log's other lines */
      const char *v = t + 12;
      size_t vl = strcspn(v, " ");
      if (vl != strlen(want) || strncmp(v, want, vl) != 0) {
        g_strlcpy(other, t, sizeof other);
        continue; /* an older firmware still answering? keep asking */
      }
      if (answer)
        *answer = g_strdup(t);
      progress(o, RS_FLASH_STAGE_DONE, 1.0, "the rig answers: %s", t);
      return TRUE;
    }
  }
  if (*other)
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_WRONG_VERSION,
                "the board answers \"%s\", not version %s: was the right file flashed?", other,
                want);
  else
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_NO_ANSWER,
                "flashed and verified, but no rigscope firmware answered IDENTIFY on %s at %u "
                "baud within %d s: is the hex the rig firmware, built for %u baud?",
                o->port, baud, IDENTIFY_TIMEOUT_S, baud);
  return FALSE;
}

gboolean rs_flash_run(const RsFlashOptions *o, char **answer, GError **error) {
  const char *hex = o->hex ? o->hex : rs_flash_default_hex();
  if (!hex) {
    g_set_error(error, RS_FLASH_ERROR, RS_FLASH_ERROR_BAD_HEX,
                "no firmware to flash: build it (ninja -C build) or give --hex FILE");
    return FALSE;
  }
  if (!check_hex(hex, error))
    return FALSE;
  /* rigscope itself (or anything using flock) on the port: say so now,
   * before avrdude resets the board under it */
  g_autoptr(GError) e = NULL;
  RsSerial *probe = rs_serial_open(o->port, 9600, &e);
  if (!probe) {
    int code = e->code == RS_SERIAL_ERROR_BUSY         ? RS_FLASH_ERROR_BUSY
               : e->code == RS_SERIAL_ERROR_PERMISSION ? RS_FLASH_ERROR_PERMISSION
               : e->code == RS_SERIAL_ERROR_NOT_FOUND  ? RS_FLASH_ERROR_NO_PORT
                                                       : RS_FLASH_ERROR_FAILED;
    if (code == RS_FLASH_ERROR_BUSY)
      g_set_error(error, RS_FLASH_ERROR, code,
                  "%s is in use (rigscope connected to it, or another program): disconnect "
                  "first, then flash",
                  o->port);
    else
      g_set_error_literal(error, RS_FLASH_ERROR, code, e->message);
    return FALSE;
  }
  rs_serial_close(probe);
  if (!run_avrdude(o, hex, error))
    return FALSE;
  return identify(o, answer, error);
}
