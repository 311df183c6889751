/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "rig_opts.h"

#include "sim_flight.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* "scenarios are static, yaw-sweep, ..." from the one list */
static const char *scenario_names_text(void) {
  static char text[160];
  size_t n = (size_t)snprintf(text, sizeof text, "scenarios are");
#define SCENARIO_NAME(e, name, what)                                                               \
  n += (size_t)snprintf(text + n, n < sizeof text ? sizeof text - n : 0, "%s %s", e ? "," : "",    \
                        name);
  SIM_SCENARIO_LIST(SCENARIO_NAME)
#undef SCENARIO_NAME
  return text;
}

void rig_opts_usage(FILE *f, const char *default_fw) {
  fprintf(
      f,
      "usage: rig-sim [OPTIONS]\n"
      "Runs the rig firmware in simavr with emulated MPU6050, HMC5883L (or QMC5883L),\n"
      "HC-SR04 and APC-220 radio link, driven by a truth motion in simulated time.\n"
      "\n"
      "run:\n"
      "  --firmware F         firmware ELF, or Intel hex (as the Arduino IDE builds it)\n"
      "                       (default %s)\n"
      "  --mcu NAME --freq HZ override the ELF's MCU and clock (atmega328p, 16000000,\n"
      "                       which a hex file, naming neither, runs at)\n"
      "  --bootloader F.hex   run this bootloader (arduino-core-avr's Optiboot,\n"
      "                       optiboot_atmega328.hex) from the boot section at every reset,\n"
      "                       as an Uno does; the application is --firmware's if given,\n"
      "                       else the flash is erased. The link is then the Uno's USB\n"
      "                       serial port (a plain wire, no radio), and opening it resets\n"
      "                       the board (the Uno's DTR auto-reset): avrdude -c arduino\n"
      "                       writes through it\n"
      "  --speed N            simulated seconds per wall second (default 1; 0: flat out)\n"
      "  --duration S         stop after S simulated seconds (default: until SIGINT)\n"
      "  --seed N             seeds every random draw (default 1)\n"
      "  --quiet              no summary on stderr\n"
      "  --outlive-parent     keep running when the program that started it ends (by\n"
      "                       default rig-sim stops with it, as a window's rig should)\n"
      "output:\n"
      "  --link PATH          ground-side pty, PATH a symlink to it (e.g. /tmp/rig0)\n"
      "  --capture F          also write every byte the ground radio outputs to F\n"
      "  --truth F.csv        the truth motion and sensor truths (--truth-rate HZ, default 100)\n"
      "  --stats F.json       link and part counters at the end\n"
      "  --uplink-file F --uplink-at S   send F's bytes from the ground side at time S\n"
      "motion:\n"
      "  --scenario NAME      the motion, one of:\n",
      default_fw);
#define SCENARIO_HELP(e, name, what) fprintf(f, "    %-10s %s\n", name, what);
  SIM_SCENARIO_LIST(SCENARIO_HELP)
#undef SCENARIO_HELP
  fputs("  --flight-alt M       flight: hovering M above the floor (default 1.5)\n"
        "  --airframe A.json    flight: fly that airframe (e.g. from rigscope-cli airframe)\n"
        "  --roll-deg --pitch-deg --heading-deg A   initial attitude (default level, north)\n"
        "  --settle S           still for S s before moving (default 2)\n"
        "  --yaw-rate-deg R     yaw-sweep mean rate, deg/s (default 30)\n"
        "  --turn-back-s S      tumble: along its path and back again every S s, easing to a\n"
        "                       stop at each end, so every orientation is passed both ways\n"
        "magnetic field:\n"
        "  --field-ut F --incl-deg I --decl-deg D   local field (default 48 uT, 64, 2)\n"
        "  --hard-iron X,Y,Z    uT, body axes (default 12,-7,4)\n"
        "  --soft-iron a,b,c,d,e,f,g,h,i   3x3 body-axes matrix, row by row\n"
        "  --no-distortion      identity soft iron, no hard iron\n"
        "  --mag-misalign-deg X,Y,Z   the magnetometer chip turned against the accelerometer\n"
        "                       by this rotation (degrees about the body axes; default 0)\n"
        "  --mag-noise-ut S     rms per axis (default 0.2)\n"
        "  --mag-wiring W       gy87 (HMC5883L behind the MPU6050 bypass, default), direct,\n"
        "                       qmc (QMC5883L clone at 0x0D), none (no magnetometer)\n"
        "MPU6050:\n"
        "  --mpu-whoami V       0x68 (default), 0x70 or 0x71 for the clones\n"
        "  --gyro-bias-dps X,Y,Z   chip axes (default 1.3,-0.8,0.45)\n"
        "  --accel-bias-mg X,Y,Z   chip axes (default 25,-18,35)\n"
        "  --gyro-noise-dps D   noise density deg/s/sqrt(Hz) (default 0.005)\n"
        "  --accel-noise-ug D   noise density ug/sqrt(Hz) (default 400)\n"
        "  --no-noise           no sensor noise at all\n"
        "  --temp C             air temperature (default 20); --die-temp-offset C (default 0)\n"
        "HC-SR04:\n"
        "  --no-range           disconnected: the echo never rises\n"
        "  --range-target T     floor (default) or wall; --range-m D distance (default 1.2)\n"
        "  --range-axis A       down (default) or forward; --range-beam-deg B (default 15)\n"
        "  --echo-delay-us U    trigger to echo (default 460); --no-target-ms M (default 38)\n"
        "faults:\n"
        "  --hang-twi-at S      the I2C bus hangs at time S\n"
        "  --hang-twi-for S     ... for S seconds (default: until the firmware clocks SCL 9\n"
        "                       times; 'inf': for good)\n"
        "  --hang-twi-mode M    hold (SDA held low: no TWI operation completes, default) or\n"
        "                       silent (every part stops answering: NACKs)\n"
        "  --flash-stuck ADDR   that flash byte cannot be programmed (a worn cell: it\n"
        "                       keeps reading 0xFF), for flashing tests\n"
        "radio (APC-220):\n"
        "  --no-radio           a plain wire instead of the radio model\n"
        "  --air-bps B          both modules' air rate (default 9600); --radio-buffer N\n"
        "                       (default 256)\n"
        "  --packet N           payload bytes per packet (default 64)\n"
        "  --packet-overhead N  preamble/sync/CRC bytes per packet (default 8)\n"
        "  --byte-loss P        probability a byte is lost (default 0)\n"
        "  --ber P              bit error rate (default 0)\n"
        "  --dropout-every S --dropout-len S [--dropout-first S]   periodic dropouts\n"
        "  --ground-radio F,AIR,POWER,UART,PARITY   the ground module's settings at start\n"
        "                       (default 434000,9600,9,auto,none; UART auto: the firmware's\n"
        "                       rate, and the host's baud is not checked)\n"
        "  --rig-radio F,AIR,POWER,UART,PARITY      the rig's module (same default). The two\n"
        "                       hear each other only on the same frequency and air rate\n"
        "  --radio-set FILE     the ground module's SET pin is low while FILE exists: its\n"
        "                       configuration mode (RD/WR answered on the pty at 9600\n"
        "                       8N1, nothing on the air); the settings written apply when\n"
        "                       FILE goes (a pty has no modem line to carry SET)\n"
        "USB adapter:\n"
        "  --unplug-every S --unplug-for S   unplug the pty periodically (simulated s);\n"
        "                       SIGUSR1 unplugs/plugs it too\n"
        "  --replug-link PATH   come back under PATH (alternating with --link)\n",
        f);
}

