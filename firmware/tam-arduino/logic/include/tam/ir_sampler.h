/* ir_sampler.h: turns the input-capture edges of the TAM's IR receiver into
 * the 0.1 ms samples the ircom decoder consumes (firmware/pic's
 * ircom_decoder.h, reused unchanged). Portable C99.
 *
 * The hardware layer timestamps every edge of the receiver output with Timer1
 * input capture (TAM_ICP_COUNTS_PER_SAMPLE counts per 0.1 ms, 32-bit extended,
 * wrapping) into a queue. The main loop reads the capture clock `now` FIRST,
 * then hands every queued edge to tam_ir_sampler_edge in order, then calls
 * tam_ir_sampler_advance(now). Each sample is the receiver level at its
 * instant, exact to one capture count, however late the main loop runs.
 * A long stretch without edges is fed as at most TAM_IR_MAX_CONSTANT samples
 * (the decoder only needs to see the silence) and then skipped, so catching
 * up after a busy moment costs a bounded time. */
#ifndef TSSWARM_TAM_IR_SAMPLER_H
#define TSSWARM_TAM_IR_SAMPLER_H

#include <stdbool.h>
#include <stdint.h>

#include "pic/ircom_decoder.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TAM_IR_MAX_CONSTANT 64u

typedef struct {
    uint32_t next;     /* capture time of the next sample */
    uint8_t level;     /* current receiver level (1 = IR light) */
    uint8_t have_byte; /* a decoded byte waits in `byte` */
    uint8_t byte;
    uint16_t lost;     /* decoded bytes overwritten before taken (wraps) */
} tam_ir_sampler_t;

void tam_ir_sampler_init(tam_ir_sampler_t *s, uint32_t now);
/* Samples strictly before `until`, at the current level. */
void tam_ir_sampler_advance(tam_ir_sampler_t *s, ircom_dec_t *d, uint32_t until);
/* One edge at capture time t; `level` holds from t on. */
void tam_ir_sampler_edge(tam_ir_sampler_t *s, ircom_dec_t *d, uint32_t t, uint8_t level);
/* The decoded byte, if any (true once per byte). */
bool tam_ir_sampler_take(tam_ir_sampler_t *s, uint8_t *byte);
/* Restart the sample grid at `now` and resynchronise the decoder (e.g. after
 * our own transmission, whose light the receiver may have seen). */
void tam_ir_sampler_reset(tam_ir_sampler_t *s, ircom_dec_t *d, uint32_t now);

#ifdef __cplusplus
}
#endif

#endif /* TSSWARM_TAM_IR_SAMPLER_H */
