/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the board writes for people and tests: the truth CSV and the
 * statistics (JSON for --stats, a few lines at the end of a run). */
#include "board.h"

#include <math.h>

static const char *wiring_name(rig_mag_wiring w) {
  switch (w) {
  case RIG_MAG_GY87: return "gy87";
  case RIG_MAG_DIRECT: return "direct";
  case RIG_MAG_QMC: return "qmc";
  case RIG_MAG_NONE: return "none";
  }
  return "?";
}

static void v3(FILE *f, const char *key, const double v[3], double scale) {
  fprintf(f, "# %s = %.9g,%.9g,%.9g\n", key, v[0] * scale, v[1] * scale, v[2] * scale);
}

void rig_board_truth_header(rig_board *b) {
  FILE *f = b->truth;
  const rig_board_cfg *c = &b->cfg;
  const sim_world_cfg *w = &c->world;
  double ned[3];
  sim_world_field_ned(w, ned);
  fprintf(f, "# rig-sim truth: scenario %s, seed %llu\n", sim_scenario_name(w->scenario),
          (unsigned long long)c->seed);
  fprintf(f,
          "# t_s: simulated time since power-on. q: attitude quaternion, Hamilton, scalar first,\n"
          "#   rotating body-frame vectors into NED. Body frame: x forward, y right, z down.\n"
          "# The MPU6050 and the magnetometer are mounted chip x forward, chip z up:\n"
          "#   body = (chip x, -chip y, -chip z); biases below are in chip axes.\n"
          "# p,q,r: body rates. f: specific force (accelerometer truth, no bias, no noise).\n"
          "# m: the earth's field in body axes. m_meas: what the magnetometer sees before\n"
          "#   noise: soft_iron * R(mag_misalign)^T m + hard_iron (body axes). range_m: along\n"
          "#   the sensor axis, empty when no echo can return.\n");
  fprintf(f, "# scenario = %s\n", sim_scenario_name(w->scenario));
  if (w->scenario == SIM_SCN_FLIGHT)
    fprintf(f,
            "# flight: gcs/model's multicopter (rs_flight), attitude-step manoeuvre,\n"
            "#   hovering %.6g m above the floor (range_m follows its height)\n"
            "# flight_alt_m = %.6g\n",
            w->flight_alt_m, w->flight_alt_m);
  fprintf(f, "# field_uT = %.6g\n# inclination_deg = %.6g\n# declination_deg = %.6g\n", w->field_ut,
          w->incl / RS_DEG, w->decl / RS_DEG);
  v3(f, "field_ned_uT", ned, 1);
  v3(f, "hard_iron_body_uT", w->hard_iron, 1);
  v3(f, "mag_misalign_deg", w->mag_misalign, 1 / RS_DEG);
  fprintf(f, "# soft_iron_body = %.9g,%.9g,%.9g;%.9g,%.9g,%.9g;%.9g,%.9g,%.9g\n",
          w->soft_iron[0][0], w->soft_iron[0][1], w->soft_iron[0][2], w->soft_iron[1][0],
          w->soft_iron[1][1], w->soft_iron[1][2], w->soft_iron[2][0], w->soft_iron[2][1],
          w->soft_iron[2][2]);
  fprintf(f, "# mpu_whoami = 0x%02x\n", c->mpu.whoami);
  v3(f, "gyro_bias_chip_rad_s", c->mpu.gyro_bias, 1);
  v3(f, "accel_bias_chip_m_s2", c->mpu.accel_bias, 1);
  fprintf(f, "# gyro_noise_density_rad_s_rtHz = %.9g\n# accel_noise_density_m_s2_rtHz = %.9g\n",
          c->mpu.gyro_nd, c->mpu.accel_nd);
  fprintf(f, "# mag_wiring = %s\n# mag_noise_uT = %.6g\n", wiring_name(c->mag_wiring),
          c->mag.noise_ut);
  fprintf(f,
          "# range_connected = %d\n# range_target = %s\n# range_axis = %s\n"
          "# range_distance_m = %.6g\n# range_beam_half_deg = %.6g\n",
          c->range_connected, w->range_target == SIM_RANGE_FLOOR ? "floor" : "wall",
          w->range_axis == SIM_RANGE_AXIS_DOWN ? "down" : "forward", w->range_dist_m,
          w->range_beam_half / RS_DEG);
  fprintf(f, "# air_temp_C = %.6g\n# die_temp_C = %.6g\n# sound_speed_m_s = %.6g\n", w->air_temp_c,
          w->air_temp_c + c->mpu.die_temp_offset_c, sim_hcsr04_sound_speed(w->air_temp_c));
  fprintf(f,
          "t_s,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg,p_rad_s,q_rad_s,r_rad_s,"
          "fx_m_s2,fy_m_s2,fz_m_s2,mx_uT,my_uT,mz_uT,mx_meas_uT,my_meas_uT,mz_meas_uT,range_m\n");
}

