/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rig firmware: boot (sensor detection and self-tests, reported in TEXT
 * frames), then a main loop that never waits. Interrupts bring the events
 * (IMU tick, TWI done, echo edge, uplink byte, alarm); the loop reacts and
 * sleeps until the next one. One TWI transfer at a time: the IMU read has
 * priority over the magnetometer's.
 */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

#include "batch.h"
#include "board.h"
#include "clock.h"
#include "cmd.h"
#include "fw_config.h"
#include "fw_proto.h"
#include "imu_block.h"
#include "mag.h"
#include "mpu6050.h"
#include "sched.h"
#include "sensor_math.h"
#include "sonar.h"
#include "textbuf.h"
#include "twi.h"
#include "txlink.h"
#include "uart.h"

/* The MCU and clock for simavr, in a section that is not flashed. */
#ifdef RS_SIMAVR_SECTION
#include "avr_mcu_section.h"
AVR_MCU(F_CPU, "atmega328p");
#endif

#define IMU_PERIOD_US RS_IMU_PERIOD_US_DEFAULT
#if IMU_PERIOD_US % 1000u
#error "the uptime counts IMU ticks: the period must be whole milliseconds"
#endif

/* Functions with an rs_msg (164 B) on the stack stay out of line: inlined
 * into one caller, their messages would all be live in its frame at once
 * (the stack has ~1 KB). */
#define MSG_FN __attribute__((noinline))

/* ---- reset cause ---------------------------------------------------------- */

/* Read before anything else: MCUSR must be cleared and the watchdog
 * stopped early, or a watchdog reset repeats itself while booting. (On an
 * Uno the Optiboot bootloader has cleared MCUSR already: the cause reads 0
 * there unless the board boots without it.) */
static uint8_t reset_cause __attribute__((section(".noinit")));
void fw_get_mcusr(void) __attribute__((naked, used, section(".init3")));
void fw_get_mcusr(void) {
  reset_cause = MCUSR;
  MCUSR = 0;
  wdt_disable();
}

/* ---- state ------------------------------------------------------------------ */

static txlink link;
static rs_decoder decoder;
static uint8_t decoder_buf[FW_RX_FRAME_CAP];

static rs_rates rates, next_rates;
static uint8_t rates_pending;

static mpu_info mpu;
static mag_info mag;
static uint8_t mpu_ok; /* detected and configured: reading at every tick */

static imu_block imu;
static mag_batch magb;
static range_batch rangeb;

enum { BUS_FREE, BUS_IMU, BUS_MAG };
static uint8_t bus_owner;
static uint8_t need_reconfig; /* a bus recovery or a new mag rate */
/* a sample in flight when the rates changed belongs to the old schedule */
static uint8_t mag_discard, range_discard;
static uint8_t imu_raw_buf[MPU_BURST_LEN];
static uint8_t mag_raw_buf[7];

static uint16_t imu_ticks_done; /* ticks given a sample */
static uint32_t imu_tick_us;    /* time of the next tick to handle */
static uint32_t mag_due, mag_t_read, range_due, range_t_trig, status_due;

static struct { uint16_t imu_held, mag_overflows, range_timeouts; } count;
static int16_t temp_cC = FW_DEFAULT_TEMP_CC;
static uint8_t temp_measured;
static uint8_t range_seen;

static load_meter load;
static uint16_t last_load_pm, last_max_pass_us;

/* ---- sending -------------------------------------------------------------- */

static txlink_result send(rs_msg *m) {
  txlink_result r = txlink_send(&link, m, uart_take_idle());
  if (r == TXLINK_QUEUED)
    uart_kick();
  return r;
}

/* Boot only: wait until the largest frame fits, so no boot report is lost
 * (at most 300 ms: the ring drains in 270 ms at 9600 bps). */
static void send_wait(rs_msg *m) {
  uint32_t t0 = clock_us();
  while (txring_free(&link.ring) < TXLINK_FRAME_MAX + 1u && clock_us() - t0 < 300000u)
    wdt_reset();
  send(m);
}

