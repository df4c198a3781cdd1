/* rab_rx.h: the 12 receivers' frame decoders, split between the 100 us slot
 * interrupt (rab_rx_slot: cheap, bit-parallel) and the main loop (rab_rx_take:
 * data extraction, check and message grouping).
 *
 * Slot interrupt, for all 12 receivers at once on 16-bit masks (bit i =
 * receiver i): the chip mask comes from the receivers' digital outputs
 * (rab_rx_slot_mask, the e-RandB) or from thresholding the samples: "on" when
 * the sample exceeds the receiver's threshold (ambient offset + margin)
 * (rab_rx_slot); it goes into a ring of the last 256 slots. A header is 6 on-chips after an off-chip on an idle
 * receiver; the slot's samples (the receivers' peaks) and the data length go
 * into a header record, and the receiver's bit goes into the end ring at the
 * slot of the frame's last chip (the frame length is fixed by the data
 * length). Inside a frame, chip pairs must be (on, off) = 1 or (off, on) = 0;
 * anything else is a Manchester violation and frees the receiver at once;
 * its end, still in the ring, is then stale: a 2-bit bit-sliced count per
 * receiver (stale0/stale1) says how many stale ends to skip. Receivers whose
 * end comes and is not stale finished their frame: they go to the main loop
 * as one frame-end event (slot, mask), with the slot's violations. No
 * per-receiver work in the interrupt. A change of the data length aborts the
 * frames in flight, so that all ends in the ring are in start order.
 *
 * Main loop: for every receiver of a frame-end event, the header record
 * gives the start and the length, the chip ring the data bits (first chip of
 * each pair) and the check (MSB first), which is verified here. Receivers
 * that decoded the same data within RAB_RX_GROUP_WINDOW slots of each other
 * form one message (their peaks give bearing and range). The main loop must
 * take messages within 256 - 78 slots (17.8 ms) of a frame's end, before the
 * chip ring is overwritten; later frames are counted as lost.
 *
 * Concurrency: single producer (slot) / single consumer (main loop) on
 * free-running indices; rab_rx_take needs no masking. Counters: rab_rx_commit
 * folds the interrupt's and the main loop's counts into rx_ok / rx_bad /
 * lost, which the I2C interrupt reads and resets, so it must run with that
 * interrupt masked (a few instructions). rab_rx_pop = take + commit.
 * Portable C99, no hardware access.
 */
#ifndef RAB_RX_H
#define RAB_RX_H

#include <stdbool.h>
#include <stdint.h>

#include "tsswarm/protocol/rab_air.h"

#define RAB_RX_GROUP_WINDOW 1u        /* slots after the first decode that others may join */
#define RAB_RX_CHIP_RING 256u         /* chip masks kept (indexed by the low 8 bits of the slot) */
#define RAB_RX_HEADERS 32u            /* header records kept (power of 2, <= 128) */
#define RAB_RX_ENDS 16u               /* frame-end events waiting for the main loop (power of 2) */
#define RAB_RX_END_RING 128u          /* > the longest frame after its header (72 chips) */
#define RAB_RX_MARGIN_DEFAULT 64u     /* ADC counts above ambient for "carrier on" */
#define RAB_RX_AMBIENT_SAMPLES_LOG2 7u /* ambient = mean of 128 samples per receiver */
/* The ambient measurement samples one receiver per slot, in turn: 12 x 128
 * slots = 153.6 ms, receiver i every 1.2 ms (15 periods of 100 Hz lamp
 * flicker, its phases evenly covered: 25 samples per 30 ms). */
#define RAB_RX_AMBIENT_SLOTS ((uint16_t)(RAB_AIR_RECEIVERS << RAB_RX_AMBIENT_SAMPLES_LOG2))

typedef struct {
    uint32_t data;
    uint16_t peak[RAB_AIR_RECEIVERS]; /* raw peak sample (ambient not subtracted), 0 outside mask */
    uint16_t mask;                    /* receivers that decoded it */
    uint8_t bits;
    uint8_t age;                      /* unused, 0 */
} rab_raw_t;

typedef struct {
    uint16_t slot;                      /* slot of the header's last chip */
    uint16_t mask;                      /* receivers that found a header in it */
    uint16_t sample[RAB_AIR_RECEIVERS]; /* that slot's samples: the receivers' peaks */
    uint16_t bits;                      /* data length of these frames */
    uint16_t spare;                     /* 32 bytes: the slot indexes with a shift */
} rab_rx_hdr_t;

typedef struct {
    uint16_t slot; /* slot of the frames' last chip */
    uint16_t mask; /* receivers whose frame ended there without a violation */
    uint16_t viol; /* receivers with a Manchester violation in that slot */
} rab_rx_end_t;

typedef struct {
    uint32_t data;
    uint16_t slot; /* of the last chip */
    uint16_t peak;
    uint8_t rcv;
    uint8_t bits;
} rab_rx_dec_t;

