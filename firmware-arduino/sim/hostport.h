/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The ground side of the link as the PC sees it: a pseudo-terminal whose
 * slave has a stable path (a symlink, e.g. /tmp/rig0), opened by any
 * serial program like /dev/ttyUSB0. Unplugging closes it and removes the
 * path; plugging back makes a new pty, under the same name or another.
 */
#ifndef RIG_HOSTPORT_H
#define RIG_HOSTPORT_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
  const char *link;     /* the stable path */
  const char *alt_link; /* NULL, or the name it comes back under */
  int use_alt;          /* the next plug uses alt_link */
  int master, slave;    /* -1 when unplugged */
  char slave_name[128];
  const char *current; /* the path in use while plugged */
  uint32_t plugs;
  int flushed; /* the client threw its input away (rig_hostport_read saw it) */
  int watch;   /* inotify descriptor watching the slave's opens, or -1 */
} rig_hostport;

void rig_hostport_init(rig_hostport *p, const char *link, const char *alt_link);
/* 0, or -1 with a message in err */
int rig_hostport_plug(rig_hostport *p, char *err, size_t errlen);
void rig_hostport_unplug(rig_hostport *p);
int rig_hostport_plugged(const rig_hostport *p);
/* Non-blocking; bytes written (0 when the pty is full), -1 on error. */
long rig_hostport_write(rig_hostport *p, const uint8_t *b, size_t n);
/* Non-blocking; bytes read (0 when none). Notes in p->flushed when the
 * client flushed its input (a serial program opening the port). */
long rig_hostport_read(rig_hostport *p, uint8_t *b, size_t cap);
/* Waits up to ms for room to write; 1 when there is. */
int rig_hostport_wait_writable(rig_hostport *p, int ms);
/* The baud the client set on the port (the pty's termios; a pty carries
 * bytes at any rate, so this is only what the client asked for), 0 when
 * unplugged or not a standard rate. */
long rig_hostport_baud(const rig_hostport *p);
/* 1 when a program opened the port since the last call (a pty has no DTR:
 * an open is when an Uno's USB serial chip would pulse it). */
int rig_hostport_opened(rig_hostport *p);
/* Bytes written that no client has read yet (0 when unplugged). */
long rig_hostport_unread(const rig_hostport *p);

#endif
