/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * probe: a test firmware for the emulated board (not the rig firmware).
 * A line protocol on UART0 at 9600 8N1 that exposes the bus and pins as
 * the real ATmega328P sees them, so tests can check each part's registers
 * through simavr exactly as firmware would:
 *
 *   P                 -> OK                    (alive)
 *   W aa rr [vv...]   -> ACK | NAK ss | TMO    write register(s) of 7-bit aa
 *   R aa rr n         -> D xx... | NAK ss      set pointer, repeated start, read n
 *   Q aa n            -> D xx... | NAK ss      read n from the current pointer
 *   X aa              -> X ss ss               START and SLA+W status codes
 *   E                 -> E us | E none         HC-SR04: trigger, time the echo (ICP1)
 *   T                 -> T ms                  uptime
 *   S ms              -> OK                    wait
 *   C                 -> OK                    bus recovery: 9 SCL clocks, STOP
 *   F                 -> F kept|lost cleared|stuck  Timer1's overflow flag when
 *                                              another TIFR1 flag is cleared, then its own
 *
 * Values are hex except n, ms and us. TWI is polled with timeouts, written
 * for the real TWI (TWINT cleared by writing 1, datasheet status codes).
 */
#include <avr/io.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "avr_mcu_section.h"
AVR_MCU(F_CPU, "atmega328p");

static void uart_init(void) {
  UBRR0H = 0;
  UBRR0L = (uint8_t)(F_CPU / 16 / 9600 - 1);
  UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);
  UCSR0B = (1 << RXEN0) | (1 << TXEN0);
}

static void putc_(char c) {
  while (!(UCSR0A & (1 << UDRE0)))
    ;
  UDR0 = (uint8_t)c;
}

static void puts_(const char *s) {
  while (*s)
    putc_(*s++);
}

static void puthex(uint8_t v) {
  static const char h[] = "0123456789abcdef";
  putc_(h[v >> 4]);
  putc_(h[v & 15]);
}

static void putdec(uint32_t v) {
  char b[11];
  int i = 10;
  b[i] = 0;
  do {
    b[--i] = (char)('0' + v % 10);
    v /= 10;
  } while (v);
  puts_(b + i);
}

/* ---- time: Timer0 overflows at 1.024 ms (prescaler 64) ------------------ */
static volatile uint32_t ms_count;
static uint8_t last_tcnt0;
static void time_init(void) { TCCR0B = (1 << CS01) | (1 << CS00); }
static uint32_t ticks4us; /* 4 µs ticks since boot, polled */
static void time_poll(void) {
  uint8_t n = TCNT0;
  ticks4us += (uint8_t)(n - last_tcnt0);
  last_tcnt0 = n;
}
static uint32_t millis_(void) {
  time_poll();
  return ticks4us / 250;
}
static void wait_ms(uint32_t ms) {
  uint32_t t0 = millis_();
  while (millis_() - t0 < ms)
    ;
}

/* ---- TWI, polled, 400 kHz --------------------------------------------- */
static uint8_t tw_status;
static int tw_wait(void) {
  for (uint16_t i = 0; i < 20000; i++)
    if (TWCR & (1 << TWINT)) {
      tw_status = TWSR & 0xF8;
      return 0;
    }
  tw_status = 0xFF;
  return -1;
}
static int tw_start(void) {
  TWCR = (1 << TWINT) | (1 << TWSTA) | (1 << TWEN);
  return tw_wait();
}
static void tw_stop(void) { TWCR = (1 << TWINT) | (1 << TWSTO) | (1 << TWEN); }
static int tw_send(uint8_t b) {
  TWDR = b;
  TWCR = (1 << TWINT) | (1 << TWEN);
  return tw_wait();
}
static int tw_recv(int ack, uint8_t *b) {
  TWCR = (1 << TWINT) | (1 << TWEN) | (ack ? (1 << TWEA) : 0);
  if (tw_wait())
    return -1;
  *b = TWDR;
  return 0;
}
static void tw_init(void) {
  TWSR = 0;
  TWBR = (uint8_t)((F_CPU / 400000UL - 16) / 2);
  TWCR = (1 << TWEN);
}