typedef struct {
    /* Written by the slot interrupt. */
    uint16_t thr[RAB_AIR_RECEIVERS];     /* chip on iff sample > thr */
    uint16_t ambient[RAB_AIR_RECEIVERS]; /* ambient offset (register 16) */
    uint16_t hist[RAB_AIR_HEADER_CHIPS]; /* chip masks of the previous slots, [0] = last */
    uint16_t busy;                       /* receivers decoding a frame */
    uint16_t second;                     /* busy receivers whose next chip ends a pair */
    uint16_t stale0, stale1;             /* per receiver: stale ends in the ring (0..3, saturating) */
    uint16_t margin;
    uint8_t bits;                        /* configured data length */
    uint8_t span;                        /* chips after the header: 2 * (bits + check bits) */
    uint16_t end_ring[RAB_RX_END_RING];  /* [slot & 127]: receivers whose frame ends in that slot */
    volatile uint16_t now;               /* slots run (wraps); slot n's chips: chips[n & 255] */
    uint16_t chips[RAB_RX_CHIP_RING];
    rab_rx_hdr_t hdr[RAB_RX_HEADERS];
    volatile uint8_t hdr_head;           /* header records written (wraps) */
    rab_rx_end_t end[RAB_RX_ENDS];
    volatile uint8_t end_head;           /* frame-end events written (wraps) */
    volatile uint8_t end_tail;           /* events taken, written by the main loop */
    volatile uint16_t lost_n;            /* events dropped (queue full), frames aborted (wraps) */
    uint16_t amb_left;                   /* rounds of the 12 receivers left in the ambient measurement */
    uint8_t amb_next;                    /* receiver the next ambient slot samples */
    volatile uint8_t amb_done;           /* sums complete, ambient[] and thr[] not yet set (rab_rx_commit) */
    uint32_t amb_sum[RAB_AIR_RECEIVERS];
    /* Main loop only. */
    rab_rx_dec_t dec[RAB_AIR_RECEIVERS]; /* decodes waiting for their group window, oldest first */
    uint8_t ndec;
    uint16_t lost_seen;                  /* interrupt count already folded in */
    uint16_t ok_pend, bad_pend, lost_pend;
    /* Counters (rab_rx_commit; read and reset by the I2C register file). */
    uint16_t rx_ok;  /* messages formed (wraps) */
    uint16_t rx_bad; /* receiver decodes rejected: violations and bad checks (wraps) */
    uint16_t lost;   /* frames lost: the main loop fell behind (saturates) */
} rab_rx_t;

void rab_rx_init(rab_rx_t *rx);

/* Data length for frames whose header is found from now on (8/16/24/32; other
 * values are ignored). A different length aborts the frames being received
 * (counted as lost). Same context as rab_rx_slot (the I2C interrupt). */
void rab_rx_set_bits(rab_rx_t *rx, uint8_t bits);

/* Starts measuring the ambient level (register 16): for RAB_RX_AMBIENT_SLOTS
 * slots the slot interrupt adds one receiver's sample per slot (one 32-bit
 * addition, not twelve); the next
 * rab_rx_commit (main loop, interrupts masked) then sets ambient[] to the
 * means and the thresholds from them, so no slot carries the divisions.
 * Busy until then. Same context as rab_rx_slot (the I2C interrupt). */
void rab_rx_ambient_start(rab_rx_t *rx);
bool rab_rx_ambient_busy(const rab_rx_t *rx);

/* One 100 us slot (interrupt): sample[i] = ADC value of receiver i's peak detector. */
void rab_rx_slot(rab_rx_t *rx, const uint16_t sample[RAB_AIR_RECEIVERS]);

/* The same slot for boards whose receivers give the chips directly (the
 * e-RandB: demodulated digital outputs): on = chip mask (bit i = receiver i),
 * peak[i] = receiver i's peak detector (ADC). Returns the receivers whose
 * peak detector should be held in reset during the next slot: idle ones at
 * the 3rd or 4th on-chip of a possible header, so that the peak sampled at
 * the header's end (the 6th chip) is that frame's, as the original firmware
 * does (it resets all detectors during the header). The ambient measurement
 * and the thresholds then only matter for the peaks. */
uint16_t rab_rx_slot_mask(rab_rx_t *rx, uint16_t on, const uint16_t peak[RAB_AIR_RECEIVERS]);

/* Main loop: decodes the frames that ended and returns the oldest complete
 * message (false: none yet). Needs no masking against rab_rx_slot. */
bool rab_rx_take(rab_rx_t *rx, rab_raw_t *out);

/* Main loop, with the I2C interrupt masked: updates rx_ok, rx_bad, lost, and
 * ends a finished ambient measurement (ambient[], thr[]). */
void rab_rx_commit(rab_rx_t *rx);

/* rab_rx_take + rab_rx_commit (for callers in one context, e.g. tests). */
bool rab_rx_pop(rab_rx_t *rx, rab_raw_t *out);

#endif /* RAB_RX_H */
