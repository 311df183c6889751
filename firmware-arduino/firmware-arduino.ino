/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * rigscope rig firmware: the Arduino IDE entry point.
 *
 * The firmware is plain C (avr-libc) in the .c files of this folder; the IDE
 * compiles them together with this sketch. It has its own main() (in
 * rig_main.c) and uses no Arduino library: the linker then leaves out the
 * core's main(), so setup() and loop() are not needed and the core's timer
 * and serial interrupts are not linked in (the firmware drives Timer1, the
 * UART and the TWI itself).
 *
 * Before the first build, copy the protocol library into src/proto/:
 *   sh prepare-arduino.sh   (or copy every .c and .h file of ../proto there by hand)
 * Board: Arduino Uno. See README.md for the pin map and for avrdude.
 */
