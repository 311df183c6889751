/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "board.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "avr_ioport.h"
#include "avr_timer.h"
#include "avr_twi.h"
#include "avr_uart.h"
#include "sim_avr.h"
#include "sim_elf.h"
#include "sim_ihex.h"
#include "sim_io.h"
#include "sim_flight.h"

/* ATmega328P I/O addresses (data space) */
#define R_TWSR 0xB9
#define R_TWCR 0xBC
#define R_TIFR1 0x36
#define TWCR_TWINT 0x80
#define TWCR_TWEN 0x04
#define R_DDRC 0x27
#define R_PORTC 0x28
#define R_UCSR0B 0xC1
#define UCSR0B_RXEN 0x10
#define R_UBRR0L 0xC4
#define R_UBRR0H 0xC5
#define R_UCSR0A 0xC0
#define R_UCSR0C 0xC2

#define TICK_S 250e-6 /* the board's housekeeping period */

static void set_error(rig_board *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(b->error, sizeof b->error, fmt, ap);
  va_end(ap);
}

int rig_byteq_put(rig_byteq *q, uint8_t v) {
  if (q->count >= RIG_BYTEQ)
    return -1;
  q->b[(q->head + q->count++) % RIG_BYTEQ] = v;
  return 0;
}

int rig_byteq_get(rig_byteq *q, uint8_t *v) {
  if (!q->count)
    return -1;
  *v = q->b[q->head];
  q->head = (q->head + 1) % RIG_BYTEQ;
  q->count--;
  return 0;
}

double rig_board_time(const rig_board *b) { return (double)b->avr->cycle / b->freq; }

static avr_cycle_count_t cycles_at(const rig_board *b, double t) {
  double c = floor(t * b->freq + 0.5);
  return c <= (double)b->avr->cycle ? 0 : (avr_cycle_count_t)c - b->avr->cycle;
}

static avr_io_t *find_io(avr_t *avr, const char *kind) {
  for (avr_io_t *io = avr->io_port; io; io = io->next)
    if (io->kind && !strcmp(io->kind, kind))
      return io;
  return NULL;
}

/* ---- TWI: the bus, simavr 1.6's bugs, the hung-bus fault --------------- */

static void twi_reply(rig_board *b, uint8_t msg, uint8_t addr, uint8_t data) {
  avr_raise_irq(b->twi_in, avr_twi_irq_msg(msg, addr, data));
}

/* Messages from the AVR's TWI master. A part answers synchronously: an ACK
 * message for an address or written byte it accepts, a READ message with
 * the byte asked for; silence is a NACK. */
static void twi_from_avr(struct avr_irq_t *irq, uint32_t value, void *param) {
  rig_board *b = param;
  avr_twi_msg_irq_t m;
  m.u.v = value;
  double t = rig_board_time(b);
  if (b->hung && b->cfg.hang_mode == RIG_HANG_HOLD)
    return; /* a held bus: nothing gets through */
  if (m.u.twi.msg & TWI_COND_STOP)
    sim_i2c_stop(&b->bus, t);
  if (m.u.twi.msg & TWI_COND_START) {
    b->twi_last = (m.u.twi.addr & 1) ? 2 : 1;
    if (sim_i2c_start(&b->bus, t, m.u.twi.addr))
      twi_reply(b, TWI_COND_ACK, m.u.twi.addr, 1);
  }
  if (m.u.twi.msg & TWI_COND_WRITE) {
    b->twi_last = 3;
    if (sim_i2c_write(&b->bus, t, m.u.twi.data))
      twi_reply(b, TWI_COND_ACK, m.u.twi.addr, 1);
  }
  if (m.u.twi.msg & TWI_COND_READ) {
    b->twi_last = 3;
    uint8_t v = sim_i2c_read(&b->bus, t, (m.u.twi.msg & TWI_COND_ACK) != 0);
    twi_reply(b, TWI_COND_READ, m.u.twi.addr, v);
  }
}

