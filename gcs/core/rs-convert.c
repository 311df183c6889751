/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Raw counts to SI units, axis mapping, the rig clock. Pure functions. */
#include "rs-convert.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_angle.h"

double rs_accel_lsb_per_g(unsigned accel_fs) {
  static const double lsb[4] = {16384.0, 8192.0, 4096.0, 2048.0};
  return accel_fs < 4 ? lsb[accel_fs] : 0.0;
}

double rs_gyro_lsb_per_dps(unsigned gyro_fs) {
  static const double lsb[4] = {131.0, 65.5, 32.8, 16.4};
  return gyro_fs < 4 ? lsb[gyro_fs] : 0.0;
}

double rs_mag_lsb_per_gauss(unsigned chip, unsigned gain) {
  static const double hmc[8] = {1370, 1090, 820, 660, 440, 390, 330, 230};
  static const double qmc[2] = {12000, 3000};
  if (chip == RS_MAG_CHIP_HMC5883L)
    return gain < 8 ? hmc[gain] : 0.0;
  if (chip == RS_MAG_CHIP_QMC5883L)
    return gain < 2 ? qmc[gain] : 0.0;
  return 0.0;
}

double rs_sound_speed(double temp_c) { return 331.3 + 0.606 * temp_c; }

/* ---- elements ---- */

void rs_convert_imu(const rs_imu_raw *raw, const rs_axes *axes, rs_imu_sample *out) {
  memset(out, 0, sizeof *out);
  double alsb = rs_accel_lsb_per_g(raw->accel_fs);
  double glsb = rs_gyro_lsb_per_dps(raw->gyro_fs);
  double period = raw->period_us * 1e-6;
  double n = raw->n;
  double f[3], w[3], th[3];
  for (int i = 0; i < 3; i++) {
    f[i] = alsb > 0 ? raw->acc[i] / alsb * RS_G0 : NAN;
    w[i] = glsb > 0 && n > 0 ? raw->gyr_sum[i] / n / glsb * RS_DEG : NAN;
    th[i] = glsb > 0 ? raw->gyr_sum[i] * period / glsb * RS_DEG : NAN;
    out->acc_raw[i] = raw->acc[i];
    out->gyr_sum_raw[i] = raw->gyr_sum[i];
  }
  rs_axes_apply(axes, f, out->f);
  rs_axes_apply(axes, w, out->w);
  rs_axes_apply(axes, th, out->dtheta);
  for (int i = 0; i < 3; i++) {
    /* a negated zero prints as "-0": make it plain zero */
    out->f[i] += 0.0;
    out->w[i] += 0.0;
    out->dtheta[i] += 0.0;
  }
  out->period = period;
  out->dt = n * period;
  out->n = raw->n;
  out->held = raw->held;
  out->accel_fs = raw->accel_fs;
  out->gyro_fs = raw->gyro_fs;
  out->dlpf = raw->dlpf;
}

void rs_convert_mag(const rs_mag_raw *raw, const rs_axes *axes, rs_mag_sample *out) {
  memset(out, 0, sizeof *out);
  double lsb = rs_mag_lsb_per_gauss(raw->chip, raw->gain);
  double b[3];
  int over = 0;
  for (int i = 0; i < 3; i++) {
    out->raw[i] = raw->xyz[i];
    b[i] = lsb > 0 ? raw->xyz[i] / lsb * 100.0 : NAN;
    if (raw->chip == RS_MAG_CHIP_HMC5883L && raw->xyz[i] == RS_MAG_OVERFLOW)
      over = 1;
  }
  /* the QMC5883L has no overflow value per axis: trust the frame's flag */
  if (raw->chip == RS_MAG_CHIP_QMC5883L && raw->frame_overflow)
    over = 1;
  rs_axes_apply(axes, b, out->b);
  for (int i = 0; i < 3; i++)
    out->b[i] += 0.0;
  out->overflow = (uint8_t)over;
  out->period = raw->period_ms * 1e-3;
  out->chip = raw->chip;
  out->gain = raw->gain;
  out->rate = raw->rate;
}

void rs_convert_range(const rs_range_raw *raw, rs_range_sample *out) {
  memset(out, 0, sizeof *out);
  out->temp_c = raw->temp_cC / 100.0;
  out->sound_speed = rs_sound_speed(out->temp_c);
  out->period = raw->period_ms * 1e-3;
  out->echo_raw_us = raw->echo_us;
  out->temp_measured = (raw->flags & RS_RANGE_FLAG_TEMP_MEASURED) != 0;
  if (raw->echo_us == RS_RANGE_NO_ECHO || raw->echo_us == RS_RANGE_NO_SENSOR) {
    out->no_echo = raw->echo_us == RS_RANGE_NO_ECHO;
    out->no_sensor = raw->echo_us == RS_RANGE_NO_SENSOR;
    out->distance = NAN;
    out->echo = 0.0;
  } else {
    out->echo = raw->echo_us * 1e-6;
    out->distance = out->sound_speed * out->echo / 2.0;
  }
}

/* ---- messages ---- */

