/* rab_rx.c: the receivers' decoders: bit-parallel slot part and main-loop
 * part (see rab_rx.h). */
#include "rab_rx.h"

#include <string.h>

#define SAT_ADD16(x, n) ((x) = (uint16_t)((uint32_t)(x) + (n) > 0xFFFFu ? 0xFFFFu : (x) + (n)))

static void set_thresholds(rab_rx_t *rx)
{
    uint8_t i;
    for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
        uint32_t t = (uint32_t)rx->ambient[i] + rx->margin;
        rx->thr[i] = (uint16_t)(t > 0xFFFFu ? 0xFFFFu : t);
    }
}

static void set_span(rab_rx_t *rx)
{
    rx->span = (uint8_t)(2u * ((unsigned)rx->bits + RAB_AIR_CHECK_BITS));
}

static uint8_t popcount12(uint16_t v)
{
    static const uint8_t nib[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
    return (uint8_t)(nib[v & 15u] + nib[(v >> 4) & 15u] + nib[(v >> 8) & 15u]);
}

void rab_rx_init(rab_rx_t *rx)
{
    memset(rx, 0, sizeof *rx);
    rx->margin = RAB_RX_MARGIN_DEFAULT;
    rx->bits = (uint8_t)RAB_AIR_DEFAULT_BITS;
    set_thresholds(rx);
    set_span(rx);
}

void rab_rx_set_bits(rab_rx_t *rx, uint8_t bits)
{
    if (rab_air_bits_valid(bits) && bits != rx->bits) {
        /* Frames in flight would end at the old length's slots: drop them,
         * so that the end ring only holds ends of one length. */
        rx->lost_n = (uint16_t)(rx->lost_n + popcount12(rx->busy));
        rx->busy = 0u;
        rx->second = 0u;
        rx->stale0 = 0u;
        rx->stale1 = 0u;
        memset(rx->end_ring, 0, sizeof rx->end_ring);
        rx->bits = bits;
        set_span(rx);
    }
}

void rab_rx_ambient_start(rab_rx_t *rx)
{
    memset(rx->amb_sum, 0, sizeof rx->amb_sum);
    rx->amb_done = 0u;
    rx->amb_next = 0u;
    rx->amb_left = (uint16_t)(1u << RAB_RX_AMBIENT_SAMPLES_LOG2);
}

bool rab_rx_ambient_busy(const rab_rx_t *rx)
{
    return rx->amb_left != 0u || rx->amb_done != 0u;
}

/* Slot interrupt: one receiver per slot, in turn. */
static void ambient_step(rab_rx_t *rx, const uint16_t *s)
{
    uint8_t i = rx->amb_next;
    rx->amb_sum[i] += s[i];
    if (++i == (uint8_t)RAB_AIR_RECEIVERS) {
        i = 0u;
        if (--rx->amb_left == 0u) {
            rx->amb_done = 1u;
        }
    }
    rx->amb_next = i;
}

/* Main loop (rab_rx_commit): the means and the thresholds. */
static void ambient_finish(rab_rx_t *rx)
{
    uint8_t i;
    for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
        rx->ambient[i] = (uint16_t)(rx->amb_sum[i] >> RAB_RX_AMBIENT_SAMPLES_LOG2);
    }
    set_thresholds(rx);
    rx->amb_done = 0u;
}

