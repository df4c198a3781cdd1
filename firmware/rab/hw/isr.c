/* isr.c: the two interrupts. Both run at RAB_ISR_IPL and only forward to the
 * portable logic (firmware/rab/logic/).
 *
 * Flag clearing is a read-modify-write of IFS0 / IFS1; safe because no other
 * enabled interrupt has its flag in those registers (DMA0 and ADC1 run without
 * interrupts). */
#include "rab_hw.h"

static uint16_t next_emitters; /* computed in the previous slot */

/* 100 us slot. The emitter pins change first, at a fixed latency after the
 * timer event, with the mask computed one slot earlier; then the receivers'
 * chips (PORTD, active low) and their 12 latest peak conversions go to the
 * decoders, and the peak detectors to reset in the next slot are set. */
RAB_ISR(_T2Interrupt)
{
    uint16_t s[RAB_AIR_RECEIVERS];
    uint16_t reset;
    uint16_t on;
    uint8_t i;
    IFS0 = (uint16_t)(IFS0 & (uint16_t)~IFS0_T2IF);
    LATB = (uint16_t)((LATB & (uint16_t)~RAB_EMITTER_PINS) | rab_hw_emitter_bits(next_emitters));
    LATA = (uint16_t)(LATA | RAB_PROBE_PIN);
    on = (uint16_t)(((uint16_t)~PORTD & RAB_RX_PINS) >> RAB_RX_SHIFT);
    for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
        s[i] = (uint16_t)(rab_hw_adc[RAB_ADC_FIRST + i] & 0x0FFFu); /* never trust: 12 bits only */
    }
    next_emitters = (uint16_t)(rab_board_slot_mask(&rab_hw_board, on, s, &reset) & RAB_TX_ALL_EMITTERS);
    LATF = (uint16_t)((LATF & (uint16_t)~RAB_RESET_F) | rab_hw_reset_f(reset));
    LATG = (uint16_t)((LATG & (uint16_t)~RAB_RESET_G) | rab_hw_reset_g(reset));
    LATA = (uint16_t)((LATA & (uint16_t)~(RAB_RESET_A | RAB_PROBE_PIN)) | rab_hw_reset_a(reset));
}

/* I2C1 slave event: the address byte (after a START or repeated START), a
 * data byte written by the master, or the master asking for the next byte.
 * The dsPIC33F module acknowledges received bytes in hardware, so the logic's
 * "refuse" cannot become a NACK here: it is counted (status register 0x3C)
 * and the byte has no effect. With STREN the clock is held after every byte
 * until SCLREL is set again. */
RAB_ISR(_SI2C1Interrupt)
{
    uint16_t stat = I2C1STAT;
    IFS1 = (uint16_t)(IFS1 & (uint16_t)~IFS1_SI2C1IF);
    if ((stat & I2CSTAT_I2COV) != 0u) {
        I2C1STAT = (uint16_t)(I2C1STAT & (uint16_t)~I2CSTAT_I2COV); /* a byte was lost */
    }
    if ((stat & I2CSTAT_D_A) == 0u) { /* address byte */
        uint8_t addr = (uint8_t)(I2C1RCV & 0xFFu); /* reading clears RBF */
        rab_slave_start(&rab_hw_board);
        (void)rab_slave_address(&rab_hw_board, addr);
        if ((stat & I2CSTAT_R_W) != 0u) {
            I2C1TRN = rab_slave_read(&rab_hw_board);
        }
    } else if ((stat & I2CSTAT_R_W) == 0u) { /* master wrote a data byte */
        (void)rab_slave_write(&rab_hw_board, (uint8_t)(I2C1RCV & 0xFFu));
    } else if ((stat & I2CSTAT_ACKSTAT) == 0u) { /* master ACKed: it wants one more */
        I2C1TRN = rab_slave_read(&rab_hw_board);
    } else {
        return; /* master NACKed the last byte: the read is over, wait for STOP */
    }
    I2C1CON = (uint16_t)(I2C1CON | I2CCON_SCLREL);
}