static uint8_t sensors_bits(void) {
  uint8_t s = 0;
  if (mpu_ok)
    s |= RS_SENSOR_MPU;
  if (mpu.kind == MPU_KIND_CLONE)
    s |= RS_SENSOR_MPU_CLONE;
  if (mag.present) {
    s |= RS_SENSOR_MAG;
    if (mag.bypass)
      s |= RS_SENSOR_MAG_BYPASS;
    if (mag.chip == RS_MAG_CHIP_QMC5883L)
      s |= RS_SENSOR_MAG_QMC;
    if (mag.selftest == 1)
      s |= RS_SENSOR_MAG_SELFTEST;
  }
  if (range_seen)
    s |= RS_SENSOR_RANGE;
  if (twi_count.hung)
    s |= RS_SENSOR_TWI_HUNG;
  return s;
}

/* periodic: a new load measurement period starts (IDENTIFY's STATUS
 * repeats the last figures instead) */
MSG_FN static void send_status(uint32_t now, uint8_t periodic) {
  rs_msg m;
  rs_status *s = &m.u.status;
  if (periodic) {
    last_load_pm = load_take(&load, now, &last_max_pass_us);
    board_led_toggle();
  }
  m.type = RS_MSG_STATUS;
  s->uptime_ms = clock_imu_ticks() * (IMU_PERIOD_US / 1000u);
  s->fw_major = RS_FW_MAJOR;
  s->fw_minor = RS_FW_MINOR;
  s->fw_patch = RS_FW_PATCH;
  s->sensors = sensors_bits();
  s->mpu_whoami = mpu.whoami;
  s->mag_id = !mag.present ? 0 : mag.chip == RS_MAG_CHIP_QMC5883L ? 0xFFu : (uint8_t)'H';
  s->accel_fs = MPU_ACCEL_FS;
  s->gyro_fs = MPU_GYRO_FS;
  s->dlpf = MPU_DLPF;
  s->mag_gain = mag.gain;
  s->mag_rate = mag.rate;
  s->imu_period_us = IMU_PERIOD_US;
  s->rates = rates;
  s->tx_dropped = link.dropped;
  s->twi_errors = twi_count.errors;
  s->twi_recoveries = twi_count.recoveries;
  s->imu_held = count.imu_held;
  s->mag_overflows = count.mag_overflows;
  s->range_timeouts = count.range_timeouts;
  s->rx_frames = (uint16_t)decoder.c.frames_ok;
  s->rx_bad = (uint16_t)decoder.c.integrity_failures;
  s->cpu_load_pm = last_load_pm;
  s->reset_cause = reset_cause;
  s->mpu_temp_cC = temp_cC;
  s->max_loop_us = last_max_pass_us;
  s->ring_peak = txlink_peak_pct(&link, periodic);
  send(&m);
}

static void reset_counters(void) {
  link.dropped = 0;
  twi_count.errors = 0;
  twi_count.recoveries = 0;
  count.imu_held = count.mag_overflows = count.range_timeouts = 0;
  for (uint8_t *p = (uint8_t *)&decoder.c; p < (uint8_t *)(&decoder.c + 1); p++)
    *p = 0;
}

static void text_version(rs_msg *m) {
  text_str(m, FW_STR("rigscope-fw "));
  text_dec(m, RS_FW_MAJOR);
  text_char(m, '.');
  text_dec(m, RS_FW_MINOR);
  text_char(m, '.');
  text_dec(m, RS_FW_PATCH);
}

MSG_FN static void send_identity(void) {
  rs_msg m;
  text_start(&m, RS_TEXT_INFO);
  text_version(&m);
  text_str(&m, FW_STR(" m328p uart "));
  text_dec(&m, (int16_t)RS_BAUD);
  text_str(&m, FW_STR(" 8N1 imu "));
  text_dec(&m, (int16_t)(1000000UL / IMU_PERIOD_US));
  text_str(&m, FW_STR("Hz proto v"));
  text_dec(&m, RS_FW_PROTO);
  send(&m);
}

/* ---- streams ---------------------------------------------------------------- */

static void imu_send_frame(void) {
  if (imu_block_count(&imu))
    send(&imu.msg);
  imu_block_next_frame(&imu);
}

MSG_FN static void mag_send_frame(void) {
  if (magb.m.count) {
    rs_msg m;
    m.type = RS_MSG_MAG;
    m.u.mag = magb.m;
    send(&m);
  }
  mag_batch_clear(&magb);
}

MSG_FN static void range_send_frame(void) {
  if (rangeb.r.count) {
    rs_msg m;
    m.type = RS_MSG_RANGE;
    m.u.range = rangeb.r;
    send(&m);
  }
  range_batch_clear(&rangeb);
}

