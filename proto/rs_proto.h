/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope link protocol: frames and messages shared by the rig firmware and
 * the ground station. Plain C99, no heap, no stdio, no floating point.
 *
 * Wire frame (docs/protocol.md has the byte layouts and the reasoning):
 *
 *   desc[2] | cobs[n] | trailer[4] | 0x00
 *
 *   desc     Hamming(14,10) of (n, version), 7 bits per byte, bit 7 set
 *   cobs     COBS encoding of body = type | seq (u16 LE) | payload
 *   trailer  CRC-16/MCRF4XX over desc and cobs, and Hamming(12,8) of n,
 *            7 bits per byte, bit 7 set
 *
 * Every multi-byte field is little-endian. Sensor values travel as the
 * chips' raw counts; the scale factors are in the message (range codes) so
 * a frame decodes without any other context.
 */
#ifndef RS_PROTO_H
#define RS_PROTO_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The rig only ever receives commands: on AVR the decoder leaves out the
 * other payload decoders and the sequence checks that need STATUS frames
 * (about 1 KB of its 32 KB flash, and RAM). Define RS_PROTO_RX_ALL to keep
 * them. */
#if defined(__AVR__) && !defined(RS_PROTO_RX_ALL)
#define RS_PROTO_RX_CMD_ONLY 1
#endif
/* Nor does it send any: on AVR the encoder knows no CMD payload (a CMD
 * message is invalid there, rs_encode gives 0), which keeps 140 to 320 B
 * out of the firmware (more without the meson build's size flags). Define
 * RS_PROTO_TX_CMD to keep it. */
#if defined(__AVR__) && !defined(RS_PROTO_TX_CMD)
#define RS_PROTO_TX_NO_CMD 1
#endif

/* ---- versions and sizes ------------------------------------------------ */

/* The 2-bit version field in desc (1..3). Version 1 and 2 share the
 * framing, the body head, the sequence rules and every payload but IMU and
 * MAG, which version 2 codes as differences (docs/protocol.md, section 7).
 * A receiver reads both; rs_encode writes version 1, rs_encode_v either. */
#define RS_PROTO_V1 1u
#define RS_PROTO_V2 2u
#define RS_PROTO_VERSION RS_PROTO_V2 /* the newest version this library speaks */

#define RS_DESC_LEN 2u
#define RS_TRAILER_LEN 4u
#define RS_BODY_HEAD_LEN 3u /* type + seq */
#define RS_BODY_MAX 253u    /* keeps COBS overhead at exactly one byte */
#define RS_COBS_MAX (RS_BODY_MAX + 1u)
#define RS_PAYLOAD_MAX (RS_BODY_MAX - RS_BODY_HEAD_LEN)
/* bytes between delimiters of the largest frame */
#define RS_FRAME_INNER_MAX (RS_DESC_LEN + RS_COBS_MAX + RS_TRAILER_LEN)
/* a whole frame including its 0x00 delimiter */
#define RS_FRAME_MAX (RS_FRAME_INNER_MAX + 1u)
/* wire bytes a frame adds to its payload: desc, COBS code, type, seq,
 * trailer, delimiter */
#define RS_FRAME_OVERHEAD (RS_DESC_LEN + 1u + RS_BODY_HEAD_LEN + RS_TRAILER_LEN + 1u)
#define RS_FRAME_SIZE(payload_len) ((payload_len) + RS_FRAME_OVERHEAD)

/* ---- message types ------------------------------------------------------ */

typedef enum {
  RS_MSG_NONE = 0,
  RS_MSG_IMU = 1,
  RS_MSG_MAG = 2,
  RS_MSG_RANGE = 3,
  RS_MSG_STATUS = 4,
  RS_MSG_TEXT = 5,
  RS_MSG_CMD = 6,
  RS_MSG_ACK = 7,
  RS_MSG_TYPE_COUNT = 8
} rs_msg_type;

