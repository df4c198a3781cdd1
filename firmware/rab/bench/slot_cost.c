/* slot_cost.c: drives the 100 us slot handler through fixed scenarios so that
 * callgrind can count its instructions per kind of slot (docs/performance.md):
 *
 *   valgrind --tool=callgrind --callgrind-out-file=s.out ./tsswarm_rab_slot_cost <scenario>
 *   callgrind_annotate --inclusive=yes s.out | grep bench_
 *
 * or firmware/rab/bench/slot_cost.sh <this program>, which runs every scenario
 * and prints the table. Scenarios (200 frames of 32 bits each):
 *   idle     no frame on the air, nothing to send
 *   tx12     12 emitters with distinct data (register 15), receivers idle
 *   rx12     all 12 receivers inside frames (3 senders, 4 receivers each), TX idle
 *   both     tx12 and rx12 at once, frames aligned (the heaviest combination)
 *   typical  one broadcast (register 14) + one sender seen by receivers 0..3
 *   mixed    headers, frame ends and violations in one slot (run_mixed)
 *   ambient  idle during the ambient measurement (register 16): 4 whole
 *            measurements; the last slot of each goes to bench_ambend, and the
 *            main loop's rab_rx_commit that finishes it to bench_finish
 *   mixed-ambient  mixed, with an ambient measurement running all the time
 *            (restarted as soon as the main loop has finished the last one)
 * A scenario name ending in "-board" runs it through rab_board_slot_mask
 * (wrappers board_*) instead of rab_board_slot (bench_*).
 * Each slot of a frame goes through the never-inlined wrapper of its kind,
 * with k = chip index in the frame: bench_start (k = 0: the encoder starts a
 * frame), bench_hdr (k = 1..4), bench_det (k = 5: headers found), bench_first /
 * bench_second (first / second chip of a data or check bit), bench_done (last
 * chip: the decodes complete), bench_close (k + 1: the old grouping window
 * closed here), bench_tail (idle slot). Inclusive Ir / calls (printed on
 * stdout) = instructions per slot of that kind. Outside the interrupt:
 * bench_take (main loop: every call, most find nothing), bench_compute (bearing and
 * range); in the I2C interrupt: bench_store (one emitter's data, registers
 * 0..11), bench_send (register 15), bench_queue (register 14).
 * Not a test; deterministic, no timing. */
#include <stdio.h>
#include <string.h>

#include "rab_board.h"

#define FRAMES 200u
#define HIGH 3000u /* carrier on: well above threshold */
#define LOW 40u    /* ambient */

typedef uint16_t (*slot_fn)(rab_board_t *, const uint16_t *);

enum { K_START, K_HDR, K_DET, K_FIRST, K_SECOND, K_DONE, K_CLOSE, K_TAIL, K_MIXED, K_REST, K_AMBEND, K_TAKE, K_COMPUTE, K_STORE, K_SEND, K_QUEUE, K_FINISH, K_N };
static const char *const names[K_N] = {"start", "hdr",  "det",   "first", "second", "done",   "close", "tail", "mixed",
                                       "rest",  "ambend", "take", "compute", "store", "send", "queue", "finish"};

/* bench_*: rab_board_slot (chips by thresholding the samples: the host model,
 * the tests); board_*: rab_board_slot_mask (chips from the digital receiver
 * outputs, samples = peaks: what hw/isr.c runs on the e-RandB). The chip mask
 * of board_* is computed outside the wrapper, as the ISR reads it from PORTD. */
static uint16_t g_on;
static uint16_t g_reset;
#define WRAP(name)                                                                                                     \
    static uint16_t bench_##name(rab_board_t *b, const uint16_t *s) { return rab_board_slot(b, s); }                 \
    static uint16_t board_##name(rab_board_t *b, const uint16_t *s) { return rab_board_slot_mask(b, g_on, s, &g_reset); }
WRAP(start)
WRAP(hdr)
WRAP(det)
WRAP(first)
WRAP(second)
WRAP(done)
WRAP(close)
WRAP(tail)
WRAP(mixed)
WRAP(rest)
WRAP(ambend)
static bool bench_take(rab_board_t *b, rab_raw_t *r) { return rab_board_take(b, r); }
static void bench_compute(const rab_board_t *b, const rab_raw_t *r, rab_msg_t *m) { rab_board_compute(b, r, m); }
static void bench_finish(rab_board_t *b) { rab_rx_commit(&b->rx); }

