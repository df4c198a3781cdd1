/* init.c: peripheral set-up of the range-and-bearing board (dsPIC33FJ256GP710). */
#include "rab_hw.h"

rab_board_t rab_hw_board;
volatile uint16_t rab_hw_adc[32] RAB_DMA_BUFFER;

/* FRC -> FRC with PLL at 79.23 MHz (FCY 39.61 MIPS). */
static void clock_init(void)
{
    PLLFBD = (uint16_t)(RAB_PLL_M - 2u); /* PLLDIV = M - 2 */
    CLKDIV = (uint16_t)((CLKDIV & (uint16_t)~(CLKDIV_PLLPOST_MASK | CLKDIV_PLLPRE_MASK)) |
                        (uint16_t)(((RAB_PLL_N2 / 2u) - 1u) << 6) | (uint16_t)(RAB_PLL_N1 - 2u));
    RAB_OSC_SWITCH(0x01u); /* NOSC = 001: FRC with PLL */
    while ((OSCCON & OSCCON_COSC_MASK) != OSCCON_COSC_FRCPLL) {
    }
    while ((OSCCON & OSCCON_LOCK) == 0u) {
    }
}

static void ports_init(void)
{
    AD1PCFGL = 0xFFFFu; /* AN0..AN15 digital: port B carries the emitters and the SPI chip select */
    LATB = (uint16_t)((LATB & (uint16_t)~RAB_EMITTER_PINS) | RAB_SPI_CS_PIN); /* emitters off, CS high */
    TRISB = (uint16_t)(TRISB & (uint16_t)~(RAB_EMITTER_PINS | RAB_SPI_CS_PIN));
    TRISD = (uint16_t)((TRISD | RAB_RX_PINS) & (uint16_t)~0x0001u); /* receivers in, OC1 (RD0) out */
    /* Peak detector resets released (low), the probe LED off. */
    LATF = (uint16_t)(LATF & (uint16_t)~(RAB_RESET_F | RAB_IR_POWER_PIN));
    LATG = (uint16_t)(LATG & (uint16_t)~RAB_RESET_G);
    LATA = (uint16_t)(LATA & (uint16_t)~(RAB_RESET_A | RAB_PROBE_PIN));
    TRISF = (uint16_t)(TRISF & (uint16_t)~(RAB_RESET_F | RAB_IR_POWER_PIN | 0x0040u | 0x0100u)); /* + SCK1, SDO1 */
    TRISF = (uint16_t)(TRISF | 0x0080u);                                                       /* SDI1 in */
    TRISG = (uint16_t)(TRISG & (uint16_t)~RAB_RESET_G);
    TRISA = (uint16_t)(TRISA & (uint16_t)~(RAB_RESET_A | RAB_PROBE_PIN));
    LATF = (uint16_t)(LATF | RAB_IR_POWER_PIN); /* IR emission supply on, as the original */
}

/* Carrier: Timer3 free-running at FCY / 86, OC1 in PWM mode, 50 % duty. */
static void carrier_init(void)
{
    T3CON = 0u;
    TMR3 = 0u;
    PR3 = RAB_CARRIER_PR;
    OC1CON = 0u;
    OC1R = RAB_CARRIER_DUTY;
    OC1RS = RAB_CARRIER_DUTY;
    OC1CON = (uint16_t)(OCxCON_OCTSEL_T3 | OCxCON_OCM_PWM);
    T3CON = (uint16_t)(TxCON_TON | TxCON_TCKPS_1);
}

/* Peak detectors: ADC1 12-bit, scanning AN20..AN31 continuously (auto-sample,
 * auto-convert: 3 + 14 TAD of 126 ns = 2.1 us per input, 26 us per scan),
 * DMA0 in peripheral-indirect (scatter/gather) mode, so that rab_hw_adc[n]
 * always holds the latest conversion of ANn. No interrupt. (The original
 * converts one channel at a time on demand.) */
