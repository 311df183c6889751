/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * fake-rig: a stand-in for the emulated board in fast tests. It writes
 * proto frames (rs_encode) at the rig's default rates to a pseudo-terminal
 * reachable at a stable path, optionally faster than real time, with a
 * simple link model (drop every k-th frame), unplugs, garbage at a wrong
 * baud, and PING answers. At the end (or on SIGTERM/SIGINT) it writes what
 * it did as JSON (--stats) so tests can account for every frame.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <glib-unix.h>
#include <glib.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include "rs_proto.h"

static volatile sig_atomic_t stop_flag;
static void on_stop(int sig) { stop_flag = 1; }

typedef struct {
  const char *link;
  int master;
  gboolean plugged;
  guint plugs;
  GString *plug_log; /* wall-clock µs of each plug, JSON array items */
  guint64 written;   /* bytes written since the plug */
  gboolean flushed;  /* the reader flushed its input since the plug */
  GArray *ends;      /* (seq, end offset) of the frames written since the plug */
} port;

typedef struct {
  guint seq;
  guint64 end;
} frame_end;

/* Bytes written to the pty that no reader has taken yet. */
static guint64 unread(port *p) {
  const char *name = ptsname(p->master);
  int s = name ? open(name, O_RDWR | O_NOCTTY | O_NONBLOCK) : -1;
  int pending = 0;
  if (s >= 0) {
    if (ioctl(s, FIONREAD, &pending) != 0)
      pending = 0;
    close(s);
  }
  return (guint64)MAX(pending, 0);
}

static gboolean plug(port *p) {
  int m = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (m < 0 || grantpt(m) != 0 || unlockpt(m) != 0) {
    perror("fake-rig: posix_openpt");
    return FALSE;
  }
  const char *name = ptsname(m);
  /* raw mode on the slave side so no byte is translated */
  int s = open(name, O_RDWR | O_NOCTTY);
  if (s >= 0) {
    struct termios t;
    tcgetattr(s, &t);
    cfmakeraw(&t);
    tcsetattr(s, TCSANOW, &t);
    close(s);
  }
  g_autofree char *tmp = g_strdup_printf("%s.tmp%d", p->link, (int)getpid());
  unlink(tmp);
  /* the time the port appears: nobody can open it before the rename */
  gint64 now = g_get_real_time();
  if (symlink(name, tmp) != 0 || rename(tmp, p->link) != 0) {
    perror("fake-rig: symlink");
    close(m);
    return FALSE;
  }
  /* packet mode: the master learns when the reader flushes its input */
  int on = 1;
  ioctl(m, TIOCPKT, &on);
  p->master = m;
  p->flushed = FALSE;
  p->plugged = TRUE;
  p->plugs++;
  p->written = 0;
  g_array_set_size(p->ends, 0);
  g_string_append_printf(p->plug_log, "%s%" G_GINT64_FORMAT, p->plugs > 1 ? ", " : "", now);
  return TRUE;
}

/*
 * Pull the plug. Closing the master throws away what the reader has not
 * read yet: the frames that ended in that unread tail were not delivered
 * after all. Returns how many, and takes them off the end of `delivered`.
 */
static guint unplug(port *p, GArray *delivered) {
  if (!p->plugged)
    return 0;
  /* bytes just written may still be on their way to the reader's queue
   * (the kernel moves them in a worker, late on a busy machine), where
   * FIONREAD does not see them: counted as read, they were lost with the
   * close (delivered 154, stored 153). Let them land first. */
  g_usleep(20000);
  guint64 read_upto = p->written - MIN(unread(p), p->written);
  guint lost = 0;
  for (guint i = 0; i < p->ends->len; i++)
    if (g_array_index(p->ends, frame_end, i).end > read_upto)
      lost++;
  g_assert(lost <= delivered->len);
  g_array_set_size(delivered, delivered->len - lost);
  unlink(p->link);
  close(p->master);
  p->master = -1;
  p->plugged = FALSE;
  return lost;
}

/*
 * Uplink bytes. The master is in packet mode, so each read starts with a
 * status byte: TIOCPKT_DATA before data, else flags alone; FLUSHREAD says
 * the reader threw away its queued input (rigscope does on opening the
 * port). Returns the data bytes read into buf (0: none).
 */
static ssize_t read_up(port *p, uint8_t *buf, size_t cap) {
  uint8_t in[513];
  for (;;) {
    ssize_t n = read(p->master, in, MIN(cap + 1, sizeof in));
    if (n <= 0)
      return 0;
    if (in[0] == TIOCPKT_DATA) {
      memcpy(buf, in + 1, (size_t)n - 1);
      return n - 1;
    }
    if (in[0] & TIOCPKT_FLUSHREAD)
      p->flushed = TRUE;
  }
}

