/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Serial ports (rs-serial.h). Real adapters go through libserialport;
 * pseudo-terminals through termios, because libserialport looks ports up
 * in /sys/class/tty and uses modem-line ioctls a pty does not have.
 */
#include "rs-serial.h"

#include <errno.h>
#include <fcntl.h>
#include <libserialport.h>
#include <poll.h>
#include <string.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

G_DEFINE_QUARK(rs - serial - error - quark, rs_serial_error)

struct _RsSerial {
  int fd;
  struct sp_port *sp; /* NULL for a pty opened with termios */
  char *path;
  char *usb_serial;
};

void rs_port_info_free(RsPortInfo *p) {
  if (!p)
    return;
  g_free(p->path);
  g_free(p->description);
  g_free(p->manufacturer);
  g_free(p->usb_serial);
  g_free(p);
}

/* Unix98 pty slaves are character devices of majors 136..143. */
gboolean rs_serial_is_pty(const char *path) {
  g_autofree char *real = realpath(path, NULL);
  if (!real)
    return FALSE;
  if (g_str_has_prefix(real, "/dev/pts/"))
    return TRUE;
  struct stat st;
  if (stat(real, &st) != 0 || !S_ISCHR(st.st_mode))
    return FALSE;
  return major(st.st_rdev) >= 136 && major(st.st_rdev) <= 143;
}

static RsPortInfo *info_from_sp(struct sp_port *p) {
  RsPortInfo *i = g_new0(RsPortInfo, 1);
  i->path = g_strdup(sp_get_port_name(p));
  const char *d = sp_get_port_description(p);
  i->description = d && *d ? g_strdup(d) : NULL;
  if (sp_get_port_transport(p) == SP_TRANSPORT_USB) {
    int vid = 0, pid = 0;
    i->usb = TRUE;
    if (sp_get_port_usb_vid_pid(p, &vid, &pid) == SP_OK) {
      i->vid = (guint16)vid;
      i->pid = (guint16)pid;
    }
    const char *s = sp_get_port_usb_serial(p);
    i->usb_serial = s && *s ? g_strdup(s) : NULL;
    const char *m = sp_get_port_usb_manufacturer(p);
    i->manufacturer = m && *m ? g_strdup(m) : NULL;
  }
  return i;
}

static gint cmp_path(gconstpointer a, gconstpointer b) {
  const RsPortInfo *x = *(RsPortInfo *const *)a, *y = *(RsPortInfo *const *)b;
  return g_strcmp0(x->path, y->path);
}

GPtrArray *rs_serial_list_ports(GError **error) {
  struct sp_port **list = NULL;
  GPtrArray *out = g_ptr_array_new_with_free_func((GDestroyNotify)rs_port_info_free);
  enum sp_return rc = sp_list_ports(&list);
  if (rc != SP_OK) {
    /* no /sys/class/tty (a container) is an empty list, not an error */
    if (rc == SP_ERR_FAIL && sp_last_error_code() == ENOENT)
      return out;
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_FAILED, "cannot list serial ports: %s",
                rc == SP_ERR_FAIL ? g_strerror(sp_last_error_code()) : "libserialport failed");
    g_ptr_array_unref(out);
    return NULL;
  }
  for (int i = 0; list[i]; i++)
    g_ptr_array_add(out, info_from_sp(list[i]));
  sp_free_port_list(list);
  g_ptr_array_sort(out, cmp_path);
  return out;
}

RsPortInfo *rs_serial_describe(const char *path, GError **error) {
  if (!g_file_test(path, G_FILE_TEST_EXISTS)) {
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_NOT_FOUND,
                "there is no port %s: is the adapter plugged in? ('rigscope-cli ports' lists "
                "the ports)",
                path);
    return NULL;
  }
  if (rs_serial_is_pty(path)) {
    RsPortInfo *i = g_new0(RsPortInfo, 1);
    i->path = g_strdup(path);
    i->pty = TRUE;
    i->description = g_strdup("pseudo-terminal (emulator or bridge)");
    return i;
  }
  struct sp_port *p = NULL;
  g_autofree char *real = realpath(path, NULL);
  if (sp_get_port_by_name(real ? real : path, &p) == SP_OK) {
    RsPortInfo *i = info_from_sp(p);
    sp_free_port(p);
    g_free(i->path);
    i->path = g_strdup(path);
    return i;
  }
  RsPortInfo *i = g_new0(RsPortInfo, 1);
  i->path = g_strdup(path);
  return i;
}

