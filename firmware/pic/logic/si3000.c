/* si3000.c: Si3000 control words and register set-up (see pic/si3000.h). */
#include "pic/si3000.h"

#define SI3000_BAD_WORD 0xFFFFu

void si3000_default_config(si3000_config_t *cfg)
{
    cfg->pll_div = 0x00u;
    cfg->pll_mul = 0x13u;
    cfg->tx_gain = (uint8_t)SI3000_TX_PGA_0DB;
    cfg->speaker_att = 0u;
    cfg->muted = false;
}

uint16_t si3000_write_word(uint8_t reg, uint8_t value)
{
    if (reg > SI3000_ADDR_MAX) {
        return (uint16_t)SI3000_BAD_WORD;
    }
    return (uint16_t)(((unsigned)reg << SI3000_ADDR_SHIFT) | value);
}

uint16_t si3000_read_word(uint8_t reg)
{
    if (reg > SI3000_ADDR_MAX) {
        return (uint16_t)SI3000_BAD_WORD;
    }
    return (uint16_t)(SI3000_READ | ((unsigned)reg << SI3000_ADDR_SHIFT));
}

uint8_t si3000_dac_volume(uint8_t tx_gain, bool muted)
{
    unsigned g = tx_gain > SI3000_PGA_MAX ? SI3000_PGA_MAX : tx_gain;
    unsigned v = g << SI3000_PGA_SHIFT;
    if (!muted) {
        v |= SI3000_DAC_SPK_L_ON | SI3000_DAC_SPK_R_ON;
    }
    return (uint8_t)v;
}

bool si3000_volume_words(uint8_t tx_gain, uint8_t speaker_att, bool muted, uint16_t out[2])
{
    if (tx_gain > SI3000_PGA_MAX || speaker_att > SI3000_SPK_ATT_MAX) {
        return false;
    }
    out[0] = si3000_write_word((uint8_t)SI3000_REG_DAC_VOLUME, si3000_dac_volume(tx_gain, muted));
    out[1] = si3000_write_word((uint8_t)SI3000_REG_ATTENUATION, speaker_att);
    return true;
}

bool si3000_setup_init(si3000_setup_t *s, const si3000_config_t *cfg)
{
    uint16_t vol[2];
    s->count = 0u;
    s->next = 0u;
    if (!si3000_volume_words(cfg->tx_gain, cfg->speaker_att, cfg->muted, vol)) {
        return false;
    }
    /* The PLL first (the e-puck library's order), then power, then levels. */
    s->word[0] = si3000_write_word((uint8_t)SI3000_REG_PLL1_DIV, cfg->pll_div);
    s->word[1] = si3000_write_word((uint8_t)SI3000_REG_PLL1_MUL, cfg->pll_mul);
    s->word[2] = si3000_write_word((uint8_t)SI3000_REG_CONTROL1,
                                   (uint8_t)(SI3000_CR1_SPEAKER_ON | SI3000_CR1_LINE_ON));
    s->word[3] = si3000_write_word((uint8_t)SI3000_REG_CONTROL2, 0u);
    s->word[4] = si3000_write_word((uint8_t)SI3000_REG_ADC_VOLUME, (uint8_t)SI3000_ADC_LINE_OUT_ON);
    s->word[5] = vol[0];
    s->word[6] = vol[1];
    s->count = (uint8_t)SI3000_SETUP_WORDS;
    return true;
}

bool si3000_setup_next(si3000_setup_t *s, uint16_t *primary, uint16_t *secondary)
{
    if (s->next >= s->count) {
        return false;
    }
    *primary = (uint16_t)SI3000_PRIMARY_SECONDARY_REQ;
    *secondary = s->word[s->next];
    s->next = (uint8_t)(s->next + 1u);
    return true;
}
