/* tlc59116.h: the I2C byte sequences that drive the TAM's TLC59116 LED driver
 * (TI datasheet register map). Portable C99: builds the bytes of one I2C write
 * (after the address byte); the hardware layer sends them.
 *
 * Each write starts with the control register: bits 7..5 = auto-increment
 * mode (100 = all registers, rolling over after 0x1B), bits 4..0 = the first
 * register. Registers: 0x00 MODE1 (bit 4 OSC: 1 = oscillator off / low power,
 * bit 0 ALLCALL), 0x01 MODE2, 0x02..0x11 PWM0..PWM15 (duty / 256),
 * 0x12 GRPPWM, 0x13 GRPFREQ, 0x14..0x17 LEDOUT0..3 (2 bits per output, output
 * 4k+i in bits 2i+1..2i: 00 off, 01 fully on, 10 PWMx, 11 PWMx and GRPPWM).
 *
 * LED wiring (an assumption, docs/tam-firmware.md): 4 RGB LEDs (3 body + top),
 * LED k on outputs 3k (red), 3k+1 (green), 3k+2 (blue), k = 0..3; outputs
 * 12..15 unused and off. All LEDs show one colour. */
#ifndef TSSWARM_TAM_TLC59116_H
#define TSSWARM_TAM_TLC59116_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TLC59116_I2C_ADDR 0x60u /* 7-bit */
#define TLC59116_REG_MODE1 0x00u
#define TLC59116_REG_MODE2 0x01u
#define TLC59116_REG_PWM0 0x02u
#define TLC59116_REG_GRPPWM 0x12u
#define TLC59116_REG_GRPFREQ 0x13u
#define TLC59116_REG_LEDOUT0 0x14u
#define TLC59116_REGS 0x1Fu
#define TLC59116_AI_ALL 0x80u
#define TLC59116_MODE1_OSC_OFF 0x10u
#define TLC59116_MODE1_ALLCALL 0x01u
#define TLC59116_LEDOUT_PWM_ALL 0xAAu /* 4 outputs in individual PWM mode */
#define TAM_RGB_LEDS 4u
#define TLC59116_MAX_WRITE 25u        /* control + MODE1..LEDOUT3 */

/* Init: oscillator on, all PWM 0, GRPPWM 0xFF, outputs 0..11 in PWM mode,
 * 12..15 off (one write from MODE1 to LEDOUT3). Returns the byte count. */
uint8_t tlc59116_build_init(uint8_t *out);
/* Colour of all 4 LEDs: PWM0..PWM15. */
uint8_t tlc59116_build_color(uint8_t *out, uint8_t r, uint8_t g, uint8_t b);
/* Low power: all outputs off (LEDOUT0..3 = 0). Follow with build_sleep. */
uint8_t tlc59116_build_outputs_off(uint8_t *out);
/* MODE1: oscillator off. */
uint8_t tlc59116_build_sleep(uint8_t *out);

#ifdef __cplusplus
}
#endif

#endif /* TSSWARM_TAM_TLC59116_H */