static int bad(const char *opt, const char *arg, const char *what) {
  fprintf(stderr, "rig-sim: --%s %s: %s (see rig-sim --help)\n", opt, arg, what);
  return 2;
}

static int num(const char *opt, const char *arg, double lo, double hi, double *out) {
  char *end;
  errno = 0;
  double v = strtod(arg, &end);
  if (end == arg || *end || errno || !(v >= lo && v <= hi)) {
    char what[96];
    snprintf(what, sizeof what, "expected a number from %g to %g", lo, hi);
    return bad(opt, arg, what);
  }
  *out = v;
  return 0;
}

static int list(const char *opt, const char *arg, int n, double *out) {
  const char *p = arg;
  for (int i = 0; i < n; i++) {
    char *end;
    errno = 0;
    out[i] = strtod(p, &end);
    if (end == p || errno || !isfinite(out[i]))
      goto fail;
    p = end;
    if (i < n - 1) {
      if (*p != ',')
        goto fail;
      p++;
    }
  }
  if (*p == 0)
    return 0;
fail:;
  char what[64];
  snprintf(what, sizeof what, "expected %d comma-separated numbers", n);
  return bad(opt, arg, what);
}

enum {
  O_FIRMWARE = 256,
  O_MCU,
  O_FREQ,
  O_SPEED,
  O_DURATION,
  O_SEED,
  O_QUIET,
  O_LINK,
  O_CAPTURE,
  O_TRUTH,
  O_TRUTH_RATE,
  O_STATS,
  O_UPLINK_FILE,
  O_UPLINK_AT,
  O_SCENARIO,
  O_ROLL,
  O_PITCH,
  O_HEADING,
  O_SETTLE,
  O_YAW_RATE,
  O_TURN_BACK,
  O_FIELD,
  O_INCL,
  O_DECL,
  O_HARD,
  O_SOFT,
  O_NODIST,
  O_MISALIGN,
  O_MAG_NOISE,
  O_MAG_WIRING,
  O_WHOAMI,
  O_GYRO_BIAS,
  O_ACCEL_BIAS,
  O_GYRO_NOISE,
  O_ACCEL_NOISE,
  O_NO_NOISE,
  O_TEMP,
  O_DIE_OFFSET,
  O_NO_RANGE,
  O_RANGE_TARGET,
  O_RANGE_M,
  O_RANGE_AXIS,
  O_RANGE_BEAM,
  O_ECHO_DELAY,
  O_NO_TARGET,
  O_HANG_AT,
  O_HANG_FOR,
  O_HANG_MODE,
  O_NO_RADIO,
  O_AIR_BPS,
  O_RADIO_BUF,
  O_PACKET,
  O_PACKET_OVH,
  O_BYTE_LOSS,
  O_BER,
  O_DROP_EVERY,
  O_DROP_LEN,
  O_DROP_FIRST,
  O_UNPLUG_EVERY,
  O_UNPLUG_FOR,
  O_REPLUG,
  O_HELP,
  O_FLIGHT_ALT,
  O_AIRFRAME,
  O_RADIO_SET,
  O_GROUND_RADIO,
  O_RIG_RADIO,
  O_BOOTLOADER,
  O_FLASH_STUCK,
  O_OUTLIVE,
};

