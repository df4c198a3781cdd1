#include "tam/ir_sampler.h"

#include "tam/tam_config.h"

/* a < b modulo 2^32 (the capture clock wraps) */
static bool before(uint32_t a, uint32_t b)
{
    return (uint32_t)(a - b) >= 0x80000000ul;
}

void tam_ir_sampler_init(tam_ir_sampler_t *s, uint32_t now)
{
    s->next = now;
    s->level = 0u;
    s->have_byte = 0u;
    s->byte = 0u;
    s->lost = 0u;
}

void tam_ir_sampler_advance(tam_ir_sampler_t *s, ircom_dec_t *d, uint32_t until)
{
    uint8_t constant = 0u;
    while (before(s->next, until)) {
        uint8_t b;
        if (constant >= TAM_IR_MAX_CONSTANT) {
            /* skip to the last sample instant before `until` */
            uint32_t gap = (uint32_t)(until - s->next - 1u);
            s->next += (gap / TAM_ICP_COUNTS_PER_SAMPLE) * TAM_ICP_COUNTS_PER_SAMPLE;
            constant = 0u;
        }
        if (ircom_dec_sample(d, s->level, &b)) {
            if (s->have_byte) {
                s->lost++;
            }
            s->byte = b;
            s->have_byte = 1u;
        }
        s->next += TAM_ICP_COUNTS_PER_SAMPLE;
        constant++;
    }
}

void tam_ir_sampler_edge(tam_ir_sampler_t *s, ircom_dec_t *d, uint32_t t, uint8_t level)
{
    tam_ir_sampler_advance(s, d, t);
    s->level = level ? 1u : 0u;
}

bool tam_ir_sampler_take(tam_ir_sampler_t *s, uint8_t *byte)
{
    if (!s->have_byte) {
        return false;
    }
    *byte = s->byte;
    s->have_byte = 0u;
    return true;
}

void tam_ir_sampler_reset(tam_ir_sampler_t *s, ircom_dec_t *d, uint32_t now)
{
    s->next = now;
    ircom_dec_resync(d);
}
