/* fuzz_rab_i2c.c: libFuzzer target for the range-and-bearing board's I2C slave
 * and register file, interleaved with 100 us slots and main-loop steps (the
 * register side effects reach the encoder, the decoders and the FIFO).
 * Built and run by scripts/fuzz-firmware.sh (target rab_i2c):
 *   clang -fsanitize=fuzzer,address,undefined ...
 * Input: a sequence of operations, low 3 bits of each op byte:
 *   0 START   1 address <byte>   2 master writes <byte>   3 master reads
 *   4 STOP    5 slot, receivers on per <lo> <hi> mask (bit 15 set: through
 *   rab_board_slot_mask, the chip mask given directly)     6 slot, 12 raw
 *   16-bit samples <24 bytes>   7 main-loop step
 * Any invariant broken aborts (a crash for libFuzzer). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "rab_board.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_at(int ok, int line)
{
    if (!ok) {
        fprintf(stderr, "fuzz_rab_i2c.c:%d: invariant broken\n", line);
        abort();
    }
}
#define check(cond) check_at((cond) ? 1 : 0, __LINE__)

static void invariants(const rab_board_t *b)
{
    check(b->fifo.count <= RAB_RX_FIFO_DEPTH && b->fifo.head < RAB_RX_FIFO_DEPTH);
    check(rab_air_bits_valid(b->data_bits) && rab_air_bits_valid(b->rx.bits));
    check((b->rx.busy & ~RAB_TX_ALL_EMITTERS) == 0u && (b->rx.second & ~b->rx.busy) == 0u);
    check((uint8_t)(b->rx.end_head - b->rx.end_tail) <= RAB_RX_ENDS && b->rx.ndec <= RAB_AIR_RECEIVERS);
    check(b->tx.total <= RAB_AIR_MAX_CHIPS && (b->tx.total == 0u || b->tx.chip < b->tx.total));
    check((b->tx.pend_mask & ~RAB_TX_ALL_EMITTERS) == 0u && (b->tx.stored_mask & ~RAB_TX_ALL_EMITTERS) == 0u);
    check(b->slave_state <= (uint8_t)RAB_SLAVE_READ);
    check(b->cur.g.sensor < RAB_AIR_RECEIVERS && b->cur.g.range <= RAB_GEOM_RANGE_MAX);
    check(b->cur.g.bearing_e4 >= -RAB_GEOM_PI_E4 && b->cur.g.bearing_e4 <= RAB_GEOM_PI_E4);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static rab_board_t b;
    size_t i = 0;
    rab_board_init(&b);
    while (i < size) {
        uint8_t op = (uint8_t)(data[i++] & 7u);
        uint16_t s[RAB_AIR_RECEIVERS];
        uint8_t k;
        switch (op) {
        case 0: rab_slave_start(&b); break;
        case 1:
            if (i < size) {
                (void)rab_slave_address(&b, data[i++]);
            }
            break;
        case 2:
            if (i < size) {
                (void)rab_slave_write(&b, data[i++]);
            }
            break;
        case 3: {
            uint8_t before = b.slave_state;
            uint8_t v = rab_slave_read(&b);
            check(before == (uint8_t)RAB_SLAVE_READ || v == 0xFFu);
            break;
        }
        case 4: rab_slave_stop(&b); break;
        case 5: {
            uint16_t on = 0u;
            if (i + 1u < size) {
                on = (uint16_t)(data[i] | (data[i + 1u] << 8));
                i += 2u;
            }
            for (k = 0u; k < RAB_AIR_RECEIVERS; ++k) {
                s[k] = (uint16_t)(((on >> k) & 1u) != 0u ? 3000u : 30u);
            }
            if ((on & 0x8000u) != 0u) { /* the e-RandB path: the chip mask given, peaks from s */
                uint16_t reset = 0xFFFFu;
                check((rab_board_slot_mask(&b, on, s, &reset) & ~RAB_TX_ALL_EMITTERS) == 0u);
                check((reset & ~RAB_TX_ALL_EMITTERS) == 0u && (reset & b.rx.busy) == 0u);
            } else {
                check((rab_board_slot(&b, s) & ~RAB_TX_ALL_EMITTERS) == 0u);
            }
            break;
        }
        case 6:
            for (k = 0u; k < RAB_AIR_RECEIVERS; ++k) {
                s[k] = 0u;
                if (i + 1u < size) {
                    s[k] = (uint16_t)(data[i] | (data[i + 1u] << 8));
                    i += 2u;
                }
            }
            check((rab_board_slot(&b, s) & ~RAB_TX_ALL_EMITTERS) == 0u);
            break;
        default: (void)rab_board_process(&b); break;
        }
        invariants(&b);
    }
    return 0;
}