/* Has a reader opened the slave and flushed it? The master reports
 * POLLHUP while nobody has the slave open; what is written after the
 * reader's flush cannot be lost to it. */
static gboolean reader_ready(port *p) {
  struct pollfd f = {.fd = p->master, .events = POLLIN};
  poll(&f, 1, 0);
  if (f.revents & POLLHUP)
    return FALSE;
  if (!p->flushed && (f.revents & (POLLIN | POLLPRI))) {
    uint8_t junk[64];
    read_up(p, junk, sizeof junk); /* no command comes before the flush */
  }
  return p->flushed;
}

/* Write all of it (the pty may be momentarily full); FALSE if it stays full. */
static gboolean write_all(port *p, const uint8_t *b, size_t n) {
  gint64 deadline = g_get_monotonic_time() + G_USEC_PER_SEC;
  while (n > 0) {
    ssize_t w = write(p->master, b, n);
    if (w > 0) {
      b += w;
      n -= (size_t)w;
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR && errno != EIO)
      return FALSE;
    if (g_get_monotonic_time() > deadline)
      return FALSE;
    struct pollfd f = {.fd = p->master, .events = POLLOUT};
    poll(&f, 1, 10);
  }
  return TRUE;
}

/* A frame of len bytes just went out whole. */
static void note_delivered(port *p, GArray *delivered, guint seq, size_t len) {
  p->written += len;
  frame_end e = {seq, p->written};
  g_array_append_val(p->ends, e);
  g_array_append_val(delivered, seq);
}

