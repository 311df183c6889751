/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rig-sim: the emulated rig. Runs the firmware in simavr on an emulated
 * board (board.c), paces simulated time against the wall clock, and
 * connects the ground end of the radio link to a pseudo-terminal, a
 * capture file, or both.
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include "board.h"
#include "hostport.h"
#include "rig_opts.h"

#ifndef RIG_SIM_DEFAULT_FIRMWARE
#define RIG_SIM_DEFAULT_FIRMWARE "firmware.elf"
#endif
#ifndef RIG_SIM_INSTALLED_FIRMWARE
#define RIG_SIM_INSTALLED_FIRMWARE RIG_SIM_DEFAULT_FIRMWARE
#endif

/* the build tree's firmware while it is there, else the installed one */
static const char *default_firmware(void) {
  return access(RIG_SIM_DEFAULT_FIRMWARE, R_OK) == 0 ? RIG_SIM_DEFAULT_FIRMWARE
                                                     : RIG_SIM_INSTALLED_FIRMWARE;
}

#define SLICE_S 0.002      /* simulated time between host I/O passes */
#define PTY_PENDING 16384u /* downlink bytes held back for a slow reader */

static volatile sig_atomic_t stop_requested, toggle_requested;

static void on_stop(int sig) {
  (void)sig;
  stop_requested = 1;
}

static void on_usr1(int sig) {
  (void)sig;
  toggle_requested = 1;
}

static double wall_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void sleep_s(double s) {
  if (s <= 0)
    return;
  struct timespec ts = {(time_t)s, (long)((s - floor(s)) * 1e9)};
  nanosleep(&ts, NULL);
}

typedef struct {
  rig_opts o;
  rig_board board;
  rig_hostport port;
  FILE *capture;
  uint8_t pending[PTY_PENDING];
  uint32_t npending;
  uint64_t dropped_unplugged, dropped_unread, host_overrun;
  uint64_t host_baud_mismatch; /* bytes lost: the host's baud is not the radio UART's */
  int baud_warned;
  int reader_gone;   /* flat out with nobody reading: stop waiting */
  double full_since; /* wall time the pty last refused bytes, 0 while it takes them */
  uint8_t *uplink;
  size_t uplink_len;
  int uplink_sent;
} rig_sim;

static int load_file(const char *path, uint8_t **data, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f)
    return -1;
  size_t cap = 4096, n = 0;
  uint8_t *buf = malloc(cap);
  size_t r;
  while (buf && (r = fread(buf + n, 1, cap - n, f)) > 0) {
    n += r;
    if (n == cap) {
      uint8_t *nb = realloc(buf, cap *= 2);
      if (!nb) {
        free(buf);
        buf = NULL;
      }
      buf = nb;
    }
  }
  fclose(f);
  if (!buf)
    return -1;
  *data = buf;
  *len = n;
  return 0;
}

static void set_plugged(rig_sim *s, int plug) {
  if (!s->o.link || plug == rig_hostport_plugged(&s->port))
    return;
  if (plug) {
    char err[256];
    if (rig_hostport_plug(&s->port, err, sizeof err) != 0)
      fprintf(stderr, "rig-sim: replug failed: %s\n", err);
    else if (!s->o.quiet)
      fprintf(stderr, "rig-sim: plugged in: %s -> %s\n", s->port.current, s->port.slave_name);
  } else {
    s->dropped_unplugged += s->npending;
    s->npending = 0;
    rig_hostport_unplug(&s->port);
    if (!s->o.quiet)
      fprintf(stderr, "rig-sim: unplugged\n");
  }
}

/* A client at another baud than the ground radio's UART gets garbage and
 * sends garbage: the bytes are lost both ways. Checked only once the
 * radio's UART rate was chosen (in its settings, or its configuration
 * mode's 9600); until then it follows whatever the client uses. */
