/* p33fj256gp710_regs.h: the special function registers of the
 * dsPIC33FJ256GP710 that firmware/rab/hw/ touches, and only those. Addresses
 * and bit positions from the device data sheet / family reference manual
 * (sections: CPU, interrupts, oscillator, timers, output compare, ADC, DMA,
 * I2C, SPI, I/O ports). Plain C: volatile 16-bit accesses at fixed addresses. */
#ifndef RAB_P33FJ256GP710_REGS_H
#define RAB_P33FJ256GP710_REGS_H

#include <stdint.h>

#define RAB_SFR(addr) (*(volatile uint16_t *)(uintptr_t)(addr))

/* CPU */
#define SR RAB_SFR(0x0042u)
#define SR_IPL_SHIFT 5u
#define SR_IPL_MASK 0x00E0u

/* Interrupt controller */
#define IFS0 RAB_SFR(0x0084u)
#define IFS1 RAB_SFR(0x0086u)
#define IEC0 RAB_SFR(0x0094u)
#define IEC1 RAB_SFR(0x0096u)
#define IPC1 RAB_SFR(0x00A6u)
#define IPC4 RAB_SFR(0x00ACu)
#define IFS0_T2IF 0x0080u      /* IFS0<7> */
#define IEC0_T2IE 0x0080u
#define IPC1_T2IP_SHIFT 12u    /* IPC1<14:12> */
#define IFS1_SI2C1IF 0x0001u   /* IFS1<0> */
#define IEC1_SI2C1IE 0x0001u
#define IPC4_SI2C1IP_SHIFT 0u  /* IPC4<2:0> */

/* Timers 2 and 3 */
#define TMR2 RAB_SFR(0x0106u)
#define TMR3 RAB_SFR(0x010Au)
#define PR2 RAB_SFR(0x010Cu)
#define PR3 RAB_SFR(0x010Eu)
#define T2CON RAB_SFR(0x0110u)
#define T3CON RAB_SFR(0x0112u)
#define TxCON_TON 0x8000u
#define TxCON_TCKPS_1 0x0000u  /* prescaler 1:1 */

/* Output compare 1 (pin OC1 = RD0) */
#define OC1RS RAB_SFR(0x0180u)
#define OC1R RAB_SFR(0x0182u)
#define OC1CON RAB_SFR(0x0184u)
#define OCxCON_OCTSEL_T3 0x0008u /* time base: Timer3 */
#define OCxCON_OCM_PWM 0x0006u   /* PWM mode, fault pin disabled */

/* I2C1 (slave) */
#define I2C1RCV RAB_SFR(0x0200u)
#define I2C1TRN RAB_SFR(0x0202u)
#define I2C1CON RAB_SFR(0x0206u)
#define I2C1STAT RAB_SFR(0x0208u)
#define I2C1ADD RAB_SFR(0x020Au)
#define I2C1MSK RAB_SFR(0x020Cu)
#define I2CCON_I2CEN 0x8000u
#define I2CCON_SCLREL 0x1000u
#define I2CCON_DISSLW 0x0200u
#define I2CCON_STREN 0x0040u
#define I2CSTAT_ACKSTAT 0x8000u
#define I2CSTAT_I2COV 0x0040u
#define I2CSTAT_D_A 0x0020u /* 1 = last byte was data, 0 = address */
#define I2CSTAT_P 0x0010u   /* stop bit detected last */
#define I2CSTAT_R_W 0x0004u /* 1 = read (slave transmits) */
#define I2CSTAT_RBF 0x0002u