/* While the bus is held, TWINT never rises: undo it right after simavr
 * raised it (a zero-delay timer runs before interrupts are serviced). */
static avr_cycle_count_t twi_hold_timer(struct avr_t *avr, avr_cycle_count_t when, void *param) {
  rig_board *b = param;
  avr_twi_t *twi = b->twi_vector;
  avr->data[R_TWCR] &= (uint8_t)~TWCR_TWINT;
  if (twi)
    avr_clear_interrupt(avr, &twi->twi);
  b->hang_suppressed++;
  return 0;
}

static void twi_status(struct avr_irq_t *irq, uint32_t value, void *param) {
  rig_board *b = param;
  uint8_t st = (uint8_t)(value & 0xF8);
  if (b->hung && b->cfg.hang_mode == RIG_HANG_HOLD && st != 0xF8) {
    avr_cycle_timer_register(b->avr, 0, twi_hold_timer, b);
    return;
  }
  /* simavr 1.6 reports SLA+W as "data sent" (0x28/0x30); a real TWI says
   * 0x18/0x20, which is what the firmware must handle */
  if (b->twi_last == 1 && (st == 0x28 || st == 0x30)) {
    b->avr->data[R_TWSR] = (uint8_t)((b->avr->data[R_TWSR] & 0x07) | (st == 0x28 ? 0x18 : 0x20));
    b->twsr_fixes++;
  }
}

/* simavr 1.6 on megax8 does not clear TWINT when a 1 is written to it;
 * this hook runs after simavr's own TWCR handler and does. */
static void twcr_fix(struct avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param) {
  rig_board *b = param;
  if ((v & TWCR_TWINT) && (avr->data[R_TWCR] & TWCR_TWINT)) {
    avr->data[R_TWCR] &= (uint8_t)~TWCR_TWINT;
    b->twint_fixes++;
  }
}

/* ---- Timer1: simavr 1.6's TIFR1 ------------------------------------------ */

/* simavr 1.6 clears every pending Timer1 flag on any write to TIFR1, where
 * an AVR clears only those written as 1: the firmware's TIFR1 = ICF1 (or
 * OCF1B) then lost an overflow flagged a moment before (its clock stepped
 * back 32.8 ms and an echo timed across it read as no echo) or an IMU tick.
 * Each vector's clears are noted (cycle); after simavr's TIFR1 handler, the
 * ones it cleared in this write without a 1 written to them are raised
 * again. */
static void t1_flag_pending(struct avr_irq_t *irq, uint32_t value, void *param) {
  struct rig_t1_flag *f = param;
  if (!value)
    f->cleared_at = f->board->avr->cycle;
}

static void tifr1_fix(struct avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param) {
  rig_board *b = param;
  for (int i = 0; i < 4; i++) {
    struct rig_t1_flag *f = &b->t1_flags[i];
    avr_int_vector_t *vec = f->vector;
    if (!vec || f->cleared_at != avr->cycle || vec->raised.reg != addr)
      continue;
    if (v & (1u << vec->raised.bit))
      continue; /* written as 1: cleared as it should be */
    avr_raise_interrupt(avr, vec);
    b->tifr_fixes++;
  }
}

static void timer1_fix_install(rig_board *b) {
  avr_timer_t *t1 = NULL;
  for (avr_io_t *io = b->avr->io_port; io && !t1; io = io->next)
    if (io->kind && !strcmp(io->kind, "timer") && ((avr_timer_t *)io)->name == '1')
      t1 = (avr_timer_t *)io;
  if (!t1)
    return;
  avr_int_vector_t *vecs[4] = {&t1->overflow, &t1->icr, &t1->comp[AVR_TIMER_COMPA].interrupt,
                               &t1->comp[AVR_TIMER_COMPB].interrupt};
  for (int i = 0; i < 4; i++) {
    b->t1_flags[i] = (struct rig_t1_flag){.board = b, .vector = vecs[i], .cleared_at = UINT64_MAX};
    avr_irq_register_notify(vecs[i]->irq + AVR_INT_IRQ_PENDING, t1_flag_pending, &b->t1_flags[i]);
  }
  avr_register_io_write(b->avr, R_TIFR1, tifr1_fix, b);
}

