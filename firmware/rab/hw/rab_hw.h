/* rab_hw.h: clock, pins and shared state of the range-and-bearing board's
 * hardware layer (dsPIC33FJ256GP710). Pins as in the original parametric
 * firmware (firmware/rab/README.md, "Hardware facts", which also lists what
 * is still unconfirmed); our own choices are marked [I]. */
#ifndef RAB_HW_H
#define RAB_HW_H

#include <stdint.h>

#include "p33fj256gp710_regs.h"
#include "rab_board.h"
#include "xc16_compat.h"

/* Clock: internal FRC 7.37 MHz x PLL (N1 = 2, M = 43, N2 = 2) = 79.23 MHz,
 * FCY = 39.61 MIPS (no crystal assumed). */
#define RAB_FRC_HZ 7370000ul
#define RAB_PLL_N1 2u
#define RAB_PLL_M 43u
#define RAB_PLL_N2 2u
#define RAB_FCY_HZ (RAB_FRC_HZ * RAB_PLL_M / (RAB_PLL_N1 * RAB_PLL_N2) / 2ul) /* 39,613,750 */

/* 100 us slot: Timer2, prescaler 1. */
#define RAB_SLOT_HZ 10000ul
#define RAB_SLOT_PR ((uint16_t)((RAB_FCY_HZ + RAB_SLOT_HZ / 2u) / RAB_SLOT_HZ - 1u)) /* 3960 */

/* Carrier: OC1 PWM (pin RD0) on Timer3, period PR3 + 1 = 86 TCY -> 460.6 kHz,
 * 50 % duty (the original: 85 TCY on Timer2). The emitter enables gate it. */
#define RAB_CARRIER_PR 85u
#define RAB_CARRIER_DUTY ((RAB_CARRIER_PR + 1u) / 2u)

/* Emitters 0..11 = EM1..EM12 on RB3, RB4, RB5, RB8..RB15, RB0 (high = on).
 * RB1, RB2 (SPI chip select), RB6, RB7 are not emitters. */
#define RAB_EMITTER_PINS 0xFF39u
static inline uint16_t rab_hw_emitter_bits(uint16_t m)
{
    return (uint16_t)(((m & 0x0007u) << 3) | ((m & 0x07F8u) << 5) | ((m >> 11) & 0x0001u));
}
/* IR emission supply enable: RF12, high = on. */
#define RAB_IR_POWER_PIN 0x1000u

/* Emitter power: a potentiometer on SPI1 (SCK1 RF6, SDO1 RF8, SDI1 RF7),
 * chip select RB2 (active low); one byte = register 12 (0 = longest range). */
#define RAB_SPI_CS_PIN 0x0004u

/* Receivers 0..11 = RE1..RE12: demodulated outputs on RD4..RD15, active low
 * (all high = no carrier); their peak detectors on AN20..AN31 (receiver i on
 * AN(20 + i)), each with a reset output, high = reset: RF0, RF1, RG0, RG1,
 * RG12..RG15, RA5, RA4, RA1, RA0. */
#define RAB_RX_SHIFT 4u
#define RAB_RX_PINS 0xFFF0u
#define RAB_ADC_FIRST 20u
#define RAB_ADC_PCFGH 0x000Fu /* AN16..19 digital, AN20..31 analog */
#define RAB_ADC_CSSH 0xFFF0u  /* scan AN20..AN31 */
#define RAB_RESET_F 0x0003u
#define RAB_RESET_G 0xF003u
#define RAB_RESET_A 0x0033u
static inline uint16_t rab_hw_reset_f(uint16_t r) { return (uint16_t)(r & 0x0003u); }
static inline uint16_t rab_hw_reset_g(uint16_t r) { return (uint16_t)(((r >> 2) & 0x0003u) | ((r & 0x00F0u) << 8)); }
static inline uint16_t rab_hw_reset_a(uint16_t r)
{
    return (uint16_t)(((r >> 3) & 0x0020u) | ((r >> 5) & 0x0010u) | ((r >> 9) & 0x0002u) | ((r >> 11) & 0x0001u));
}

/* RA3, the board's test LED: high while the slot interrupt runs (scope probe
 * for the ISR budget) [I]. */
#define RAB_PROBE_PIN 0x0008u

/* Interrupt priority of the slot timer and of the I2C slave: equal, so that
 * they never preempt each other (rab_board.h). The main loop raises the CPU
 * priority to this level around its short critical sections. */
#define RAB_ISR_IPL 5u

extern rab_board_t rab_hw_board;
extern volatile uint16_t rab_hw_adc[32]; /* DMA buffer: rab_hw_adc[n] = latest ANn result */

void rab_hw_init(void);
void rab_hw_set_power(uint8_t tx_power); /* main loop: SPI write */

static inline uint16_t rab_hw_mask_isrs(void)
{
    uint16_t sr = SR;
    SR = (uint16_t)((sr & (uint16_t)~SR_IPL_MASK) | (uint16_t)(RAB_ISR_IPL << SR_IPL_SHIFT));
    return sr;
}

static inline void rab_hw_unmask_isrs(uint16_t saved_sr)
{
    SR = (uint16_t)((SR & (uint16_t)~SR_IPL_MASK) | (saved_sr & SR_IPL_MASK));
}

RAB_ISR_DECL(_T2Interrupt);
RAB_ISR_DECL(_SI2C1Interrupt);

#endif /* RAB_HW_H */
