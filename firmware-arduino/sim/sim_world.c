/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim_world.h"

#include <math.h>

#include "sim_flight.h"
#include <string.h>

#define SCENARIO_NAME(e, name, what) [e] = name,
static const char *const scenario_names[] = {SIM_SCENARIO_LIST(SCENARIO_NAME)};
#undef SCENARIO_NAME

const char *sim_scenario_name(sim_scenario s) {
  if ((unsigned)s < sizeof scenario_names / sizeof scenario_names[0])
    return scenario_names[s];
  return "?";
}

int sim_scenario_parse(const char *name) {
  for (unsigned i = 0; i < sizeof scenario_names / sizeof scenario_names[0]; i++)
    if (!strcmp(name, scenario_names[i]))
      return (int)i;
  return -1;
}

void sim_world_cfg_default(sim_world_cfg *c) {
  memset(c, 0, sizeof *c);
  c->scenario = SIM_SCN_STATIC;
  c->settle_s = 2.0;
  c->yaw_rate = 30 * RS_DEG;
  /* a mid-latitude European field */
  c->field_ut = 48.0;
  c->incl = 64 * RS_DEG;
  c->decl = 2 * RS_DEG;
  /* a rig with some steel and a battery near the magnetometer */
  rs_v3_set(c->hard_iron, 12.0, -7.0, 4.0);
  double s[3][3] = {{1.04, 0.02, -0.01}, {0.02, 0.97, 0.015}, {-0.01, 0.015, 1.0}};
  memcpy(c->soft_iron, s, sizeof s);
  c->flight_alt_m = 1.5;
  c->range_target = SIM_RANGE_FLOOR;
  c->range_axis = SIM_RANGE_AXIS_DOWN;
  c->range_dist_m = 1.2;
  c->range_beam_half = 15 * RS_DEG;
  c->air_temp_c = 20.0;
}

void sim_body_to_chip(const double body[3], double chip[3]) {
  rs_v3_set(chip, body[0], -body[1], -body[2]);
}

void sim_world_field_ned(const sim_world_cfg *c, double out[3]) {
  rs_v3_set(out, c->field_ut * cos(c->incl) * cos(c->decl),
            c->field_ut * cos(c->incl) * sin(c->decl), c->field_ut * sin(c->incl));
}

/*
 * A smooth start: time warp G(u) whose rate G'(u) rises from 0 to 1 over
 * ramp seconds (smoothstep) after the settle time; u = t - settle.
 */
#define RAMP_S 2.0
static void warp(double u, double *g, double *gd) {
  if (u <= 0) {
    *g = 0;
    *gd = 0;
  } else if (u < RAMP_S) {
    double v = u / RAMP_S;
    *g = RAMP_S * (v * v * v - v * v * v * v / 2);
    *gd = v * v * (3 - 2 * v);
  } else {
    *g = RAMP_S / 2 + (u - RAMP_S);
    *gd = 1;
  }
}

/* Body rates from Z-Y-X Euler angles and their derivatives. */
static void euler_rates(double phi, double theta, double dphi, double dtheta, double dpsi,
                        double rate[3]) {
  rate[0] = dphi - dpsi * sin(theta);
  rate[1] = dtheta * cos(phi) + dpsi * cos(theta) * sin(phi);
  rate[2] = -dtheta * sin(phi) + dpsi * cos(theta) * cos(phi);
}

