/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The `flight` scenario: the multicopter model of gcs/model (rs_flight:
 * airframe, attitude controller, manoeuvre generator) flown in simulated
 * time. The parts ask for the truth at any instant, not always in order
 * (the MPU6050 catches up sample by sample, the magnetometer a little
 * behind it), so the model is stepped ahead at 1 kHz and the last few
 * seconds are kept; a query between two steps is interpolated.
 */
#ifndef SIM_FLIGHT_H
#define SIM_FLIGHT_H

typedef struct sim_flight sim_flight;

#include <stddef.h>

/* Hovering at altitude (m above the ground) and flying the model's
 * attitude-step manoeuvre, with the airframe file at airframe_path (NULL:
 * the lesson's quadcopter). NULL when out of memory, the file does not
 * load or the model refuses. */
sim_flight *sim_flight_new(double altitude, const char *airframe_path);
/* Check that the airframe file at path loads: 0, or -1 with a sentence in
 * err (for the option parser, before the board starts). */
int sim_flight_check_airframe(const char *path, char *err, size_t err_len);
void sim_flight_free(sim_flight *f);
/* The truth at time t (s): attitude, body rates, specific force (body,
 * m/s^2) and NED position (m; the ground is at z = 0). */
void sim_flight_truth(sim_flight *f, double t, double q[4], double rate[3], double f_body[3],
                      double p_ned[3]);

#endif
