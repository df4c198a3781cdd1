/* tlc59116_model.h: a register-level model of the TLC59116 LED driver as an
 * I2C slave (write path), for the host tests and the simavr harness. C99,
 * static inline. Control byte: bits 7..5 auto-increment mode, bits 4..0 the
 * register; 100 = all registers 0x00..0x1B, rolling over; 101 = PWM0..15 only;
 * 110 = GRPPWM..GRPFREQ only; 111 = PWM0..GRPFREQ; 000 = no increment. */
#ifndef TSSWARM_TESTS_TAM_TLC59116_MODEL_H
#define TSSWARM_TESTS_TAM_TLC59116_MODEL_H

#include <stdint.h>

#define TLC_MODEL_REGS 0x1Fu

typedef struct {
    uint8_t regs[TLC_MODEL_REGS];
    uint8_t ptr;
    uint8_t ai;          /* control bits 7..5 */
    uint8_t have_control;
    uint32_t writes;     /* data bytes written to registers */
    uint32_t transactions;
} tlc_model_t;

static inline void tlc_model_init(tlc_model_t *m)
{
    uint8_t i;
    for (i = 0u; i < TLC_MODEL_REGS; ++i) {
        m->regs[i] = 0u;
    }
    m->regs[0x00] = 0x91u; /* MODE1 reset value: AI2, OSC off, ALLCALL */
    m->regs[0x01] = 0x00u;
    m->regs[0x12] = 0xFFu;
    m->regs[0x18] = 0xD2u;
    m->regs[0x19] = 0xD4u;
    m->regs[0x1A] = 0xD8u;
    m->regs[0x1B] = 0xD0u;
    m->regs[0x1C] = 0xFFu;
    m->ptr = 0u;
    m->ai = 0u;
    m->have_control = 0u;
    m->writes = 0u;
    m->transactions = 0u;
}

static inline void tlc_model_start(tlc_model_t *m)
{
    m->have_control = 0u;
    m->transactions++;
}

static inline void tlc_model_write(tlc_model_t *m, uint8_t b)
{
    if (!m->have_control) {
        m->ptr = (uint8_t)(b & 0x1Fu);
        m->ai = (uint8_t)(b >> 5);
        m->have_control = 1u;
        return;
    }
    if (m->ptr < TLC_MODEL_REGS && m->ptr != 0x1Du && m->ptr != 0x1Eu) { /* EFLAGs read-only */
        m->regs[m->ptr] = b;
    }
    m->writes++;
    switch (m->ai) {
    case 4u: m->ptr = (uint8_t)(m->ptr >= 0x1Bu ? 0x00u : m->ptr + 1u); break;
    case 5u: m->ptr = (uint8_t)(m->ptr >= 0x11u || m->ptr < 0x02u ? 0x02u : m->ptr + 1u); break;
    case 6u: m->ptr = (uint8_t)(m->ptr == 0x12u ? 0x13u : 0x12u); break;
    case 7u: m->ptr = (uint8_t)(m->ptr >= 0x13u || m->ptr < 0x02u ? 0x02u : m->ptr + 1u); break;
    default: break;
    }
}

/* Duty (0..255) of output `ch` as the LEDOUT mode makes it: off 0, on 255. */
static inline uint8_t tlc_model_output(const tlc_model_t *m, uint8_t ch)
{
    uint8_t mode = (uint8_t)((m->regs[0x14u + ch / 4u] >> (2u * (ch % 4u))) & 3u);
    if ((m->regs[0x00] & 0x10u) != 0u) {
        return 0u; /* oscillator off */
    }
    switch (mode) {
    case 0u: return 0u;
    case 1u: return 255u;
    case 2u: return m->regs[0x02u + ch];
    default: return (uint8_t)(((uint16_t)m->regs[0x02u + ch] * m->regs[0x12]) / 255u);
    }
}

#endif /* TSSWARM_TESTS_TAM_TLC59116_MODEL_H */
