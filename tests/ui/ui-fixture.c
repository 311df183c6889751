/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ui-fixture.h"

#include <math.h>
#include <string.h>

#include "rs-convert.h"
#include "rs-ingest.h"
#include "rs-recorder.h"
#include "rs_proto.h"
#include "rs_maths.h"
#include "rs_synth.h"

void
ui_fixture_spec_default (UiFixtureSpec *s)
{
  memset (s, 0, sizeof *s);
  s->seconds = 60;
  for (int i = 0; i < 3; i++)
    s->soft_iron[i][i] = 1;
  s->range_m = 1.2;
  s->seed = 11;
}

char *
ui_fixture_temp_db (void)
{
  g_autoptr (GError) err = NULL;
  g_autofree char *dir = g_dir_make_tmp ("rigscope-ui-XXXXXX", &err);
  g_assert_no_error (err);
  return g_build_filename (dir, "fixture.db", NULL);
}

typedef struct {
  RsRecorder *rec;
  guint frames;
} Sink;

static void
on_frame (void *data, const rs_frame_event *f)
{
  Sink *s = data;
  rs_recorder_push_frame (s->rec, f);
  s->frames++;
}

static void
emit (rs_ingest *in, Sink *sink, rs_msg *m, uint16_t *seq)
{
  uint8_t buf[RS_FRAME_MAX];
  m->seq = (*seq)++;
  m->restart = m->seq < RS_RESTART_WINDOW;
  size_t len = rs_encode (m, buf, sizeof buf);
  g_assert_cmpuint (len, >, 0);
  rs_recorder_push_raw (sink->rec, buf, len, -1);
  rs_ingest_feed (in, buf, len, -1, on_frame, sink);
}

static int16_t
clamp16 (double v)
{
  return (int16_t) CLAMP (lround (v), -32768, 32767);
}

/* body vector to the chip's axes: the default mapping x,-y,-z is its own
 * inverse */
static void
to_chip (const double b[3], double c[3])
{
  c[0] = b[0];
  c[1] = -b[1];
  c[2] = -b[2];
}

