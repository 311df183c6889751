/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The emulated rig: simavr running the firmware, with the parts wired as
 * on the real board -- I2C on PC4/PC5 (MPU6050, magnetometer), UART0 to
 * the APC-220, HC-SR04 TRIG on PB1 and ECHO on PB0 (ICP1), LED on PB5.
 * This is the only file that talks to simavr; the parts are plain C.
 */
#ifndef RIG_BOARD_H
#define RIG_BOARD_H

#include <stdint.h>
#include <stdio.h>

#include "sim_apc220.h"
#include "sim_hcsr04.h"
#include "sim_hmc5883l.h"
#include "sim_i2c.h"
#include "sim_mpu6050.h"
#include "sim_qmc5883l.h"
#include "sim_radio.h"
#include "sim_world.h"

struct avr_t;
struct avr_irq_t;

typedef enum { RIG_MAG_GY87 = 0, RIG_MAG_DIRECT, RIG_MAG_QMC, RIG_MAG_NONE } rig_mag_wiring;
typedef enum { RIG_HANG_HOLD = 0, RIG_HANG_SILENT } rig_hang_mode;

typedef struct {
  const char *firmware;   /* NULL: none (with a bootloader: an erased application) */
  const char *bootloader; /* Intel hex of a boot-section bootloader (Optiboot), or NULL */
  long flash_stuck;       /* a flash byte that cannot be programmed (reads 0xFF), or -1 */
  const char *mcu;        /* NULL: from the ELF, else atmega328p */
  uint32_t freq;          /* 0: from the ELF, else 16 MHz */
  uint64_t seed;
  sim_world_cfg world;
  sim_mpu6050_cfg mpu;
  sim_mag_cfg mag;
  rig_mag_wiring mag_wiring;
  int range_connected;
  double echo_delay_s, no_target_s;
  double hang_at;  /* < 0: never */
  double hang_for; /* < 0: until the firmware clocks SCL 9 times; inf: never */
  rig_hang_mode hang_mode;
  sim_radio_cfg radio;
  sim_apc220 modules; /* the two APC-220s' settings at power-on */
} rig_board_cfg;

/* a queue of bytes between the board and the host side */
#define RIG_BYTEQ 65536u
typedef struct {
  uint8_t b[RIG_BYTEQ];
  uint32_t head, count;
} rig_byteq;

int rig_byteq_put(rig_byteq *q, uint8_t v);
int rig_byteq_get(rig_byteq *q, uint8_t *v);

typedef struct rig_board {
  rig_board_cfg cfg;
  struct avr_t *avr;
  void *elf; /* simavr's elf_firmware_t, kept to be freed */
  double freq;
  sim_i2c_bus bus;
  sim_mpu6050 mpu;
  sim_hmc5883l hmc;
  sim_qmc5883l qmc;
  sim_i2c_dev mag_dev; /* the HMC5883L's bus entry with the wiring's reachability */
  sim_hcsr04 sonar;
  sim_radio radio;
  sim_apc220 modules;     /* settings and the ground module's SET */
  char link_problem[160]; /* why the radios do not hear each other, or "" */
  double firmware_baud;   /* the rig UART's rate (UBRR), 0 before it is set */
  double config_answer_t; /* when the pending configuration answer starts */
  char config_answer[RS_APC220_LINE_MAX];
  size_t config_answer_len, config_answer_sent;
  /* TWI glue */
  struct avr_irq_t *twi_in; /* to the AVR's TWI */
  int twi_last;             /* last master action: 1 SLA+W, 2 SLA+R, 3 data */
  void *twi_vector;         /* the TWI interrupt vector, for the TWINT fix */
  uint32_t twint_fixes, twsr_fixes;
  /* Timer1's flags, for the TIFR1 fix: each vector and when it was last cleared */
  struct rig_t1_flag {
    struct rig_board *board;
    void *vector;        /* simavr's avr_int_vector_t */
    uint64_t cleared_at; /* cycle */
  } t1_flags[4];
  uint32_t tifr_fixes;
  /* hung bus */
  int hung, hang_done;
  uint32_t scl_edges;
  int scl_level;
  double hang_started;
  uint32_t hang_suppressed;
  /* UART */
  struct avr_irq_t *uart_in;
  void *uart; /* simavr's avr_uart_t of UART0 */
  int uart_xoff;
  uint32_t rig_rx_dropped; /* uplink bytes the rig's UART was not ready for */
  double uplink_next_t;    /* ground UART pacing of host bytes into the radio */
  rig_byteq to_host;       /* downlink bytes out of the ground radio */
  rig_byteq from_host;     /* uplink bytes waiting for the ground UART */
  /* pins */
  struct avr_irq_t *echo_pin;
  uint32_t led_toggles;
  int led;
  int trig_level;
  /* resets (simavr's reset restarts the cycle count and drops every timer) */
  void (*core_reset)(struct avr_t *avr);
  int reset_pending;
  uint64_t reset_cycle; /* the cycle count when it happened */
  uint32_t resets_external, resets_other;
  uint32_t boot_addr; /* the bootloader's first byte, 0 without one */
  /* truth output */
  FILE *truth;
  double truth_period;
  uint64_t truth_rows;
  char error[512];
} rig_board;

/* Loads the firmware and wires the parts. 0, or -1 with b->error set. */
int rig_board_init(rig_board *b, const rig_board_cfg *cfg);
void rig_board_free(rig_board *b);
/* Simulated time, s since power-on. */
double rig_board_time(const rig_board *b);
/* Runs until simulated time t. 0, or -1 when the AVR stopped (b->error). */
int rig_board_run_until(rig_board *b, double t);
/* At the end of a run: what the radio still has to put out goes to the
 * host queue. */
void rig_board_finish(rig_board *b);
/* The CSV's header: comment lines with the set-up, then the columns. */
void rig_board_truth_header(rig_board *b);
/* One truth row at time t (the board's timer calls it). */
void rig_board_truth_row(rig_board *b, double t);
/* Starts writing the truth CSV (header comments included). */
void rig_board_truth_start(rig_board *b, FILE *f, double rate_hz);
/* The summary for --stats (JSON) and for the end of the run. */
void rig_board_write_stats(const rig_board *b, FILE *f);
void rig_board_summary(const rig_board *b, FILE *f);
void rig_board_cfg_default(rig_board_cfg *c);
/* The reset pin pulsed (the Uno's auto-reset when its USB port is opened):
 * the MCU restarts at its reset vector (the bootloader's, with one) with
 * EXTRF in MCUSR. */
void rig_board_external_reset(rig_board *b);
/* The ground APC-220's SET pin: low (1) for configuration mode, high (0)
 * to apply the settings. */
void rig_board_radio_set(rig_board *b, int low);
/* The baud the ground radio's UART talks at now (its configuration mode:
 * 9600), and whether a rate was chosen for it (else it follows the
 * firmware's and the host's rate is not checked). */
double rig_board_ground_baud(const rig_board *b, int *chosen);

#endif