static const struct option longopts[] = {
    {"firmware", 1, 0, O_FIRMWARE},
    {"mcu", 1, 0, O_MCU},
    {"freq", 1, 0, O_FREQ},
    {"speed", 1, 0, O_SPEED},
    {"duration", 1, 0, O_DURATION},
    {"seed", 1, 0, O_SEED},
    {"quiet", 0, 0, O_QUIET},
    {"outlive-parent", 0, 0, O_OUTLIVE},
    {"link", 1, 0, O_LINK},
    {"capture", 1, 0, O_CAPTURE},
    {"truth", 1, 0, O_TRUTH},
    {"truth-rate", 1, 0, O_TRUTH_RATE},
    {"stats", 1, 0, O_STATS},
    {"uplink-file", 1, 0, O_UPLINK_FILE},
    {"uplink-at", 1, 0, O_UPLINK_AT},
    {"scenario", 1, 0, O_SCENARIO},
    {"roll-deg", 1, 0, O_ROLL},
    {"pitch-deg", 1, 0, O_PITCH},
    {"heading-deg", 1, 0, O_HEADING},
    {"settle", 1, 0, O_SETTLE},
    {"yaw-rate-deg", 1, 0, O_YAW_RATE},
    {"turn-back-s", 1, 0, O_TURN_BACK},
    {"field-ut", 1, 0, O_FIELD},
    {"incl-deg", 1, 0, O_INCL},
    {"decl-deg", 1, 0, O_DECL},
    {"hard-iron", 1, 0, O_HARD},
    {"soft-iron", 1, 0, O_SOFT},
    {"no-distortion", 0, 0, O_NODIST},
    {"mag-noise-ut", 1, 0, O_MAG_NOISE},
    {"mag-misalign-deg", 1, 0, O_MISALIGN},
    {"mag-wiring", 1, 0, O_MAG_WIRING},
    {"mpu-whoami", 1, 0, O_WHOAMI},
    {"gyro-bias-dps", 1, 0, O_GYRO_BIAS},
    {"accel-bias-mg", 1, 0, O_ACCEL_BIAS},
    {"gyro-noise-dps", 1, 0, O_GYRO_NOISE},
    {"accel-noise-ug", 1, 0, O_ACCEL_NOISE},
    {"no-noise", 0, 0, O_NO_NOISE},
    {"temp", 1, 0, O_TEMP},
    {"die-temp-offset", 1, 0, O_DIE_OFFSET},
    {"no-range", 0, 0, O_NO_RANGE},
    {"range-target", 1, 0, O_RANGE_TARGET},
    {"range-m", 1, 0, O_RANGE_M},
    {"range-axis", 1, 0, O_RANGE_AXIS},
    {"range-beam-deg", 1, 0, O_RANGE_BEAM},
    {"echo-delay-us", 1, 0, O_ECHO_DELAY},
    {"no-target-ms", 1, 0, O_NO_TARGET},
    {"hang-twi-at", 1, 0, O_HANG_AT},
    {"hang-twi-for", 1, 0, O_HANG_FOR},
    {"hang-twi-mode", 1, 0, O_HANG_MODE},
    {"no-radio", 0, 0, O_NO_RADIO},
    {"air-bps", 1, 0, O_AIR_BPS},
    {"radio-buffer", 1, 0, O_RADIO_BUF},
    {"packet", 1, 0, O_PACKET},
    {"packet-overhead", 1, 0, O_PACKET_OVH},
    {"byte-loss", 1, 0, O_BYTE_LOSS},
    {"ber", 1, 0, O_BER},
    {"dropout-every", 1, 0, O_DROP_EVERY},
    {"dropout-len", 1, 0, O_DROP_LEN},
    {"dropout-first", 1, 0, O_DROP_FIRST},
    {"unplug-every", 1, 0, O_UNPLUG_EVERY},
    {"unplug-for", 1, 0, O_UNPLUG_FOR},
    {"replug-link", 1, 0, O_REPLUG},
    {"flight-alt", 1, 0, O_FLIGHT_ALT},
    {"airframe", 1, 0, O_AIRFRAME},
    {"radio-set", 1, 0, O_RADIO_SET},
    {"ground-radio", 1, 0, O_GROUND_RADIO},
    {"rig-radio", 1, 0, O_RIG_RADIO},
    {"bootloader", 1, 0, O_BOOTLOADER},
    {"flash-stuck", 1, 0, O_FLASH_STUCK},
    {"help", 0, 0, O_HELP},
    {0, 0, 0, 0},
};