static int host_baud_ok(rig_sim *s) {
  int chosen;
  double want = rig_board_ground_baud(&s->board, &chosen);
  long have = rig_hostport_baud(&s->port);
  int ok = !chosen || !have || fabs(have - want) <= 0.03 * want;
  if (!ok && !s->baud_warned && !s->o.quiet)
    fprintf(stderr,
            "rig-sim: the host opened the link at %ld baud, the ground radio's UART "
            "runs at %.0f: bytes are lost both ways\n",
            have, want);
  s->baud_warned = !ok;
  return ok;
}

/* Move the ground radio's output to the capture file and the pty. */
static void pump_up(rig_sim *s);

/* A serial program opening the port throws away what was queued before
 * (rigscope does): the bytes held back for nobody go with it, as an
 * adapter's buffer is purged on open. */
static void purge_if_flushed(rig_sim *s) {
  if (!s->port.flushed)
    return;
  s->port.flushed = 0;
  if (!s->o.quiet)
    fprintf(stderr, "rig-sim: the client flushed its input at %.3f s; %u bytes held back dropped\n",
            rig_board_time(&s->board), (unsigned)s->npending);
  s->dropped_unread += s->npending;
  s->npending = 0;
}

static void pump_down(rig_sim *s) {
  rig_byteq *q = &s->board.to_host;
  uint8_t v;
  purge_if_flushed(s);
  /* in real time, nobody was reading: is there room again? */
  if (s->o.speed > 0 && s->reader_gone && rig_hostport_plugged(&s->port) &&
      rig_hostport_wait_writable(&s->port, 0)) {
    s->reader_gone = 0;
    s->full_since = 0;
  }
  int baud_ok = !s->o.link || host_baud_ok(s);
  while (q->count) {
    rig_byteq_get(q, &v);
    if (s->capture)
      fputc(v, s->capture);
    if (!s->o.link)
      continue;
    if (!baud_ok)
      s->host_baud_mismatch++;
    else if (!rig_hostport_plugged(&s->port))
      s->dropped_unplugged++;
    else if (s->npending < PTY_PENDING && !(s->o.speed > 0 && s->reader_gone))
      s->pending[s->npending++] = v;
    else
      s->dropped_unread++;
  }
  /* held-back bytes go only to a client known not to have flushed since:
   * its status is read just before */
  if (s->npending && s->o.link) {
    pump_up(s);
    purge_if_flushed(s);
  }
  while (s->npending && rig_hostport_plugged(&s->port)) {
    long w = rig_hostport_write(&s->port, s->pending, s->npending);
    if (w > 0) {
      memmove(s->pending, s->pending + w, s->npending - (size_t)w);
      s->npending -= (uint32_t)w;
      s->reader_gone = 0;
      s->full_since = 0;
      continue;
    }
    /* the pty is full. Flat out, wait for the reader (the simulation
     * simply pauses); if nobody reads for a second, stop waiting. In real
     * time, bytes nobody reads are lost, as on a serial port: held back
     * for a slow reader, but dropped once the pty has been full for a
     * second (nobody is reading; what a reader opening the port later
     * gets is then what came after, not what waited here) */
    if (s->o.speed == 0 && !s->reader_gone && s->npending >= PTY_PENDING / 2) {
      if (rig_hostport_wait_writable(&s->port, 1000))
        continue;
      s->reader_gone = 1;
    } else if (s->o.speed > 0) {
      double now = wall_now();
      if (!s->full_since)
        s->full_since = now;
      else if (now - s->full_since > 1.0 && !s->reader_gone) {
        s->reader_gone = 1;
        s->dropped_unread += s->npending;
        s->npending = 0;
      }
    }
    break;
  }
}

static void pump_up(rig_sim *s) {
  uint8_t buf[256];
  long n;
  while ((n = rig_hostport_read(&s->port, buf, sizeof buf)) > 0) {
    if (!host_baud_ok(s)) {
      s->host_baud_mismatch += (uint64_t)n;
      continue;
    }
    for (long i = 0; i < n; i++)
      if (rig_byteq_put(&s->board.from_host, buf[i]))
        s->host_overrun++;
  }
}

