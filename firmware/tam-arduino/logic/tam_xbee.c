/* tam_xbee.c: the TAM's side of the XBee link: boot (reset, network ID),
 * finding the coordinator (DN "COORD", back-off), transmit status, and the
 * dispatch of received frames (tam_app.h). */
#include "tam/tam_app.h"
#include "tam/tam_config.h"
#include "tam/tam_internal.h"

static uint8_t take_frame_id(tam_app_t *a)
{
    uint8_t id = a->next_frame_id;
    a->next_frame_id = (uint8_t)(a->next_frame_id == 255u ? 1u : a->next_frame_id + 1u);
    return id;
}

static void send_frame(tam_app_t *a, const uint8_t *fd, uint16_t len)
{
    uint8_t wire[XB_ENCODED_MAX(XB_TX_HEADER_LEN + TAM_COORD_MAX_LEN)];
    size_t n = xb_encode(wire, sizeof wire, fd, len);
    if (n > 0u) {
        a->io->uart_write(a->io->ctx, wire, (uint16_t)n);
    }
}

static void send_at(tam_app_t *a, const char cmd[2], const uint8_t *param, uint8_t plen)
{
    uint8_t fd[XB_AT_HEADER_LEN + 8u];
    uint16_t n;
    a->at_frame_id = take_frame_id(a);
    n = xb_build_at_command(fd, sizeof fd, a->at_frame_id, cmd, param, plen);
    send_frame(a, fd, n);
}

void tam_send_to_coord(tam_app_t *a, const uint8_t *msg, uint8_t len)
{
    uint8_t fd[XB_TX_HEADER_LEN + TAM_COORD_MAX_LEN];
    uint16_t n;
    uint8_t id;
    if (!a->have_coord || len > TAM_COORD_MAX_LEN) {
        return;
    }
    id = take_frame_id(a);
    n = xb_build_tx_request(fd, sizeof fd, id, &a->coord, 0u, 0u, msg, len);
    send_frame(a, fd, n);
    if (!a->tx_pending) {
        a->tx_pending = true;
        a->tx_frame_id = id;
        a->tx_deadline_ms = a->now_ms + TAM_TX_STATUS_TIMEOUT_MS;
    } else {
        a->tx_frame_id = id; /* the newest frame stands for the link */
    }
}

static void enter_set_network(tam_app_t *a)
{
    uint8_t p[2];
    xb_put_u16be(p, (uint16_t)(TAM_NETWORK_ID_BASE + a->network));
    a->phase = TAM_PHASE_SET_NETWORK;
    a->tries++;
    send_at(a, "ID", p, 2u);
    a->deadline_ms = a->now_ms + TAM_AT_TIMEOUT_MS;
}

static void enter_discover(tam_app_t *a)
{
    static const char ni[] = TAM_COORD_NODE_ID;
    a->phase = TAM_PHASE_DISCOVER;
    send_at(a, "DN", (const uint8_t *)ni, (uint8_t)(sizeof ni - 1u));
    a->deadline_ms = a->now_ms + TAM_DN_TIMEOUT_MS;
}

static void discovery_failed(tam_app_t *a)
{
    a->counters[TAM_DIAG_C_DISCOVERY]++;
    a->phase = TAM_PHASE_BACKOFF;
    a->deadline_ms = a->now_ms + a->backoff_ms;
    a->backoff_ms = a->backoff_ms * 2u > TAM_DISCOVERY_BACKOFF_MAX_MS ? TAM_DISCOVERY_BACKOFF_MAX_MS
                                                                       : a->backoff_ms * 2u;
}

static void coordinator_found(tam_app_t *a, const xb_addr64_t *addr)
{
    a->coord = *addr;
    a->have_coord = true;
    a->backoff_ms = TAM_DISCOVERY_BACKOFF_MIN_MS;
    a->tx_fails_in_row = 0u;
    a->tx_pending = false;
    a->phase = TAM_PHASE_READY;
    a->report_forced = true; /* introduce ourselves */
    a->last_report_ms = a->now_ms - TAM_REPORT_MIN_GAP_MS;
    a->last_periodic_ms = a->now_ms;
}

static void coordinator_lost(tam_app_t *a)
{
    a->have_coord = false;
    a->tx_pending = false;
    a->tx_fails_in_row = 0u;
    discovery_failed(a);
}

static void tx_result(tam_app_t *a, bool ok)
{
    a->tx_pending = false;
    if (ok) {
        a->tx_fails_in_row = 0u;
        return;
    }
    a->counters[TAM_DIAG_C_TX_FAILED]++;
    if (++a->tx_fails_in_row >= TAM_TX_FAILS_TO_REDISCOVER && a->phase == TAM_PHASE_READY) {
        coordinator_lost(a);
    }
}

