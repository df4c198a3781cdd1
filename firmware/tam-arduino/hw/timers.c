/* timers.c: Timer0 = the 10 kHz ircom tick (encoder output, ms clock);
 * Timer1 = free-running 2 MHz clock whose input capture (ICP1) timestamps
 * every edge of the IR receiver (both edges: ICES1 is flipped after each). */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "board.h"
#include "pic/ircom_encoder.h"
#include "pins.h"

#define EDGE_SIZE 64u /* power of two */

static ircom_enc_t enc;
static volatile uint8_t tick10;
static volatile uint32_t ms;
static volatile uint16_t t1_high;
static volatile uint32_t edges[EDGE_SIZE];
static volatile uint8_t edge_head, edge_tail;
static volatile uint16_t edges_lost;

void timers_init(void)
{
    ircom_enc_init(&enc);
    TAM_IR_TX_PORT = (uint8_t)(TAM_IR_TX_PORT & (uint8_t)~(1u << TAM_IR_TX_BIT));
    TAM_IR_TX_DDR = (uint8_t)(TAM_IR_TX_DDR | (1u << TAM_IR_TX_BIT));
    /* Timer0: CTC, clk/8 = 2 MHz, 200 counts = 0.1 ms */
    TCCR0A = (uint8_t)(1u << WGM01);
    OCR0A = 199u;
    TCCR0B = (uint8_t)(1u << CS01);
    TIMSK0 = (uint8_t)(1u << OCIE0A);
    /* Timer1: normal mode, clk/8 = 2 MHz; capture the first rising edge */
    TCCR1A = 0u;
    TCCR1B = (uint8_t)((1u << ICES1) | (1u << CS11));
    TIFR1 = (uint8_t)((1u << ICF1) | (1u << TOV1));
    TIMSK1 = (uint8_t)((1u << ICIE1) | (1u << TOIE1));
}

ISR(TIMER0_COMPA_vect)
{
    if (ircom_enc_tick(&enc)) {
        TAM_IR_TX_PORT = (uint8_t)(TAM_IR_TX_PORT | (1u << TAM_IR_TX_BIT));
    } else {
        TAM_IR_TX_PORT = (uint8_t)(TAM_IR_TX_PORT & (uint8_t)~(1u << TAM_IR_TX_BIT));
    }
    if (++tick10 >= 10u) {
        tick10 = 0u;
        ms++;
    }
}

ISR(TIMER1_OVF_vect)
{
    t1_high++;
}

ISR(TIMER1_CAPT_vect)
{
    uint16_t lo = ICR1;
    uint16_t hi = t1_high;
    uint8_t rising = (uint8_t)((TCCR1B >> ICES1) & 1u);
    uint8_t next;
    /* an overflow not yet serviced that happened before this capture */
    if ((TIFR1 & (1u << TOV1)) != 0u && lo < 0x8000u) {
        hi++;
    }
    TCCR1B = (uint8_t)(TCCR1B ^ (1u << ICES1));
    TIFR1 = (uint8_t)(1u << ICF1); /* changing the edge may set ICF1 */
    next = (uint8_t)((edge_head + 1u) & (EDGE_SIZE - 1u));
    if (next == edge_tail) {
        edges_lost++;
        return;
    }
    edges[edge_head] = ((((uint32_t)hi << 16) | lo) & ~1ul) | rising;
    edge_head = next;
}

uint32_t timers_ms(void)
{
    uint32_t v;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { v = ms; }
    return v;
}

uint32_t timers_capture_now(void)
{
    uint16_t lo;
    uint16_t hi;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        lo = TCNT1;
        hi = t1_high;
        if ((TIFR1 & (1u << TOV1)) != 0u && lo < 0x8000u) {
            hi++;
        }
    }
    return ((uint32_t)hi << 16) | lo;
}

bool timers_edge_pop(uint32_t *t_and_level)
{
    if (edge_head == edge_tail) {
        return false;
    }
    *t_and_level = edges[edge_tail];
    edge_tail = (uint8_t)((edge_tail + 1u) & (EDGE_SIZE - 1u));
    return true;
}

uint16_t timers_take_edges_lost(void)
{
    uint16_t n;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        n = edges_lost;
        edges_lost = 0u;
    }
    return n;
}

void ir_tx_push(uint8_t byte)
{
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { (void)ircom_enc_push(&enc, byte); }
}

bool ir_tx_busy(void)
{
    bool busy;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { busy = ircom_enc_busy(&enc) || enc.count > 0u; }
    return busy;
}

void ir_tx_off(void)
{
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        ircom_enc_init(&enc);
        TAM_IR_TX_PORT = (uint8_t)(TAM_IR_TX_PORT & (uint8_t)~(1u << TAM_IR_TX_BIT));
    }
}