/* The sensor boards' pull-ups hold SDA and SCL high; a slave stuck
 * mid-byte pulls SDA low, which the firmware sees on PINC when it looks. */
static void sda_drive(rig_board *b, int low) {
  avr_ioport_external_t ext = {.name = 'C', .mask = 0x30, .value = low ? 0x20 : 0x30};
  avr_ioctl(b->avr, AVR_IOCTL_IOPORT_SET_EXTERNAL('C'), &ext);
  if (low || !(b->avr->data[R_DDRC] & 0x10))
    avr_raise_irq(avr_io_getirq(b->avr, AVR_IOCTL_IOPORT_GETIRQ('C'), 4), low ? 0 : 1);
}

static void hang_release(rig_board *b) {
  b->hung = 0;
  b->hang_done = 1;
  b->bus.silent = 0;
  if (b->cfg.hang_mode == RIG_HANG_HOLD)
    sda_drive(b, 0);
}

/* SCL as a GPIO (bus recovery): low when driven low */
static void scl_update(rig_board *b) {
  avr_t *avr = b->avr;
  if (avr->data[R_TWCR] & TWCR_TWEN)
    return; /* the TWI owns the pin */
  int low = (avr->data[R_DDRC] & 0x20) && !(avr->data[R_PORTC] & 0x20);
  int level = !low;
  if (b->scl_level && !level && b->hung) {
    b->scl_edges++;
    if (b->cfg.hang_for < 0 && b->scl_edges >= 9)
      hang_release(b); /* the stuck slave has clocked its byte out */
  }
  b->scl_level = level;
}

static void scl_pin_hook(struct avr_irq_t *irq, uint32_t value, void *param) { scl_update(param); }

static void hang_check(rig_board *b, double t) {
  const rig_board_cfg *c = &b->cfg;
  if (!b->hung && !b->hang_done && c->hang_at >= 0 && t >= c->hang_at) {
    b->hung = 1;
    b->hang_started = t;
    b->scl_edges = 0;
    b->bus.silent = c->hang_mode == RIG_HANG_SILENT;
    if (c->hang_mode == RIG_HANG_HOLD) {
      sim_i2c_stop(&b->bus, t); /* the transfer in progress never ends */
      sda_drive(b, 1);
    }
  }
  if (!b->hung)
    return;
  /* (without a duration, scl_update lets go after nine SCL clocks) */
  if (c->hang_for >= 0 && !isinf(c->hang_for) && t >= b->hang_started + c->hang_for)
    hang_release(b);
}

/* ---- the APC-220 modules' settings ---------------------------------------- */

/* The settings decide the link: the air rate, each UART's rate, and
 * whether the radios hear each other at all. A module whose UART rate was
 * never chosen follows the firmware's (as a pair set up for the rig is). */
static void radio_link_update(rig_board *b) {
  sim_apc220 *m = &b->modules;
  sim_radio_cfg *rc = &b->radio.cfg;
  double fw = b->firmware_baud > 0 ? b->firmware_baud : 9600;
  rc->uart_bps = m->rig.uart_auto ? fw : m->rig.s.uart_baud;
  rc->ground_uart_bps = m->ground.uart_auto ? rc->uart_bps : m->ground.s.uart_baud;
  if (!m->config)
    rc->air_bps = m->ground.s.air_bps;
  char why[sizeof b->link_problem];
  const char *p = sim_apc220_link_problem(m, b->firmware_baud, why, sizeof why);
  rc->silent = p != NULL;
  snprintf(b->link_problem, sizeof b->link_problem, "%s", p ? p : "");
}

