/* board.h: the ATmega1284P drivers of the TAM (plain avr-libc, 16 MHz).
 * uart.c: USART0 9600 8N1, interrupt-driven ring buffers.
 * timers.c: Timer0 10 kHz tick (ircom encoder, ms clock), Timer1 input
 *           capture of the IR receiver (2 MHz, 32-bit extended).
 * adc.c: blocking conversions with a bounded wait.  twi.c: I2C master. */
#ifndef TSSWARM_TAM_BOARD_H
#define TSSWARM_TAM_BOARD_H

#include <stdbool.h>
#include <stdint.h>

void uart_init(void);
bool uart_rx_pop(uint8_t *b);
/* all-or-nothing: false (nothing queued) when the ring lacks room */
bool uart_tx_write(const uint8_t *data, uint16_t len);
uint16_t uart_take_rx_lost(void);

void timers_init(void);
uint32_t timers_ms(void);
uint32_t timers_capture_now(void);
/* next edge: time in capture counts with the new level in bit 0 */
bool timers_edge_pop(uint32_t *t_and_level);
uint16_t timers_take_edges_lost(void);
void ir_tx_push(uint8_t byte);
bool ir_tx_busy(void);
void ir_tx_off(void);

void adc_init(void);
/* 10-bit reading of one channel, 0 on timeout */
uint16_t adc_read(uint8_t channel);

void twi_init(void);
bool twi_write(uint8_t addr7, const uint8_t *data, uint8_t len);

#endif /* TSSWARM_TAM_BOARD_H */
