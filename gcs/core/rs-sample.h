/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Decoded samples: what every sample source (live link, replay, the store's
 * range reads) delivers. Plain C, no GLib, so the model and calibration
 * libraries and their tests can use the same structs.
 *
 * Units are SI and vectors are in the body frame (x forward, y right,
 * z down) after the session's axis mapping (default chip (x, -y, -z): the
 * sensors are mounted chip x forward, chip z up).
 *
 * Times: t is rig time in seconds, unwrapped from the protocol's 32-bit µs
 * counter and relative to the start of the session (a live link's session
 * starts when it connects; a recorded session's when recording started).
 * host_t is the host's receive time on the same base (seconds since the
 * session start on the host clock). At the first frame both agree; they
 * drift apart by the link latency, clock drift, and by the emulator's
 * --speed when it runs faster than real time. For an imported capture
 * (no host clock) host_t equals t.
 */
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "rs_proto.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  RS_SAMPLE_IMU = 0,
  RS_SAMPLE_MAG = 1,
  RS_SAMPLE_RANGE = 2,
  RS_SAMPLE_STATUS = 3,
  RS_SAMPLE_TEXT = 4,
  RS_SAMPLE_EVENT = 5,
  RS_SAMPLE_KIND_COUNT = 6
} rs_sample_kind;

/* Masks of kinds for the range reads: RS_KIND(RS_SAMPLE_IMU) | ... */
#define RS_KIND(k) (1u << (k))
#define RS_KINDS_ALL ((1u << RS_SAMPLE_KIND_COUNT) - 1u)
#define RS_KINDS_SENSORS                                                                           \
  (RS_KIND(RS_SAMPLE_IMU) | RS_KIND(RS_SAMPLE_MAG) | RS_KIND(RS_SAMPLE_RANGE))

/* Standard gravity: converts the accelerometer's g to m/s². */
#define RS_G0 9.80665

/* One IMU block: n consecutive samples of the MPU6050 averaged (accel) and
 * summed (gyro) by the firmware. t is the time of the block's first sample. */
typedef struct {
  double f[3];            /* mean specific force [m/s²]; level at rest: f[2] ≈ -9.81 */
  double w[3];            /* mean angular rate [rad/s] */
  double dtheta[3];       /* delta angle over dt [rad] (= w · dt) */
  double dt;              /* block length n · period [s] */
  double period;          /* IMU sample period [s] */
  uint16_t n;             /* samples in the block */
  uint8_t held;           /* 1: the frame had samples repeated after a failed read */
  uint8_t accel_fs;       /* RS_ACCEL_FS_* */
  uint8_t gyro_fs;        /* RS_GYRO_FS_* */
  uint8_t dlpf;           /* MPU6050 DLPF_CFG */
  int16_t acc_raw[3];     /* chip axes, LSB (block average) */
  int32_t gyr_sum_raw[3]; /* chip axes, LSB summed over n samples */
} rs_imu_sample;

/* One magnetometer sample. */
typedef struct {
  double b[3];      /* field [µT]; not meaningful when overflow is set */
  double period;    /* interval to the next sample [s] */
  int16_t raw[3];   /* chip axes X, Y, Z in counts */
  uint8_t overflow; /* 1: an axis overflowed: skip this sample */
  uint8_t chip;     /* rs_mag_chip */
  uint8_t gain;     /* gain code as sent */
  uint8_t rate;     /* HMC5883L rate code */
} rs_mag_sample;

/* One HC-SR04 measurement. */
typedef struct {
  double distance;    /* [m]; NAN when no_echo or no_sensor */
  double echo;        /* echo pulse length [s]; 0 when none */
  double temp_c;      /* air temperature used for the speed of sound [°C] */
  double sound_speed; /* 331.3 + 0.606 · temp_c [m/s] */
  double period;      /* interval between triggers [s] */
  uint16_t echo_raw_us;
  uint8_t no_echo;       /* the echo ran to the 38 ms timeout: nothing in range */
  uint8_t no_sensor;     /* the echo never rose: sensor missing */
  uint8_t temp_measured; /* temp_c came from a sensor, not the default */
} rs_range_sample;

typedef struct {
  uint8_t level;              /* rs_text_level */
  char text[RS_TEXT_MAX + 1]; /* NUL-terminated */
} rs_text_sample;

/* Link and recording events. They travel in the sample stream, in time
 * order, so a replay shows them where they happened. */
typedef enum {
  RS_EVENT_CONNECTED = 1,    /* port opened (text: port path) */
  RS_EVENT_DISCONNECTED = 2, /* port gone: a gap starts (text: why) */
  RS_EVENT_RECONNECTED = 3,  /* back; value: gap length [s] (text: port) */
  RS_EVENT_WRONG_BAUD = 4,   /* bytes arrive but no valid frame: check the baud */
  RS_EVENT_RIG_RESTART = 5,  /* the rig's sequence restarted (reboot) */
  RS_EVENT_RECORDING_STARTED = 6,
  RS_EVENT_RECORDING_STOPPED = 7, /* text: why (user, duration, disk full...) */
  RS_EVENT_STORE_ERROR = 8,       /* recording failed; text: the message */
  RS_EVENT_ACK = 9,               /* value: rs_ack_result; text: command name */
  RS_EVENT_NOTE = 10,             /* free text added by the user */
  RS_EVENT_KIND_MAX = 10
} rs_event_kind;

#define RS_EVENT_TEXT_MAX 159u
typedef struct {
  uint16_t kind;                    /* rs_event_kind */
  double value;                     /* kind-specific, see above; 0 otherwise */
  char text[RS_EVENT_TEXT_MAX + 1]; /* NUL-terminated, may be empty */
} rs_event_sample;

/* A sample of any kind. */
typedef struct {
  uint8_t kind;    /* rs_sample_kind */
  uint8_t restart; /* the frame carried the restart flag */
  uint16_t seq;    /* sequence number of the frame it came in (0: event) */
  double t;        /* rig time [s] since the session start */
  double host_t;   /* host receive time [s] since the session start */
  union {
    rs_imu_sample imu;
    rs_mag_sample mag;
    rs_range_sample range;
    rs_status status; /* as sent; its meaning is in rs_proto.h */
    rs_text_sample text;
    rs_event_sample event;
  } u;
} rs_sample;

/* A short lowercase name of a kind ("imu", "mag", ...) or of an event
 * ("connected", "disconnected", ...); "?" when unknown. */
const char *rs_sample_kind_name(unsigned kind);
const char *rs_event_kind_name(unsigned kind);
/* The kind of a name as above, or -1. */
int rs_sample_kind_from_name(const char *name);
int rs_event_kind_from_name(const char *name);

#ifdef __cplusplus
}
#endif