/* bit 7 of the type byte: the sender's sequence counter restarted (set on
 * every frame whose seq is below RS_RESTART_WINDOW after a reset) */
#define RS_TYPE_FLAG_RESTART 0x80u
#define RS_TYPE_MASK 0x0Fu
#define RS_RESTART_WINDOW 256u

/* ---- IMU: averaged accelerometer and integrated gyro per block --------- */

#define RS_IMU_BLOCKS_MAX 8u
#define RS_IMU_HEAD_LEN 8u
#define RS_IMU_BLOCK_LEN 15u

/* Version 2: block 0 as in version 1, the others as differences from the
 * block before, each channel (acc x, y, z, gyro x, y, z) in a width of at
 * most these many bits with a shift (docs/protocol.md, section 7). */
#define RS_V2_IMU_CHANNELS 6u
#define RS_V2_ACC_BITS_MAX 9u
#define RS_V2_GYR_BITS_MAX 11u
#define RS_V2_SHIFT_MAX 15u

/* range codes as in the MPU6050's GYRO_CONFIG / ACCEL_CONFIG bits 4:3 */
#define RS_ACCEL_FS_2G 0u
#define RS_ACCEL_FS_4G 1u
#define RS_ACCEL_FS_8G 2u
#define RS_ACCEL_FS_16G 3u
#define RS_GYRO_FS_250 0u
#define RS_GYRO_FS_500 1u
#define RS_GYRO_FS_1000 2u
#define RS_GYRO_FS_2000 3u

typedef struct {
  int16_t acc[3];     /* average of the block's samples, raw LSB */
  int32_t gyr_sum[3]; /* sum of the block's raw gyro samples (24-bit on air) */
} rs_imu_block;

typedef struct {
  uint32_t t_us;      /* rig time at the start of block 0, µs since boot */
  uint16_t period_us; /* IMU sample period */
  uint8_t n;          /* samples per block */
  uint8_t accel_fs;   /* RS_ACCEL_FS_* */
  uint8_t gyro_fs;    /* RS_GYRO_FS_* */
  uint8_t dlpf;       /* MPU6050 DLPF_CFG 0..6 */
  uint8_t held;       /* 1: some samples were repeated after a failed read */
  uint8_t count;      /* blocks, 1..RS_IMU_BLOCKS_MAX */
  rs_imu_block block[RS_IMU_BLOCKS_MAX];
} rs_imu;

/* ---- MAG: magnetometer raw counts --------------------------------------- */

#define RS_MAG_SAMPLES_MAX 8u
#define RS_MAG_HEAD_LEN 6u
#define RS_MAG_SAMPLE_LEN 6u
#define RS_MAG_OVERFLOW (-4096) /* HMC5883L's value for an overflowed axis */
#define RS_V2_MAG_BITS_MAX 9u

typedef enum { RS_MAG_CHIP_HMC5883L = 0, RS_MAG_CHIP_QMC5883L = 1 } rs_mag_chip;

typedef struct {
  uint32_t t_us;                      /* rig time of sample 0 */
  uint8_t period_ms;                  /* interval between samples */
  uint8_t gain;                       /* HMC5883L CRB gain code 0..7; QMC5883L 0 = 2 G,
                                         1 = 8 G (2..7 are refused) */
  uint8_t rate;                       /* HMC5883L CRA rate code 0..6, QMC5883L ODR code 0..3 */
  uint8_t overflow;                   /* 1: HMC5883L, an axis of some sample read
                                         RS_MAG_OVERFLOW; QMC5883L, the chip flagged an
                                         overflow (OVL) for some sample of the frame */
  uint8_t chip;                       /* rs_mag_chip */
  uint8_t count;                      /* samples, 1..RS_MAG_SAMPLES_MAX */
  int16_t xyz[RS_MAG_SAMPLES_MAX][3]; /* chip axes X, Y, Z (reordered from
                                         the HMC5883L's X, Z, Y registers) */
} rs_mag;

