/* main.c: the range-and-bearing board's main loop. Interrupts do the slot
 * (rab_board_slot) and the I2C slave; the loop decodes the frames that ended
 * and groups them into messages (rab_rx_take), computes bearing and range (a
 * few hundred cycles each, never inside an interrupt), notices STOP
 * conditions and applies the TX power. It must come round within 17.8 ms of
 * a frame's end (rab_rx.h); one pass is a few hundred microseconds at most. */
#include "rab_hw.h"

int main(void)
{
    uint8_t power = (uint8_t)RAB_TX_POWER_DEFAULT;
    rab_hw_init();
    for (;;) {
        rab_raw_t raw;
        rab_msg_t msg;
        bool got;
        uint16_t sr;
        /* Decoding and grouping: no masking (single producer / single consumer
         * hand-over with the slot interrupt, rab_rx.h). */
        got = rab_rx_take(&rab_hw_board.rx, &raw);
        if (got) {
            rab_board_compute(&rab_hw_board, &raw, &msg);
        }
        /* Counters and FIFO are shared with the I2C interrupt: masked. */
        sr = rab_hw_mask_isrs();
        rab_rx_commit(&rab_hw_board.rx);
        if (got) {
            rab_board_deliver(&rab_hw_board, &msg);
        }
        rab_hw_unmask_isrs(sr);
        /* The slave module has no STOP interrupt: poll for it. */
        if ((I2C1STAT & I2CSTAT_P) != 0u && rab_hw_board.slave_state != (uint8_t)RAB_SLAVE_IDLE) {
            sr = rab_hw_mask_isrs();
            rab_slave_stop(&rab_hw_board);
            rab_hw_unmask_isrs(sr);
        }
        if (rab_hw_board.tx_power != power) { /* register 12 */
            power = rab_hw_board.tx_power;
            rab_hw_set_power(power);
        }
    }
}