/* The option groups, as the help lists them: each returns 0 when it took
 * option c (argument a), 2 when it refused it (and said why), NOT_MINE
 * when c is another group's. */
enum { NOT_MINE = -1 };

static int run_option(rig_opts *o, int c, const char *opt, const char *a, int *fw_given) {
  rig_board_cfg *b = &o->board;
  double v;
  switch (c) {
  case O_FIRMWARE:
    b->firmware = a;
    *fw_given = 1;
    return 0;
  case O_BOOTLOADER: b->bootloader = a; return 0;
  case O_MCU: b->mcu = a; return 0;
  case O_FREQ: {
    int r = num(opt, a, 1e5, 1e8, &v);
    if (!r)
      b->freq = (uint32_t)v;
    return r;
  }
  case O_SPEED: return num(opt, a, 0, 1e6, &o->speed);
  case O_DURATION: return num(opt, a, 0, 1e9, &o->duration);
  case O_SEED: {
    int r = num(opt, a, 0, 1e18, &v);
    if (!r)
      b->seed = (uint64_t)v;
    return r;
  }
  case O_QUIET: o->quiet = 1; return 0;
  case O_OUTLIVE: o->outlive_parent = 1; return 0;
  }
  return NOT_MINE;
}

static int output_option(rig_opts *o, int c, const char *opt, const char *a) {
  switch (c) {
  case O_LINK: o->link = a; return 0;
  case O_CAPTURE: o->capture = a; return 0;
  case O_TRUTH: o->truth = a; return 0;
  case O_TRUTH_RATE: return num(opt, a, 0.1, 10000, &o->truth_rate);
  case O_STATS: o->stats = a; return 0;
  case O_UPLINK_FILE: o->uplink_file = a; return 0;
  case O_UPLINK_AT: return num(opt, a, 0, 1e9, &o->uplink_at);
  }
  return NOT_MINE;
}