/* ---- RANGE: HC-SR04 echo times ------------------------------------------ */

#define RS_RANGE_SAMPLES_MAX 8u
#define RS_RANGE_HEAD_LEN 8u
#define RS_RANGE_SAMPLE_LEN 2u
#define RS_RANGE_NO_ECHO 0xFFFFu          /* echo pulse ran to the 38 ms timeout */
#define RS_RANGE_NO_SENSOR 0x0000u        /* echo never rose: sensor missing */
#define RS_RANGE_FLAG_TEMP_MEASURED 0x01u /* temp_cC came from a sensor */

typedef struct {
  uint32_t t_us;     /* rig time of trigger 0 */
  uint8_t period_ms; /* interval between triggers */
  int16_t temp_cC;   /* temperature used for the speed of sound, 0.01 °C */
  uint8_t flags;     /* RS_RANGE_FLAG_* */
  uint8_t count;     /* samples, 1..RS_RANGE_SAMPLES_MAX */
  uint16_t echo_us[RS_RANGE_SAMPLES_MAX];
} rs_range;

/* ---- STATUS: 1 Hz heartbeat --------------------------------------------- */

#define RS_STATUS_LEN 49u

#define RS_SENSOR_MPU 0x01u          /* MPU6050 (or clone) answered */
#define RS_SENSOR_MPU_CLONE 0x02u    /* WHO_AM_I was 0x70/0x71, not 0x68 */
#define RS_SENSOR_MAG 0x04u          /* a magnetometer answered */
#define RS_SENSOR_MAG_BYPASS 0x08u   /* reached through the MPU6050 bypass */
#define RS_SENSOR_MAG_QMC 0x10u      /* it is a QMC5883L clone at 0x0D */
#define RS_SENSOR_MAG_SELFTEST 0x20u /* HMC5883L self-test passed */
#define RS_SENSOR_RANGE 0x40u        /* HC-SR04 echoes seen */
#define RS_SENSOR_TWI_HUNG 0x80u     /* bus is being recovered */

typedef struct {
  uint8_t imu_n;            /* samples per IMU block (rate = 1/(n·period)) */
  uint8_t imu_k;            /* IMU blocks per frame, 0 = IMU off */
  uint8_t mag_period_ms;    /* 0 = magnetometer off */
  uint8_t mag_k;            /* samples per MAG frame */
  uint8_t range_period_ms;  /* 0 = range off; >= 60 when on */
  uint8_t range_k;          /* samples per RANGE frame */
  uint8_t status_period_ds; /* STATUS period in 0.1 s, >= 1 */
} rs_rates;

typedef struct {
  uint32_t uptime_ms;
  uint32_t frames_sent; /* frames queued since boot, this one excluded */
  uint8_t fw_major, fw_minor, fw_patch;
  uint8_t sensors;    /* RS_SENSOR_* */
  uint8_t mpu_whoami; /* 0 when absent */
  uint8_t mag_id;     /* 'H' for HMC5883L, 0xFF for QMC5883L, 0 absent */
  uint8_t accel_fs, gyro_fs, dlpf;
  uint8_t mag_gain, mag_rate;
  uint16_t imu_period_us;
  rs_rates rates;
  uint16_t tx_dropped;     /* frames dropped whole: UART ring full */
  uint16_t twi_errors;     /* failed transfers */
  uint16_t twi_recoveries; /* bus recoveries (SCL clocked out, TWI reset) */
  uint16_t imu_held;       /* IMU samples repeated after a failed read */
  uint16_t mag_overflows;
  uint16_t range_timeouts;
  uint16_t rx_frames;   /* uplink frames accepted */
  uint16_t rx_bad;      /* uplink integrity failures */
  uint16_t cpu_load_pm; /* busy time over the last period, per mille */
  uint8_t reset_cause;  /* MCUSR at boot */
  int16_t mpu_temp_cC;  /* MPU6050 die temperature, 0.01 °C */
  uint16_t max_loop_us; /* longest main-loop pass since the last STATUS */
  uint8_t ring_peak;    /* UART ring peak fill, percent */
} rs_status;