static void report_fail(void) {
  if (tw_status == 0xFF) {
    puts_("TMO\n");
  } else {
    puts_("NAK ");
    puthex(tw_status);
    putc_('\n');
  }
  tw_stop();
}

/* ---- command parsing ---------------------------------------------------- */
static char line[96];
static uint8_t args[40];
static int nargs;

static int parse_args(const char *p, int base) {
  nargs = 0;
  while (*p && nargs < 40) {
    while (*p == ' ')
      p++;
    if (!*p)
      break;
    char *end;
    long v = strtol(p, &end, base);
    if (end == p)
      return -1;
    args[nargs++] = (uint8_t)v;
    p = end;
  }
  return 0;
}

static void cmd_write(void) {
  if (nargs < 2) {
    puts_("ERR\n");
    return;
  }
  if (tw_start() || tw_send((uint8_t)(args[0] << 1)) || tw_status != 0x18) {
    report_fail();
    return;
  }
  for (int i = 1; i < nargs; i++)
    if (tw_send(args[i]) || tw_status != 0x28) {
      report_fail();
      return;
    }
  tw_stop();
  puts_("ACK\n");
}

static void read_n(uint8_t addr, uint8_t n) {
  static uint8_t buf[32];
  if (n > 32)
    n = 32;
  if (tw_send((uint8_t)(addr << 1 | 1)) || tw_status != 0x40) {
    report_fail();
    return;
  }
  for (uint8_t i = 0; i < n; i++)
    if (tw_recv(i + 1 < n, &buf[i])) {
      report_fail();
      return;
    }
  tw_stop();
  puts_("D");
  for (uint8_t i = 0; i < n; i++) {
    putc_(' ');
    puthex(buf[i]);
  }
  putc_('\n');
}

static void cmd_read(void) {
  if (nargs != 3) {
    puts_("ERR\n");
    return;
  }
  if (tw_start() || tw_send((uint8_t)(args[0] << 1)) || tw_status != 0x18 || tw_send(args[1]) ||
      tw_status != 0x28) {
    report_fail();
    return;
  }
  if (tw_start() || tw_status != 0x10) { /* repeated start */
    report_fail();
    return;
  }
  read_n(args[0], args[2]);
}

static void cmd_query(void) {
  if (nargs != 2) {
    puts_("ERR\n");
    return;
  }
  if (tw_start()) {
    report_fail();
    return;
  }
  read_n(args[0], args[1]);
}

static void cmd_status(void) {
  uint8_t s1, s2;
  tw_start();
  s1 = tw_status;
  tw_send((uint8_t)(args[0] << 1));
  s2 = tw_status;
  tw_stop();
  puts_("X ");
  puthex(s1);
  putc_(' ');
  puthex(s2);
  putc_('\n');
}

/* Timer1's flags: writing a 1 to one TIFR1 flag clears that flag only */
static void cmd_flags(void) {
  TCCR1A = 0;
  TCCR1B = (1 << CS10); /* clk/1: a wrap every 4.1 ms */
  TIFR1 = 0xFF;
  uint16_t n = 0;
  while (!(TIFR1 & (1 << TOV1)))
    if (++n == 0) {
      puts_("F none\n");
      return;
    }
  TIFR1 = (1 << ICF1);
  uint8_t kept = TIFR1 & (1 << TOV1);
  TIFR1 = (1 << TOV1);
  uint8_t cleared = !(TIFR1 & (1 << TOV1));
  puts_(kept ? "F kept" : "F lost");
  puts_(cleared ? " cleared\n" : " stuck\n");
}