/* One slot with its chip mask m known (bit i = receiver i sees the carrier). */
static void slot_core(rab_rx_t *rx, uint16_t m, const uint16_t sample[RAB_AIR_RECEIVERS])
{
    const uint16_t now = rx->now;
    const uint16_t busy0 = rx->busy;
    uint16_t busy = busy0;
    uint16_t fin = 0u;
    uint16_t b2;
    uint16_t viol;
    uint16_t det;
    rx->chips[now & (RAB_RX_CHIP_RING - 1u)] = m;
    if (rx->amb_left != 0u) {
        ambient_step(rx, sample);
    }
    /* Second chip of a pair: it must differ from the first (hist[0], the
     * previous slot's chips). A violation frees the receiver; its end in the
     * ring becomes stale (count + 1, saturating at 3). */
    b2 = (uint16_t)(busy & rx->second);
    viol = (uint16_t)(b2 & (uint16_t)~(rx->hist[0] ^ m));
    if (viol != 0u) {
        uint16_t s0 = rx->stale0;
        uint16_t s1 = rx->stale1;
        busy = (uint16_t)(busy & (uint16_t)~viol);
        rx->stale0 = (uint16_t)((s0 ^ viol) | (s1 & viol));
        rx->stale1 = (uint16_t)(s1 | (s0 & viol));
    }
    /* Frame ends due now: stale ones count down, the others finish. */
    {
        uint16_t *slot_end = &rx->end_ring[now & (RAB_RX_END_RING - 1u)];
        uint16_t e = *slot_end;
        if (e != 0u) {
            uint16_t s0 = rx->stale0;
            uint16_t s1 = rx->stale1;
            uint16_t st = (uint16_t)(e & (s0 | s1));
            *slot_end = 0u;
            if (st != 0u) {
                rx->stale0 = (uint16_t)(s0 ^ st);
                rx->stale1 = (uint16_t)(s1 ^ (st & (uint16_t)~s0));
            }
            fin = (uint16_t)(e & busy & (uint16_t)~st);
            busy = (uint16_t)(busy & (uint16_t)~fin);
        }
    }
    if ((fin | viol) != 0u) {
        uint8_t h = rx->end_head;
        if ((uint8_t)(h - rx->end_tail) >= RAB_RX_ENDS) {
            rx->lost_n = (uint16_t)(rx->lost_n + 1u);
        } else {
            rab_rx_end_t *ev = &rx->end[h & (RAB_RX_ENDS - 1u)];
            ev->slot = now;
            ev->mask = fin;
            ev->viol = viol;
            rx->end_head = (uint8_t)(h + 1u);
        }
    }
    /* Headers: 6 on-chips ending now, after an off-chip, on idle receivers. */
    det = (uint16_t)(m & rx->hist[0] & rx->hist[1] & rx->hist[2] & rx->hist[3] & rx->hist[4] &
                     (uint16_t)~(rx->hist[5] | busy0));
    rx->second = (uint16_t)((rx->second ^ busy0) & busy);
    if (det != 0u) {
        uint8_t h = rx->hdr_head;
        rab_rx_hdr_t *r = &rx->hdr[h & (RAB_RX_HEADERS - 1u)];
        rx->end_ring[(uint16_t)(now + rx->span) & (RAB_RX_END_RING - 1u)] |= det;
        r->slot = now;
        r->mask = det;
        r->bits = rx->bits;
        memcpy(r->sample, sample, sizeof r->sample);
        rx->hdr_head = (uint8_t)(h + 1u);
        busy = (uint16_t)(busy | det); /* a new frame starts with a first chip: not in `second` */
    }
    rx->busy = busy;
    /* A receiver that just finished a frame counts as having seen an off-chip,
     * so that a frame sent right after it is found too. */
    rx->hist[5] = rx->hist[4];
    rx->hist[4] = rx->hist[3];
    rx->hist[3] = rx->hist[2];
    rx->hist[2] = rx->hist[1];
    rx->hist[1] = rx->hist[0];
    rx->hist[0] = (uint16_t)(m & (uint16_t)~fin);
    rx->now = (uint16_t)(now + 1u);
}

void rab_rx_slot(rab_rx_t *rx, const uint16_t sample[RAB_AIR_RECEIVERS])
{
    uint16_t m = 0u;
    uint8_t i = RAB_AIR_RECEIVERS;
    while (i-- != 0u) { /* m = 2m + carry: receiver 11 ends in bit 11 (dsPIC33: SUB, RLC) */
        m = (uint16_t)(m + m + (rx->thr[i] < sample[i] ? 1u : 0u));
    }
    slot_core(rx, (uint16_t)(m & 0x0FFFu), sample);
}

uint16_t rab_rx_slot_mask(rab_rx_t *rx, uint16_t on, const uint16_t peak[RAB_AIR_RECEIVERS])
{
    slot_core(rx, (uint16_t)(on & 0x0FFFu), peak);
    /* Idle receivers at the 3rd or 4th on-chip of what may be a header. */
    return (uint16_t)(rx->hist[0] & rx->hist[1] & rx->hist[2] & (uint16_t)~(rx->hist[3] & rx->hist[4]) &
                      (uint16_t)~rx->busy);
}

/* ---- main loop ---------------------------------------------------------- */

/* Decodes receiver i's frame that ended in slot `end`: true and *d filled if
 * its check holds; counts a bad check or a loss otherwise. */