void rig_board_truth_row(rig_board *b, double t) {
  sim_truth tr;
  sim_world_truth(&b->cfg.world, t, &tr);
  double r, p, y;
  rs_q_to_euler(&r, &p, &y, tr.q);
  fprintf(b->truth,
          "%.6f,%.9f,%.9f,%.9f,%.9f,%.5f,%.5f,%.5f,%.8f,%.8f,%.8f,%.6f,%.6f,%.6f,"
          "%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,",
          t, tr.q[0], tr.q[1], tr.q[2], tr.q[3], r / RS_DEG, p / RS_DEG, y / RS_DEG, tr.rate[0],
          tr.rate[1], tr.rate[2], tr.f_body[0], tr.f_body[1], tr.f_body[2], tr.mag_body[0],
          tr.mag_body[1], tr.mag_body[2], tr.mag_meas[0], tr.mag_meas[1], tr.mag_meas[2]);
  if (tr.range_m < 0)
    fputs("\n", b->truth); /* no echo: an empty field */
  else
    fprintf(b->truth, "%.5f\n", tr.range_m);
  b->truth_rows++;
}

static void dir_stats(FILE *f, const char *name, const sim_radio_stats *s, int last) {
  fprintf(f, "    \"%s\": {\n", name);
  fprintf(f,
          "      \"uart_in_bytes\": %llu,\n      \"overflow_bytes\": %llu,\n"
          "      \"packets\": %llu,\n      \"air_bytes\": %llu,\n"
          "      \"lost_bytes\": %llu,\n      \"dropout_bytes\": %llu,\n"
          "      \"dropout_packets\": %llu,\n      \"corrupted_bytes\": %llu,\n"
          "      \"flipped_bits\": %llu,\n      \"delivered_bytes\": %llu,\n"
          "      \"unheard_bytes\": %llu,\n      \"unheard_packets\": %llu,\n"
          "      \"peak_fill_bytes\": %.0f,\n",
          (unsigned long long)s->uart_in, (unsigned long long)s->overflow,
          (unsigned long long)s->packets, (unsigned long long)s->air_bytes,
          (unsigned long long)s->lost, (unsigned long long)s->dropout_bytes,
          (unsigned long long)s->dropout_packets, (unsigned long long)s->corrupted,
          (unsigned long long)s->flipped_bits, (unsigned long long)s->delivered,
          (unsigned long long)s->unheard_bytes, (unsigned long long)s->unheard_packets,
          s->peak_fill);
  fprintf(f,
          "      \"frames_in\": %llu,\n      \"frames_intact\": %llu,\n"
          "      \"frames_damaged\": %llu,\n      \"frames_span\": %llu,\n"
          "      \"first_seq\": %u,\n      \"last_seq\": %u,\n",
          (unsigned long long)s->frames_in, (unsigned long long)s->frames_intact,
          (unsigned long long)s->frames_damaged, (unsigned long long)s->frames_span,
          (unsigned)s->first_seq, (unsigned)s->last_seq);
  const char *keys[2] = {"frames_in_by_type", "frames_intact_by_type"};
  for (int k = 0; k < 2; k++) {
    const uint64_t *v = k == 0 ? s->per_type_in : s->per_type_intact;
    fprintf(f, "      \"%s\": [", keys[k]);
    for (int i = 0; i < RS_MSG_TYPE_COUNT; i++)
      fprintf(f, "%s%llu", i ? ", " : "", (unsigned long long)v[i]);
    fprintf(f, "]%s\n", k == 0 ? "," : "");
  }
  fprintf(f, "    }%s\n", last ? "" : ",");
}

