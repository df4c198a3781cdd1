/* mcu-test: needs rab */
/* The RAB receivers' decoder on a 16-bit int target: frames built by the
 * reference encoder rab_air_chip() are fed as ADC samples; 32-bit data must
 * come back intact (bytes assembled with 32-bit shifts), the check nibble must
 * reject corrupted frames, and the ambient mean must not overflow (128
 * samples of up to 4095 need more than 16 bits). */
#include "mcu_test.h"

#include <stdint.h>

#include "rab_rx.h"
#include "tsswarm/protocol/rab_air.h"

#define LEVEL_OFF 20u

static rab_rx_t rx;
static uint16_t sample[RAB_AIR_RECEIVERS];

static uint16_t level_on(unsigned i)
{
    return (uint16_t)(1500u + 200u * i); /* up to 3700: 12-bit ADC */
}

/* One slot where the receivers of `on` see the carrier. */
static void slot(uint16_t on)
{
    unsigned i;
    for (i = 0; i < RAB_AIR_RECEIVERS; ++i) {
        sample[i] = ((on >> i) & 1u) != 0u ? level_on(i) : (uint16_t)LEVEL_OFF;
    }
    rab_rx_slot(&rx, sample);
}

/* Idle slots, the frame (chips from rab_air_chip, with the check XORed with
 * check_flip) seen by `receivers`, then idle slots for the grouping window. */
static void send(uint32_t data, uint8_t bits, uint16_t receivers, uint8_t check_flip)
{
    unsigned k;
    unsigned chips = RAB_AIR_CHIPS(bits);
    for (k = 0; k < 3u; ++k) {
        slot(0u);
    }
    for (k = 0; k < chips; ++k) {
        bool on = rab_air_chip(data, bits, k);
        if (check_flip != 0u && k >= chips - 2u * RAB_AIR_CHECK_BITS) {
            /* Re-encode the check bits: bit j of the check is chips 2j, 2j+1. */
            unsigned j = (k - (chips - 2u * RAB_AIR_CHECK_BITS)) >> 1;
            uint8_t c = (uint8_t)(rab_air_check(data, bits) ^ check_flip);
            bool bit = (((unsigned)c >> (RAB_AIR_CHECK_BITS - 1u - j)) & 1u) != 0u;
            on = ((k - (chips - 2u * RAB_AIR_CHECK_BITS)) & 1u) == 0u ? bit : !bit;
        }
        slot(on ? receivers : 0u);
    }
    for (k = 0; k < 4u; ++k) {
        slot(0u);
    }
}

static const uint32_t data_values[] = {
    UINT32_C(0x89ABCDEF), UINT32_C(0xFFFFFFFF), UINT32_C(0x00010000),
    UINT32_C(0x80000000), UINT32_C(0x00000001), UINT32_C(0x5A5AA5A5),
};
static const uint8_t lengths[] = {8u, 16u, 24u, 32u};

MT_TEST(frames_of_every_length_decode)
{
    unsigned li;
    unsigned di;
    for (li = 0; li < sizeof lengths; ++li) {
        uint8_t bits = lengths[li];
        for (di = 0; di < sizeof data_values / sizeof data_values[0]; ++di) {
            rab_raw_t m;
            uint16_t receivers = (uint16_t)(0x0801u | (0x0006u << (di % 4u))); /* several, incl. 0 and 11 */
            unsigned i;
            rab_rx_init(&rx);
            rab_rx_set_bits(&rx, bits);
            send(data_values[di], bits, receivers, 0u);
            MT_CHECK(rab_rx_pop(&rx, &m));
            MT_CHECK_EQ(m.data, rab_air_mask(data_values[di], bits));
            MT_CHECK_EQ(m.bits, bits);
            MT_CHECK_EQ(m.mask, receivers);
            for (i = 0; i < RAB_AIR_RECEIVERS; ++i) {
                if (((receivers >> i) & 1u) != 0u) {
                    MT_CHECK_EQ(m.peak[i], level_on(i));
                }
            }
            MT_CHECK(!rab_rx_pop(&rx, &m));
        }
    }
}