/* num() into *out, scaled by k (degrees to radians, units to SI). */
static int num_scaled(const char *opt, const char *a, double lo, double hi, double k, double *out) {
  double v;
  int r = num(opt, a, lo, hi, &v);
  if (!r)
    *out = v * k;
  return r;
}

static int motion_option(rig_opts *o, int c, const char *opt, const char *a) {
  sim_world_cfg *w = &o->board.world;
  switch (c) {
  case O_SCENARIO: {
    int s = sim_scenario_parse(a);
    if (s < 0)
      return bad(opt, a, scenario_names_text());
    w->scenario = (sim_scenario)s;
    return 0;
  }
  case O_ROLL: return num_scaled(opt, a, -180, 180, RS_DEG, &w->roll0);
  case O_PITCH: return num_scaled(opt, a, -89, 89, RS_DEG, &w->pitch0);
  case O_HEADING: return num_scaled(opt, a, -360, 360, RS_DEG, &w->yaw0);
  case O_SETTLE: return num(opt, a, 0, 1e6, &w->settle_s);
  case O_FLIGHT_ALT: return num(opt, a, 0.1, 1000, &w->flight_alt_m);
  case O_AIRFRAME: {
    char err[400];
    int r = 0;
    if (sim_flight_check_airframe(a, err, sizeof err) != 0) {
      fprintf(stderr, "rig-sim: --airframe: %s\n", err);
      r = 2;
    }
    w->airframe_path = a;
    return r;
  }
  case O_YAW_RATE: return num_scaled(opt, a, -720, 720, RS_DEG, &w->yaw_rate);
  case O_TURN_BACK: return num(opt, a, 1, 1e6, &w->turn_back_s);
  }
  return NOT_MINE;
}