static void bench_store(rab_board_t *b, uint8_t e, uint32_t data) { rab_tx_store(&b->tx, e, data, 32u); }
static void bench_send(rab_board_t *b) { rab_tx_send_stored(&b->tx, 32u); }
static void bench_queue(rab_board_t *b, uint32_t data) { rab_tx_queue(&b->tx, RAB_TX_ALL_EMITTERS, data, 32u); }

static unsigned long calls[K_N];
static volatile uint16_t sink;

/* Volatile pointers: the compiler cannot inline the wrappers away. */
static slot_fn volatile f_slot[K_TAKE] = {bench_start, bench_hdr,  bench_det,   bench_first, bench_second, bench_done,
                                          bench_close, bench_tail, bench_mixed, bench_rest,  bench_ambend};
static const slot_fn f_board[K_TAKE] = {board_start, board_hdr,  board_det,   board_first, board_second, board_done,
                                        board_close, board_tail, board_mixed, board_rest,  board_ambend};
static const char *prefix = "bench";

/* The chip mask the ISR would read from the receivers (board_* only). */
static void set_on(const rab_board_t *b, const uint16_t *s)
{
    uint8_t i;
    g_on = 0u;
    for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
        if (s[i] > b->rx.thr[i]) {
            g_on = (uint16_t)(g_on | (1u << i));
        }
    }
}
static bool (*volatile f_take)(rab_board_t *, rab_raw_t *) = bench_take;
static void (*volatile f_compute)(const rab_board_t *, const rab_raw_t *, rab_msg_t *) = bench_compute;
static void (*volatile f_store)(rab_board_t *, uint8_t, uint32_t) = bench_store;
static void (*volatile f_send)(rab_board_t *) = bench_send;
static void (*volatile f_queue)(rab_board_t *, uint32_t) = bench_queue;
static void (*volatile f_finish)(rab_board_t *) = bench_finish;
static int g_ambient; /* mixed-ambient: keep a measurement running */

/* Register 15 as the host uses it: the 12 emitters' data (registers 0..11,
 * one store each), then the send. I2C interrupt context. */
static void request12(rab_board_t *b, uint32_t seed)
{
    uint8_t e;
    for (e = 0u; e < RAB_AIR_EMITTERS; ++e) {
        (*f_store)(b, e, seed * 2654435761u + e * 40503u);
        ++calls[K_STORE];
    }
    (*f_send)(b);
    ++calls[K_SEND];
}


static int kind(uint32_t k, uint32_t chips)
{
    if (k == 0u) {
        return K_START;
    }
    if (k < RAB_AIR_HEADER_CHIPS - 1u) {
        return K_HDR;
    }
    if (k == RAB_AIR_HEADER_CHIPS - 1u) {
        return K_DET;
    }
    if (k + 1u < chips) {
        return ((k - RAB_AIR_HEADER_CHIPS) & 1u) == 0u ? K_FIRST : K_SECOND;
    }
    return k + 1u == chips ? K_DONE : k == chips ? K_CLOSE : K_TAIL;
}

/* tx 1: 12 distinct emitters (register 15); tx 2: one broadcast (register 14).
 * rx 1: all 12 receivers (3 senders); rx 2: receivers 0..3 (one sender). */
static void run(rab_board_t *b, int tx, int rx)
{
    uint32_t n;
    uint32_t k;
    uint16_t s[RAB_AIR_RECEIVERS];
    uint8_t i;
    const uint32_t chips = RAB_AIR_CHIPS(32u);
    for (n = 0u; n < FRAMES; ++n) {
        uint32_t data = n * 0x9E3779B9u;
        if (tx == 1) {
            request12(b, n);
        } else if (tx == 2) {
            (*f_queue)(b, n * 2654435761u);
            ++calls[K_QUEUE];
        }
        for (k = 0u; k < chips + 3u; ++k) { /* + 3 idle slots */
            int c = kind(k, chips);
            for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
                int on = rx && k < chips && (rx == 1 || i < 4u) && rab_air_chip(data + (i >> 2), 32u, k);
                s[i] = (uint16_t)(on ? HIGH : LOW);
            }
            set_on(b, s);
            sink = (*f_slot[c])(b, s);
            ++calls[c];
            {
                rab_raw_t raw;
                rab_msg_t msg;
                while (++calls[K_TAKE], (*f_take)(b, &raw)) {
                    (*f_compute)(b, &raw, &msg);
                    ++calls[K_COMPUTE];
                    rab_board_deliver(b, &msg);
                    (void)rab_fifo_pop(&b->fifo, &msg);
                }
            }
        }
    }
}

/* The heaviest slot the decoders can meet, which aligned frames never
 * produce: in period slot 5 receivers 0..3 find a header, receivers 4..7
 * receive their last chip and receivers 8..11 a Manchester violation (chip 7
 * of their frame flipped), while the 12 emitters start a frame. Period 81
 * slots; every other slot goes to bench_rest. */