/* ---- TEXT: boot log and warnings ---------------------------------------- */

#define RS_TEXT_MAX 64u
typedef enum { RS_TEXT_INFO = 0, RS_TEXT_WARN = 1, RS_TEXT_ERROR = 2 } rs_text_level;
typedef struct {
  uint8_t level;          /* rs_text_level */
  uint8_t len;            /* 1..RS_TEXT_MAX */
  char text[RS_TEXT_MAX]; /* not NUL-terminated */
} rs_text;

/* ---- CMD / ACK: the uplink ---------------------------------------------- */

typedef enum {
  RS_CMD_PING = 1,           /* arg: token; ACK echoes it (round-trip time) */
  RS_CMD_SET_RATES = 2,      /* arg: rs_rates */
  RS_CMD_RESET_COUNTERS = 3, /* STATUS counters back to zero */
  RS_CMD_IDENTIFY = 4        /* rig answers with TEXT identity and STATUS */
} rs_cmd_id;

typedef enum {
  RS_ACK_OK = 0,
  RS_ACK_UNKNOWN = 1,     /* command not known to this firmware */
  RS_ACK_BAD_ARGS = 2,    /* a field is out of its range */
  RS_ACK_OVER_BUDGET = 3, /* the rates do not fit the link budget */
  RS_ACK_BUSY = 4
} rs_ack_result;

#define RS_CMD_MAX_LEN 8u
typedef struct {
  uint8_t cmd;    /* rs_cmd_id */
  uint32_t token; /* PING */
  rs_rates rates; /* SET_RATES */
} rs_cmd;

#define RS_ACK_LEN 8u
typedef struct {
  uint16_t cmd_seq; /* seq of the CMD frame answered */
  uint8_t cmd;
  uint8_t result; /* rs_ack_result */
  uint32_t token; /* PING's token, else 0 */
} rs_ack;

/* ---- a decoded message ---------------------------------------------------- */

typedef struct {
  uint8_t type;    /* rs_msg_type */
  uint8_t restart; /* RS_TYPE_FLAG_RESTART was set */
  uint16_t seq;
  union {
    rs_imu imu;
    rs_mag mag;
    rs_range range;
    rs_status status;
    rs_text text;
    rs_cmd cmd;
    rs_ack ack;
  } u;
} rs_msg;

/* ---- encoding --------------------------------------------------------------- */

/* Payload bytes the message needs on the wire (0 when it is invalid). */
size_t rs_payload_len(const rs_msg *msg);

/*
 * Encode msg as one complete wire frame into out (cap bytes; RS_FRAME_MAX
 * is always enough). msg->seq and msg->restart are used as given.
 * Returns the frame's length including its delimiter, or 0 when the
 * message is invalid (a count out of range, an unknown type) or cap is too
 * small; nothing useful is in out then.
 */
size_t rs_encode(const rs_msg *msg, uint8_t *out, size_t cap);

/*
 * The same in a given protocol version (RS_PROTO_V1 or RS_PROTO_V2).
 * Version 1 carries every message exactly. Version 2 carries IMU and MAG
 * exactly while each channel's differences fit its width; beyond, it
 * coarsens that channel for the frame (a shift of s bits: within 2^(s-1)
 * LSB, the gyro sums' total over the frame too; an HMC5883L overflow
 * value always exact). rs_v2_frame_size_max gives the bound.
 */
size_t rs_encode_v(const rs_msg *msg, uint8_t version, uint8_t *out, size_t cap);
/* rs_encode_v in version 2 (what a rig that sends version 2 calls: it links
 * none of version 1's IMU and MAG code beyond the first element's) */
