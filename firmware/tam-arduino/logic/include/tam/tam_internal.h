/* tam_internal.h: shared between tam_app.c and tam_xbee.c only. */
#ifndef TSSWARM_TAM_INTERNAL_H
#define TSSWARM_TAM_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

#include "tam/tam_app.h"

/* now >= deadline, modulo the 32-bit ms wrap */
bool tam_due(uint32_t now, uint32_t deadline);
void tam_send_to_coord(tam_app_t *a, const uint8_t *msg, uint8_t len);
void tam_send_diag(tam_app_t *a);
void tam_handle_message(tam_app_t *a, const uint8_t *m, uint8_t len);
void tam_begin_shutdown(tam_app_t *a);
void tam_xbee_step(tam_app_t *a);

#endif /* TSSWARM_TAM_INTERNAL_H */