void rig_board_radio_set(rig_board *b, int low) {
  if ((low != 0) == b->modules.config)
    return;
  sim_apc220_set(&b->modules, low);
  b->config_answer_len = b->config_answer_sent = 0;
  radio_link_update(b);
}

double rig_board_ground_baud(const rig_board *b, int *chosen) {
  if (chosen)
    *chosen = b->modules.config || !b->modules.ground.uart_auto;
  if (b->modules.config)
    return RS_APC220_CONFIG_BAUD;
  return b->radio.cfg.ground_uart_bps;
}

/* A byte from the host while the ground module is in configuration mode:
 * its answer goes out on the same UART a moment after the line ends. */
static void config_from_host(rig_board *b, double t, uint8_t v) {
  char answer[RS_APC220_LINE_MAX];
  size_t n = sim_apc220_config_byte(&b->modules, v, answer, sizeof answer);
  if (n) {
    memcpy(b->config_answer, answer, n);
    b->config_answer_len = n;
    b->config_answer_sent = 0;
    b->config_answer_t = t + SIM_APC220_ANSWER_DELAY_S;
  }
}

static void config_to_host(rig_board *b, double t) {
  double bt = 10.0 / RS_APC220_CONFIG_BAUD;
  while (b->config_answer_sent < b->config_answer_len &&
         b->config_answer_t + b->config_answer_sent * bt <= t)
    rig_byteq_put(&b->to_host, (uint8_t)b->config_answer[b->config_answer_sent++]);
}

/* ---- UART ---------------------------------------------------------------- */

static void uart_from_avr(struct avr_irq_t *irq, uint32_t value, void *param) {
  rig_board *b = param;
  sim_radio_input(&b->radio, SIM_RADIO_DOWN, rig_board_time(b), (uint8_t)value);
}

static void uart_xon(struct avr_irq_t *irq, uint32_t value, void *param) {
  ((rig_board *)param)->uart_xoff = 0;
}

static void uart_xoff(struct avr_irq_t *irq, uint32_t value, void *param) {
  ((rig_board *)param)->uart_xoff = value != 0;
}

/* simavr 1.6 times a UART byte as start + data + parity + stop even with
 * no parity (11 bits at 8N1); set the frame time from the real format */
static void uart_timing_fix(struct avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param) {
  rig_board *b = param;
  avr_uart_t *u = b->uart;
  if (addr == R_UCSR0C)
    avr->data[addr] = v; /* simavr keeps no handler of its own here */
  uint32_t ubrr = avr->data[R_UBRR0L] | ((uint32_t)(avr->data[R_UBRR0H] & 0x0F) << 8);
  uint32_t div = (avr->data[R_UCSR0A] & 0x02) ? 8 : 16;
  uint8_t c = avr->data[R_UCSR0C];
  int bits = 1 + (5 + ((c >> 1) & 3)) + (((c >> 4) & 3) ? 1 : 0) + ((c & 0x08) ? 2 : 1);
  u->cycles_per_byte = (avr_cycle_count_t)div * (ubrr + 1) * (avr_cycle_count_t)bits;
  b->firmware_baud = b->freq / ((double)div * (ubrr + 1));
  radio_link_update(b);
}

static void uplink_to_avr(rig_board *b, uint8_t v) {
  if (!(b->avr->data[R_UCSR0B] & UCSR0B_RXEN) || b->uart_xoff) {
    b->rig_rx_dropped++; /* a real UART would overrun or not listen */
    return;
  }
  avr_raise_irq(b->uart_in, v);
}

/* ---- pins: HC-SR04 and LED --------------------------------------------- */

static avr_cycle_count_t echo_rise(struct avr_t *avr, avr_cycle_count_t when, void *param) {
  rig_board *b = param;
  avr_raise_irq(b->echo_pin, 1);
  return 0;
}

static avr_cycle_count_t echo_fall(struct avr_t *avr, avr_cycle_count_t when, void *param) {
  rig_board *b = param;
  avr_raise_irq(b->echo_pin, 0);
  return 0;
}

