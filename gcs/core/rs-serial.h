/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Serial ports: listing (libserialport), opening (libserialport for real
 * adapters, termios for pseudo-terminals, which libserialport cannot open),
 * 8N1 at a chosen baud, non-blocking. The result is a plain file descriptor
 * the link reads with poll().
 */
#pragma once

#include <gio/gio.h>

G_BEGIN_DECLS

#define RS_SERIAL_ERROR (rs_serial_error_quark())
GQuark rs_serial_error_quark(void);

typedef enum {
  RS_SERIAL_ERROR_NOT_FOUND,  /* no such port (unplugged?) */
  RS_SERIAL_ERROR_PERMISSION, /* not allowed: the dialout group */
  RS_SERIAL_ERROR_BUSY,       /* another program has it open */
  RS_SERIAL_ERROR_BAUD,       /* the baud rate is not supported */
  RS_SERIAL_ERROR_NOT_SERIAL, /* the path is not a terminal */
  RS_SERIAL_ERROR_IO,         /* read/write failed: the port went away */
  RS_SERIAL_ERROR_FAILED
} RsSerialError;

typedef struct {
  char *path;         /* /dev/ttyUSB0 */
  char *description;  /* "CP2102 USB to UART Bridge Controller", or NULL */
  char *manufacturer; /* or NULL */
  char *usb_serial;   /* USB serial number, or NULL */
  guint16 vid, pid;   /* USB IDs, 0 when not USB */
  gboolean usb;
  gboolean pty; /* a pseudo-terminal (emulator, socat bridge) */
} RsPortInfo;

void rs_port_info_free(RsPortInfo *p);
G_DEFINE_AUTOPTR_CLEANUP_FUNC(RsPortInfo, rs_port_info_free)

/* The serial ports of the machine (libserialport's list; ptys are not
 * listed): a GPtrArray of RsPortInfo, sorted by path. */
GPtrArray *rs_serial_list_ports(GError **error);

/* Describe one path (a listed port, or a pty / symlink to one). NULL with
 * RS_SERIAL_ERROR_NOT_FOUND when it does not exist. */
RsPortInfo *rs_serial_describe(const char *path, GError **error);

/* TRUE when path is (or links to) a pseudo-terminal. */
gboolean rs_serial_is_pty(const char *path);

/* An open port. */
typedef struct _RsSerial RsSerial;

/*
 * Open path at baud, 8N1, no flow control, exclusive, non-blocking, and
 * throw away the input queued before the open (a pty keeps all its
 * emulator wrote while nobody read): what is read is what arrived after.
 * The error message says what to do (e.g. for EACCES: join the dialout
 * group): RS_SERIAL_ERROR_NOT_FOUND when nothing is there,
 * RS_SERIAL_ERROR_NOT_SERIAL for a file, a folder or a device that is not
 * a terminal.
 */
RsSerial *rs_serial_open(const char *path, guint baud, GError **error);
/* The same, keeping what is queued: for a reconnection, where what arrived
 * since the port came back belongs to the session. */
RsSerial *rs_serial_reopen(const char *path, guint baud, GError **error);
void rs_serial_close(RsSerial *s);
G_DEFINE_AUTOPTR_CLEANUP_FUNC(RsSerial, rs_serial_close)

/* For poll(): readable when bytes arrive; POLLHUP/POLLERR when it is gone. */
int rs_serial_fd(RsSerial *s);
/* The USB serial number of the adapter, NULL for ptys and non-USB ports. */
const char *rs_serial_usb_serial(RsSerial *s);

/* Read what is there (never blocks): bytes read, 0 when nothing, -1 with
 * RS_SERIAL_ERROR_IO when the port is gone (the message is the cause
 * only, e.g. "end of file", without the path). */
gssize rs_serial_read(RsSerial *s, guint8 *buf, gsize cap, GError **error);
/* Write all of len (waits up to timeout_ms for room); FALSE on error. */
gboolean rs_serial_write(RsSerial *s, const guint8 *data, gsize len, guint timeout_ms,
                         GError **error);

/* The path of the port whose USB serial number is usb_serial now (it may
 * have come back under another name), or NULL. */
char *rs_serial_find_by_usb_serial(const char *usb_serial);

/*
 * RsPortMonitor: the port list kept up to date for a port chooser. Polls
 * rs_serial_list_ports() once per second on the owner context and emits
 * "changed" (void) when ports appear or disappear.
 */
#define RS_TYPE_PORT_MONITOR (rs_port_monitor_get_type())
G_DECLARE_FINAL_TYPE(RsPortMonitor, rs_port_monitor, RS, PORT_MONITOR, GObject)

RsPortMonitor *rs_port_monitor_new(void);
/* The current list (GPtrArray of RsPortInfo, owned by the monitor; valid
 * until the next "changed"). */
GPtrArray *rs_port_monitor_get_ports(RsPortMonitor *self);
/* Stop polling (while connected: nobody chooses a port then), or poll
 * again: at once, then once per second. */
void rs_port_monitor_set_paused(RsPortMonitor *self, gboolean paused);

G_END_DECLS