static uint8_t imu_streaming(void) { return mpu_ok && rates.imu_k; }

/* At an IMU block boundary (or at once with the IMU off): partial frames
 * go out, the new rates start. */
static void apply_rates(uint32_t now) {
  uint8_t was_streaming = imu_streaming();
  imu_send_frame();
  mag_send_frame();
  range_send_frame();
  rates = next_rates;
  rates_pending = 0;
  if (imu_streaming()) {
    if (was_streaming)
      imu_block_set_rates(&imu, rates.imu_n, rates.imu_k);
    else
      imu_block_init(&imu, imu_tick_us, IMU_PERIOD_US, rates.imu_n, rates.imu_k, MPU_ACCEL_FS,
                     MPU_GYRO_FS, MPU_DLPF);
  }
  mag_discard = bus_owner == BUS_MAG;
  if (mag.present && rates.mag_period_ms) {
    uint8_t rate = mag.rate;
    mag_plan(&mag, rates.mag_period_ms);
    if (mag.rate != rate)
      need_reconfig = 1; /* written when the bus is free */
    mag_batch_init(&magb, rates.mag_period_ms, rates.mag_k, mag.chip, mag.gain, mag.rate);
    mag_due = now;
  }
  range_discard = sonar_active();
  range_batch_init(&rangeb, rates.range_period_ms, rates.range_k);
  range_due = now;
  status_due = now + (uint32_t)rates.status_period_ds * 100000u;
}

/* one IMU sample (raw == NULL: held) for the oldest unhandled tick */
static void imu_sample(const int16_t *raw, uint32_t now) {
  imu_ticks_done++;
  imu_tick_us += IMU_PERIOD_US;
  if (raw) {
    temp_cC = mpu_temp_cC(raw[IMU_TEMP]);
    temp_measured = 1;
  }
  if (!imu_streaming())
    return;
  if (!raw)
    count.imu_held++;
  if (imu_block_add(&imu, raw))
    imu_send_frame();
  if (rates_pending && imu_block_at_boundary(&imu))
    apply_rates(now);
}

/* ---- the bus ------------------------------------------------------------------ */

static void bus_done(twi_status st, uint32_t now) {
  uint8_t owner = bus_owner;
  bus_owner = BUS_FREE;
  if (st == TWI_FAULT)
    need_reconfig = 1;
  if (owner == BUS_IMU) {
    int16_t raw[IMU_RAW_COUNT];
    mpu_parse_burst(imu_raw_buf, raw);
    imu_sample(st == TWI_OK ? raw : 0, now);
  } else if (owner == BUS_MAG) {
    if (mag_discard || !rates.mag_period_ms) {
      mag_discard = 0;
      return;
    }
    if (st != TWI_OK) {
      mag_send_frame(); /* a gap: the frame ends here */
      return;
    }
    int16_t xyz[3];
    uint8_t ovf;
    mag_parse(&mag, mag_raw_buf, xyz, &ovf);
    if (ovf) {
      count.mag_overflows++;
      magb.m.overflow = 1; /* for the frame this sample goes into */
    }
    if (mag_batch_add(&magb, mag_t_read, xyz))
      mag_send_frame();
  }
}

static void service_bus(uint32_t now) {
  if (bus_owner != BUS_FREE) {
    twi_status st = twi_poll();
    if (st == TWI_BUSY)
      return;
    bus_done(st, now);
  }
  if (need_reconfig) {
    /* blocking, < 2 ms; IMU ticks missed meanwhile are held */
    if ((!mpu_ok || mpu_configure()) && (!mag.present || mag_configure(&mag)))
      need_reconfig = 0;
  }
  uint16_t pending = (uint16_t)((uint16_t)clock_imu_ticks() - imu_ticks_done);
  if (pending) {
    if (!mpu_ok) {
      imu_ticks_done += pending;
      imu_tick_us += (uint32_t)pending * IMU_PERIOD_US;
      return;
    }
    /* late by more than a tick: those samples repeat the last one */
    while (pending-- > 1)
      imu_sample(0, now);
    if (mpu_start_read(imu_raw_buf))
      bus_owner = BUS_IMU;
    else
      imu_sample(0, now);
    return;
  }
  if (mag.present && rates.mag_period_ms) {
    due_result d = periodic_due(&mag_due, (uint32_t)rates.mag_period_ms * 1000u, now, &mag_t_read);
    if (d == DUE_LATE)
      mag_send_frame(); /* a long reconfiguration: the grid restarts */
    if (d == DUE_NOT)
      return;
    if (mag_start_read(&mag, mag_raw_buf))
      bus_owner = BUS_MAG;
    else
      mag_send_frame();
  }
}