size_t rs_msg_sample_count(const rs_msg *m) {
  switch (m->type) {
  case RS_MSG_IMU: return m->u.imu.count <= RS_IMU_BLOCKS_MAX ? m->u.imu.count : 0;
  case RS_MSG_MAG: return m->u.mag.count <= RS_MAG_SAMPLES_MAX ? m->u.mag.count : 0;
  case RS_MSG_RANGE: return m->u.range.count <= RS_RANGE_SAMPLES_MAX ? m->u.range.count : 0;
  case RS_MSG_STATUS:
  case RS_MSG_TEXT: return 1;
  default: return 0;
  }
}

int64_t rs_msg_element_offset_us(const rs_msg *m, size_t i) {
  switch (m->type) {
  case RS_MSG_IMU: return (int64_t)i * m->u.imu.n * m->u.imu.period_us;
  case RS_MSG_MAG: return (int64_t)i * m->u.mag.period_ms * 1000;
  case RS_MSG_RANGE: return (int64_t)i * m->u.range.period_ms * 1000;
  default: return 0;
  }
}

void rs_msg_imu_raw(const rs_msg *m, size_t i, rs_imu_raw *out) {
  const rs_imu *x = &m->u.imu;
  memset(out, 0, sizeof *out);
  for (int a = 0; a < 3; a++) {
    out->acc[a] = x->block[i].acc[a];
    out->gyr_sum[a] = x->block[i].gyr_sum[a];
  }
  out->period_us = x->period_us;
  out->n = x->n;
  out->accel_fs = x->accel_fs;
  out->gyro_fs = x->gyro_fs;
  out->dlpf = x->dlpf;
  out->held = x->held;
}

void rs_msg_mag_raw(const rs_msg *m, size_t i, rs_mag_raw *out) {
  const rs_mag *x = &m->u.mag;
  memset(out, 0, sizeof *out);
  for (int a = 0; a < 3; a++)
    out->xyz[a] = x->xyz[i][a];
  out->period_ms = x->period_ms;
  out->gain = x->gain;
  out->rate = x->rate;
  out->chip = x->chip;
  out->frame_overflow = x->overflow;
}

void rs_msg_range_raw(const rs_msg *m, size_t i, rs_range_raw *out) {
  const rs_range *x = &m->u.range;
  memset(out, 0, sizeof *out);
  out->echo_us = x->echo_us[i];
  out->period_ms = x->period_ms;
  out->temp_cC = x->temp_cC;
  out->flags = x->flags;
}

size_t rs_convert_msg(const rs_msg *m, double t0, double host_t, const rs_axes *axes,
                      rs_sample *out, size_t cap) {
  size_t n = rs_msg_sample_count(m);
  if (n > cap)
    n = cap;
  for (size_t i = 0; i < n; i++) {
    rs_sample *s = &out[i];
    memset(s, 0, sizeof *s);
    s->seq = m->seq;
    s->restart = m->restart;
    s->t = t0 + rs_msg_element_offset_us(m, i) * 1e-6;
    s->host_t = host_t;
    switch (m->type) {
    case RS_MSG_IMU: {
      rs_imu_raw r;
      rs_msg_imu_raw(m, i, &r);
      s->kind = RS_SAMPLE_IMU;
      rs_convert_imu(&r, axes, &s->u.imu);
      break;
    }
    case RS_MSG_MAG: {
      rs_mag_raw r;
      rs_msg_mag_raw(m, i, &r);
      s->kind = RS_SAMPLE_MAG;
      rs_convert_mag(&r, axes, &s->u.mag);
      break;
    }
    case RS_MSG_RANGE: {
      rs_range_raw r;
      rs_msg_range_raw(m, i, &r);
      s->kind = RS_SAMPLE_RANGE;
      rs_convert_range(&r, &s->u.range);
      break;
    }
    case RS_MSG_STATUS:
      s->kind = RS_SAMPLE_STATUS;
      s->u.status = m->u.status;
      break;
    case RS_MSG_TEXT: {
      size_t len = m->u.text.len <= RS_TEXT_MAX ? m->u.text.len : RS_TEXT_MAX;
      s->kind = RS_SAMPLE_TEXT;
      s->u.text.level = m->u.text.level;
      memcpy(s->u.text.text, m->u.text.text, len);
      s->u.text.text[len] = '\0';
      break;
    }
    default: break;
    }
  }
  return n;
}

/* ---- clock ---- */

void rs_clock_init(rs_clock *c) { memset(c, 0, sizeof *c); }

int64_t rs_clock_map(rs_clock *c, uint32_t raw_us, int64_t host_us, int restart) {
  if (!c->have || restart) {
    c->have = 1;
    c->last_raw = raw_us;
    c->last_us = host_us;
    return host_us;
  }
  /* signed distance on the 32-bit circle: within ±35 min of the newest */
  int32_t d = (int32_t)(raw_us - c->last_raw);
  int64_t t = c->last_us + d;
  if (d > 0) {
    c->last_raw = raw_us;
    c->last_us = t;
  }
  return t;
}

int64_t rs_clock_now(const rs_clock *c, int64_t host_us) { return c->have ? c->last_us : host_us; }