static void set_open_error(GError **error, int err, const char *path) {
  switch (err) {
  case ENOENT:
  case ENODEV:
  case ENXIO:
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_NOT_FOUND,
                "there is no port %s: is the adapter plugged in? ('rigscope-cli ports' "
                "lists the ports)",
                path);
    break;
  case EACCES:
  case EPERM:
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_PERMISSION,
                "permission denied on %s: serial ports belong to the dialout group; join it "
                "with 'sudo usermod -aG dialout %s', then log out and in again (or restart)",
                path, g_get_user_name());
    break;
  case EBUSY:
  case EWOULDBLOCK:
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_BUSY,
                "%s is busy: another program has it open; close that program (fuser %s "
                "shows which) and try again",
                path, path);
    break;
  case ENOTTY:
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_NOT_SERIAL,
                "%s is not a serial port: pass the device, e.g. /dev/ttyUSB0, or a pty", path);
    break;
  default:
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_FAILED, "cannot open %s: %s", path,
                g_strerror(err));
    break;
  }
}

static speed_t baud_constant(guint baud) {
  switch (baud) {
  case 1200: return B1200;
  case 2400: return B2400;
  case 4800: return B4800;
  case 9600: return B9600;
  case 19200: return B19200;
  case 38400: return B38400;
  case 57600: return B57600;
  case 115200: return B115200;
  case 230400: return B230400;
  case 460800: return B460800;
  case 500000: return B500000;
  case 921600: return B921600;
  case 1000000: return B1000000;
  default: return 0;
  }
}

/* Our own instances (and tools using flock) see the port as busy; TIOCEXCL
 * keeps other non-root programs out. */
static gboolean lock_fd(int fd, const char *path, GError **error) {
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    set_open_error(error, errno == EWOULDBLOCK ? EBUSY : errno, path);
    return FALSE;
  }
  ioctl(fd, TIOCEXCL);
  return TRUE;
}

static RsSerial *open_termios(const char *path, guint baud, gboolean flush, GError **error) {
  speed_t speed = baud_constant(baud);
  if (!speed) {
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_BAUD,
                "%u baud is not supported here: use 9600 (the rig's default), 19200, "
                "38400, 57600 or 115200",
                baud);
    return NULL;
  }
  int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    set_open_error(error, errno, path);
    return NULL;
  }
  if (!isatty(fd)) {
    close(fd);
    set_open_error(error, ENOTTY, path);
    return NULL;
  }
  if (!lock_fd(fd, path, error)) {
    close(fd);
    return NULL;
  }
  struct termios t;
  if (tcgetattr(fd, &t) != 0) {
    int e = errno;
    close(fd);
    set_open_error(error, e, path);
    return NULL;
  }
  cfmakeraw(&t);
  t.c_cflag &= ~(tcflag_t)(CSIZE | PARENB | CSTOPB | CRTSCTS);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= ~(tcflag_t)(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, speed);
  cfsetospeed(&t, speed);
  if (tcsetattr(fd, TCSANOW, &t) != 0) {
    int e = errno;
    close(fd);
    set_open_error(error, e, path);
    return NULL;
  }
  /* what was queued before the open is not part of what follows (a pty
   * keeps everything its emulator wrote while nobody read) */
  if (flush)
    tcflush(fd, TCIFLUSH);
  RsSerial *s = g_new0(RsSerial, 1);
  s->fd = fd;
  s->path = g_strdup(path);
  return s;
}