MT_TEST(back_to_back_frames)
{
    rab_raw_t m;
    rab_rx_init(&rx);
    rab_rx_set_bits(&rx, 32u);
    send(UINT32_C(0xDEADBEEF), 32u, 0x0FFFu, 0u);
    send(UINT32_C(0x01234567), 32u, 0x0FFFu, 0u);
    MT_CHECK(rab_rx_pop(&rx, &m));
    MT_CHECK_EQ(m.data, UINT32_C(0xDEADBEEF));
    MT_CHECK(rab_rx_pop(&rx, &m));
    MT_CHECK_EQ(m.data, UINT32_C(0x01234567));
    MT_CHECK(!rab_rx_pop(&rx, &m));
}

MT_TEST(bad_check_nibble_is_rejected)
{
    rab_raw_t m;
    uint8_t flip;
    for (flip = 1u; flip < 16u; ++flip) {
        rab_rx_init(&rx);
        rab_rx_set_bits(&rx, 32u);
        send(UINT32_C(0x89ABCDEF), 32u, 0x0003u, flip);
        MT_CHECK(!rab_rx_pop(&rx, &m));
        MT_CHECK_EQ(rx.rx_bad, 2); /* one per receiver */
    }
}

MT_TEST(ambient_mean_of_128_full_scale_samples_per_receiver)
{
    unsigned k;
    unsigned i;
    rab_rx_init(&rx);
    rab_rx_ambient_start(&rx);
    MT_CHECK(rab_rx_ambient_busy(&rx));
    for (k = 0; k < RAB_RX_AMBIENT_SLOTS; ++k) {
        /* Receiver 0: full scale all the time; receiver i > 0 alternates
         * 4095 - i and 4096 - i every round of the 12 receivers (one
         * sampled per slot): 64 samples of each, mean 4095 - i + 0.5, floored. */
        sample[0] = 4095u;
        for (i = 1; i < RAB_AIR_RECEIVERS; ++i) {
            sample[i] = (uint16_t)(4095u - i + ((k / RAB_AIR_RECEIVERS) & 1u));
        }
        rab_rx_slot(&rx, sample);
    }
    /* The sums are complete; the means wait for the main loop. */
    MT_CHECK(rab_rx_ambient_busy(&rx));
    MT_CHECK_EQ(rx.thr[0], RAB_RX_MARGIN_DEFAULT);
    rab_rx_commit(&rx);
    MT_CHECK(!rab_rx_ambient_busy(&rx));
    MT_CHECK_EQ(rx.ambient[0], 4095);
    for (i = 1; i < RAB_AIR_RECEIVERS; ++i) {
        MT_CHECK_EQ(rx.ambient[i], 4095u - i); /* floor(4095 - i + 0.5) */
        MT_CHECK_EQ(rx.thr[i], 4095u - i + RAB_RX_MARGIN_DEFAULT);
    }
}

MT_TEST(ok_counter_counts_messages)
{
    unsigned n;
    rab_raw_t m;
    rab_rx_init(&rx);
    rab_rx_set_bits(&rx, 8u);
    for (n = 0; n < 10u; ++n) {
        send((uint32_t)n, 8u, 0x0100u, 0u);
        MT_CHECK(rab_rx_pop(&rx, &m));
        MT_CHECK_EQ(m.data, n);
    }
    MT_CHECK_EQ(rx.rx_ok, 10);
    MT_CHECK_EQ(rx.rx_bad, 0);
}

static const mt_test tests[] = {
    MT_ENTRY(frames_of_every_length_decode),
    MT_ENTRY(back_to_back_frames),
    MT_ENTRY(bad_check_nibble_is_rejected),
    MT_ENTRY(ambient_mean_of_128_full_scale_samples_per_receiver),
    MT_ENTRY(ok_counter_counts_messages),
};
MT_MAIN(tests)