/* The ground radio's SET pin, from its side channel (a file's presence) */
static void radio_set_poll(rig_sim *s) {
  int low = access(s->o.radio_set, F_OK) == 0;
  rig_board *b = &s->board;
  if (low == b->modules.config)
    return;
  rig_board_radio_set(b, low);
  if (s->o.quiet)
    return;
  if (low) {
    fprintf(stderr, "rig-sim: ground radio SET low: configuration mode (9600 8N1)\n");
    return;
  }
  char g[64], r[64];
  sim_apc220_spec(&b->modules.ground, g, sizeof g);
  sim_apc220_spec(&b->modules.rig, r, sizeof r);
  fprintf(stderr, "rig-sim: ground radio SET high: ground %s, rig %s: %s\n", g, r,
          b->link_problem[0] ? b->link_problem : "the radios hear each other");
}

static int run(rig_sim *s) {
  rig_opts *o = &s->o;
  double wall0 = wall_now(), behind_warned = 0;
  for (;;) {
    double t = rig_board_time(&s->board);
    if (stop_requested || (o->duration > 0 && t >= o->duration - 1e-12))
      return 0;
    double next = t + SLICE_S;
    if (o->duration > 0 && next > o->duration)
      next = o->duration;
    if (rig_board_run_until(&s->board, next) != 0) {
      fprintf(stderr, "rig-sim: %s\n", s->board.error);
      return 1;
    }
    t = rig_board_time(&s->board);
    if (o->radio_set)
      radio_set_poll(s);
    if (s->uplink && !s->uplink_sent && t >= o->uplink_at) {
      for (size_t i = 0; i < s->uplink_len; i++)
        rig_byteq_put(&s->board.from_host, s->uplink[i]);
      s->uplink_sent = 1;
    }
    if (o->unplug_every > 0) {
      double phase = fmod(t, o->unplug_every);
      int want = !(t >= o->unplug_every && phase < o->unplug_for);
      set_plugged(s, want);
    }
    if (toggle_requested) {
      toggle_requested = 0;
      set_plugged(s, !rig_hostport_plugged(&s->port));
    }
    if (o->board.bootloader && rig_hostport_opened(&s->port)) {
      /* the Uno's DTR pulses its reset when a program opens the port */
      rig_board_external_reset(&s->board);
      s->npending = 0;
      if (!o->quiet)
        fprintf(stderr, "rig-sim: the port was opened: reset (auto-reset by DTR)\n");
    }
    /* up first: it learns whether the client just flushed, before the
     * bytes held back for it are written */
    if (o->link)
      pump_up(s);
    pump_down(s);
    if (o->speed > 0) {
      double lag = wall_now() - (wall0 + t / o->speed);
      if (lag < 0)
        sleep_s(-lag);
      else if (lag > 1 && lag > behind_warned + 10 && !o->quiet) {
        fprintf(stderr,
                "rig-sim: %.1f s behind the wall clock: this machine cannot run "
                "--speed %g; try a lower one or 0\n",
                lag, o->speed);
        behind_warned = lag;
      }
    }
  }
}

/* The emulated rig ends with the program that started it (rigscope --sim,
 * a test, a shell script): SIGTERM when that parent dies, even by SIGKILL,
 * so no rig-sim is left holding its link. A rig-sim already adopted by
 * init (started detached) keeps running, as does one asked to
 * (--outlive-parent, e.g. under nohup). */
static void end_with_parent(void) {
#ifdef __linux__
  pid_t parent = getppid();
  if (parent == 1)
    return;
  if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0)
    return;
  if (getppid() != parent) /* died before the request took hold */
    raise(SIGTERM);
#endif
}

