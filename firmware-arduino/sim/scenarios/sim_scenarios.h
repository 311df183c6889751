/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The emulated rig's motion scenarios, listed once: rig-sim takes its
 * enum, names and --help lines from here, and rigscope checks --scenario
 * against it before it starts rig-sim. A header alone, plain C, in a
 * folder of its own so that the GUI sees nothing else of the board.
 *
 * X(enum value, name on the command line, what the rig does)
 */
#ifndef SIM_SCENARIOS_H
#define SIM_SCENARIOS_H

#define SIM_SCENARIO_LIST(X)                                                                       \
  X(SIM_SCN_STATIC, "static", "still (the default), at --roll-deg --pitch-deg --heading-deg")      \
  X(SIM_SCN_YAW_SWEEP, "yaw-sweep", "turning about the vertical at --yaw-rate-deg")                \
  X(SIM_SCN_TUMBLE, "tumble", "turned by hand through every orientation")                          \
  X(SIM_SCN_FLIGHT, "flight", "gcs/model's multicopter hovering, flying attitude steps")           \
  X(SIM_SCN_CARRY, "carry", "walked back and forth along its heading, 0.4 m each way every 2.5 s")

#endif
