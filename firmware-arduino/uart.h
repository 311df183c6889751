/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * UART0 to the radio, RS_BAUD 8N1. Transmit drains the txlink ring from the
 * data-register-empty interrupt; receive fills a small ring the main loop
 * empties into the frame decoder. Nothing here ever waits.
 */
#ifndef UART_H
#define UART_H

#include <stdint.h>

#include "txring.h"

/* tx: the ring the interrupt sends from */
void uart_init(txring *tx);

/* bytes were added to the ring: make sure the interrupt runs */
void uart_kick(void);

/* 1 when the line has been idle since the last byte left (and clears the
 * flag: the caller is about to send) */
uint8_t uart_take_idle(void);

/* next received byte: 1 and *b, or 0 when none is waiting */
uint8_t uart_rx(uint8_t *b);

/* receive errors (framing, overrun, ring full) since boot */
uint16_t uart_rx_errors(void);

#endif
