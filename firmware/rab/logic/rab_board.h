/* rab_board.h: the whole board's portable logic: encoder, decoders, message
 * computation, the 10-deep receive FIFO and the I2C register file / slave.
 *
 * Who calls what (firmware/rab/hw/ does exactly this, and the tests too):
 *   100 us timer interrupt : rab_board_slot_mask()   (e-RandB: chip mask + peaks in, emitter mask out)
 *                            or rab_board_slot()     (ADC samples thresholded: host model, tests)
 *   I2C slave interrupt    : rab_slave_*()           (one call per peripheral event)
 *   main loop              : rab_board_take(), rab_board_compute(), rab_board_deliver()
 *                            (or rab_board_process() = the three in a row)
 * The slot and I2C interrupts run at the same priority, so they never preempt
 * each other. The main loop decodes and groups frames (rab_rx_take) without
 * masking them: the decoder's hand-over is single-producer/single-consumer.
 * It masks them only around rab_rx_commit (the counters that the I2C
 * interrupt reads and resets) and deliver (the FIFO), never around decoding
 * or the computation. rab_board_take = rab_rx_take + rab_rx_commit, for
 * callers in one context; firmware/rab/hw/main.c calls the two apart.
 * Portable C99, no hardware access.
 */
#ifndef RAB_BOARD_H
#define RAB_BOARD_H

#include <stdbool.h>
#include <stdint.h>

#include "rab_geom.h"
#include "rab_rx.h"
#include "rab_tx.h"
#include "tsswarm/protocol/rab_i2c.h"

typedef struct {
    uint32_t data;
    rab_geom_t g;
} rab_msg_t;

typedef struct {
    rab_msg_t m[RAB_RX_FIFO_DEPTH];
    uint8_t head;      /* oldest */
    uint8_t count;
    uint16_t overflow; /* messages dropped because the FIFO was full (saturates) */
} rab_fifo_t;

typedef enum {
    RAB_SLAVE_IDLE = 0,  /* not addressed */
    RAB_SLAVE_POINTER,   /* addressed for writing, next byte = register pointer */
    RAB_SLAVE_WRITE,     /* data bytes go to ptr, ptr + 1, ... */
    RAB_SLAVE_IGNORE,    /* refused pointer: the rest of the write is dropped */
    RAB_SLAVE_READ       /* read requests return ptr, ptr + 1, ... */
} rab_slave_state_t;

typedef struct {
    rab_tx_t tx;
    rab_rx_t rx;
    rab_fifo_t fifo;
    rab_msg_t cur;        /* message popped by the last read of register 0 */
    uint32_t aux;         /* registers 13, 19, 20 */
    uint8_t data_bits;    /* register 21 */
    uint8_t tx_power;     /* register 12 */
    uint8_t calc_mode;    /* register 17 */
    uint8_t bad_access;   /* refused accesses (saturates) */
    uint8_t slave_state;  /* rab_slave_state_t */
    uint8_t ptr;          /* register pointer */
    uint8_t snap[RAB_I2C_STATUS_LEN]; /* status block, latched when a read is addressed */
} rab_board_t;

void rab_board_init(rab_board_t *b);

/* 100 us slot: decodes one sample per receiver, returns the emitters to light. */
uint16_t rab_board_slot(rab_board_t *b, const uint16_t sample[RAB_AIR_RECEIVERS]);

/* The slot for digital receivers (rab_rx_slot_mask): chip mask and peaks in,
 * emitters to light out; *peak_reset = the receivers whose peak detector to
 * hold in reset during the next slot. What firmware/rab/hw/isr.c calls. */
uint16_t rab_board_slot_mask(rab_board_t *b, uint16_t on, const uint16_t peak[RAB_AIR_RECEIVERS],
                             uint16_t *peak_reset);

bool rab_board_take(rab_board_t *b, rab_raw_t *raw);
void rab_board_compute(const rab_board_t *b, const rab_raw_t *raw, rab_msg_t *msg);
void rab_board_deliver(rab_board_t *b, const rab_msg_t *msg);
bool rab_board_process(rab_board_t *b); /* true if a message was handled */

/* Receive FIFO (10 deep). Push drops the new message and counts it when full. */
bool rab_fifo_push(rab_fifo_t *f, const rab_msg_t *m);
bool rab_fifo_pop(rab_fifo_t *f, rab_msg_t *m);

/* I2C slave events, in bus order. The hw layer forwards them as they come. */
void rab_slave_start(rab_board_t *b);                   /* START or repeated START */
bool rab_slave_address(rab_board_t *b, uint8_t addr_rw); /* true = ours, ACK */
bool rab_slave_write(rab_board_t *b, uint8_t byte);     /* master wrote a byte; true = ACK */
uint8_t rab_slave_read(rab_board_t *b);                 /* master reads: the byte to send */
void rab_slave_stop(rab_board_t *b);                    /* STOP */

#endif /* RAB_BOARD_H */