int main(int argc, char **argv) {
  g_autofree char *link = NULL, *stats = NULL, *capture = NULL;
  gdouble speed = 1, duration = 10, unplug_every = 0, unplug_for = 0.5, garbage_baud = 0;
  gint drop_every = 0, seed = 1;
  gboolean wait_open = FALSE, answer_ping = TRUE, wrap = FALSE;
  GOptionEntry entries[] = {
      {"link", 0, 0, G_OPTION_ARG_FILENAME, &link, "Symlink to the pty (required)", "PATH"},
      {"speed", 0, 0, G_OPTION_ARG_DOUBLE, &speed, "Rig seconds per wall second (default 1)", "N"},
      {"duration", 0, 0, G_OPTION_ARG_DOUBLE, &duration, "Rig seconds to run (default 10)", "S"},
      {"drop-every", 0, 0, G_OPTION_ARG_INT, &drop_every, "Link model: lose every k-th frame", "K"},
      {"unplug-every", 0, 0, G_OPTION_ARG_DOUBLE, &unplug_every, "Unplug every S wall s", "S"},
      {"unplug-for", 0, 0, G_OPTION_ARG_DOUBLE, &unplug_for, "... for S wall s (0.5)", "S"},
      {"garbage", 0, 0, G_OPTION_ARG_DOUBLE, &garbage_baud,
       "Send what the rig sends at another baud looks like: random bytes at B/10 bytes/s", "B"},
      {"wait-open", 0, 0, G_OPTION_ARG_NONE, &wait_open,
       "Start when a reader has opened the pty and flushed it", NULL},
      {"no-ping", 0, G_OPTION_FLAG_REVERSE, G_OPTION_ARG_NONE, &answer_ping, "Do not answer PING",
       NULL},
      {"wrap", 0, 0, G_OPTION_ARG_NONE, &wrap, "Start the rig clock 5 s before its 32-bit wrap",
       NULL},
      {"seed", 0, 0, G_OPTION_ARG_INT, &seed, "Random seed", "N"},
      {"stats", 0, 0, G_OPTION_ARG_FILENAME, &stats, "Write counts as JSON here at the end", "F"},
      {"capture", 0, 0, G_OPTION_ARG_FILENAME, &capture, "Also write the bytes sent to F", "F"},
      {NULL}};
  GOptionContext *ctx = g_option_context_new("- write rig frames to a pty");
  g_option_context_add_main_entries(ctx, entries, NULL);
  GError *err = NULL;
  if (!g_option_context_parse(ctx, &argc, &argv, &err) || !link || speed <= 0) {
    fprintf(stderr, "fake-rig: %s\n", err ? err->message : "--link is required, --speed > 0");
    return 2;
  }
  g_option_context_free(ctx);
  signal(SIGTERM, on_stop);
  signal(SIGINT, on_stop);
  signal(SIGPIPE, SIG_IGN);
  FILE *cap = capture ? fopen(capture, "wb") : NULL;

  port p = {.link = link,
            .master = -1,
            .plug_log = g_string_new(""),
            .ends = g_array_new(FALSE, FALSE, sizeof(frame_end))};
  if (!plug(&p))
    return 1;
  if (wait_open)
    while (!stop_flag && !reader_ready(&p))
      g_usleep(2000);

  GRand *rng = g_rand_new_with_seed((guint32)seed);
  rs_rates rates;
  rs_rates_default(&rates);
  const uint32_t imu_period_us = RS_IMU_PERIOD_US_DEFAULT;
  const uint32_t t0 = wrap ? UINT32_MAX - 5000000u : 1000000u;
  /* frame schedule in rig µs since start */
  const gint64 imu_every = (gint64)imu_period_us * rates.imu_n * rates.imu_k;
  const gint64 mag_every = (gint64)rates.mag_period_ms * 1000 * rates.mag_k;
  const gint64 range_every = (gint64)rates.range_period_ms * 1000 * rates.range_k;
  const gint64 status_every = (gint64)rates.status_period_ds * 100000;
  gint64 next[4] = {0, 13000, 29000, 500000};
  const gint64 every[4] = {imu_every, mag_every, range_every, status_every};
  uint16_t seq = 0;
  guint64 sent = 0, dropped = 0, unplugged_lost = 0, pings = 0, sent_bytes = 0;
  gint64 start = g_get_monotonic_time(), next_unplug = start + (gint64)(unplug_every * 1e6);
  gint64 replug_at = 0, rig_now = 0, end = (gint64)(duration * 1e6);
  GArray *delivered = g_array_new(FALSE, FALSE, sizeof(guint));
  uint8_t rx[512];
  uint8_t rxbuf[64];
  rs_decoder up;
  rs_decoder_init(&up, rxbuf, sizeof rxbuf);

  while (!stop_flag && rig_now < end) {
    gint64 wall = g_get_monotonic_time();
    /* unplug / replug on wall time */
    if (unplug_every > 0 && p.plugged && wall >= next_unplug) {
      unplugged_lost += unplug(&p, delivered);
      replug_at = wall + (gint64)(unplug_for * 1e6);
    }
    if (!p.plugged && replug_at && wall >= replug_at) {
      if (!plug(&p))
        break;
      replug_at = 0;
      next_unplug = wall + (gint64)(unplug_every * 1e6);
    }
    /* uplink: answer PING with ACK */
    if (p.plugged) {
      ssize_t n = read_up(&p, rx, sizeof rx);
      for (ssize_t i = 0; i < n; i++) {
        rs_msg m;
        if (rs_decoder_push(&up, rx[i], &m) && m.type == RS_MSG_CMD && answer_ping) {
          rs_msg a;
          memset(&a, 0, sizeof a);
          a.type = RS_MSG_ACK;
          a.seq = seq;
          a.restart = seq < RS_RESTART_WINDOW;
          a.u.ack.cmd_seq = m.seq;
          a.u.ack.cmd = m.u.cmd.cmd;
          a.u.ack.result = m.u.cmd.cmd <= RS_CMD_IDENTIFY ? RS_ACK_OK : RS_ACK_UNKNOWN;
          a.u.ack.token = m.u.cmd.token;
          uint8_t f[RS_FRAME_MAX];
          size_t len = rs_encode(&a, f, sizeof f);
          seq++;
          sent++;
          pings++;
          if (write_all(&p, f, len)) {
            sent_bytes += len;
            note_delivered(&p, delivered, a.seq, len);
          }
        }
      }
    }
    rig_now = (gint64)((wall - start) * speed);
    if (garbage_baud > 0) {
      /* bytes at the wrong baud: a steady stream with no valid frame */
      static gint64 garbage_sent;
      gint64 want = (gint64)((wall - start) * 1e-6 * garbage_baud / 10);
      uint8_t junk[256];
      while (garbage_sent < want) {
        size_t n = (size_t)MIN(want - garbage_sent, (gint64)sizeof junk);
        for (size_t i = 0; i < n; i++)
          junk[i] = (uint8_t)(g_rand_int(rng) | 0x01); /* never a delimiter */
        if (p.plugged)
          write_all(&p, junk, n);
        garbage_sent += (gint64)n;
      }
      g_usleep(5000);
      continue;
    }
    for (int k = 0; k < 4; k++) {
      while (next[k] <= rig_now && next[k] < end) {
        rs_msg m;
        memset(&m, 0, sizeof m);
        uint32_t t = t0 + (uint32_t)next[k];
        double ang = next[k] * 1e-6 * 0.5; /* slow yaw */
        switch (k) {
        case 0:
          m.type = RS_MSG_IMU;
          m.u.imu.t_us = t;
          m.u.imu.period_us = (uint16_t)imu_period_us;
          m.u.imu.n = rates.imu_n;
          m.u.imu.count = rates.imu_k;
          for (int b = 0; b < rates.imu_k; b++) {
            m.u.imu.block[b].acc[0] = (int16_t)g_rand_int_range(rng, -40, 40);
            m.u.imu.block[b].acc[1] = (int16_t)g_rand_int_range(rng, -40, 40);
            m.u.imu.block[b].acc[2] = (int16_t)(16384 + g_rand_int_range(rng, -40, 40));
            m.u.imu.block[b].gyr_sum[2] = 131 * 29 * rates.imu_n / 10;
          }
          break;
        case 1:
          m.type = RS_MSG_MAG;
          m.u.mag.t_us = t;
          m.u.mag.period_ms = rates.mag_period_ms;
          m.u.mag.gain = 1;
          m.u.mag.rate = 4;
          m.u.mag.count = rates.mag_k;
          for (int i = 0; i < rates.mag_k; i++) {
            m.u.mag.xyz[i][0] = (int16_t)(240 * cos(ang));
            m.u.mag.xyz[i][1] = (int16_t)(-240 * sin(ang));
            m.u.mag.xyz[i][2] = -420;
          }
          break;
        case 2:
          m.type = RS_MSG_RANGE;
          m.u.range.t_us = t;
          m.u.range.period_ms = rates.range_period_ms;
          m.u.range.temp_cC = 2000;
          m.u.range.count = rates.range_k;
          for (int i = 0; i < rates.range_k; i++)
            m.u.range.echo_us[i] = 6988; /* 1.2 m at 20 °C */
          break;
        case 3:
          m.type = RS_MSG_STATUS;
          m.u.status.uptime_ms = t / 1000;
          m.u.status.frames_sent = (uint32_t)sent;
          m.u.status.fw_major = 0;
          m.u.status.fw_minor = 9;
          m.u.status.fw_patch = 1;
          m.u.status.sensors = RS_SENSOR_MPU | RS_SENSOR_MAG | RS_SENSOR_RANGE;
          m.u.status.mpu_whoami = 0x68;
          m.u.status.mag_id = 'H';
          m.u.status.imu_period_us = (uint16_t)imu_period_us;
          m.u.status.rates = rates;
          break;
        }
        m.seq = seq;
        m.restart = seq < RS_RESTART_WINDOW;
        uint8_t f[RS_FRAME_MAX];
        size_t len = rs_encode(&m, f, sizeof f);
        seq++;
        sent++;
        next[k] += every[k];
        if (drop_every > 0 && sent % (guint64)drop_every == 0) {
          dropped++;
          continue;
        }
        if (!p.plugged) {
          unplugged_lost++;
          continue;
        }
        if (!write_all(&p, f, len)) {
          unplugged_lost++;
          continue;
        }
        if (cap)
          fwrite(f, 1, len, cap);
        sent_bytes += len;
        note_delivered(&p, delivered, m.seq, len);
      }
    }
    g_usleep(2000);
  }
  /* keep the pty until the reader has read everything (closing the
   * master throws away what is still unread), at most 3 s; what is still
   * unread then was not delivered (and is no loss anyone can count) */
  for (int i = 0; i < 300 && p.plugged && unread(&p) > 0; i++)
    g_usleep(10000);
  guint tail_lost = unplug(&p, delivered);
  if (stats) {
    GString *seqs = g_string_new("");
    for (guint i = 0; i < delivered->len; i++)
      g_string_append_printf(seqs, "%s%u", i ? "," : "", g_array_index(delivered, guint, i));
    g_autofree char *json =
        g_strdup_printf("{\"sent\": %" G_GUINT64_FORMAT ", \"dropped\": %" G_GUINT64_FORMAT
                        ", \"unplugged_lost\": %" G_GUINT64_FORMAT ", \"delivered\": %u"
                        ", \"unread_at_end\": %u"
                        ", \"pings_answered\": %" G_GUINT64_FORMAT ", \"bytes\": %" G_GUINT64_FORMAT
                        ", \"plugs_us\": [%s], \"delivered_seq\": [%s]}\n",
                        sent, dropped, unplugged_lost, delivered->len, tail_lost, pings, sent_bytes,
                        p.plug_log->str, seqs->str);
    g_file_set_contents(stats, json, -1, NULL);
    g_string_free(seqs, TRUE);
  }
  if (cap)
    fclose(cap);
  g_array_free(delivered, TRUE);
  g_array_free(p.ends, TRUE);
  g_string_free(p.plug_log, TRUE);
  g_rand_free(rng);
  return 0;
}
