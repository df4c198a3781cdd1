/* uart.c: USART0 to the XBee, 9600 8N1, interrupt-driven rings. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "board.h"

#define BAUD 9600ul
#define UBRR_VALUE ((F_CPU / (16ul * BAUD)) - 1ul)
#define RX_SIZE 128u /* powers of two */
#define TX_SIZE 256u

static volatile uint8_t rx_buf[RX_SIZE];
static volatile uint8_t rx_head, rx_tail;
static volatile uint16_t rx_lost;
static volatile uint8_t tx_buf[TX_SIZE];
static volatile uint8_t tx_head, tx_tail; /* 8-bit indices wrap at 256 = TX_SIZE */

void uart_init(void)
{
    UBRR0H = (uint8_t)(UBRR_VALUE >> 8);
    UBRR0L = (uint8_t)(UBRR_VALUE & 0xFFu);
    UCSR0A = 0u;
    UCSR0C = (uint8_t)((1u << UCSZ01) | (1u << UCSZ00));
    UCSR0B = (uint8_t)((1u << RXEN0) | (1u << TXEN0) | (1u << RXCIE0));
}

ISR(USART0_RX_vect)
{
    uint8_t status = UCSR0A;
    uint8_t b = UDR0;
    uint8_t next = (uint8_t)((rx_head + 1u) & (RX_SIZE - 1u));
    if ((status & (uint8_t)((1u << DOR0) | (1u << FE0))) != 0u) {
        rx_lost++;
    }
    if (next == rx_tail) {
        rx_lost++;
        return;
    }
    rx_buf[rx_head] = b;
    rx_head = next;
}

ISR(USART0_UDRE_vect)
{
    if (tx_head == tx_tail) {
        UCSR0B = (uint8_t)(UCSR0B & (uint8_t)~(1u << UDRIE0));
        return;
    }
    UDR0 = tx_buf[tx_tail];
    tx_tail = (uint8_t)(tx_tail + 1u);
}

bool uart_rx_pop(uint8_t *b)
{
    if (rx_head == rx_tail) {
        return false;
    }
    *b = rx_buf[rx_tail];
    rx_tail = (uint8_t)((rx_tail + 1u) & (RX_SIZE - 1u));
    return true;
}

bool uart_tx_write(const uint8_t *data, uint16_t len)
{
    uint16_t used;
    uint16_t i;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { used = (uint8_t)(tx_head - tx_tail); }
    if (len > (uint16_t)(TX_SIZE - 1u - used)) {
        return false;
    }
    for (i = 0u; i < len; ++i) {
        tx_buf[tx_head] = data[i];
        ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { tx_head = (uint8_t)(tx_head + 1u); }
    }
    UCSR0B = (uint8_t)(UCSR0B | (1u << UDRIE0));
    return true;
}

uint16_t uart_take_rx_lost(void)
{
    uint16_t n;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        n = rx_lost;
        rx_lost = 0u;
    }
    return n;
}