void rig_board_write_stats(const rig_board *b, FILE *f) {
  const rig_board_cfg *c = &b->cfg;
  fprintf(f, "{\n  \"sim_time_s\": %.6f,\n  \"cycles\": %llu,\n  \"seed\": %llu,\n",
          rig_board_time(b), (unsigned long long)(rig_board_time(b) * b->freq + 0.5),
          (unsigned long long)c->seed);
  fprintf(f,
          "  \"radio\": {\n    \"enabled\": %d,\n    \"air_bps\": %.0f,\n"
          "    \"capacity_bytes_per_s\": %.1f,\n",
          c->radio.enabled, c->radio.air_bps, sim_radio_capacity(&c->radio));
  dir_stats(f, "down", &b->radio.d[SIM_RADIO_DOWN].st, 0);
  dir_stats(f, "up", &b->radio.d[SIM_RADIO_UP].st, 1);
  fprintf(f, "  },\n");
  char g[64], r[64];
  sim_apc220_spec(&b->modules.ground, g, sizeof g);
  sim_apc220_spec(&b->modules.rig, r, sizeof r);
  fprintf(f,
          "  \"apc220\": {\"ground\": \"%s\", \"rig\": \"%s\", \"config_entries\": %u, "
          "\"reads\": %u, \"writes\": %u, \"bad_lines\": %u, \"link_problem\": \"%s\"},\n",
          g, r, b->modules.entries, b->modules.reads, b->modules.writes, b->modules.bad_lines,
          b->link_problem);
  fprintf(f, "  \"rig_rx_dropped_bytes\": %u,\n", b->rig_rx_dropped);
  fprintf(f,
          "  \"twi\": {\"starts\": %u, \"nacks\": %u, \"twint_fixes\": %u, \"twsr_fixes\": %u, "
          "\"hang_suppressed\": %u, \"hung\": %d, \"hang_released\": %d, \"scl_clocks\": %u},\n",
          b->bus.starts, b->bus.nacks, b->twint_fixes, b->twsr_fixes, b->hang_suppressed, b->hung,
          b->hang_done, b->scl_edges);
  fprintf(f, "  \"timer1\": {\"tifr_fixes\": %u},\n", b->tifr_fixes);
  fprintf(f, "  \"mpu6050\": {\"samples\": %u},\n", b->mpu.samples_latched);
  fprintf(f, "  \"hmc5883l\": {\"measurements\": %u, \"latched\": %u, \"overflows\": %u},\n",
          b->hmc.measurements, b->hmc.latched, b->hmc.overflows);
  fprintf(f, "  \"qmc5883l\": {\"measurements\": %u},\n", b->qmc.measurements);
  fprintf(
      f,
      "  \"hcsr04\": {\"triggers\": %u, \"ignored\": %u, \"short_pulses\": %u, \"no_echo\": %u},\n",
      b->sonar.triggers, b->sonar.ignored, b->sonar.short_pulses, b->sonar.no_echo);
  fprintf(f, "  \"led_toggles\": %u,\n  \"truth_rows\": %llu\n}\n", b->led_toggles,
          (unsigned long long)b->truth_rows);
}

void rig_board_summary(const rig_board *b, FILE *f) {
  const sim_radio_stats *d = &b->radio.d[SIM_RADIO_DOWN].st, *u = &b->radio.d[SIM_RADIO_UP].st;
  double t = rig_board_time(b);
  fprintf(f, "rig-sim: %.3f s simulated\n", t);
  fprintf(f,
          "rig-sim: downlink %llu bytes in, %llu frames (%llu intact, %llu damaged); "
          "dropped %llu overflow, %llu lost, %llu in dropouts; %llu corrupted\n",
          (unsigned long long)d->uart_in, (unsigned long long)d->frames_in,
          (unsigned long long)d->frames_intact, (unsigned long long)d->frames_damaged,
          (unsigned long long)d->overflow, (unsigned long long)d->lost,
          (unsigned long long)d->dropout_bytes, (unsigned long long)d->corrupted);
  fprintf(f, "rig-sim: uplink %llu bytes in, %llu frames (%llu intact)\n",
          (unsigned long long)u->uart_in, (unsigned long long)u->frames_in,
          (unsigned long long)u->frames_intact);
  if (t > 0) {
    static const char *names[RS_MSG_TYPE_COUNT] = {"none",   "IMU",  "MAG", "RANGE",
                                                   "STATUS", "TEXT", "CMD", "ACK"};
    fprintf(f, "rig-sim: frames/s delivered intact:");
    for (int i = 1; i < RS_MSG_TYPE_COUNT; i++)
      if (d->per_type_in[i])
        fprintf(f, " %s %.2f", names[i], d->per_type_intact[i] / t);
    fprintf(f, "\n");
  }
}
