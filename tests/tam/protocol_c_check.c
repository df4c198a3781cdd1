/* protocol_c_check.c: xbee_api.h, tam_coord.h and the golden vectors compiled
 * as strict C (C99 and C11 objects, -Wconversion), and one round trip checked
 * from C, the firmware's language. Returns 0 when every check passes. */
#include "tsswarm/protocol/tam_coord.h"
#include "tsswarm/protocol/tam_coord_golden.h"
#include "tsswarm/protocol/xbee_api.h"

#ifndef TAM_C_CHECK_FN
#define TAM_C_CHECK_FN tam_protocol_c99_check
#endif

int TAM_C_CHECK_FN(void);

int TAM_C_CHECK_FN(void)
{
    uint8_t wire[XB_ENCODED_MAX(sizeof TAM_GOLDEN_TX_STATE_FD)];
    size_t n = xb_encode(wire, sizeof wire, TAM_GOLDEN_TX_STATE_FD, (uint16_t)sizeof TAM_GOLDEN_TX_STATE_FD);
    xb_decoder_t d;
    size_t i;
    int got = 0;
    xb_rx_packet_t p;
    uint8_t rgb[3];
    if (n != sizeof TAM_GOLDEN_TX_STATE_WIRE) {
        return 1;
    }
    for (i = 0u; i < n; ++i) {
        if (wire[i] != TAM_GOLDEN_TX_STATE_WIRE[i]) {
            return 2;
        }
    }
    xb_decoder_init(&d);
    for (i = 0u; i < sizeof TAM_GOLDEN_RX_SET_LEDS_WIRE; ++i) {
        got |= xb_decoder_push(&d, TAM_GOLDEN_RX_SET_LEDS_WIRE[i]);
    }
    if (!got || !xb_parse_rx_packet(d.buf, d.len, &p)) {
        return 3;
    }
    if (!tam_coord_unpack_set_leds(p.data, p.data_len, rgb) || rgb[2] != 0xFFu) {
        return 4;
    }
    return 0;
}