/* ---- range --------------------------------------------------------------------- */

static void service_range(uint32_t now) {
  uint16_t echo;
  if (sonar_poll(&echo) && !range_discard && rates.range_period_ms) {
    range_seen = echo != RS_RANGE_NO_SENSOR;
    if (echo == RS_RANGE_NO_ECHO)
      count.range_timeouts++;
    if (range_batch_add(&rangeb, range_t_trig, echo, temp_cC, temp_measured))
      range_send_frame();
  }
  if (sonar_active())
    return;
  range_discard = 0;
  if (!rates.range_period_ms)
    return;
  due_result d =
      periodic_due(&range_due, (uint32_t)rates.range_period_ms * 1000u, now, &range_t_trig);
  if (d == DUE_LATE)
    range_send_frame();
  if (d != DUE_NOT)
    sonar_trigger();
}

/* ---- uplink ---------------------------------------------------------------------- */

/* IDENTIFY's answer waits for an empty ring: a 130-byte burst on a link
 * run near its budget would otherwise push out a stream frame. */
enum { IDENT_TEXT = 1, IDENT_STATUS = 2 };
static uint8_t identify_pending;

MSG_FN static void service_rx(void) {
  uint8_t b;
  while (uart_rx(&b)) {
    rs_msg m;
    if (!rs_decoder_push(&decoder, b, &m) || m.type != RS_MSG_CMD)
      continue;
    uint8_t actions = cmd_handle(&m, IMU_PERIOD_US, RS_BAUD, &m, &next_rates);
    send(&m);
    if (actions & CMD_DO_SET_RATES)
      rates_pending = 1; /* from the next IMU block boundary */
    if (actions & CMD_DO_RESET_COUNTERS)
      reset_counters();
    if (actions & CMD_DO_IDENTIFY)
      identify_pending = IDENT_TEXT | IDENT_STATUS;
  }
}

static void service_identify(uint32_t now) {
  if (!identify_pending || txring_used(&link.ring))
    return;
  if (identify_pending & IDENT_TEXT) {
    identify_pending &= (uint8_t)~IDENT_TEXT;
    send_identity();
  } else {
    identify_pending = 0;
    send_status(now, 0);
  }
}

/* ---- boot ----------------------------------------------------------------------- */

MSG_FN static void boot_report_mpu(void) {
  rs_msg m;
  if (mpu.whoami == 0) {
    text_start(&m, RS_TEXT_ERROR);
    text_str(&m, FW_STR("MPU6050 absent at 0x68: no IMU"));
  } else {
    text_start(&m, mpu.kind == MPU_KIND_GENUINE ? RS_TEXT_INFO
                   : mpu_ok                     ? RS_TEXT_WARN
                                                : RS_TEXT_ERROR);
    text_str(&m, FW_STR("MPU6050 0x68 WHO_AM_I "));
    text_hex8(&m, mpu.whoami);
    if (mpu.kind == MPU_KIND_CLONE)
      text_str(&m, FW_STR(" clone"));
    else if (mpu.kind == MPU_KIND_NONE)
      text_str(&m, FW_STR(": unknown part, IMU off"));
    else if (!mpu_ok)
      text_str(&m, FW_STR(": set-up failed, IMU off"));
    else
      text_str(&m, FW_STR(" ok"));
  }
  send_wait(&m);
}