static void motion(const sim_world_cfg *c, double t, double q[4], double rate[3]) {
  double u = t - c->settle_s, g, gd;
  double phi = c->roll0, theta = c->pitch0, psi = c->yaw0;
  double dphi = 0, dtheta = 0, dpsi = 0;
  switch (c->scenario) {
  case SIM_SCN_YAW_SWEEP: {
    /* slow full turns about the vertical, the rate varying by +-30 %
     * over 20 s so a delta-angle sum depends on getting time right */
    const double om = 2 * RS_PI / 20.0, a = 0.3;
    warp(u, &g, &gd);
    double w = u > RAMP_S ? u - RAMP_S : 0;
    psi += c->yaw_rate * (g + a / om * (1 - cos(om * w)));
    dpsi = c->yaw_rate * (gd + (u > RAMP_S ? a * sin(om * w) : 0));
    break;
  }
  case SIM_SCN_TUMBLE: {
    /* full rolls, pitch swinging +-75 deg and full yaw turns at
     * incommensurate rates: the body axes pass through every direction */
    const double wr = 25 * RS_DEG, wy = 11 * RS_DEG;
    const double amp = 75 * RS_DEG, wp = 2 * RS_PI / 37.0;
    warp(u, &g, &gd);
    if (c->turn_back_s > 0) {
      /* back and forth along the same path, easing to a stop at each end:
       * every orientation is passed turning both ways */
      double S = c->turn_back_s;
      gd *= RS_PI / 2 * sin(RS_PI * g / S);
      g = S / 2 * (1 - cos(RS_PI * g / S));
    }
    phi += wr * g;
    dphi = wr * gd;
    psi += wy * g;
    dpsi = wy * gd;
    theta += amp * sin(wp * g);
    dtheta = amp * wp * cos(wp * g) * gd;
    break;
  }
  case SIM_SCN_CARRY: {
    /* carried by hand: the attitude swaying a little (1.5 deg, 0.3 Hz)
     * while the rig is walked back and forth (carry_accel below) */
    const double sway = 1.5 * RS_DEG, ws = 2 * RS_PI * 0.3;
    double on = u > 0 ? 1 : 0;
    phi += on * sway * sin(ws * u);
    dphi = on * sway * ws * cos(ws * u);
    theta += on * sway * sin(ws * u * 1.3 + 1);
    dtheta = on * sway * ws * 1.3 * cos(ws * u * 1.3 + 1);
    break;
  }
  case SIM_SCN_STATIC:
  case SIM_SCN_FLIGHT: break;
  }
  rs_q_from_euler(q, phi, theta, psi);
  rs_q_normalize(q);
  rs_q_make_positive(q);
  euler_rates(phi, theta, dphi, dtheta, dpsi, rate);
}

/* carry: the rig walked back and forth along its heading, 0.4 m either
 * way every 2.5 s, bobbing 2 cm at each of two steps a second; the
 * acceleration in NED, m/s^2 */
static void carry_accel(const sim_world_cfg *c, double t, double a[3]) {
  double u = t - c->settle_s;
  a[0] = a[1] = a[2] = 0;
  if (u <= 0)
    return;
  const double amp = 0.4, w = 2 * RS_PI / 2.5, bob = 0.02, wb = 2 * RS_PI * 2;
  /* eased in over the first second so the start is smooth */
  double e = u < 1 ? u : 1;
  double along = -amp * w * w * sin(w * u) * e;
  a[0] = along * cos(c->yaw0);
  a[1] = along * sin(c->yaw0);
  a[2] = -bob * wb * wb * sin(wb * u) * e;
}

static double range_along(const sim_world_cfg *c, const double q[4], double dist) {
  double axis[3], u[3];
  if (c->range_axis == SIM_RANGE_AXIS_DOWN)
    rs_v3_set(axis, 0, 0, 1);
  else
    rs_v3_set(axis, 1, 0, 0);
  rs_q_rotate(u, q, axis);
  /* cosine of the incidence on the target plane */
  double ci = c->range_target == SIM_RANGE_FLOOR ? u[2] : u[0];
  if (ci <= 0 || acos(ci > 1 ? 1 : ci) > c->range_beam_half)
    return -1; /* the echo is reflected away from the sensor */
  return dist / ci;
}

void sim_world_truth(const sim_world_cfg *c, double t, sim_truth *out) {
  out->t = t;
  double dist = c->range_dist_m;
  if (c->scenario == SIM_SCN_FLIGHT && c->flight) {
    double p[3];
    sim_flight_truth(c->flight, t, out->q, out->rate, out->f_body, p);
    if (c->range_target == SIM_RANGE_FLOOR)
      dist = -p[2]; /* height above the floor at NED z = 0 */
  } else {
    motion(c, t, out->q, out->rate);
    /* the rig turns about its own centre: no linear acceleration, so the
     * specific force is minus gravity */
    double g_ned[3] = {0, 0, -SIM_G};
    if (c->scenario == SIM_SCN_CARRY) {
      /* carried: the specific force is the acceleration minus gravity */
      double a[3];
      carry_accel(c, t, a);
      for (int i = 0; i < 3; i++)
        g_ned[i] += a[i];
    }
    rs_q_rotate_inv(out->f_body, out->q, g_ned);
  }
  double b_ned[3];
  sim_world_field_ned(c, b_ned);
  rs_q_rotate_inv(out->mag_body, out->q, b_ned);
  double in_chip[3];
  if (rs_v3_norm(c->mag_misalign) > 0) {
    double turn[4];
    rs_q_from_rotvec(turn, c->mag_misalign);
    rs_q_rotate_inv(in_chip, turn, out->mag_body);
  } else {
    memcpy(in_chip, out->mag_body, sizeof in_chip);
  }
  rs_m3_mul_v(out->mag_meas, c->soft_iron, in_chip);
  for (int i = 0; i < 3; i++)
    out->mag_meas[i] += c->hard_iron[i];
  out->range_m = dist > 0 ? range_along(c, out->q, dist) : -1;
}