static void trig_hook(struct avr_irq_t *irq, uint32_t value, void *param) {
  rig_board *b = param;
  double rise, fall, t = rig_board_time(b);
  if (sim_hcsr04_trig(&b->sonar, t, value != 0, &rise, &fall)) {
    avr_cycle_timer_register(b->avr, cycles_at(b, rise), echo_rise, b);
    avr_cycle_timer_register(b->avr, cycles_at(b, fall), echo_fall, b);
  }
}

static void led_hook(struct avr_irq_t *irq, uint32_t value, void *param) {
  rig_board *b = param;
  int v = value != 0;
  if (v != b->led)
    b->led_toggles++;
  b->led = v;
}

/* ---- housekeeping tick ---------------------------------------------------- */

static avr_cycle_count_t tick(struct avr_t *avr, avr_cycle_count_t when, void *param) {
  rig_board *b = param;
  double t = (double)when / b->freq;
  hang_check(b, t);
  /* host bytes enter the ground radio at the ground UART's pace: to the
   * air, or to the module itself in configuration mode */
  double bt = 10.0 / rig_board_ground_baud(b, NULL);
  uint8_t v;
  if (b->uplink_next_t < t)
    b->uplink_next_t = t; /* an idle line: the next byte starts now */
  while (b->from_host.count && b->uplink_next_t <= t) {
    rig_byteq_get(&b->from_host, &v);
    if (b->modules.config)
      config_from_host(b, b->uplink_next_t, v);
    else
      sim_radio_input(&b->radio, SIM_RADIO_UP, b->uplink_next_t, v);
    b->uplink_next_t += bt;
  }
  config_to_host(b, t);
  sim_radio_advance(&b->radio, t);
  uint8_t buf[64];
  int n;
  while ((n = sim_radio_output(&b->radio, SIM_RADIO_DOWN, t, buf, sizeof buf)) > 0)
    for (int i = 0; i < n; i++)
      if (rig_byteq_put(&b->to_host, buf[i]))
        break; /* the host side is far behind: rig-sim reports it */
  while ((n = sim_radio_output(&b->radio, SIM_RADIO_UP, t, buf, sizeof buf)) > 0)
    for (int i = 0; i < n; i++)
      uplink_to_avr(b, buf[i]);
  return when + (avr_cycle_count_t)(TICK_S * b->freq);
}

static avr_cycle_count_t truth_tick(struct avr_t *avr, avr_cycle_count_t when, void *param) {
  rig_board *b = param;
  rig_board_truth_row(b, (double)when / b->freq);
  return when + (avr_cycle_count_t)floor(b->truth_period * b->freq + 0.5);
}

/* ---- set-up ----------------------------------------------------------------- */

static int mag_reachable(void *ctx) {
  rig_board *b = ctx;
  if (b->cfg.mag_wiring == RIG_MAG_GY87)
    return sim_mpu6050_bypass(&b->mpu);
  return 1;
}

void rig_board_cfg_default(rig_board_cfg *c) {
  memset(c, 0, sizeof *c);
  c->seed = 1;
  sim_world_cfg_default(&c->world);
  sim_mpu6050_cfg_default(&c->mpu);
  sim_mag_cfg_default(&c->mag);
  c->mag_wiring = RIG_MAG_GY87;
  c->range_connected = 1;
  c->echo_delay_s = 460e-6;
  c->no_target_s = 0.038;
  c->hang_at = -1;
  c->hang_for = -1;
  c->flash_stuck = -1;
  sim_radio_cfg_default(&c->radio);
  sim_apc220_init(&c->modules);
}

static void sleep_nothing(avr_t *avr, avr_cycle_count_t how_long) {
  (void)avr;
  (void)how_long; /* rig-sim paces simulated time itself */
}

static void quiet_logger(avr_t *avr, const int level, const char *fmt, va_list ap) {
  if (level <= LOG_ERROR) {
    fputs("rig-sim: simavr: ", stderr);
    vfprintf(stderr, fmt, ap);
  }
}