/* SPI1 (master: the emitters' power potentiometer) */
#define SPI1STAT RAB_SFR(0x0240u)
#define SPI1CON1 RAB_SFR(0x0242u)
#define SPI1CON2 RAB_SFR(0x0244u)
#define SPI1BUF RAB_SFR(0x0248u)
#define SPISTAT_SPIEN 0x8000u
#define SPISTAT_SPIRBF 0x0001u
#define SPICON1_CKE 0x0100u    /* output changes from active to idle clock */
#define SPICON1_MSTEN 0x0020u
#define SPICON1_SPRE_8 0x0000u /* SPRE<4:2> = 000: secondary prescale 8:1 */
#define SPICON1_PPRE_16 0x0001u /* PPRE<1:0> = 01: primary prescale 16:1 */

/* I/O ports */
#define TRISA RAB_SFR(0x02C0u)
#define LATA RAB_SFR(0x02C4u)
#define TRISB RAB_SFR(0x02C6u)
#define LATB RAB_SFR(0x02CAu)
#define TRISD RAB_SFR(0x02D2u)
#define PORTD RAB_SFR(0x02D4u)
#define TRISF RAB_SFR(0x02DEu)
#define LATF RAB_SFR(0x02E2u)
#define TRISG RAB_SFR(0x02E4u)
#define LATG RAB_SFR(0x02E8u)

/* ADC1 */
#define ADC1BUF0 RAB_SFR(0x0300u)
#define AD1CON1 RAB_SFR(0x0320u)
#define AD1CON2 RAB_SFR(0x0322u)
#define AD1CON3 RAB_SFR(0x0324u)
#define AD1CHS0 RAB_SFR(0x0328u)
#define AD1PCFGH RAB_SFR(0x032Au)
#define AD1PCFGL RAB_SFR(0x032Cu)
#define AD1CSSH RAB_SFR(0x032Eu)
#define AD1CSSL RAB_SFR(0x0330u)
#define AD1CON4 RAB_SFR(0x0332u)
#define AD1CON1_ADON 0x8000u
#define AD1CON1_ADDMABM 0x1000u   /* 1 = DMA in conversion order, 0 = scatter/gather */
#define AD1CON1_AD12B 0x0400u     /* 12-bit, 1-channel mode */
#define AD1CON1_SSRC_AUTO 0x00E0u /* SSRC<7:5> = 111: internal counter ends sampling */
#define AD1CON1_ASAM 0x0004u      /* sampling restarts after each conversion */
#define AD1CON2_CSCNA 0x0400u     /* scan the inputs of AD1CSSL/H */
#define AD1CON2_SMPI_SHIFT 2u     /* SMPI<5:2> */
#define AD1CON3_SAMC_SHIFT 8u     /* SAMC<12:8>, in TAD */
#define AD1CON3_ADCS_SHIFT 0u     /* ADCS<7:0>: TAD = (ADCS + 1) TCY */

/* DMA channel 0 */
#define DMA0CON RAB_SFR(0x0380u)
#define DMA0REQ RAB_SFR(0x0382u)
#define DMA0STA RAB_SFR(0x0384u)
#define DMA0STB RAB_SFR(0x0386u)
#define DMA0PAD RAB_SFR(0x0388u)
#define DMA0CNT RAB_SFR(0x038Au)
#define DMAxCON_CHEN 0x8000u
#define DMAxCON_AMODE_PIA 0x0020u /* AMODE<5:4> = 10: peripheral indirect addressing */
#define DMAxCON_MODE_CONT 0x0000u /* continuous, ping-pong off; SIZE = word, DIR = from peripheral */
#define DMA_IRQ_ADC1 0x000Du      /* IRQSEL: ADC1 conversion done */

/* Oscillator */
#define OSCCON RAB_SFR(0x0742u)
#define CLKDIV RAB_SFR(0x0744u)
#define PLLFBD RAB_SFR(0x0746u)
#define OSCCON_COSC_MASK 0x7000u
#define OSCCON_COSC_FRCPLL 0x1000u
#define OSCCON_LOCK 0x0020u
#define CLKDIV_PLLPOST_MASK 0x00C0u
#define CLKDIV_PLLPRE_MASK 0x001Fu

#endif /* RAB_P33FJ256GP710_REGS_H */