static int field_option(rig_opts *o, int c, const char *opt, const char *a) {
  rig_board_cfg *b = &o->board;
  sim_world_cfg *w = &b->world;
  double v3[3], m9[9];
  int r;
  switch (c) {
  case O_FIELD: return num(opt, a, 0, 1000, &w->field_ut);
  case O_INCL: return num_scaled(opt, a, -90, 90, RS_DEG, &w->incl);
  case O_DECL: return num_scaled(opt, a, -180, 180, RS_DEG, &w->decl);
  case O_HARD:
    if (!(r = list(opt, a, 3, v3)))
      memcpy(w->hard_iron, v3, sizeof v3);
    return r;
  case O_SOFT:
    if (!(r = list(opt, a, 9, m9)))
      for (int i = 0; i < 9; i++)
        w->soft_iron[i / 3][i % 3] = m9[i];
    return r;
  case O_NODIST:
    memset(w->hard_iron, 0, sizeof w->hard_iron);
    memset(w->soft_iron, 0, sizeof w->soft_iron);
    for (int i = 0; i < 3; i++)
      w->soft_iron[i][i] = 1;
    return 0;
  case O_MISALIGN:
    if ((r = list(opt, a, 3, v3)))
      return r;
    for (int i = 0; i < 3; i++)
      w->mag_misalign[i] = v3[i] * RS_DEG;
    if (rs_v3_norm(w->mag_misalign) > 30 * RS_DEG) {
      fprintf(stderr, "rig-sim: --mag-misalign-deg is a small rotation (at most 30 deg)\n");
      return 2;
    }
    return 0;
  case O_MAG_NOISE: return num(opt, a, 0, 100, &b->mag.noise_ut);
  case O_MAG_WIRING:
    if (!strcmp(a, "gy87"))
      b->mag_wiring = RIG_MAG_GY87;
    else if (!strcmp(a, "direct"))
      b->mag_wiring = RIG_MAG_DIRECT;
    else if (!strcmp(a, "qmc"))
      b->mag_wiring = RIG_MAG_QMC;
    else if (!strcmp(a, "none"))
      b->mag_wiring = RIG_MAG_NONE;
    else
      return bad(opt, a, "wirings are gy87, direct, qmc, none");
    return 0;
  }
  return NOT_MINE;
}

static int mpu_option(rig_opts *o, int c, const char *opt, const char *a) {
  rig_board_cfg *b = &o->board;
  double v, v3[3];
  int r;
  switch (c) {
  case O_WHOAMI: {
    char *end;
    long x = strtol(a, &end, 0);
    if (*end || x < 0 || x > 255)
      return bad(opt, a, "expected a byte, e.g. 0x68");
    b->mpu.whoami = (uint8_t)x;
    return 0;
  }
  case O_GYRO_BIAS:
    if (!(r = list(opt, a, 3, v3)))
      for (int i = 0; i < 3; i++)
        b->mpu.gyro_bias[i] = v3[i] * RS_DEG;
    return r;
  case O_ACCEL_BIAS:
    if (!(r = list(opt, a, 3, v3)))
      for (int i = 0; i < 3; i++)
        b->mpu.accel_bias[i] = v3[i] * 1e-3 * SIM_G;
    return r;
  case O_GYRO_NOISE: return num_scaled(opt, a, 0, 10, RS_DEG, &b->mpu.gyro_nd);
  case O_ACCEL_NOISE:
    if (!(r = num(opt, a, 0, 1e5, &v)))
      b->mpu.accel_nd = v * 1e-6 * SIM_G; /* ug/sqrt(Hz) */
    return r;
  case O_NO_NOISE:
    b->mpu.gyro_nd = b->mpu.accel_nd = 0;
    b->mag.noise_ut = 0;
    return 0;
  case O_TEMP: return num(opt, a, -40, 85, &b->world.air_temp_c);
  case O_DIE_OFFSET: return num(opt, a, -50, 50, &b->mpu.die_temp_offset_c);
  }
  return NOT_MINE;
}

static int range_option(rig_opts *o, int c, const char *opt, const char *a) {
  rig_board_cfg *b = &o->board;
  sim_world_cfg *w = &b->world;
  switch (c) {
  case O_NO_RANGE: b->range_connected = 0; return 0;
  case O_RANGE_TARGET:
    if (!strcmp(a, "floor"))
      w->range_target = SIM_RANGE_FLOOR;
    else if (!strcmp(a, "wall"))
      w->range_target = SIM_RANGE_WALL;
    else
      return bad(opt, a, "targets are floor, wall");
    return 0;
  case O_RANGE_M: return num(opt, a, 0, 100, &w->range_dist_m);
  case O_RANGE_AXIS:
    if (!strcmp(a, "down"))
      w->range_axis = SIM_RANGE_AXIS_DOWN;
    else if (!strcmp(a, "forward"))
      w->range_axis = SIM_RANGE_AXIS_FORWARD;
    else
      return bad(opt, a, "axes are down, forward");
    return 0;
  case O_RANGE_BEAM: return num_scaled(opt, a, 0, 90, RS_DEG, &w->range_beam_half);
  case O_ECHO_DELAY: return num_scaled(opt, a, 0, 1e5, 1e-6, &b->echo_delay_s);
  case O_NO_TARGET: return num_scaled(opt, a, 1, 1000, 1e-3, &b->no_target_s);
  }
  return NOT_MINE;
}

