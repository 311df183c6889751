/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "hostport.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <termios.h>
#include <sys/inotify.h>
#include <sys/ioctl.h>
#include <unistd.h>

void rig_hostport_init(rig_hostport *p, const char *link, const char *alt_link) {
  memset(p, 0, sizeof *p);
  p->link = link;
  p->alt_link = alt_link;
  p->master = p->slave = -1;
  p->watch = -1;
}

int rig_hostport_plugged(const rig_hostport *p) { return p->master >= 0; }

/* Replace a symlink at path, never anything else. */
static int make_link(const char *target, const char *path, char *err, size_t errlen) {
  struct stat st;
  if (lstat(path, &st) == 0) {
    if (!S_ISLNK(st.st_mode)) {
      snprintf(err, errlen, "%s exists and is not a symlink: give --link another path", path);
      return -1;
    }
    unlink(path);
  }
  if (symlink(target, path) != 0) {
    snprintf(err, errlen, "cannot create the link %s: %s", path, strerror(errno));
    return -1;
  }
  return 0;
}

int rig_hostport_plug(rig_hostport *p, char *err, size_t errlen) {
  int m, s;
  if (openpty(&m, &s, p->slave_name, NULL, NULL) != 0) {
    snprintf(err, errlen, "cannot create a pseudo-terminal: %s", strerror(errno));
    return -1;
  }
  /* The board keeps the slave open (no EIO on the master when no client
   * is attached) and raw (the line discipline must not alter bytes). */
  struct termios tio;
  tcgetattr(s, &tio);
  cfmakeraw(&tio);
  cfsetispeed(&tio, B9600);
  cfsetospeed(&tio, B9600);
  tcsetattr(s, TCSANOW, &tio);
  fcntl(m, F_SETFL, fcntl(m, F_GETFL) | O_NONBLOCK);
  fcntl(m, F_SETFD, FD_CLOEXEC);
  /* packet mode: the master also learns when the client flushes its
   * input, as rigscope does on opening the port */
  int on = 1;
  ioctl(m, TIOCPKT, &on);
  fcntl(s, F_SETFD, FD_CLOEXEC);
  const char *path = (p->use_alt && p->alt_link) ? p->alt_link : p->link;
  if (make_link(p->slave_name, path, err, errlen) != 0) {
    close(m);
    close(s);
    return -1;
  }
  p->master = m;
  p->slave = s;
  p->current = path;
  p->plugs++;
  p->flushed = 0;
  /* our own open of the slave came before the watch */
  p->watch = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (p->watch >= 0 && inotify_add_watch(p->watch, p->slave_name, IN_OPEN) < 0) {
    close(p->watch);
    p->watch = -1;
  }
  return 0;
}

void rig_hostport_unplug(rig_hostport *p) {
  if (p->master < 0)
    return;
  if (p->current) {
    char target[sizeof p->slave_name];
    ssize_t n = readlink(p->current, target, sizeof target - 1);
    if (n > 0) {
      target[n] = 0;
      if (!strcmp(target, p->slave_name))
        unlink(p->current);
    }
  }
  close(p->master);
  close(p->slave);
  if (p->watch >= 0)
    close(p->watch);
  p->master = p->slave = p->watch = -1;
  p->current = NULL;
  if (p->alt_link)
    p->use_alt = !p->use_alt;
}

long rig_hostport_write(rig_hostport *p, const uint8_t *b, size_t n) {
  if (p->master < 0)
    return -1;
  ssize_t w = write(p->master, b, n);
  if (w < 0)
    return (errno == EAGAIN || errno == EINTR) ? 0 : -1;
  return (long)w;
}

long rig_hostport_read(rig_hostport *p, uint8_t *b, size_t cap) {
  if (p->master < 0 || cap == 0)
    return 0;
  /* in packet mode each read starts with a status byte: 0 before data,
   * else flags alone (TIOCPKT_FLUSHREAD: the client flushed its input) */
  uint8_t buf[257];
  for (;;) {
    ssize_t r = read(p->master, buf, cap < sizeof buf - 1 ? cap + 1 : sizeof buf);
    if (r <= 0)
      return 0; /* EAGAIN: nothing; EIO cannot happen while we hold the slave */
    if (buf[0] == TIOCPKT_DATA) {
      memcpy(b, buf + 1, (size_t)r - 1);
      return (long)r - 1;
    }
    if (buf[0] & TIOCPKT_FLUSHREAD)
      p->flushed = 1;
  }
}

int rig_hostport_wait_writable(rig_hostport *p, int ms) {
  if (p->master < 0)
    return 0;
  struct pollfd pf = {.fd = p->master, .events = POLLOUT};
  return poll(&pf, 1, ms) > 0 && (pf.revents & POLLOUT);
}

long rig_hostport_unread(const rig_hostport *p) {
  int n = 0;
  if (p->slave < 0 || ioctl(p->slave, FIONREAD, &n) != 0)
    return 0;
  return n;
}

long rig_hostport_baud(const rig_hostport *p) {
  static const struct {
    speed_t c;
    long baud;
  } rates[] = {{B1200, 1200},   {B2400, 2400},     {B4800, 4800},
               {B9600, 9600},   {B19200, 19200},   {B38400, 38400},
               {B57600, 57600}, {B115200, 115200}, {B230400, 230400}};
  struct termios t;
  if (p->slave < 0 || tcgetattr(p->slave, &t) != 0)
    return 0;
  speed_t sp = cfgetospeed(&t);
  for (size_t i = 0; i < sizeof rates / sizeof rates[0]; i++)
    if (rates[i].c == sp)
      return rates[i].baud;
  return 0;
}

int rig_hostport_opened(rig_hostport *p) {
  if (p->watch < 0)
    return 0;
  char buf[sizeof(struct inotify_event) * 8 + 256];
  int opened = 0;
  while (read(p->watch, buf, sizeof buf) > 0)
    opened = 1;
  return opened;
}
