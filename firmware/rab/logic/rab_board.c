/* rab_board.c: slot, main-loop processing and the receive FIFO (rab_board.h). */
#include "rab_board.h"

#include <string.h>

void rab_board_init(rab_board_t *b)
{
    memset(b, 0, sizeof *b);
    rab_tx_init(&b->tx);
    rab_rx_init(&b->rx);
    b->data_bits = (uint8_t)RAB_AIR_DEFAULT_BITS;
    b->tx_power = (uint8_t)RAB_TX_POWER_DEFAULT;
    b->calc_mode = (uint8_t)RAB_CALC_ON_BOARD;
    b->slave_state = (uint8_t)RAB_SLAVE_IDLE;
}

uint16_t rab_board_slot(rab_board_t *b, const uint16_t sample[RAB_AIR_RECEIVERS])
{
    rab_rx_slot(&b->rx, sample);
    return rab_tx_slot(&b->tx);
}

uint16_t rab_board_slot_mask(rab_board_t *b, uint16_t on, const uint16_t peak[RAB_AIR_RECEIVERS],
                             uint16_t *peak_reset)
{
    *peak_reset = rab_rx_slot_mask(&b->rx, on, peak);
    return rab_tx_slot(&b->tx);
}

bool rab_board_take(rab_board_t *b, rab_raw_t *raw)
{
    return rab_rx_pop(&b->rx, raw);
}

void rab_board_compute(const rab_board_t *b, const rab_raw_t *raw, rab_msg_t *msg)
{
    uint16_t p[RAB_AIR_RECEIVERS];
    uint8_t i;
    for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
        uint16_t a = b->rx.ambient[i];
        p[i] = ((raw->mask >> i) & 1u) != 0u && raw->peak[i] > a ? (uint16_t)(raw->peak[i] - a) : 0u;
    }
    msg->data = raw->data;
    rab_geom_compute(p, raw->mask, &msg->g);
    if (b->calc_mode != RAB_CALC_ON_BOARD) {
        msg->g.bearing_e4 = 0; /* the host computes from peak and sensor */
        msg->g.range = 0u;
    }
}

void rab_board_deliver(rab_board_t *b, const rab_msg_t *msg)
{
    (void)rab_fifo_push(&b->fifo, msg);
}

bool rab_board_process(rab_board_t *b)
{
    rab_raw_t raw;
    rab_msg_t msg;
    if (!rab_board_take(b, &raw)) {
        return false;
    }
    rab_board_compute(b, &raw, &msg);
    rab_board_deliver(b, &msg);
    return true;
}

bool rab_fifo_push(rab_fifo_t *f, const rab_msg_t *m)
{
    if (f->count >= RAB_RX_FIFO_DEPTH) {
        if (f->overflow != 0xFFFFu) {
            ++f->overflow;
        }
        return false;
    }
    f->m[(unsigned)(f->head + f->count) % RAB_RX_FIFO_DEPTH] = *m;
    ++f->count;
    return true;
}

bool rab_fifo_pop(rab_fifo_t *f, rab_msg_t *m)
{
    if (f->count == 0u) {
        return false;
    }
    *m = f->m[f->head];
    f->head = (uint8_t)((f->head + 1u) % RAB_RX_FIFO_DEPTH);
    --f->count;
    return true;
}