static int fault_option(rig_opts *o, int c, const char *opt, const char *a) {
  rig_board_cfg *b = &o->board;
  switch (c) {
  case O_HANG_AT: return num(opt, a, 0, 1e9, &b->hang_at);
  case O_HANG_FOR:
    if (!strcmp(a, "inf")) {
      b->hang_for = INFINITY;
      return 0;
    }
    return num(opt, a, 0, 1e9, &b->hang_for);
  case O_HANG_MODE:
    if (!strcmp(a, "hold"))
      b->hang_mode = RIG_HANG_HOLD;
    else if (!strcmp(a, "silent"))
      b->hang_mode = RIG_HANG_SILENT;
    else
      return bad(opt, a, "modes are hold, silent");
    return 0;
  case O_FLASH_STUCK: {
    char *end;
    long x = strtol(a, &end, 0);
    if (*end || x < 0 || x > 0x3FFFF)
      return bad(opt, a, "expected a flash byte address, e.g. 0x0000");
    b->flash_stuck = x;
    return 0;
  }
  }
  return NOT_MINE;
}

/* num() into an int field. */
static int num_int(const char *opt, const char *a, double lo, double hi, int *out) {
  double v;
  int r = num(opt, a, lo, hi, &v);
  if (!r)
    *out = (int)v;
  return r;
}

static int radio_option(rig_opts *o, int c, const char *opt, const char *a) {
  rig_board_cfg *b = &o->board;
  int r;
  switch (c) {
  case O_NO_RADIO: b->radio.enabled = 0; return 0;
  case O_AIR_BPS:
    if (!(r = num(opt, a, 300, 1e6, &b->radio.air_bps)))
      b->modules.ground.s.air_bps = b->modules.rig.s.air_bps = (uint32_t)b->radio.air_bps;
    return r;
  case O_RADIO_SET: o->radio_set = a; return 0;
  case O_GROUND_RADIO:
  case O_RIG_RADIO: {
    char why[160];
    sim_apc220_module *m = c == O_RIG_RADIO ? &b->modules.rig : &b->modules.ground;
    if (sim_apc220_parse_spec(a, m, why, sizeof why))
      return bad(opt, a, why);
    return 0;
  }
  case O_RADIO_BUF: return num_int(opt, a, 1, SIM_RADIO_BUF_MAX, &b->radio.buf_cap);
  case O_PACKET: return num_int(opt, a, 1, SIM_RADIO_BUF_MAX, &b->radio.pkt_max);
  case O_PACKET_OVH: return num_int(opt, a, 0, 1000, &b->radio.pkt_overhead);
  case O_BYTE_LOSS: return num(opt, a, 0, 1, &b->radio.byte_loss);
  case O_BER: return num(opt, a, 0, 1, &b->radio.ber);
  case O_DROP_EVERY: return num(opt, a, 0.001, 1e9, &b->radio.dropout_every_s);
  case O_DROP_LEN: return num(opt, a, 0.001, 1e9, &b->radio.dropout_len_s);
  case O_DROP_FIRST: return num(opt, a, 0, 1e9, &b->radio.dropout_first_s);
  }
  return NOT_MINE;
}

static int usb_option(rig_opts *o, int c, const char *opt, const char *a) {
  switch (c) {
  case O_UNPLUG_EVERY: return num(opt, a, 0.01, 1e9, &o->unplug_every);
  case O_UNPLUG_FOR: return num(opt, a, 0.001, 1e9, &o->unplug_for);
  case O_REPLUG: o->replug_link = a; return 0;
  }
  return NOT_MINE;
}

