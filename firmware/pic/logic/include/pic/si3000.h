/* si3000.h: control (secondary) frames of the Si3000 voice-band codec and the
 * register setup the e-puck's speaker needs, as portable logic: the words to
 * send, in order; the DCI driver (hw/codec.c) only moves them.
 *
 * Facts used (Si3000 data sheet, as also encoded by the e-puck library's
 * codec set-up, e_init_codec_slave.s, and the Linux 405LP Si3000 driver
 * header ibmcsi3k.h):
 *  - bit 0 of a primary (audio) word = 1 requests a secondary frame, which
 *    follows on the next frame sync; the DAC sample is bits 15..1;
 *  - a secondary word is: bits 15..14 = 0, bit 13 = read (1) / write (0),
 *    bits 12..8 = register address (5 bits), bits 7..0 = data
 *    (e.g. 0x0118 = write 0x18 to Control 1);
 *  - registers: 1 Control 1, 2 Control 2, 3 PLL1 divide N1 (minus 1),
 *    4 PLL1 multiply M1 (minus 1), 5 RX gain control 1, 6 ADC volume
 *    control, 7 DAC volume control, 8 status report, 9 analog attenuation;
 *  - Control 1: 0x80 software reset, 0x10 speaker drive on, 0x08 line
 *    driver on, 0x04 handset driver on, 0x02 mic bias off, 0x01 chip off;
 *  - ADC volume (6): RX PGA gain bits 6..2, 0x02 line out on (0 = mute);
 *  - DAC volume (7): TX PGA gain bits 6..2 (code 23 = 0 dB), 0x02 / 0x01
 *    left / right speaker on (0 = mute);
 *  - analog attenuation (9): speaker attenuation bits 1..0.
 * The e-puck library's values (PLL1 N1 = 0, M1 = 0x13, Control 1 = 0x18,
 * Control 2 = 0, ADC volume = 0x02, DAC volume = 0x5F) are the defaults here:
 * they are what runs on e-pucks. Portable C99, no hardware access.
 */
#ifndef TSSWARM_PIC_SI3000_H
#define TSSWARM_PIC_SI3000_H

#include <stdbool.h>
#include <stdint.h>

#define SI3000_PRIMARY_SECONDARY_REQ 0x0001u /* primary word bit 0: a secondary frame follows */
#define SI3000_READ 0x2000u                  /* secondary word bit 13 */
#define SI3000_ADDR_SHIFT 8u
#define SI3000_ADDR_MAX 31u

enum {
    SI3000_REG_CONTROL1 = 1,
    SI3000_REG_CONTROL2 = 2,
    SI3000_REG_PLL1_DIV = 3,
    SI3000_REG_PLL1_MUL = 4,
    SI3000_REG_RX_GAIN1 = 5,
    SI3000_REG_ADC_VOLUME = 6,
    SI3000_REG_DAC_VOLUME = 7,
    SI3000_REG_STATUS = 8,
    SI3000_REG_ATTENUATION = 9
};

#define SI3000_CR1_RESET 0x80u
#define SI3000_CR1_SPEAKER_ON 0x10u
#define SI3000_CR1_LINE_ON 0x08u
#define SI3000_CR1_HANDSET_ON 0x04u
#define SI3000_CR1_MIC_BIAS_OFF 0x02u
#define SI3000_CR1_CHIP_OFF 0x01u
#define SI3000_ADC_LINE_OUT_ON 0x02u
#define SI3000_DAC_SPK_L_ON 0x02u
#define SI3000_DAC_SPK_R_ON 0x01u
#define SI3000_PGA_SHIFT 2u
#define SI3000_PGA_MAX 31u
#define SI3000_TX_PGA_0DB 23u /* DAC volume 0x5F = gain 23 + both speakers on */
#define SI3000_SPK_ATT_MAX 3u

typedef struct {
    uint8_t pll_div;    /* register 3 (N1 - 1) */
    uint8_t pll_mul;    /* register 4 (M1 - 1) */
    uint8_t tx_gain;    /* TX PGA gain code 0..31 (23 = 0 dB): the speaker volume */
    uint8_t speaker_att; /* register 9 speaker attenuation code 0..3 (0 = none) */
    bool muted;         /* speakers muted (DAC volume mute bits) */
} si3000_config_t;

#define SI3000_SETUP_WORDS 7u

typedef struct {
    uint16_t word[SI3000_SETUP_WORDS]; /* secondary words, in the order they are sent */
    uint8_t count;
    uint8_t next;
} si3000_setup_t;

/* The e-puck defaults (see the file comment), unmuted, volume 0 dB. */
void si3000_default_config(si3000_config_t *cfg);

/* Secondary words. Return 0xFFFF for an address above 31 (not a valid word:
 * bits 15..14 must be 0). */
uint16_t si3000_write_word(uint8_t reg, uint8_t value);
uint16_t si3000_read_word(uint8_t reg);

/* DAC volume register value for a gain code (clamped to 31) and mute. */
uint8_t si3000_dac_volume(uint8_t tx_gain, bool muted);

/* Builds the set-up sequence: PLL1 divide, PLL1 multiply, Control 1 (speaker
 * and line drivers on), Control 2, ADC volume (line out on), DAC volume,
 * analog attenuation. false (and an empty sequence) if cfg is out of range. */
bool si3000_setup_init(si3000_setup_t *s, const si3000_config_t *cfg);

/* Next frame pair of the sequence: *primary gets the request bit (OR it into
 * the audio word), *secondary the control word; false when done. */
bool si3000_setup_next(si3000_setup_t *s, uint16_t *primary, uint16_t *secondary);

/* Words to change only the volume later (DAC volume, attenuation): 2 words
 * into out[0..1]; false if out of range. */
bool si3000_volume_words(uint8_t tx_gain, uint8_t speaker_att, bool muted, uint16_t out[2]);

#endif /* TSSWARM_PIC_SI3000_H */