MSG_FN static void boot_report_mag(void) {
  rs_msg m;
  if (mag.other_at_1e) {
    text_start(&m, RS_TEXT_WARN);
    text_str(&m, FW_STR("0x1E is not an HMC5883L (ID not H43)"));
    send_wait(&m);
  }
  if (!mag.present) {
    text_start(&m, RS_TEXT_ERROR);
    text_str(&m, FW_STR("no magnetometer"));
    send_wait(&m);
    return;
  }
  text_start(&m, RS_TEXT_INFO);
  text_str(&m, mag.chip == RS_MAG_CHIP_QMC5883L ? FW_STR("QMC5883L clone 0x0D")
                                                : FW_STR("HMC5883L 0x1E ID H43"));
  text_str(&m, mag.bypass ? FW_STR(" via bypass") : FW_STR(", direct"));
  send_wait(&m);
  if (mag.chip != RS_MAG_CHIP_HMC5883L)
    return;
  text_start(&m, mag.selftest == 1 ? RS_TEXT_INFO : RS_TEXT_WARN);
  text_str(&m, FW_STR("HMC5883L self-test "));
  text_str(&m, mag.selftest == 1   ? FW_STR("pass")
               : mag.selftest == 2 ? FW_STR("FAIL")
                                   : FW_STR("no data"));
  if (mag.selftest != 3) {
    for (uint8_t a = 0; a < 3; a++) {
      text_char(&m, ' ');
      text_char(&m, (char)('x' + a));
      text_char(&m, '=');
      text_dec(&m, mag.selftest_xyz[a]);
    }
    text_str(&m, FW_STR(" (243..575)"));
  }
  send_wait(&m);
}

MSG_FN static void boot(void) {
  rs_msg m;
  DDRB |= (uint8_t)(1u << BOARD_LED_BIT);
  board_led(1);
  txlink_init(&link);
  uart_init(&link.ring);
  imu_tick_us = clock_init(IMU_PERIOD_US);
  twi_init();
  sonar_init();
  rs_decoder_init(&decoder, decoder_buf, sizeof decoder_buf);
  rs_rates_default(&next_rates);
  sei();

  text_start(&m, RS_TEXT_INFO);
  text_version(&m);
  text_str(&m, FW_STR(" boot, reset cause "));
  text_hex8(&m, reset_cause);
  send_wait(&m);

  mpu_boot(&mpu);
  mpu_ok = mpu.kind != MPU_KIND_NONE;
  boot_report_mpu();
  mag_boot(&mag, mpu_ok, next_rates.mag_period_ms);
  boot_report_mag();
  /* the first STATUS and RANGE frames already have the temperature */
  if (mpu_ok)
    temp_measured = mpu_read_temp(&temp_cC);
  /* the probes of absent parts are not errors */
  twi_count.errors = 0;
  uint32_t now = clock_us();
  load_init(&load, now);
  /* streaming starts with the next tick; the boot's ticks are skipped */
  uint16_t ticks = (uint16_t)clock_imu_ticks();
  imu_ticks_done = ticks;
  imu_tick_us = ((uint32_t)ticks + 1u) * IMU_PERIOD_US;
  apply_rates(now); /* from all-off (rates is still zero) to the defaults */
  send_status(now, 1);
}

/* ---- main loop ---------------------------------------------------------------- */

/* The IMU tick wakes the loop every 5 ms; the alarm only makes the
 * magnetometer reads and the HC-SR04 triggers start on their exact grid.
 * A deadline already past is not waited for: it was served in this pass,
 * or waits for the bus, whose interrupt wakes the loop. */
static void arm_wake(uint32_t now) {
  uint32_t d = 30000u, x;
  if (mag.present && rates.mag_period_ms && (x = mag_due - now) < d)
    d = x;
  if (rates.range_period_ms && !sonar_active() && (x = range_due - now) < d)
    d = x;
  clock_wake_in(now, d);
}

int main(void) {
  wdt_enable(WDTO_500MS);
  boot();
  set_sleep_mode(SLEEP_MODE_IDLE);
  for (;;) {
    clock_work = 0;
    wdt_reset();
    uint32_t t0 = clock_us();
    service_bus(t0);
    service_range(t0);
    service_rx();
    if (rates_pending && (!imu_streaming() || imu_block_at_boundary(&imu)))
      apply_rates(t0);
    uint32_t now = clock_us(), t;
    service_identify(now);
    if (periodic_due(&status_due, (uint32_t)rates.status_period_ds * 100000u, now, &t))
      send_status(now, 1);
    arm_wake(now);
    load_pass(&load, t0, clock_us());
    /* sleep until an interrupt brings work (the UART and TWI interrupts
     * that only move bytes wake the core too: back to sleep then) */
    cli();
    while (!clock_work) {
      sleep_enable();
      sei(); /* the instruction after sei runs first: no wake-up is lost */
      sleep_cpu();
      sleep_disable();
      cli();
    }
    sei();
  }
}