int main(int argc, char **argv) {
  static rig_sim sim;
  rig_sim *s = &sim;
  int r = rig_opts_parse(&s->o, argc, argv, default_firmware());
  if (r)
    return r == 1 ? 0 : 2;
  if (!s->o.outlive_parent)
    end_with_parent();
  rig_opts *o = &s->o;
  if (o->uplink_file) {
    if (load_file(o->uplink_file, &s->uplink, &s->uplink_len) != 0) {
      fprintf(stderr, "rig-sim: cannot read --uplink-file %s: %s\n", o->uplink_file,
              strerror(errno));
      return 1;
    }
  }
  if (o->board.bootloader && access(o->board.bootloader, R_OK) != 0) {
    fprintf(stderr,
            "rig-sim: no bootloader at %s: give arduino-core-avr's "
            "optiboot_atmega328.hex (dpkg -L arduino-core-avr shows where)\n",
            o->board.bootloader);
    return 1;
  }
  if (o->board.firmware && access(o->board.firmware, R_OK) != 0) {
    fprintf(stderr,
            "rig-sim: no firmware at %s: build it (ninja -C build) or give --firmware FILE.elf or "
            "FILE.hex\n",
            o->board.firmware);
    return 1;
  }
  if (rig_board_init(&s->board, &o->board) != 0) {
    fprintf(stderr, "rig-sim: %s\n", s->board.error);
    return 1;
  }
  FILE *truth = NULL;
  if (o->truth) {
    truth = fopen(o->truth, "w");
    if (!truth) {
      fprintf(stderr, "rig-sim: cannot write --truth %s: %s\n", o->truth, strerror(errno));
      return 1;
    }
    rig_board_truth_start(&s->board, truth, o->truth_rate);
  }
  if (o->capture) {
    s->capture = fopen(o->capture, "wb");
    if (!s->capture) {
      fprintf(stderr, "rig-sim: cannot write --capture %s: %s\n", o->capture, strerror(errno));
      return 1;
    }
  }
  rig_hostport_init(&s->port, o->link, o->replug_link);
  if (o->link) {
    char err[256];
    if (rig_hostport_plug(&s->port, err, sizeof err) != 0) {
      fprintf(stderr, "rig-sim: %s\n", err);
      return 1;
    }
    if (!o->quiet)
      fprintf(stderr, "rig-sim: link %s -> %s\n", s->port.current, s->port.slave_name);
  }
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGHUP, &sa, NULL);
  sa.sa_handler = on_usr1;
  sigaction(SIGUSR1, &sa, NULL);
  signal(SIGPIPE, SIG_IGN);

  double w0 = wall_now();
  int rc = run(s);
  double wall = wall_now() - w0;
  rig_board_finish(&s->board);
  pump_down(s);

  if (o->stats) {
    FILE *f = fopen(o->stats, "w");
    if (!f) {
      fprintf(stderr, "rig-sim: cannot write --stats %s: %s\n", o->stats, strerror(errno));
      rc = 1;
    } else {
      rig_board_write_stats(&s->board, f);
      fclose(f);
    }
  }
  if (!o->quiet) {
    rig_board_summary(&s->board, stderr);
    double t = rig_board_time(&s->board);
    fprintf(stderr, "rig-sim: %.2f s wall, %.2fx real time\n", wall, wall > 0 ? t / wall : 0);
    if (s->dropped_unplugged || s->dropped_unread || s->host_overrun || s->host_baud_mismatch)
      fprintf(stderr,
              "rig-sim: host side lost %llu bytes while unplugged, %llu unread, "
              "%llu uplink bytes over the queue, %llu at the wrong baud\n",
              (unsigned long long)s->dropped_unplugged, (unsigned long long)s->dropped_unread,
              (unsigned long long)s->host_overrun, (unsigned long long)s->host_baud_mismatch);
  }
  if (truth && fclose(truth) != 0) {
    fprintf(stderr, "rig-sim: writing %s failed\n", o->truth);
    rc = 1;
  }
  if (s->capture && fclose(s->capture) != 0) {
    fprintf(stderr, "rig-sim: writing %s failed\n", o->capture);
    rc = 1;
  }
  /* closing the pty throws away what the client has not read: give it up
   * to a second to take the last frames, while it keeps reading */
  long left = rig_hostport_unread(&s->port);
  for (int i = 0, idle = 0; i < 100 && left > 0 && idle < 10; i++) {
    usleep(10000);
    long now = rig_hostport_unread(&s->port);
    idle = now < left ? 0 : idle + 1;
    left = now;
  }
  rig_hostport_unplug(&s->port);
  rig_board_free(&s->board);
  free(s->uplink);
  return rc;
}