static void handle_frame(tam_app_t *a, const uint8_t *fd, uint16_t len)
{
    switch (fd[0]) {
    case XB_T_MODEM_STATUS: {
        uint8_t st;
        if (!xb_parse_modem_status(fd, len, &st)) {
            a->counters[TAM_DIAG_C_BAD_MESSAGE]++;
            return;
        }
        if ((st == XB_MODEM_HW_RESET || st == XB_MODEM_WDT_RESET) && a->phase != TAM_PHASE_XBEE_RESET &&
            a->phase != TAM_PHASE_SHUTDOWN && a->phase != TAM_PHASE_OFF) {
            /* the radio (re)started: its network ID is the saved one again */
            a->tries = 0u;
            enter_set_network(a);
        }
        return;
    }
    case XB_T_AT_RESPONSE: {
        xb_at_response_t r;
        if (!xb_parse_at_response(fd, len, &r)) {
            a->counters[TAM_DIAG_C_BAD_MESSAGE]++;
            return;
        }
        if (r.frame_id != a->at_frame_id || r.frame_id == 0u) {
            return; /* stale */
        }
        a->at_frame_id = 0u;
        if (a->phase == TAM_PHASE_SET_NETWORK && r.cmd[0] == 'I' && r.cmd[1] == 'D') {
            if (r.status == XB_AT_STATUS_OK) {
                enter_discover(a);
            } else {
                a->deadline_ms = a->now_ms; /* retry at once (counted in tries) */
            }
        } else if (a->phase == TAM_PHASE_DISCOVER && r.cmd[0] == 'D' && r.cmd[1] == 'N') {
            xb_node_t node;
            if (r.status == XB_AT_STATUS_OK && xb_parse_node(r.data, r.data_len, &node)) {
                coordinator_found(a, &node.addr);
            } else {
                discovery_failed(a);
            }
        }
        return;
    }
    case XB_T_TX_STATUS: {
        xb_tx_status_t s;
        if (!xb_parse_tx_status(fd, len, &s)) {
            a->counters[TAM_DIAG_C_BAD_MESSAGE]++;
            return;
        }
        if (a->tx_pending && s.frame_id == a->tx_frame_id) {
            tx_result(a, s.delivery == XB_DELIVERY_OK);
        }
        return;
    }
    case XB_T_RX_PACKET: {
        xb_rx_packet_t p;
        if (!xb_parse_rx_packet(fd, len, &p)) {
            a->counters[TAM_DIAG_C_BAD_MESSAGE]++;
            return;
        }
        if (a->phase == TAM_PHASE_SHUTDOWN || a->phase == TAM_PHASE_OFF) {
            return;
        }
        if (tam_coord_check(p.data, p.data_len) == TAM_COORD_OK && p.data[0] >= TAM_COORD_SET_LEDS &&
            (!a->have_coord || !xb_addr64_equal(&p.src, &a->coord))) {
            /* a valid command names the coordinator (it may have restarted on
             * another radio, or found us before we found it) */
            coordinator_found(a, &p.src);
        }
        tam_handle_message(a, p.data, p.data_len);
        return;
    }
    default: a->counters[TAM_DIAG_C_UNKNOWN_TYPE]++; return;
    }
}

void tam_app_uart_byte(tam_app_t *a, uint8_t byte, uint32_t now_ms)
{
    a->now_ms = now_ms;
    if (xb_decoder_push(&a->dec, byte)) {
        handle_frame(a, a->dec.buf, a->dec.len);
    }
}

void tam_xbee_step(tam_app_t *a)
{
    if (a->tx_pending && tam_due(a->now_ms, a->tx_deadline_ms)) {
        tx_result(a, false);
    }
    if (!tam_due(a->now_ms, a->deadline_ms)) {
        return;
    }
    switch (a->phase) {
    case TAM_PHASE_XBEE_RESET:
        a->io->xbee_reset(a->io->ctx, false);
        a->phase = TAM_PHASE_MODEM_WAIT;
        a->deadline_ms = a->now_ms + TAM_XBEE_MODEM_WAIT_MS;
        break;
    case TAM_PHASE_MODEM_WAIT: /* no modem status: try anyway */
        a->tries = 0u;
        enter_set_network(a);
        break;
    case TAM_PHASE_SET_NETWORK:
        if (a->tries < TAM_AT_RETRIES) {
            enter_set_network(a);
        } else {
            enter_discover(a); /* keep the radio's saved network */
        }
        break;
    case TAM_PHASE_DISCOVER: discovery_failed(a); break;
    case TAM_PHASE_BACKOFF: enter_discover(a); break;
    default: break;
    }
}
