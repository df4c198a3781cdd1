/* tam_app.h: the TAM firmware's logic, independent of the hardware. Portable
 * C99; the hardware layer (hw/) and the host tests drive it the same way.
 *
 *   tam_app_init(app, io, network 0..3, reset cause, now_ms)
 *   tam_app_uart_byte(app, byte, now_ms)       every byte from the XBee
 *   tam_app_barriers(app, front, back, now_ms) one light-barrier sample (50 ms)
 *   tam_app_battery(app, mv, now_ms)           one battery reading (1 s)
 *   tam_app_ir_edge(app, t, level)             an input-capture edge (t in counts)
 *   tam_app_ir_advance(app, t_now)             decode up to the capture clock
 *   tam_app_step(app, now_ms)                  timers: boot, reports, IR repeat
 *   tam_app_count(app, counter, n)             a fault seen by the hardware layer
 *
 * Phases (docs/tam-firmware.md): XBEE_RESET -> MODEM_WAIT -> SET_NETWORK ->
 * DISCOVER <-> BACKOFF -> READY; SHUTDOWN -> OFF. Sensing, LEDs and the robot
 * link run in every phase; only the reports wait for a coordinator.
 */
#ifndef TSSWARM_TAM_APP_H
#define TSSWARM_TAM_APP_H

#include <stdbool.h>
#include <stdint.h>

#include "pic/ircom_decoder.h"
#include "tam/ir_sampler.h"
#include "tam/presence.h"
#include "tsswarm/protocol/tam_coord.h"
#include "tsswarm/protocol/xbee_api.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    void *ctx;
    /* queue bytes for the XBee UART (never blocks) */
    void (*uart_write)(void *ctx, const uint8_t *data, uint16_t len);
    /* one I2C write transaction; false when not acknowledged or timed out */
    bool (*i2c_write)(void *ctx, uint8_t addr7, const uint8_t *data, uint8_t len);
    void (*xbee_reset)(void *ctx, bool asserted);
    /* start one ircom word to the robot; ir_busy: a word is still going out */
    void (*ir_send)(void *ctx, uint8_t byte);
    bool (*ir_busy)(void *ctx);
    /* cut the power (does not return on the hardware) */
    void (*power_off)(void *ctx);
} tam_io_t;

#define TAM_PHASE_XBEE_RESET 0u
#define TAM_PHASE_MODEM_WAIT 1u
#define TAM_PHASE_SET_NETWORK 2u
#define TAM_PHASE_DISCOVER 3u
#define TAM_PHASE_BACKOFF 4u
#define TAM_PHASE_READY 5u
#define TAM_PHASE_SHUTDOWN 6u
#define TAM_PHASE_OFF 7u

typedef struct {
    const tam_io_t *io;
    uint8_t phase;
    uint32_t deadline_ms;
    uint8_t network;
    uint8_t tries;
    uint32_t backoff_ms;
    uint8_t next_frame_id;
    uint8_t at_frame_id;
    bool tx_pending;
    uint8_t tx_frame_id;
    uint32_t tx_deadline_ms;
    uint8_t tx_fails_in_row;
    bool have_coord;
    xb_addr64_t coord;
    xb_decoder_t dec;
    tam_presence_t presence;
    uint8_t rgb[3];
    bool leds_ok;
    uint16_t battery_mv;
    bool battery_low;
    uint8_t battery_off_run;
    bool robot_out_valid;
    bool robot_out_new;
    uint8_t robot_out;
    uint32_t ir_last_ms;
    uint8_t robot_in;
    uint8_t robot_count;
    bool boot_flag;
    bool report_forced;
    bool report_sent_once;
    tam_state_msg_t last_sent;
    uint32_t last_report_ms;
    uint32_t last_periodic_ms;
    uint16_t counters[TAM_DIAG_COUNTERS];
    uint16_t diag_sent[TAM_DIAG_COUNTERS];
    uint8_t reset_cause;
    ircom_dec_t ir_dec;
    tam_ir_sampler_t ir;
    uint32_t now_ms;
} tam_app_t;

void tam_app_init(tam_app_t *a, const tam_io_t *io, uint8_t network, uint8_t reset_cause, uint32_t now_ms);
void tam_app_uart_byte(tam_app_t *a, uint8_t byte, uint32_t now_ms);
void tam_app_barriers(tam_app_t *a, bool front_blocked, bool back_blocked, uint32_t now_ms);
void tam_app_battery(tam_app_t *a, uint16_t mv, uint32_t now_ms);
void tam_app_ir_edge(tam_app_t *a, uint32_t t, uint8_t level);
void tam_app_ir_advance(tam_app_t *a, uint32_t t_now);
void tam_app_step(tam_app_t *a, uint32_t now_ms);
void tam_app_count(tam_app_t *a, uint8_t counter, uint16_t n);

/* The state as it would be reported now, and the diagnostic counters. */
void tam_app_state(const tam_app_t *a, tam_state_msg_t *s);
void tam_app_diag(const tam_app_t *a, tam_diag_msg_t *d);

#ifdef __cplusplus
}
#endif

#endif /* TSSWARM_TAM_APP_H */