size_t rs_encode_v2(const rs_msg *msg, uint8_t *out, size_t cap);

/* The largest version 2 frame (wire bytes, delimiter included) of an IMU
 * or MAG message of count elements; other types as version 1 (0 for an
 * unknown type or count). */
size_t rs_v2_frame_size_max(uint8_t type, uint8_t count);

/*
 * Lower level: frame an already serialised body (type byte, seq, payload).
 * Returns the frame length or 0. rs_frame_encode_v in a given version.
 */
size_t rs_frame_encode(const uint8_t *body, size_t body_len, uint8_t *out, size_t cap);
size_t rs_frame_encode_v(const uint8_t *body, size_t body_len, uint8_t version, uint8_t *out,
                         size_t cap);

/* ---- decoding ------------------------------------------------------------- */

typedef enum {
  RS_FRAME_OK = 0,
  RS_FRAME_EMPTY,   /* two delimiters in a row: nothing to do */
  RS_FRAME_SHORT,   /* fewer bytes than the smallest frame */
  RS_FRAME_DESC,    /* descriptor failed its code or markers */
  RS_FRAME_VERSION, /* a protocol version this build does not know */
  RS_FRAME_LENGTH,  /* length disagrees with desc or trailer */
  RS_FRAME_TRAILER, /* trailer failed its code or markers */
  RS_FRAME_CRC,     /* checksum mismatch */
  RS_FRAME_COBS,    /* COBS structure broken */
  RS_FRAME_TYPE,    /* unknown message type */
  RS_FRAME_PAYLOAD, /* payload length wrong for the type */
  RS_FRAME_RESULT_COUNT
} rs_frame_result;

/* A short English name of a result, for logs. */
const char *rs_frame_result_name(rs_frame_result r);

/*
 * Check and decode the bytes between two delimiters (delimiters excluded).
 * On RS_FRAME_OK *msg holds the message. Pure: no state.
 */
rs_frame_result rs_frame_decode(const uint8_t *frame, size_t len, rs_msg *msg);

/* The protocol version a frame's descriptor states (the bytes between two
 * delimiters), or 0 when the descriptor fails its checks. */
uint8_t rs_frame_version(const uint8_t *frame, size_t len);

typedef struct {
  uint32_t bytes_in;                         /* bytes fed */
  uint32_t frames_ok;                        /* frames accepted */
  uint32_t integrity_failures;               /* candidate frames rejected by any check */
  uint32_t resyncs;                          /* times the decoder dropped bytes to find
                                                the next delimiter */
  uint32_t bytes_discarded;                  /* bytes not part of an accepted frame */
  uint32_t lost_frames;                      /* frames missing from sequence gaps */
  uint32_t restarts;                         /* sender restarts seen after the first frame
                                                (docs/protocol.md, "Sequence numbers") */
  uint32_t per_type[RS_MSG_TYPE_COUNT];      /* accepted frames by type */
  uint32_t by_result[RS_FRAME_RESULT_COUNT]; /* rejections by cause */
  uint32_t duplicates;                       /* intact frames dropped as repeats of one of
                                                the last RS_SEQ_HISTORY frames */
} rs_counters;

/* frames remembered (seq and CRC) to drop repeats; the rig, which receives
 * only commands, keeps the last one */
#ifdef RS_PROTO_RX_CMD_ONLY
#define RS_SEQ_HISTORY 1u
#else
#define RS_SEQ_HISTORY 4u
#endif

