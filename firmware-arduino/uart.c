/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "clock.h"
#include "fw_config.h"

#define BAUD RS_BAUD
#include <util/setbaud.h>

#if (FW_RX_RING_SIZE & (FW_RX_RING_SIZE - 1u)) != 0
#error "FW_RX_RING_SIZE must be a power of two"
#endif

static txring *ring;
static uint8_t idle = 1; /* nothing sent yet counts as idle */
static uint8_t rx_buf[FW_RX_RING_SIZE];
static volatile uint8_t rx_head, rx_tail;
static volatile uint16_t rx_errors;

ISR(USART_UDRE_vect) {
  uint8_t b;
  if (txring_pop(ring, &b))
    UDR0 = b;
  else
    UCSR0B &= (uint8_t) ~(1u << UDRIE0);
}

ISR(USART_RX_vect) {
  uint8_t err = UCSR0A & (uint8_t)((1u << FE0) | (1u << DOR0));
  uint8_t b = UDR0;
  uint8_t next = (uint8_t)((rx_head + 1u) & (FW_RX_RING_SIZE - 1u));
  if (err || next == rx_tail) {
    rx_errors++; /* dropped: the decoder will reject the frame it was in */
    return;
  }
  rx_buf[rx_head] = b;
  rx_head = next;
  clock_work = 1;
}

void uart_init(txring *tx) {
  ring = tx;
  UBRR0H = UBRRH_VALUE;
  UBRR0L = UBRRL_VALUE;
#if USE_2X
  UCSR0A = (uint8_t)(1u << U2X0);
#else
  UCSR0A = 0;
#endif
  UCSR0C = (uint8_t)((1u << UCSZ01) | (1u << UCSZ00)); /* 8N1 */
  UCSR0B = (uint8_t)((1u << RXEN0) | (1u << TXEN0) | (1u << RXCIE0));
}

void uart_kick(void) { UCSR0B |= (uint8_t)(1u << UDRIE0); }

/* TXC0 (no interrupt) is set once the last byte has left the shift
 * register with nothing behind it; writing 1 clears it. */
uint8_t uart_take_idle(void) {
  uint8_t was = idle;
  idle = 0;
  if (txring_used(ring) == 0 && (UCSR0A & (1u << TXC0)))
    was = 1;
  /* FE0, DOR0 and UPE0 must be written as zero: keep only U2X0 */
  UCSR0A = (uint8_t)((UCSR0A & (1u << U2X0)) | (1u << TXC0));
  return was;
}

uint8_t uart_rx(uint8_t *b) {
  uint8_t t = rx_tail;
  if (t == rx_head)
    return 0;
  *b = rx_buf[t];
  rx_tail = (uint8_t)((t + 1u) & (FW_RX_RING_SIZE - 1u));
  return 1;
}

uint16_t uart_rx_errors(void) {
  uint16_t e;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { e = rx_errors; }
  return e;
}