static int has_suffix(const char *s, const char *suffix) {
  size_t n = strlen(s), k = strlen(suffix);
  return n >= k && !strcasecmp(s + n - k, suffix);
}

/* An Intel hex image (what the Arduino IDE and avrdude work with) goes into
 * flash at its own addresses; it names no MCU or clock, so the defaults
 * (atmega328p, 16 MHz) or --mcu/--freq apply. Anything else is an ELF. */
static int read_firmware(const char *path, elf_firmware_t *fw) {
  if (!has_suffix(path, ".hex"))
    return elf_read_firmware(path, fw);
  enum { FLASH_MAX = 0x40000 }; /* the largest AVR's */
  uint8_t *flash = malloc(FLASH_MAX);
  uint32_t lo, hi;
  char err[160];
  if (!flash)
    return -1;
  memset(flash, 0xFF, FLASH_MAX); /* erased flash */
  if (sim_ihex_load(path, flash, FLASH_MAX, &lo, &hi, err, sizeof err) != 0) {
    fprintf(stderr, "rig-sim: %s\n", err);
    free(flash);
    return -1;
  }
  fw->flash = flash;
  fw->flashsize = hi;
  fw->flashbase = 0;
  return 0;
}

/* The bootloader into the boot section, where the Uno's fuses (BOOTRST,
 * 256 words) start the MCU at every reset; the application, if any, stays
 * below it. */
static int load_bootloader(rig_board *b, const char *path) {
  uint32_t lo, hi;
  char err[160];
  if (sim_ihex_load(path, b->avr->flash, b->avr->flashend + 1, &lo, &hi, err, sizeof err)) {
    /* Debian 12's optiboot_atmega328.hex: see build-optiboot.sh */
    if (strstr(err, "past the flash"))
      set_error(b,
                "the bootloader %s does not fit the %u-byte flash (%s): no chip can hold "
                "it, and avrdude would not burn it. Debian 12's optiboot_atmega328.hex is "
                "532 bytes, over the Uno's 512-byte boot section; build one that fits with "
                "firmware-arduino/sim/build-optiboot.sh",
                path, (unsigned)b->avr->flashend + 1, err);
    else
      set_error(b, "cannot load the bootloader %s: %s", path, err);
    return -1;
  }
  b->boot_addr = lo;
  b->avr->reset_pc = lo;
  b->avr->pc = lo;
  b->avr->codeend = b->avr->flashend; /* the application may be written anywhere */
  return 0;
}

static avr_cycle_count_t tick(struct avr_t *avr, avr_cycle_count_t when, void *param);
static avr_cycle_count_t truth_tick(struct avr_t *avr, avr_cycle_count_t when, void *param);

/* simavr's reset (the watchdog's, the reset pin's) sets the cycle count
 * back to 0 and drops every cycle timer: note it, and put both right once
 * the reset is over (after_reset). */
static void on_core_reset(avr_t *avr) {
  rig_board *b = avr->custom.data;
  if (b->core_reset)
    b->core_reset(avr);
  b->reset_pending = 1;
  b->reset_cycle = avr->cycle;
}

static void after_reset(rig_board *b) {
  avr_t *avr = b->avr;
  b->reset_pending = 0;
  if (avr->cycle < b->reset_cycle)
    avr->cycle += b->reset_cycle; /* simulated time goes on */
  b->uart_xoff = 0;
  avr_cycle_timer_register(avr, (avr_cycle_count_t)(TICK_S * b->freq), tick, b);
  if (b->truth)
    avr_cycle_timer_register(avr, 1, truth_tick, b);
  avr_raise_irq(b->echo_pin, 0);
}

void rig_board_external_reset(rig_board *b) {
  avr_reset(b->avr);
  avr_regbit_set(b->avr, b->avr->reset_flags.extrf);
  after_reset(b);
  b->resets_external++;
}

