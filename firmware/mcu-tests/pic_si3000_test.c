/* mcu-test: needs pic */
/* The Si3000 control words on a 16-bit int target: the 5-bit address shifted
 * into bits 12..8 and the gain code into bits 6..2 (int promotions of uint8_t
 * shifts), against the same golden set-up sequence as the host test. */
#include "mcu_test.h"

#include <stdint.h>

#include "pic/si3000.h"

static const uint16_t golden[SI3000_SETUP_WORDS] = {0x0300u, 0x0413u, 0x0118u, 0x0200u,
                                                     0x0602u, 0x075Fu, 0x0900u};

MT_TEST(setup_sequence_is_golden)
{
    si3000_config_t cfg;
    si3000_setup_t s;
    uint16_t p;
    uint16_t q;
    unsigned n = 0u;
    si3000_default_config(&cfg);
    MT_CHECK(si3000_setup_init(&s, &cfg));
    while (si3000_setup_next(&s, &p, &q)) {
        MT_CHECK(n < SI3000_SETUP_WORDS);
        if (n < SI3000_SETUP_WORDS) {
            MT_CHECK_EQ(p, 0x0001u);
            MT_CHECK_EQ(q, golden[n]);
        }
        ++n;
    }
    MT_CHECK_EQ(n, SI3000_SETUP_WORDS);
}

MT_TEST(word_format_at_the_edges)
{
    uint16_t w[2];
    MT_CHECK_EQ(si3000_write_word(31u, 0xFFu), 0x1FFFu);
    MT_CHECK_EQ(si3000_read_word(31u), 0x3F00u);
    MT_CHECK_EQ(si3000_write_word(32u, 0u), 0xFFFFu);
    MT_CHECK_EQ(si3000_dac_volume(31u, false), 0x7Fu);
    MT_CHECK(si3000_volume_words(31u, 3u, true, w));
    MT_CHECK_EQ(w[0], 0x077Cu);
    MT_CHECK_EQ(w[1], 0x0903u);
}

static const mt_test tests[] = {
    MT_ENTRY(setup_sequence_is_golden),
    MT_ENTRY(word_format_at_the_edges),
};
MT_MAIN(tests)