static bool decode(rab_rx_t *rx, uint8_t i, uint16_t end, rab_rx_dec_t *d)
{
    const volatile uint16_t *chips = rx->chips; /* ordered with the check of rx->now below */
    uint8_t head = rx->hdr_head;
    uint8_t n;
    for (n = 1u; n <= RAB_RX_HEADERS; ++n) {
        uint8_t j = (uint8_t)(head - n);
        /* Read through volatile: ordered with the volatile indices around it
         * (the slot interrupt may overwrite the record meanwhile). */
        const volatile rab_rx_hdr_t *r = &rx->hdr[j & (RAB_RX_HEADERS - 1u)];
        uint16_t slot;
        uint16_t peak;
        uint8_t bits;
        uint32_t data = 0u;
        uint8_t check = 0u;
        unsigned manchester = 1u;
        uint16_t idx;
        uint8_t k;
        if ((((unsigned)r->mask >> i) & 1u) == 0u) {
            continue;
        }
        slot = r->slot;
        bits = (uint8_t)r->bits;
        peak = r->sample[i];
        if ((uint8_t)(rx->hdr_head - j) > RAB_RX_HEADERS) {
            break; /* overwritten while we read it */
        }
        if ((uint16_t)(slot + 2u * ((unsigned)bits + RAB_AIR_CHECK_BITS)) != end) {
            continue; /* an older header of this receiver (its frame was cut short) */
        }
        idx = (uint16_t)(slot + 1u); /* first chip of the first pair: the bit's value */
        for (k = 0u; k < bits + RAB_AIR_CHECK_BITS; ++k, idx = (uint16_t)(idx + 2u)) {
            unsigned c1 = ((unsigned)chips[idx & (RAB_RX_CHIP_RING - 1u)] >> i) & 1u;
            unsigned c2 = ((unsigned)chips[(uint16_t)(idx + 1u) & (RAB_RX_CHIP_RING - 1u)] >> i) & 1u;
            manchester &= c1 ^ c2; /* always 1 unless the end was a stale one (4+ cuts in one frame) */
            if (k < bits) {
                data |= (uint32_t)c1 << k;
            } else {
                check = (uint8_t)((unsigned)(check << 1) | c1);
            }
        }
        /* Chip slot + 1 is overwritten by slot slot + 1 + 256, after which now > slot + 257. */
        if ((uint16_t)(rx->now - (uint16_t)(slot + 1u)) > RAB_RX_CHIP_RING) {
            break;
        }
        if (manchester == 0u || !rab_air_check_ok(data, bits, check)) {
            SAT_ADD16(rx->bad_pend, 1u);
            return false;
        }
        d->data = data;
        d->slot = end;
        d->peak = peak;
        d->rcv = i;
        d->bits = bits;
        return true;
    }
    SAT_ADD16(rx->lost_pend, 1u);
    return false;
}

/* The oldest decode's message: every decode with its data and length within
 * the window joins it. */
static void form(rab_rx_t *rx, rab_raw_t *out)
{
    const rab_rx_dec_t d0 = rx->dec[0];
    uint8_t keep = 0u;
    uint8_t j;
    memset(out, 0, sizeof *out);
    out->data = d0.data;
    out->bits = d0.bits;
    for (j = 0u; j < rx->ndec; ++j) {
        const rab_rx_dec_t *d = &rx->dec[j];
        if ((uint16_t)(d->slot - d0.slot) <= RAB_RX_GROUP_WINDOW && d->data == d0.data && d->bits == d0.bits) {
            out->mask = (uint16_t)(out->mask | (1u << d->rcv));
            out->peak[d->rcv] = d->peak;
        } else {
            rx->dec[keep++] = *d;
        }
    }
    rx->ndec = keep;
    rx->ok_pend = (uint16_t)(rx->ok_pend + 1u);
}

bool rab_rx_take(rab_rx_t *rx, rab_raw_t *out)
{
    for (;;) {
        uint8_t tail = rx->end_tail;
        bool pending = tail != rx->end_head;
        rab_rx_end_t ev = {0u, 0u, 0u};
        uint8_t i;
        if (pending) { /* after the volatile end_head read: through volatile */
            const volatile rab_rx_end_t *e = &rx->end[tail & (RAB_RX_ENDS - 1u)];
            ev.slot = e->slot;
            ev.mask = e->mask;
            ev.viol = e->viol;
        }
        if (rx->ndec != 0u) {
            uint16_t e0 = rx->dec[0].slot;
            bool joins = pending && (uint16_t)(ev.slot - e0) <= RAB_RX_GROUP_WINDOW;
            if (!joins) {
                /* Complete once the interrupt has run past the window. */
                if ((uint16_t)(rx->now - e0) > RAB_RX_GROUP_WINDOW) {
                    form(rx, out);
                    return true;
                }
                return false;
            }
        }
        if (!pending) {
            return false;
        }
        rx->end_tail = (uint8_t)(tail + 1u);
        SAT_ADD16(rx->bad_pend, popcount12(ev.viol));
        for (i = 0u; i < RAB_AIR_RECEIVERS; ++i) {
            rab_rx_dec_t d;
            if ((((unsigned)ev.mask >> i) & 1u) != 0u && decode(rx, i, ev.slot, &d)) {
                if (rx->ndec < RAB_AIR_RECEIVERS) {
                    rx->dec[rx->ndec++] = d;
                } else {
                    SAT_ADD16(rx->lost_pend, 1u);
                }
            }
        }
    }
}

void rab_rx_commit(rab_rx_t *rx)
{
    uint16_t l = rx->lost_n;
    rx->rx_ok = (uint16_t)(rx->rx_ok + rx->ok_pend);
    rx->rx_bad = (uint16_t)(rx->rx_bad + rx->bad_pend);
    SAT_ADD16(rx->lost, (uint32_t)rx->lost_pend + (uint16_t)(l - rx->lost_seen));
    rx->lost_seen = l;
    rx->ok_pend = 0u;
    rx->bad_pend = 0u;
    rx->lost_pend = 0u;
    if (rx->amb_done != 0u) {
        ambient_finish(rx);
    }
}

bool rab_rx_pop(rab_rx_t *rx, rab_raw_t *out)
{
    bool got = rab_rx_take(rx, out);
    rab_rx_commit(rx);
    return got;
}