int rig_board_init(rig_board *b, const rig_board_cfg *cfg) {
  memset(b, 0, sizeof *b);
  b->cfg = *cfg;
  const char *why = sim_radio_cfg_check(&cfg->radio);
  if (why) {
    set_error(b, "%s", why);
    return -1;
  }
  avr_global_logger_set(quiet_logger);
  elf_firmware_t *fwp = calloc(1, sizeof *fwp);
  if (!fwp) {
    set_error(b, "out of memory");
    return -1;
  }
  b->elf = fwp;
  elf_firmware_t fw;
  memset(&fw, 0, sizeof fw);
  if (cfg->firmware && read_firmware(cfg->firmware, &fw) != 0) {
    set_error(b,
              "cannot read the firmware %s (build it with ninja, or give --firmware "
              "FILE.elf or FILE.hex)",
              cfg->firmware);
    return -1;
  }
  const char *mcu = cfg->mcu ? cfg->mcu : (fw.mmcu[0] ? fw.mmcu : "atmega328p");
  b->avr = avr_make_mcu_by_name(mcu);
  if (!b->avr) {
    set_error(b, "simavr does not know the MCU '%s'", mcu);
    return -1;
  }
  avr_init(b->avr);
  b->avr->frequency = cfg->freq ? cfg->freq : (fw.frequency ? fw.frequency : 16000000);
  b->freq = b->avr->frequency;
  *fwp = fw; /* what elf_read_firmware allocated, freed at the end */
  if (fw.flash)
    avr_load_firmware(b->avr, &fw);
  b->avr->frequency = cfg->freq ? cfg->freq : (fw.frequency ? fw.frequency : 16000000);
  b->avr->sleep = sleep_nothing;
  b->avr->log = LOG_ERROR;
  avr_t *avr = b->avr;
  if (cfg->bootloader && load_bootloader(b, cfg->bootloader) != 0)
    return -1;
  /* the board follows the MCU's resets (watchdog, reset pin) */
  avr->custom.data = b;
  b->core_reset = avr->reset;
  avr->reset = on_core_reset;

  if (cfg->world.scenario == SIM_SCN_FLIGHT) {
    b->cfg.world.flight = sim_flight_new(cfg->world.flight_alt_m, cfg->world.airframe_path);
    if (!b->cfg.world.flight) {
      set_error(b, "the multicopter model (gcs/model) would not start");
      return -1;
    }
  }
  /* the parts */
  sim_i2c_init(&b->bus);
  sim_mpu6050_init(&b->mpu, &cfg->mpu, &b->cfg.world, cfg->seed);
  sim_i2c_attach(&b->bus, &b->mpu.dev);
  if (cfg->mag_wiring == RIG_MAG_GY87 || cfg->mag_wiring == RIG_MAG_DIRECT) {
    sim_hmc5883l_init(&b->hmc, &cfg->mag, &b->cfg.world, cfg->seed);
    b->mag_dev = b->hmc.dev;
    b->mag_dev.ctx = &b->hmc;
    if (cfg->mag_wiring == RIG_MAG_GY87) {
      b->mag_dev.reachable = mag_reachable;
      b->mag_dev.reach_ctx = b;
    }
    sim_i2c_attach(&b->bus, &b->mag_dev);
  } else if (cfg->mag_wiring == RIG_MAG_QMC) {
    sim_qmc5883l_init(&b->qmc, &cfg->mag, &b->cfg.world, cfg->seed);
    sim_i2c_attach(&b->bus, &b->qmc.dev);
  }
  sim_hcsr04_init(&b->sonar, &b->cfg.world);
  b->sonar.connected = cfg->range_connected;
  b->sonar.echo_delay_s = cfg->echo_delay_s;
  b->sonar.no_target_s = cfg->no_target_s;
  sim_radio_init(&b->radio, &cfg->radio, cfg->seed);
  b->modules = cfg->modules;
  b->modules.config = 0;
  radio_link_update(b);

  /* TWI */
  static const char *twi_names[1] = {"8>rig.twi"};
  b->twi_in = avr_alloc_irq(&avr->irq_pool, 0, 1, twi_names);
  avr_connect_irq(b->twi_in, avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT));
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT), twi_from_avr,
                          b);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_STATUS), twi_status,
                          b);
  avr_register_io_write(avr, R_TWCR, twcr_fix, b);
  timer1_fix_install(b);
  b->twi_vector = find_io(avr, "twi");
  b->scl_level = 1;
  avr_ioport_external_t pullups = {.name = 'C', .mask = 0x30, .value = 0x30};
  avr_ioctl(avr, AVR_IOCTL_IOPORT_SET_EXTERNAL('C'), &pullups);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('C'), 5), scl_pin_hook, b);
  avr_irq_register_notify(avr_iomem_getirq(avr, R_DDRC, NULL, AVR_IOMEM_IRQ_ALL), scl_pin_hook, b);

  /* UART0 to the radio */
  uint32_t flags = 0;
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                          uart_from_avr, b);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                          uart_xon, b);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                          uart_xoff, b);
  b->uart_in = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  b->uart = find_io(avr, "uart");
  if (b->uart) {
    avr_register_io_write(avr, R_UBRR0L, uart_timing_fix, b);
    avr_register_io_write(avr, R_UCSR0C, uart_timing_fix, b);
  }

  /* pins */
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 1), trig_hook, b);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 5), led_hook, b);
  b->echo_pin = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 0);
  avr_raise_irq(b->echo_pin, 0);

  avr_cycle_timer_register(avr, (avr_cycle_count_t)(TICK_S * b->freq), tick, b);
  return 0;
}