gint64
ui_fixture_make_session (const char *db_path, const UiFixtureSpec *spec, GError **error)
{
  RsSessionParams p
      = { .origin = "import",
          .port = "ui-fixture",
          .baud = 9600,
          .notes = spec->planar ? "fixture: turned about z only" : "fixture: tumble" };
  RsRecorder *rec = rs_recorder_new_sync (db_path, &p, error);
  if (!rec)
    return 0;
  gint64 id = rs_recorder_get_session (rec);
  Sink sink = { rec, 0 };
  rs_ingest in;
  rs_ingest_init (&in);

  rs_motion motion;
  rs_motion_init (&motion, spec->planar ? RS_MOTION_STILL : RS_MOTION_TUMBLE, spec->seed);
  rs_sensor_params sp;
  rs_sensor_params_default (&sp);
  sp.seed = spec->seed;
  sp.rate = 200;
  sp.mag_rate = 200; /* read at every step; the fixture picks its times */
  rs_sensor_model sensors;
  rs_sensor_init (&sensors, &sp);

  const uint32_t period_us = 5000, n = 10, k = 4; /* the firmware's defaults */
  const double acc_lsb = 8192 / RS_G0;            /* ±4 g */
  const double gyr_lsb = 65.5 * 180 / G_PI;       /* ±500 °/s */
  const double mag_lsb = 1090 / 100.0;            /* gain 1, per µT */
  uint16_t seq = 0;
  GString *truth = spec->truth_csv ? g_string_new ("# ui-fixture truth\nt_s,qw,qx,qy,qz\n") : NULL;
  rs_msg imu = { .type = RS_MSG_IMU }, mag = { .type = RS_MSG_MAG },
         range = { .type = RS_MSG_RANGE };
  double acc_sum[3] = { 0 }, gyr_sum[3] = { 0 };
  guint in_block = 0;
  guint64 steps = (guint64) (spec->seconds * 1e6 / period_us);
  for (guint64 i = 0; i < steps; i++)
    {
      uint32_t t_us = (uint32_t) (i * period_us);
      double t = t_us * 1e-6;
      rs_truth_sample tr;
      rs_est_sample es;
      if (spec->planar)
        {
          /* level, turning slowly about the vertical */
          memset (&tr, 0, sizeof tr);
          tr.t = t;
          rs_q_from_euler (tr.q, 0, 0, 0.6 * t);
          tr.w[2] = 0.6;
          tr.f[2] = -RS_G0;
        }
      else
        rs_motion_advance (&motion, t, &tr);
      rs_sensor_read (&sensors, &tr, &es);
      if (truth && i % 2 == 0)
        g_string_append_printf (truth, "%.4f,%.9f,%.9f,%.9f,%.9f\n", t, tr.q[0], tr.q[1], tr.q[2],
                                tr.q[3]);

      double c[3];
      to_chip (es.accel, c);
      for (int a = 0; a < 3; a++)
        acc_sum[a] += c[a] * acc_lsb;
      to_chip (es.gyro, c);
      for (int a = 0; a < 3; a++)
        gyr_sum[a] += clamp16 (c[a] * gyr_lsb);
      if (in_block == 0 && imu.u.imu.count == 0)
        {
          imu.u.imu.t_us = t_us;
          imu.u.imu.period_us = (uint16_t) period_us;
          imu.u.imu.n = (uint8_t) n;
          imu.u.imu.accel_fs = RS_ACCEL_FS_4G;
          imu.u.imu.gyro_fs = RS_GYRO_FS_500;
        }
      if (++in_block == n)
        {
          rs_imu_block *b = &imu.u.imu.block[imu.u.imu.count++];
          for (int a = 0; a < 3; a++)
            {
              b->acc[a] = clamp16 (acc_sum[a] / n);
              b->gyr_sum[a] = (int32_t) gyr_sum[a];
              acc_sum[a] = gyr_sum[a] = 0;
            }
          in_block = 0;
          if (imu.u.imu.count == k)
            {
              emit (&in, &sink, &imu, &seq);
              imu.u.imu.count = 0;
            }
        }

      /* magnetometer at about 15 Hz (every 13th step, 65 ms), 3 a frame */
      if (i % 13 == 0 && es.has_mag)
        {
          double b[3], m[3];
          memcpy (b, es.mag, sizeof b);
          for (int r = 0; r < 3; r++)
            m[r] = spec->hard_iron[r] + spec->soft_iron[r][0] * b[0] + spec->soft_iron[r][1] * b[1]
                   + spec->soft_iron[r][2] * b[2];
          to_chip (m, c);
          rs_mag *mm = &mag.u.mag;
          if (mm->count == 0)
            {
              mm->t_us = t_us;
              mm->period_ms = 65;
              mm->gain = 1;
              mm->rate = 4;
              mm->chip = RS_MAG_CHIP_HMC5883L;
            }
          for (int a = 0; a < 3; a++)
            mm->xyz[mm->count][a] = clamp16 (c[a] * mag_lsb);
          if (++mm->count == 3)
            {
              emit (&in, &sink, &mag, &seq);
              mm->count = 0;
            }
        }

      /* range every 100 ms, 2 a frame; every 25th a missed echo */
      if (i % 20 == 0)
        {
          rs_range *rr = &range.u.range;
          if (rr->count == 0)
            {
              rr->t_us = t_us;
              rr->period_ms = 100;
              rr->temp_cC = 2000;
              rr->flags = 0;
            }
          guint64 shot = i / 20;
          double d = spec->range_m + 0.4 * sin (0.5 * t);
          rr->echo_us[rr->count] = shot % 25 == 24
                                       ? RS_RANGE_NO_ECHO
                                       : (uint16_t) lround (2 * d / rs_sound_speed (20.0) * 1e6);
          if (++rr->count == 2)
            {
              emit (&in, &sink, &range, &seq);
              rr->count = 0;
            }
        }

      if (i % 200 == 0)
        {
          rs_msg st = { .type = RS_MSG_STATUS };
          st.u.status.uptime_ms = t_us / 1000;
          st.u.status.frames_sent = seq;
          st.u.status.fw_major = 0;
          st.u.status.fw_minor = 1;
          st.u.status.sensors
              = RS_SENSOR_MPU | RS_SENSOR_MAG | RS_SENSOR_MAG_BYPASS | RS_SENSOR_RANGE;
          st.u.status.mpu_whoami = 0x68;
          st.u.status.mag_id = 'H';
          st.u.status.accel_fs = RS_ACCEL_FS_4G;
          st.u.status.gyro_fs = RS_GYRO_FS_500;
          st.u.status.imu_period_us = (uint16_t) period_us;
          rs_rates_default (&st.u.status.rates);
          emit (&in, &sink, &st, &seq);
        }
    }
  if (truth)
    {
      gboolean ok = g_file_set_contents (spec->truth_csv, truth->str, (gssize) truth->len, error);
      g_string_free (truth, TRUE);
      if (!ok)
        {
          rs_recorder_finish (rec, NULL);
          return 0;
        }
    }
  rs_recorder_push_counters (rec, &in.dec.c, -1, NAN);
  if (!rs_recorder_finish (rec, error))
    return 0;
  return id;
}