typedef struct {
  uint8_t *buf;     /* caller's buffer for one frame */
  uint16_t cap;     /* its size; RS_FRAME_INNER_MAX holds any frame */
  uint16_t len;     /* bytes collected since the last delimiter */
  uint8_t overflow; /* current candidate exceeded cap: skipping */
  uint8_t have_seq;
  uint8_t last_restart;
  uint16_t last_seq;
  uint16_t hist_seq[RS_SEQ_HISTORY], hist_crc[RS_SEQ_HISTORY];
  uint8_t hist_n, hist_at;
#ifndef RS_PROTO_RX_CMD_ONLY
  /* what STATUS frames tell of the sender's run: pos is the last frame's
   * number since the sender's boot (STATUS frames_sent), up_ms the last
   * STATUS uptime */
  uint8_t pos_known, up_known;
  uint32_t pos, up_ms;
  /* a step of RS_RESTART_WINDOW frames or more, or backwards, waiting for
   * the next STATUS to tell a gap from a restart: from seq gap_from (at
   * position gap_pos when gap_pos_known, uptime gap_up when gap_up_known)
   * to seq gap_to */
  uint8_t waiting, gap_pos_known, gap_up_known;
  uint16_t gap_from, gap_to;
  uint32_t gap_pos, gap_up;
#endif
  rs_counters c;
} rs_decoder;

/* buf/cap are the caller's (cap >= 16; RS_FRAME_INNER_MAX for any frame;
 * a rig that only receives commands can give a few dozen bytes). */
void rs_decoder_init(rs_decoder *d, uint8_t *buf, uint16_t cap);

/* Forget the sequence history (a new link: a gap here is not a loss). */
void rs_decoder_reset_seq(rs_decoder *d);

/* The stream ended: a step still waiting for a STATUS is judged by its
 * sequence numbers alone (docs/protocol.md), so the counters are final. */
void rs_decoder_settle(rs_decoder *d);

/* Frames a waiting step would count lost if it is a gap (0 when none
 * waits): not yet in lost_frames. */
uint32_t rs_decoder_lost_waiting(const rs_decoder *d);

/*
 * Feed bytes. Stops right after the first whole message and returns the
 * number of bytes consumed; *got is 1 and *msg is filled when a message
 * was decoded, else 0 (then all len bytes were consumed). Call again with
 * the rest. Any chunking of the stream gives the same messages.
 */
size_t rs_decoder_feed(rs_decoder *d, const uint8_t *data, size_t len, rs_msg *msg, int *got);

/* One byte: 1 when it completed a message in *msg, else 0. */
int rs_decoder_push(rs_decoder *d, uint8_t byte, rs_msg *msg);

/* ---- link budget ------------------------------------------------------------ */

/* Wire bytes per second, in tenths (integers only), of a rate setting with
 * an IMU sample period period_us, sent in version 1 (the _v forms: in a
 * given version; version 2 counts each frame at its largest size). */
uint32_t rs_rates_dbytes_per_s(const rs_rates *r, uint16_t imu_period_us);
uint32_t rs_rates_dbytes_per_s_v(const rs_rates *r, uint16_t imu_period_us, uint8_t version);

/* Load on a UART of baud (8N1: baud/10 bytes/s) in per mille. */
uint32_t rs_rates_load_pm(const rs_rates *r, uint16_t imu_period_us, uint32_t baud);
uint32_t rs_rates_load_pm_v(const rs_rates *r, uint16_t imu_period_us, uint32_t baud,
                            uint8_t version);

/* 0 when r is within the field ranges, else an RS_ACK_* code (BAD_ARGS, or
 * OVER_BUDGET above max_load_pm of baud). */
uint8_t rs_rates_check(const rs_rates *r, uint16_t imu_period_us, uint32_t baud,
                       uint32_t max_load_pm);
uint8_t rs_rates_check_v(const rs_rates *r, uint16_t imu_period_us, uint32_t baud,
                         uint32_t max_load_pm, uint8_t version);

/* The defaults: fit 80 % of 9600 bps with STATUS at 1 Hz. */
void rs_rates_default(rs_rates *r);
#define RS_IMU_PERIOD_US_DEFAULT 5000u /* 200 Hz sampling */
#define RS_LINK_MAX_LOAD_PM 800u

#ifdef __cplusplus
}
#endif
#endif /* RS_PROTO_H */