static RsSerial *open_sp(const char *path, guint baud, gboolean flush, GError **error) {
  struct sp_port *p = NULL;
  g_autofree char *real = realpath(path, NULL);
  if (!real) {
    set_open_error(error, errno, path);
    return NULL;
  }
  if (sp_get_port_by_name(real, &p) != SP_OK)
    return open_termios(path, baud, flush, error); /* a device it does not know: termios tells */
  enum sp_return rc = sp_open(p, SP_MODE_READ_WRITE);
  if (rc != SP_OK) {
    int e = rc == SP_ERR_FAIL ? sp_last_error_code() : EINVAL;
    sp_free_port(p);
    /* a tty libserialport does not know (no sysfs entry): termios can */
    if (e != EACCES && e != EPERM && e != EBUSY && e != ENOENT)
      return open_termios(path, baud, flush, error);
    set_open_error(error, e, path);
    return NULL;
  }
  int fd = -1;
  sp_get_port_handle(p, &fd);
  if (!lock_fd(fd, path, error)) {
    sp_close(p);
    sp_free_port(p);
    return NULL;
  }
  if (sp_set_baudrate(p, (int)baud) != SP_OK || sp_set_bits(p, 8) != SP_OK ||
      sp_set_parity(p, SP_PARITY_NONE) != SP_OK || sp_set_stopbits(p, 1) != SP_OK ||
      sp_set_flowcontrol(p, SP_FLOWCONTROL_NONE) != SP_OK) {
    g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_BAUD,
                "%s refused %u baud 8N1: try 9600 (the rig's default)", path, baud);
    sp_close(p);
    sp_free_port(p);
    return NULL;
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  if (flush)
    sp_flush(p, SP_BUF_INPUT);
  RsSerial *s = g_new0(RsSerial, 1);
  s->fd = fd;
  s->sp = p;
  s->path = g_strdup(path);
  const char *serial =
      sp_get_port_transport(p) == SP_TRANSPORT_USB ? sp_get_port_usb_serial(p) : NULL;
  s->usb_serial = serial && *serial ? g_strdup(serial) : NULL;
  return s;
}

static RsSerial *open_port(const char *path, guint baud, gboolean flush, GError **error) {
  g_return_val_if_fail(path != NULL, NULL);
  if (baud == 0)
    baud = 9600;
  struct stat st;
  if (stat(path, &st) != 0) {
    set_open_error(error, errno, path);
    return NULL;
  }
  if (!S_ISCHR(st.st_mode)) {
    /* a file or folder given by mistake: it exists, so not "unplugged" */
    set_open_error(error, ENOTTY, path);
    return NULL;
  }
  if (rs_serial_is_pty(path))
    return open_termios(path, baud, flush, error);
  return open_sp(path, baud, flush, error);
}

RsSerial *rs_serial_open(const char *path, guint baud, GError **error) {
  return open_port(path, baud, TRUE, error);
}

RsSerial *rs_serial_reopen(const char *path, guint baud, GError **error) {
  return open_port(path, baud, FALSE, error);
}

void rs_serial_close(RsSerial *s) {
  if (!s)
    return;
  if (s->sp) {
    sp_close(s->sp);
    sp_free_port(s->sp);
  } else if (s->fd >= 0) {
    close(s->fd);
  }
  g_free(s->path);
  g_free(s->usb_serial);
  g_free(s);
}

int rs_serial_fd(RsSerial *s) { return s->fd; }
const char *rs_serial_usb_serial(RsSerial *s) { return s->usb_serial; }

gssize rs_serial_read(RsSerial *s, guint8 *buf, gsize cap, GError **error) {
  ssize_t n = read(s->fd, buf, cap);
  if (n > 0)
    return n;
  if (n < 0 && (errno == EAGAIN || errno == EINTR))
    return 0;
  g_set_error_literal(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_IO,
                      n == 0 ? "end of file" : g_strerror(errno));
  return -1;
}

