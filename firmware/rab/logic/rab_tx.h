/* rab_tx.h: the 12 emitters' frame encoder, driven by the 100 us slot.
 *
 * Every emitter has a one-frame pending slot. A send request (register 14 for
 * all emitters, 15 for each emitter's stored data) fills the pending slot of
 * the emitters concerned, replacing a frame still pending there: a request
 * queues exactly one frame per emitter (the original queued 12 frames every
 * 20 ms and overflowed). When no frame is on the air, all pending frames start
 * together in the next slot, so neighbouring emitters never overlap with a
 * shifted copy. Portable C99, no hardware access.
 */
#ifndef RAB_TX_H
#define RAB_TX_H

#include <stdbool.h>
#include <stdint.h>

#include "tsswarm/protocol/rab_air.h"

#define RAB_TX_PLANES (RAB_AIR_MAX_BITS + RAB_AIR_CHECK_BITS) /* bits of the longest frame */
#define RAB_TX_ALL_EMITTERS 0x0FFFu

/* Frames are stored transposed, as bit planes: plane[b] = the emitters whose
 * frame bit b (data LSB first, then the check MSB first) is 1. A request
 * pays for the transposition (rab_tx_queue: 36 plane updates; rab_tx_store:
 * the same for one emitter; rab_tx_send_stored: a masked copy), so that the
 * slot costs one load per bit whatever the emitters carry. */
typedef struct {
    uint16_t plane[2][RAB_TX_PLANES]; /* [cur] on the air, [cur ^ 1] pending */
    uint8_t cur;          /* index of the planes on the air */
    uint8_t chip;         /* next chip of the frame on the air */
    uint8_t total;        /* chips of the frame on the air; 0 = idle */
    uint8_t pend_bits;    /* data bits of the pending frames */
    uint16_t active;      /* emitters of the frame on the air */
    uint16_t pend_mask;   /* emitters with a pending frame */
    uint16_t bits;        /* value of the current bit, one per emitter */
    uint16_t stored_plane[RAB_TX_PLANES]; /* registers 0..11, transposed */
    uint32_t stored_data[RAB_AIR_EMITTERS];
    uint16_t stored_mask;
    uint8_t stored_bits;
} rab_tx_t;

void rab_tx_init(rab_tx_t *tx);

/* Queues one frame of `bits` (8/16/24/32) data bits on the emitters of `mask`
 * (bit i = emitter i). Invalid lengths or empty masks are ignored. */
void rab_tx_queue(rab_tx_t *tx, uint16_t mask, uint32_t data, uint8_t bits);

/* Stores data for emitter e (registers 0..11), encoded now so that sending is
 * a masked copy (short I2C interrupt). */
void rab_tx_store(rab_tx_t *tx, uint8_t e, uint32_t data, uint8_t bits);

/* Queues one frame of its stored data on every emitter that has some
 * (register 15), re-encoded if the data length changed since it was stored. */
void rab_tx_send_stored(rab_tx_t *tx, uint8_t bits);

/* One 100 us slot: returns the emitters whose carrier is on during it. */
uint16_t rab_tx_slot(rab_tx_t *tx);

/* A frame on the air or pending. */
bool rab_tx_busy(const rab_tx_t *tx);

#endif /* RAB_TX_H */