void rig_board_finish(rig_board *b) {
  /* bytes that have crossed the air leave the ground radio's UART: the
   * far end gets every frame the link counted as delivered */
  uint8_t buf[64];
  int n;
  while ((n = sim_radio_output(&b->radio, SIM_RADIO_DOWN, INFINITY, buf, sizeof buf)) > 0)
    for (int i = 0; i < n; i++)
      rig_byteq_put(&b->to_host, buf[i]);
}

void rig_board_truth_start(rig_board *b, FILE *f, double rate_hz) {
  b->truth = f;
  b->truth_period = 1.0 / rate_hz;
  rig_board_truth_header(b);
  avr_cycle_timer_register(b->avr, 1, truth_tick, b);
}

void rig_board_free(rig_board *b) {
  sim_flight_free(b->cfg.world.flight);
  b->cfg.world.flight = NULL;
  if (b->avr) {
    avr_terminate(b->avr);
    b->avr = NULL;
  }
  elf_firmware_t *fw = b->elf;
  if (fw) {
    free(fw->flash);
    free(fw->eeprom);
    for (uint32_t i = 0; fw->symbol && i < fw->symbolcount; i++)
      free(fw->symbol[i]);
    free(fw->symbol);
    free(fw);
    b->elf = NULL;
  }
}

int rig_board_run_until(rig_board *b, double t) {
  avr_t *avr = b->avr;
  avr_cycle_count_t end = (avr_cycle_count_t)floor(t * b->freq);
  while (avr->cycle < end) {
    int st = avr_run(avr);
    if (b->cfg.flash_stuck >= 0 && avr->flash[b->cfg.flash_stuck] != 0xFF)
      avr->flash[b->cfg.flash_stuck] = 0xFF; /* a worn cell: programming does not take */
    if (b->reset_pending) {                  /* the watchdog's */
      after_reset(b);
      b->resets_other++;
    }
    if (st == cpu_Done || st == cpu_Crashed) {
      set_error(b, "the AVR %s at %.6f s (pc 0x%04x)",
                st == cpu_Done ? "stopped (sleep with interrupts off)" : "crashed",
                rig_board_time(b), (unsigned)avr->pc);
      return -1;
    }
  }
  if (b->radio.error) {
    set_error(b, "%s", b->radio.error);
    return -1;
  }
  return 0;
}
