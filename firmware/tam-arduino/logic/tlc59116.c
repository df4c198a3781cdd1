#include "tam/tlc59116.h"

uint8_t tlc59116_build_init(uint8_t *out)
{
    uint8_t n = 0u;
    uint8_t i;
    out[n++] = (uint8_t)(TLC59116_AI_ALL | TLC59116_REG_MODE1);
    out[n++] = TLC59116_MODE1_ALLCALL; /* oscillator on */
    out[n++] = 0x00u;                  /* MODE2: outputs change on STOP */
    for (i = 0u; i < 16u; ++i) {
        out[n++] = 0x00u; /* PWM0..15 */
    }
    out[n++] = 0xFFu; /* GRPPWM */
    out[n++] = 0x00u; /* GRPFREQ */
    out[n++] = TLC59116_LEDOUT_PWM_ALL; /* outputs 0..3 */
    out[n++] = TLC59116_LEDOUT_PWM_ALL; /* 4..7 */
    out[n++] = TLC59116_LEDOUT_PWM_ALL; /* 8..11 */
    out[n++] = 0x00u;                   /* 12..15 off */
    return n;
}

uint8_t tlc59116_build_color(uint8_t *out, uint8_t r, uint8_t g, uint8_t b)
{
    uint8_t n = 0u;
    uint8_t k;
    out[n++] = (uint8_t)(TLC59116_AI_ALL | TLC59116_REG_PWM0);
    for (k = 0u; k < TAM_RGB_LEDS; ++k) {
        out[n++] = r;
        out[n++] = g;
        out[n++] = b;
    }
    for (k = 3u * TAM_RGB_LEDS; k < 16u; ++k) {
        out[n++] = 0x00u;
    }
    return n;
}

uint8_t tlc59116_build_outputs_off(uint8_t *out)
{
    uint8_t n = 0u;
    uint8_t i;
    out[n++] = (uint8_t)(TLC59116_AI_ALL | TLC59116_REG_LEDOUT0);
    for (i = 0u; i < 4u; ++i) {
        out[n++] = 0x00u;
    }
    return n;
}

uint8_t tlc59116_build_sleep(uint8_t *out)
{
    out[0] = TLC59116_REG_MODE1; /* no auto-increment */
    out[1] = (uint8_t)(TLC59116_MODE1_OSC_OFF | TLC59116_MODE1_ALLCALL);
    return 2u;
}
