/* presence.h: is a robot inside the TAM? Portable C99.
 * Two light barriers, front (entrance) and back. One sample per
 * TAM_BARRIER_PERIOD_MS: present after TAM_PRESENCE_SAMPLES samples in a row
 * with the front clear and the back blocked; absent after as many with both
 * clear; any other sample breaks the run in progress and changes nothing. */
#ifndef TSSWARM_TAM_PRESENCE_H
#define TSSWARM_TAM_PRESENCE_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    uint8_t in_run;  /* samples in a row of the "present" pattern */
    uint8_t out_run; /* samples in a row of the "absent" pattern */
    bool present;
} tam_presence_t;

void tam_presence_init(tam_presence_t *p);
/* A barrier is blocked when its lit reading exceeds the ambient one by less
 * than TAM_BARRIER_MIN_DELTA counts (ADC counts, more light = larger). */
bool tam_barrier_blocked(uint16_t ambient, uint16_t lit);
/* One sample; returns true when `present` changed. */
bool tam_presence_sample(tam_presence_t *p, bool front_blocked, bool back_blocked);

#ifdef __cplusplus
}
#endif

#endif /* TSSWARM_TAM_PRESENCE_H */
