/* board.h: the e-puck's pins on the dsPIC30F6014A (e-puck hardware
 * documentation and its standard library's port map):
 *
 *   ring LEDs 0..7 (front, then clockwise)  RA6 RA7 RA9 RA12 RA10 RA13 RA14 RA15
 *   front LED RC1, body LED RC2
 *   left motor (MOTOR1) phases A..D         RD0..RD3
 *   right motor (MOTOR2) phases A..D        RD4..RD7
 *   IR LED pulses: sensors 0+4 RF7, 1+5 RF8, 2+6 RG0, 3+7 RG1
 *   IR receivers 0..7 on AN8..AN15, microphones on AN2..AN4,
 *   accelerometer x, y, z on AN5..AN7
 *   battery low RF1 (input, active low: Vbatt < 3.4 V)
 *   audio power / Si3000 reset RF0 (low at boot; codec_init raises it)
 *   UART2 (Linux board) U2RX RF4, U2TX RF5 (driven by the UART)
 *
 * Ownership, to avoid read-modify-write races: LATD (motors) and LATF/LATG
 * (IR pulses) are written only by the Timer1 interrupt after board_init();
 * LATA/LATC (LEDs) only by the main loop.
 */
#ifndef TSSWARM_PIC_HW_BOARD_H
#define TSSWARM_PIC_HW_BOARD_H

#include <stdbool.h>
#include <stdint.h>

#define BOARD_FCY_HZ 14745600uL /* 7.3728 MHz crystal, PLL x8, 4 clocks per cycle */

#define BOARD_AN_MIC0 2u
#define BOARD_AN_ACC_X 5u
#define BOARD_AN_IR0 8u

void board_init(void);
void board_set_ring_leds(uint8_t mask);
void board_set_front_led(bool on);
void board_set_body_led(bool on);
bool board_battery_low(void);
/* Timer1 interrupt only: */
void board_set_motor_phases(uint8_t left, uint8_t right);
void board_set_ir_pulse_pairs(uint8_t pairs); /* bit p lights sensors p and p+4 */

#endif /* TSSWARM_PIC_HW_BOARD_H */
