/* rab_tx.c: slot-driven frame encoder for the 12 emitters (see rab_tx.h). */
#include "rab_tx.h"

#include <string.h>

void rab_tx_init(rab_tx_t *tx)
{
    memset(tx, 0, sizeof *tx);
    tx->pend_bits = (uint8_t)RAB_AIR_DEFAULT_BITS;
    tx->stored_bits = (uint8_t)RAB_AIR_DEFAULT_BITS;
}

/* Writes one frame of `bits` data bits into the planes of the emitters of
 * `mask`: data LSB first (byte by byte: no variable 32-bit shifts on a
 * 16-bit CPU), then the 4-bit check MSB first. */
static void put_frame(uint16_t *plane, uint16_t mask, uint32_t data, uint8_t bits)
{
    const uint16_t keep = (uint16_t)~mask;
    uint8_t c = rab_air_check(data, bits);
    uint8_t n = (uint8_t)(bits >> 3);
    uint8_t byte;
    uint8_t k;
    for (byte = 0u; byte < n; ++byte) {
        uint8_t v = (uint8_t)((data >> (8u * byte)) & 0xFFu);
        for (k = 0u; k < 8u; ++k, v = (uint8_t)(v >> 1), ++plane) {
            *plane = (uint16_t)((*plane & keep) | ((v & 1u) != 0u ? mask : 0u));
        }
    }
    for (k = 0u; k < RAB_AIR_CHECK_BITS; ++k, ++plane) {
        *plane = (uint16_t)((*plane & keep) | ((((unsigned)c >> (RAB_AIR_CHECK_BITS - 1u - k)) & 1u) != 0u ? mask : 0u));
    }
}

void rab_tx_queue(rab_tx_t *tx, uint16_t mask, uint32_t data, uint8_t bits)
{
    mask &= RAB_TX_ALL_EMITTERS;
    if (mask == 0u || !rab_air_bits_valid(bits)) {
        return;
    }
    if (bits != tx->pend_bits) {
        tx->pend_mask = 0u; /* one length per round: older requests of another length are dropped */
        tx->pend_bits = bits;
    }
    put_frame(tx->plane[tx->cur ^ 1u], mask, data, bits);
    tx->pend_mask |= mask;
}

void rab_tx_store(rab_tx_t *tx, uint8_t e, uint32_t data, uint8_t bits)
{
    uint16_t bit;
    if (e >= RAB_AIR_EMITTERS || !rab_air_bits_valid(bits)) {
        return;
    }
    if (bits != tx->stored_bits) {
        tx->stored_mask = 0u; /* older data of another length is forgotten */
        tx->stored_bits = bits;
    }
    bit = (uint16_t)(1u << e);
    tx->stored_data[e] = rab_air_mask(data, bits);
    put_frame(tx->stored_plane, bit, data, bits);
    tx->stored_mask = (uint16_t)(tx->stored_mask | bit);
}

void rab_tx_send_stored(rab_tx_t *tx, uint8_t bits)
{
    uint16_t *pend;
    uint16_t m = tx->stored_mask;
    uint16_t keep = (uint16_t)~m;
    uint8_t b;
    uint8_t n;
    if (m == 0u || !rab_air_bits_valid(bits)) {
        return;
    }
    if (bits != tx->stored_bits) { /* re-encode every stored frame for the new length */
        uint8_t e;
        for (e = 0u; e < RAB_AIR_EMITTERS; ++e) {
            if ((((unsigned)m >> e) & 1u) != 0u) {
                put_frame(tx->stored_plane, (uint16_t)(1u << e), tx->stored_data[e], bits);
            }
        }
        tx->stored_bits = bits;
    }
    if (bits != tx->pend_bits) {
        tx->pend_mask = 0u;
        tx->pend_bits = bits;
    }
    pend = tx->plane[tx->cur ^ 1u];
    n = (uint8_t)(bits + RAB_AIR_CHECK_BITS);
    for (b = 0u; b < n; ++b) {
        pend[b] = (uint16_t)((pend[b] & keep) | (tx->stored_plane[b] & m));
    }
    tx->pend_mask |= m;
}

uint16_t rab_tx_slot(rab_tx_t *tx)
{
    uint16_t out;
    uint8_t k;
    if (tx->total == 0u) {
        if (tx->pend_mask == 0u) {
            return 0u;
        }
        tx->cur ^= 1u;
        tx->active = tx->pend_mask;
        tx->total = (uint8_t)RAB_AIR_CHIPS(tx->pend_bits);
        tx->chip = 0u;
        tx->pend_mask = 0u;
    }
    k = tx->chip;
    if (k < RAB_AIR_HEADER_CHIPS) {
        out = tx->active;
    } else if (((k - RAB_AIR_HEADER_CHIPS) & 1u) == 0u) { /* first chip of a bit: 1 = (on, off) */
        out = (uint16_t)(tx->plane[tx->cur][(k - RAB_AIR_HEADER_CHIPS) >> 1] & tx->active);
        tx->bits = out;
    } else {
        out = (uint16_t)(tx->active & (uint16_t)~tx->bits);
    }
    tx->chip = (uint8_t)(k + 1u);
    if (tx->chip >= tx->total) {
        tx->total = 0u;
    }
    return out;
}

bool rab_tx_busy(const rab_tx_t *tx)
{
    return tx->total != 0u || tx->pend_mask != 0u;
}