gboolean rs_serial_write(RsSerial *s, const guint8 *data, gsize len, guint timeout_ms,
                         GError **error) {
  gint64 deadline = g_get_monotonic_time() + (gint64)timeout_ms * 1000;
  while (len > 0) {
    ssize_t n = write(s->fd, data, len);
    if (n > 0) {
      data += n;
      len -= (gsize)n;
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_IO, "writing to %s failed: %s", s->path,
                  g_strerror(errno));
      return FALSE;
    }
    gint64 left = deadline - g_get_monotonic_time();
    if (left <= 0) {
      g_set_error(error, RS_SERIAL_ERROR, RS_SERIAL_ERROR_IO,
                  "writing to %s timed out (the port does not drain)", s->path);
      return FALSE;
    }
    struct pollfd p = {.fd = s->fd, .events = POLLOUT};
    poll(&p, 1, (int)MAX(1, left / 1000));
  }
  return TRUE;
}

char *rs_serial_find_by_usb_serial(const char *usb_serial) {
  if (!usb_serial)
    return NULL;
  g_autoptr(GPtrArray) ports = rs_serial_list_ports(NULL);
  for (guint i = 0; ports && i < ports->len; i++) {
    RsPortInfo *p = ports->pdata[i];
    if (p->usb_serial && !strcmp(p->usb_serial, usb_serial))
      return g_strdup(p->path);
  }
  return NULL;
}

/* ---- port monitor ---- */

struct _RsPortMonitor {
  GObject parent_instance;
  GPtrArray *ports;
  guint timer;
};

G_DEFINE_FINAL_TYPE(RsPortMonitor, rs_port_monitor, G_TYPE_OBJECT)

static guint monitor_changed;

static gboolean same_ports(GPtrArray *a, GPtrArray *b) {
  if (!a || !b || a->len != b->len)
    return a == b;
  for (guint i = 0; i < a->len; i++) {
    RsPortInfo *x = a->pdata[i], *y = b->pdata[i];
    if (g_strcmp0(x->path, y->path) || g_strcmp0(x->usb_serial, y->usb_serial) ||
        g_strcmp0(x->description, y->description))
      return FALSE;
  }
  return TRUE;
}

static gboolean monitor_poll(gpointer data) {
  RsPortMonitor *self = data;
  GPtrArray *now = rs_serial_list_ports(NULL);
  if (!now)
    return G_SOURCE_CONTINUE;
  if (same_ports(now, self->ports)) {
    g_ptr_array_unref(now);
    return G_SOURCE_CONTINUE;
  }
  g_ptr_array_unref(self->ports);
  self->ports = now;
  g_signal_emit(self, monitor_changed, 0);
  return G_SOURCE_CONTINUE;
}

static void rs_port_monitor_dispose(GObject *obj) {
  RsPortMonitor *self = RS_PORT_MONITOR(obj);
  g_clear_handle_id(&self->timer, g_source_remove);
  g_clear_pointer(&self->ports, g_ptr_array_unref);
  G_OBJECT_CLASS(rs_port_monitor_parent_class)->dispose(obj);
}

static void rs_port_monitor_class_init(RsPortMonitorClass *klass) {
  G_OBJECT_CLASS(klass)->dispose = rs_port_monitor_dispose;
  monitor_changed = g_signal_new("changed", G_TYPE_FROM_CLASS(klass), G_SIGNAL_RUN_LAST, 0, NULL,
                                 NULL, NULL, G_TYPE_NONE, 0);
}

static void rs_port_monitor_init(RsPortMonitor *self) {
  self->ports = rs_serial_list_ports(NULL);
  if (!self->ports)
    self->ports = g_ptr_array_new_with_free_func((GDestroyNotify)rs_port_info_free);
  self->timer = g_timeout_add_seconds(1, monitor_poll, self);
}

RsPortMonitor *rs_port_monitor_new(void) { return g_object_new(RS_TYPE_PORT_MONITOR, NULL); }

void rs_port_monitor_set_paused(RsPortMonitor *self, gboolean paused) {
  g_return_if_fail(RS_IS_PORT_MONITOR(self));
  if (paused) {
    g_clear_handle_id(&self->timer, g_source_remove);
    return;
  }
  if (self->timer)
    return;
  monitor_poll(self);
  self->timer = g_timeout_add_seconds(1, monitor_poll, self);
}

GPtrArray *rs_port_monitor_get_ports(RsPortMonitor *self) {
  g_return_val_if_fail(RS_IS_PORT_MONITOR(self), NULL);
  return self->ports;
}