static void adc_init(void)
{
    AD1CON1 = 0u;
    AD1PCFGH = RAB_ADC_PCFGH;
    AD1CSSL = 0u;
    AD1CSSH = RAB_ADC_CSSH;
    AD1CHS0 = 0u;
    AD1CON2 = (uint16_t)(AD1CON2_CSCNA | (11u << AD1CON2_SMPI_SHIFT)); /* AVDD/AVSS refs, 12 per DMA block */
    AD1CON3 = (uint16_t)((3u << AD1CON3_SAMC_SHIFT) | (4u << AD1CON3_ADCS_SHIFT)); /* TAD = 5 TCY */
    AD1CON4 = 0u; /* DMABL: 1 word per input */

    DMA0CON = 0u;
    DMA0REQ = DMA_IRQ_ADC1;
    DMA0PAD = (uint16_t)(uintptr_t)&ADC1BUF0;
    DMA0STA = RAB_DMA_OFFSET(rab_hw_adc);
    DMA0CNT = 11u; /* 12 transfers per block */
    DMA0CON = (uint16_t)(DMAxCON_CHEN | DMAxCON_AMODE_PIA | DMAxCON_MODE_CONT);

    AD1CON1 = (uint16_t)(AD1CON1_AD12B | AD1CON1_SSRC_AUTO | AD1CON1_ASAM); /* ADDMABM = 0 */
    AD1CON1 = (uint16_t)(AD1CON1 | AD1CON1_ADON);
}

/* SPI1 master, 8-bit, clock idle low, data changes on the active-to-idle edge,
 * FCY / 128 (the original's settings), chip select by hand on RB2. */
static void spi_init(void)
{
    SPI1STAT = 0u;
    SPI1CON1 = (uint16_t)(SPICON1_CKE | SPICON1_MSTEN | SPICON1_SPRE_8 | SPICON1_PPRE_16);
    SPI1CON2 = 0u;
    SPI1STAT = SPISTAT_SPIEN;
}

/* I2C1 slave at 0x20, clock stretching so the interrupt has time to answer. */
static void i2c_init(void)
{
    I2C1CON = 0u;
    I2C1ADD = RAB_I2C_ADDRESS;
    I2C1MSK = 0u;
    I2C1CON = (uint16_t)(I2CCON_I2CEN | I2CCON_SCLREL | I2CCON_STREN | I2CCON_DISSLW);
    IFS1 = (uint16_t)(IFS1 & (uint16_t)~IFS1_SI2C1IF);
    IPC4 = (uint16_t)((IPC4 & (uint16_t)~(7u << IPC4_SI2C1IP_SHIFT)) | (uint16_t)(RAB_ISR_IPL << IPC4_SI2C1IP_SHIFT));
    IEC1 = (uint16_t)(IEC1 | IEC1_SI2C1IE);
}

/* The 100 us slot: Timer2, prescaler 1, period RAB_SLOT_PR + 1 cycles. */
static void slot_timer_init(void)
{
    T2CON = 0u;
    TMR2 = 0u;
    PR2 = RAB_SLOT_PR;
    IFS0 = (uint16_t)(IFS0 & (uint16_t)~IFS0_T2IF);
    IPC1 = (uint16_t)((IPC1 & (uint16_t)~(7u << IPC1_T2IP_SHIFT)) | (uint16_t)(RAB_ISR_IPL << IPC1_T2IP_SHIFT));
    IEC0 = (uint16_t)(IEC0 | IEC0_T2IE);
    T2CON = (uint16_t)(TxCON_TON | TxCON_TCKPS_1);
}

/* Register 12 -> the potentiometer, one byte (0 = longest range). Main loop.
 * LATB is shared with the slot interrupt (emitters), so the chip-select
 * read-modify-writes are masked; the transfer itself (~1000 cycles) is not. */
void rab_hw_set_power(uint8_t tx_power)
{
    uint16_t sr = rab_hw_mask_isrs();
    LATB = (uint16_t)(LATB & (uint16_t)~RAB_SPI_CS_PIN);
    rab_hw_unmask_isrs(sr);
    (void)SPI1BUF; /* clears SPIRBF */
    SPI1BUF = tx_power;
    while ((SPI1STAT & SPISTAT_SPIRBF) == 0u) {
    }
    (void)SPI1BUF;
    sr = rab_hw_mask_isrs();
    LATB = (uint16_t)(LATB | RAB_SPI_CS_PIN);
    rab_hw_unmask_isrs(sr);
}

void rab_hw_init(void)
{
    clock_init();
    ports_init();
    rab_board_init(&rab_hw_board);
    adc_init();
    carrier_init();
    spi_init();
    rab_hw_set_power((uint8_t)RAB_TX_POWER_DEFAULT);
    i2c_init();
    slot_timer_init();
}