/* HC-SR04: TRIG PB1, ECHO PB0 = ICP1; Timer1 at prescaler 64 (4 µs) */
static void cmd_echo(void) {
  TCCR1A = 0;
  TCCR1B = (1 << ICES1) | (1 << CS11) | (1 << CS10);
  TIFR1 = (1 << ICF1) | (1 << TOV1);
  PORTB |= (1 << PB1);
  uint16_t t0 = TCNT1;
  while ((uint16_t)(TCNT1 - t0) < 4) /* >= 12 µs */
    ;
  PORTB &= (uint8_t) ~(1 << PB1);
  uint16_t start = TCNT1;
  while (!(TIFR1 & (1 << ICF1)))
    if ((uint16_t)(TCNT1 - start) > 25000) { /* 100 ms */
      puts_("E none\n");
      return;
    }
  uint16_t rise = ICR1;
  TCCR1B = (1 << CS11) | (1 << CS10); /* falling edge next */
  TIFR1 = (1 << ICF1);
  while (!(TIFR1 & (1 << ICF1)))
    if ((uint16_t)(TCNT1 - rise) > 25000) {
      puts_("E stuck\n");
      return;
    }
  uint16_t fall = ICR1;
  puts_("E ");
  putdec((uint32_t)(uint16_t)(fall - rise) * 4);
  putc_('\n');
}

static void cmd_recover(void) {
  TWCR = 0; /* release the pins to the port */
  DDRC &= (uint8_t) ~((1 << PC4) | (1 << PC5));
  PORTC &= (uint8_t) ~((1 << PC4) | (1 << PC5));
  for (int i = 0; i < 9; i++) {
    DDRC |= (1 << PC5); /* SCL low */
    for (volatile int d = 0; d < 20; d++)
      ;
    DDRC &= (uint8_t) ~(1 << PC5); /* released: high */
    for (volatile int d = 0; d < 20; d++)
      ;
  }
  tw_init();
  tw_stop();
  puts_("OK\n");
}

static void execute(void) {
  char c = line[0];
  const char *rest = line + 1;
  switch (c) {
  case 'P': puts_("OK\n"); break;
  case 'W':
    if (parse_args(rest, 16) == 0)
      cmd_write();
    else
      puts_("ERR\n");
    break;
  case 'R':
    if (parse_args(rest, 16) == 0 && nargs == 3) {
      uint8_t n = (uint8_t)strtol(strrchr(line, ' ') + 1, NULL, 10);
      args[2] = n;
      cmd_read();
    } else {
      puts_("ERR\n");
    }
    break;
  case 'Q':
    if (parse_args(rest, 16) == 0 && nargs == 2) {
      args[1] = (uint8_t)strtol(strrchr(line, ' ') + 1, NULL, 10);
      cmd_query();
    } else {
      puts_("ERR\n");
    }
    break;
  case 'X':
    if (parse_args(rest, 16) == 0 && nargs == 1)
      cmd_status();
    else
      puts_("ERR\n");
    break;
  case 'E': cmd_echo(); break;
  case 'F': cmd_flags(); break;
  case 'T':
    puts_("T ");
    putdec(millis_());
    putc_('\n');
    break;
  case 'S':
    wait_ms((uint32_t)strtol(rest, NULL, 10));
    puts_("OK\n");
    break;
  case 'C': cmd_recover(); break;
  default: puts_("ERR\n");
  }
}

int main(void) {
  DDRB = (1 << PB1) | (1 << PB5); /* TRIG and LED out, ECHO in, no pull-up */
  PORTB = 0;
  uart_init();
  time_init();
  tw_init();
  puts_("probe ready\n");
  uint8_t n = 0;
  for (;;) {
    time_poll();
    if (!(UCSR0A & (1 << RXC0)))
      continue;
    char c = (char)UDR0;
    if (c == '\r')
      continue;
    if (c == '\n') {
      line[n] = 0;
      if (n)
        execute();
      n = 0;
      PORTB ^= (1 << PB5);
    } else if (n < sizeof line - 1) {
      line[n++] = c;
    }
  }
}
