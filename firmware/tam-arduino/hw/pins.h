/* pins.h: the TAM board's pin assignment (ATmega1284P, 40-pin package) and
 * analog scaling. Facts from platform.md: XBee on a UART, TLC59116 on I2C,
 * light barriers on the ADC, the robot link on input capture (ICP1) and a
 * timer. Every individual pin below except the fixed-function ones (RXD0/TXD0,
 * SCL/SDA, ICP1, ADCn) is an ASSUMPTION (no schematic was available):
 * docs/tam-firmware.md lists them; change them here only. */
#ifndef TSSWARM_TAM_PINS_H
#define TSSWARM_TAM_PINS_H

#include <avr/io.h>

/* XBee: USART0 (PD0 RXD0, PD1 TXD0), fixed. Reset: PD4, active low (assumed). */
#define TAM_XBEE_RESET_DDR DDRD
#define TAM_XBEE_RESET_PORT PORTD
#define TAM_XBEE_RESET_BIT PD4

/* Robot link. Receiver: ICP1 = PD6, fixed; 1 = IR light (assumed polarity,
 * i.e. a comparator / inverter after the phototransistor). Emitter: PD5,
 * 1 = IR LED on (assumed). */
#define TAM_IR_RX_PIN PIND
#define TAM_IR_RX_BIT PD6
#define TAM_IR_TX_DDR DDRD
#define TAM_IR_TX_PORT PORTD
#define TAM_IR_TX_BIT PD5

/* Light barriers: both IR LEDs on PB0, 1 = lit (assumed); phototransistors on
 * ADC0 (front, PA0) and ADC1 (back, PA1), more light = higher reading (assumed). */
#define TAM_BARRIER_LED_DDR DDRB
#define TAM_BARRIER_LED_PORT PORTB
#define TAM_BARRIER_LED_BIT PB0
#define TAM_ADC_FRONT 0u
#define TAM_ADC_BACK 1u

/* Battery: ADC7 (PA7) through a 1:2 divider (assumed); AVCC = 3.3 V reference. */
#define TAM_ADC_BATTERY 7u
#define TAM_ADC_REF_MV 3300u
#define TAM_BATTERY_DIVIDER 2u

/* Power latch: PB2 high keeps the regulator on, low cuts it (assumed). */
#define TAM_POWER_DDR DDRB
#define TAM_POWER_PORT PORTB
#define TAM_POWER_BIT PB2

/* DIP switch (network 0..3): PC2 = bit 0, PC3 = bit 1, to ground when ON,
 * internal pull-ups (assumed). TWI (PC0 SCL, PC1 SDA) is fixed. */
#define TAM_DIP_DDR DDRC
#define TAM_DIP_PORT PORTC
#define TAM_DIP_PIN PINC
#define TAM_DIP_BIT0 PC2
#define TAM_DIP_BIT1 PC3

#endif /* TSSWARM_TAM_PINS_H */