static void run_mixed(rab_board_t *b)
{
    const uint32_t chips = RAB_AIR_CHIPS(32u);
    const uint32_t period = chips + 3u;
    const uint32_t off[3] = {0u, 9u, 79u}; /* frame start of each group, in period slots */
    uint32_t n;
    uint32_t p;
    uint16_t s[RAB_AIR_RECEIVERS];
    uint8_t i;
    for (n = 0u; n < FRAMES; ++n) {
        for (p = 0u; p < period; ++p) {
            int c = p == 5u ? K_MIXED : K_REST;
            uint32_t t = n * period + p;
            if (p == 5u) {
                request12(b, n);
            }
            if (g_ambient && !rab_rx_ambient_busy(&b->rx)) {
                rab_rx_ambient_start(&b->rx); /* register 16, I2C interrupt */
            }
            for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
                uint32_t g = i >> 2;
                uint32_t u = t - off[g]; /* slots since this group's first frame started */
                uint32_t k = u % period; /* chip index in this group's current frame */
                int on = t >= off[g] && k < chips && rab_air_chip((u / period) * 0x9E3779B9u + g, 32u, k);
                if (g == 2u && k == 7u) {
                    on = !on;
                }
                s[i] = (uint16_t)(on ? HIGH : LOW);
            }
            set_on(b, s);
            sink = (*f_slot[c])(b, s);
            ++calls[c];
            {
                rab_raw_t raw;
                rab_msg_t msg;
                while (++calls[K_TAKE], (*f_take)(b, &raw)) {
                    (*f_compute)(b, &raw, &msg);
                    ++calls[K_COMPUTE];
                    rab_board_deliver(b, &msg);
                    (void)rab_fifo_pop(&b->fifo, &msg);
                }
            }
        }
    }
}

int main(int argc, char **argv)
{
    static rab_board_t b;
    static char name[32];
    const char *sc = argc > 1 ? argv[1] : "";
    size_t len = strlen(sc);
    int j;
    if (len > 6u && len < sizeof name && strcmp(sc + len - 6u, "-board") == 0) {
        memcpy(name, sc, len - 6u);
        name[len - 6u] = '\0';
        sc = name;
        prefix = "board";
        for (j = 0; j < K_TAKE; ++j) {
            f_slot[j] = f_board[j];
        }
    }
    rab_board_init(&b);
    b.data_bits = 32u;
    rab_rx_set_bits(&b.rx, 32u);
    if (strcmp(sc, "idle") == 0) {
        run(&b, 0, 0);
    } else if (strcmp(sc, "tx12") == 0) {
        run(&b, 1, 0);
    } else if (strcmp(sc, "rx12") == 0) {
        run(&b, 0, 1);
    } else if (strcmp(sc, "both") == 0) {
        run(&b, 1, 1);
    } else if (strcmp(sc, "typical") == 0) {
        run(&b, 2, 2);
    } else if (strcmp(sc, "mixed") == 0) {
        run_mixed(&b);
    } else if (strcmp(sc, "mixed-ambient") == 0) {
        g_ambient = 1;
        run_mixed(&b);
    } else if (strcmp(sc, "ambient") == 0) {
        for (j = 0; j < 4; ++j) {
            uint16_t s[RAB_AIR_RECEIVERS];
            uint16_t k;
            uint8_t i;
            rab_rx_ambient_start(&b.rx); /* 153.6 ms, then rab_rx_commit sets the means */
            for (k = 0u; k < RAB_RX_AMBIENT_SLOTS; ++k) {
                int c = k + 1u == RAB_RX_AMBIENT_SLOTS ? K_AMBEND : K_TAIL;
                for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
                    s[i] = (uint16_t)(LOW + ((k + i) & 7u));
                }
                set_on(&b, s);
                sink = (*f_slot[c])(&b, s);
                ++calls[c];
            }
            (*f_finish)(&b);
            ++calls[K_FINISH];
        }
    } else {
        fprintf(stderr, "usage: %s idle|tx12|rx12|both|typical|mixed|mixed-ambient|ambient[-board]\n", argv[0]);
        return 2;
    }
    printf("calls:");
    for (j = 0; j < K_N; ++j) {
        printf(" %s_%s %lu", j < K_TAKE ? prefix : "bench", names[j], calls[j]);
    }
    printf("\nmessages formed %u, rejected decodes %u, lost %u\n", (unsigned)b.rx.rx_ok, (unsigned)b.rx.rx_bad,
           (unsigned)b.rx.lost);
    return 0;
}
