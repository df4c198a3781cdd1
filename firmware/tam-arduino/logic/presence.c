#include "tam/presence.h"

#include "tam/tam_config.h"

void tam_presence_init(tam_presence_t *p)
{
    p->in_run = 0u;
    p->out_run = 0u;
    p->present = false;
}

bool tam_barrier_blocked(uint16_t ambient, uint16_t lit)
{
    return lit < ambient || (uint16_t)(lit - ambient) < TAM_BARRIER_MIN_DELTA;
}

bool tam_presence_sample(tam_presence_t *p, bool front_blocked, bool back_blocked)
{
    bool was = p->present;
    if (!front_blocked && back_blocked) {
        p->out_run = 0u;
        if (p->in_run < TAM_PRESENCE_SAMPLES) {
            p->in_run++;
        }
        if (p->in_run >= TAM_PRESENCE_SAMPLES) {
            p->present = true;
        }
    } else if (!front_blocked && !back_blocked) {
        p->in_run = 0u;
        if (p->out_run < TAM_PRESENCE_SAMPLES) {
            p->out_run++;
        }
        if (p->out_run >= TAM_PRESENCE_SAMPLES) {
            p->present = false;
        }
    } else {
        p->in_run = 0u;
        p->out_run = 0u;
    }
    return p->present != was;
}