/* Option c taken by its group: 0, 2 (refused), or NOT_MINE (unknown). */
static int one_option(rig_opts *o, int c, const char *opt, const char *a, int *fw_given) {
  int r = run_option(o, c, opt, a, fw_given);
  if (r == NOT_MINE)
    r = output_option(o, c, opt, a);
  if (r == NOT_MINE)
    r = motion_option(o, c, opt, a);
  if (r == NOT_MINE)
    r = field_option(o, c, opt, a);
  if (r == NOT_MINE)
    r = mpu_option(o, c, opt, a);
  if (r == NOT_MINE)
    r = range_option(o, c, opt, a);
  if (r == NOT_MINE)
    r = fault_option(o, c, opt, a);
  if (r == NOT_MINE)
    r = radio_option(o, c, opt, a);
  if (r == NOT_MINE)
    r = usb_option(o, c, opt, a);
  return r;
}

static const char *option_name(int c) {
  const char *optname = "?";
  for (const struct option *lo = longopts; lo->name; lo++)
    if (lo->val == c)
      optname = lo->name;
  return optname;
}

/* Options that go together, or exclude each other: 0, or 2 (said why). */
static int check_together(const rig_opts *o) {
  const rig_board_cfg *b = &o->board;
  if ((o->unplug_every > 0) != (o->unplug_for > 0)) {
    fprintf(stderr, "rig-sim: --unplug-every and --unplug-for go together\n");
    return 2;
  }
  if (o->unplug_for >= o->unplug_every && o->unplug_every > 0) {
    fprintf(stderr, "rig-sim: --unplug-for must be shorter than --unplug-every\n");
    return 2;
  }
  if (o->replug_link && !o->link) {
    fprintf(stderr, "rig-sim: --replug-link needs --link\n");
    return 2;
  }
  if ((o->uplink_file != NULL) != (o->uplink_at >= 0)) {
    fprintf(stderr, "rig-sim: --uplink-file and --uplink-at go together\n");
    return 2;
  }
  if ((b->radio.dropout_every_s > 0) != (b->radio.dropout_len_s > 0)) {
    fprintf(stderr, "rig-sim: --dropout-every and --dropout-len go together\n");
    return 2;
  }
  return 0;
}

int rig_opts_parse(rig_opts *o, int argc, char **argv, const char *default_fw) {
  memset(o, 0, sizeof *o);
  rig_board_cfg_default(&o->board);
  rig_board_cfg *b = &o->board;
  b->firmware = default_fw;
  o->speed = 1;
  o->truth_rate = 100;
  o->uplink_at = -1;
  int c, r = 0, fw_given = 0;
  opterr = 0;
  optind = 1;
  while (!r && (c = getopt_long(argc, argv, "", longopts, NULL)) != -1) {
    const char *name = (optind > 1 && optind <= argc) ? argv[optind - 1] : "?";
    if (c == O_HELP) {
      rig_opts_usage(stdout, default_fw);
      return 1;
    }
    if (c == ':') {
      fprintf(stderr, "rig-sim: %s needs a value (see rig-sim --help)\n", name);
      return 2;
    }
    r = one_option(o, c, option_name(c), optarg, &fw_given);
    if (r == NOT_MINE) {
      fprintf(stderr, "rig-sim: unknown option %s (see rig-sim --help)\n", name);
      return 2;
    }
  }
  if (r)
    return r;
  if (optind < argc) {
    fprintf(stderr, "rig-sim: unexpected argument %s (see rig-sim --help)\n", argv[optind]);
    return 2;
  }
  if ((r = check_together(o)))
    return r;
  if (b->bootloader) {
    /* the Uno's own USB serial port, not the radio: flashing needs the
     * radio off D0/D1; an application only when one is named */
    b->radio.enabled = 0;
    if (!fw_given)
      b->firmware = NULL;
  }
  const char *why = sim_radio_cfg_check(&b->radio);
  if (why) {
    fprintf(stderr, "rig-sim: %s\n", why);
    return 2;
  }
  return 0;
}
