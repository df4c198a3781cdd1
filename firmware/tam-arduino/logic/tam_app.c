/* tam_app.c: the TAM's logic (tam_app.h): boot and discovery, messages,
 * reports, robot link, battery. The XBee frames are handled in tam_xbee.c. */
#include "tam/tam_app.h"

#include "tam/tam_config.h"
#include "tam/tam_internal.h"
#include "tam/tlc59116.h"
#include "tsswarm/protocol/tam_robot.h"

bool tam_due(uint32_t now, uint32_t deadline)
{
    return (uint32_t)(now - deadline) < 0x80000000ul;
}

static void leds_write(tam_app_t *a, const uint8_t *bytes, uint8_t n)
{
    if (!a->io->i2c_write(a->io->ctx, TLC59116_I2C_ADDR, bytes, n)) {
        a->counters[TAM_DIAG_C_I2C_FAILED]++;
        a->leds_ok = false;
    }
}

static void leds_apply(tam_app_t *a)
{
    uint8_t buf[TLC59116_MAX_WRITE];
    uint8_t n;
    if (!a->leds_ok) {
        a->leds_ok = true;
        n = tlc59116_build_init(buf);
        leds_write(a, buf, n);
        if (!a->leds_ok) {
            return;
        }
    }
    n = tlc59116_build_color(buf, a->rgb[0], a->rgb[1], a->rgb[2]);
    leds_write(a, buf, n);
}

void tam_app_init(tam_app_t *a, const tam_io_t *io, uint8_t network, uint8_t reset_cause, uint32_t now_ms)
{
    uint8_t i;
    a->io = io;
    a->network = (uint8_t)(network & 3u);
    a->reset_cause = reset_cause;
    a->now_ms = now_ms;
    a->tries = 0u;
    a->backoff_ms = TAM_DISCOVERY_BACKOFF_MIN_MS;
    a->next_frame_id = 1u;
    a->at_frame_id = 0u;
    a->tx_pending = false;
    a->tx_frame_id = 0u;
    a->tx_deadline_ms = now_ms;
    a->tx_fails_in_row = 0u;
    a->have_coord = false;
    for (i = 0u; i < 8u; ++i) {
        a->coord.b[i] = 0u;
    }
    xb_decoder_init(&a->dec);
    tam_presence_init(&a->presence);
    a->rgb[0] = a->rgb[1] = a->rgb[2] = 0u;
    a->leds_ok = false;
    a->battery_mv = 0u;
    a->battery_low = false;
    a->battery_off_run = 0u;
    a->robot_out_valid = false;
    a->robot_out_new = false;
    a->robot_out = 0u;
    a->ir_last_ms = now_ms;
    a->robot_in = 0u;
    a->robot_count = 0u;
    a->boot_flag = true;
    a->report_forced = false;
    a->report_sent_once = false;
    tam_app_state(a, &a->last_sent);
    a->last_report_ms = now_ms;
    a->last_periodic_ms = now_ms;
    for (i = 0u; i < TAM_DIAG_COUNTERS; ++i) {
        a->counters[i] = 0u;
        a->diag_sent[i] = 0u;
    }
    ircom_dec_init(&a->ir_dec);
    tam_ir_sampler_init(&a->ir, 0u);
    leds_apply(a); /* LEDs off, driver initialised */
    a->io->xbee_reset(a->io->ctx, true);
    a->phase = TAM_PHASE_XBEE_RESET;
    a->deadline_ms = now_ms + TAM_XBEE_RESET_MS;
}

void tam_app_count(tam_app_t *a, uint8_t counter, uint16_t n)
{
    if (counter < TAM_DIAG_COUNTERS) {
        a->counters[counter] = (uint16_t)(a->counters[counter] + n);
    }
}

void tam_app_state(const tam_app_t *a, tam_state_msg_t *s)
{
    s->r = a->rgb[0];
    s->g = a->rgb[1];
    s->b = a->rgb[2];
    s->present = a->presence.present ? 1u : 0u;
    s->battery_mv = a->battery_mv;
    s->robot_byte = a->robot_in;
    s->robot_count = a->robot_count;
    s->flags = (uint8_t)((a->battery_low ? TAM_STATE_FLAG_BATTERY_LOW : 0u) |
                         (a->boot_flag ? TAM_STATE_FLAG_BOOT : 0u) |
                         (a->robot_out_valid && a->presence.present ? TAM_STATE_FLAG_IR_SENDING : 0u));
    s->extended = 1u;
}

void tam_app_diag(const tam_app_t *a, tam_diag_msg_t *d)
{
    uint8_t i;
    d->version = TAM_FW_VERSION;
    d->reset_cause = a->reset_cause;
    for (i = 0u; i < TAM_DIAG_COUNTERS; ++i) {
        d->counters[i] = a->counters[i];
    }
    d->counters[TAM_DIAG_C_XB_BAD_CHECKSUM] = (uint16_t)(d->counters[TAM_DIAG_C_XB_BAD_CHECKSUM] + a->dec.bad_checksum);
    d->counters[TAM_DIAG_C_XB_OVERSIZE] = (uint16_t)(d->counters[TAM_DIAG_C_XB_OVERSIZE] + a->dec.oversize);
    d->counters[TAM_DIAG_C_XB_BAD_ESCAPE] = (uint16_t)(d->counters[TAM_DIAG_C_XB_BAD_ESCAPE] + a->dec.bad_escape);
    d->counters[TAM_DIAG_C_XB_TRUNCATED] = (uint16_t)(d->counters[TAM_DIAG_C_XB_TRUNCATED] + a->dec.truncated);
    d->counters[TAM_DIAG_C_IR_REJECTED] = (uint16_t)(d->counters[TAM_DIAG_C_IR_REJECTED] + a->ir_dec.errors);
    d->counters[TAM_DIAG_C_IR_WORDS] = (uint16_t)(d->counters[TAM_DIAG_C_IR_WORDS] + a->ir_dec.words);
}

/* ---- reports ---- */
static bool state_changed(const tam_state_msg_t *x, const tam_state_msg_t *y)
{
    /* battery mV and the byte count alone do not trigger a report */
    return x->r != y->r || x->g != y->g || x->b != y->b || x->present != y->present ||
           x->robot_byte != y->robot_byte || x->flags != y->flags;
}

static void send_state(tam_app_t *a)
{
    uint8_t msg[TAM_STATE_LEN];
    tam_state_msg_t s;
    tam_app_state(a, &s);
    (void)tam_coord_pack_state(msg, &s);
    tam_send_to_coord(a, msg, (uint8_t)TAM_STATE_LEN);
    a->last_sent = s;
    a->last_report_ms = a->now_ms;
    a->report_forced = false;
    a->report_sent_once = true;
}

void tam_send_diag(tam_app_t *a)
{
    uint8_t msg[TAM_DIAG_LEN];
    tam_diag_msg_t d;
    uint8_t i;
    tam_app_diag(a, &d);
    (void)tam_coord_pack_diag(msg, &d);
    tam_send_to_coord(a, msg, (uint8_t)TAM_DIAG_LEN);
    for (i = 0u; i < TAM_DIAG_COUNTERS; ++i) {
        a->diag_sent[i] = d.counters[i];
    }
}

static void reports_step(tam_app_t *a)
{
    tam_state_msg_t now;
    if (a->phase != TAM_PHASE_READY && a->phase != TAM_PHASE_SHUTDOWN) {
        return;
    }
    tam_app_state(a, &now);
    if (tam_due(a->now_ms, a->last_periodic_ms + TAM_REPORT_PERIOD_MS)) {
        tam_diag_msg_t d;
        uint8_t i;
        bool diag_changed = false;
        a->last_periodic_ms = a->now_ms;
        send_state(a);
        tam_app_diag(a, &d);
        for (i = 0u; i < TAM_DIAG_COUNTERS; ++i) {
            if (d.counters[i] != a->diag_sent[i]) {
                diag_changed = true;
            }
        }
        if (diag_changed) {
            tam_send_diag(a);
        }
        return;
    }
    if ((a->report_forced || !a->report_sent_once || state_changed(&now, &a->last_sent)) &&
        tam_due(a->now_ms, a->last_report_ms + TAM_REPORT_MIN_GAP_MS)) {
        send_state(a);
    }
}

/* ---- commands from the coordinator ---- */
void tam_handle_message(tam_app_t *a, const uint8_t *m, uint8_t len)
{
    int check = tam_coord_check(m, len);
    if (check == TAM_COORD_UNKNOWN_TYPE || check == TAM_COORD_EMPTY) {
        a->counters[TAM_DIAG_C_UNKNOWN_TYPE]++;
        return;
    }
    if (check != TAM_COORD_OK) {
        a->counters[TAM_DIAG_C_BAD_MESSAGE]++;
        return;
    }
    switch (m[0]) {
    case TAM_COORD_SET_LEDS:
        a->boot_flag = false;
        (void)tam_coord_unpack_set_leds(m, len, a->rgb);
        leds_apply(a);
        a->report_forced = true; /* answered with the state */
        a->last_report_ms = a->now_ms - TAM_REPORT_MIN_GAP_MS;
        break;
    case TAM_COORD_WRITE_ROBOT: {
        tam_write_msg_t w = {0u, 0u};
        a->boot_flag = false;
        if (!tam_coord_unpack_write_robot(m, len, &w)) {
            break; /* cannot happen: checked above */
        }
        if (w.silence) {
            a->robot_out_valid = false;
        } else if (!a->presence.present) {
            /* nobody inside: a late answer to a robot that has left must not
             * greet the next one (the coordinator learns of arrivals from us) */
            a->robot_out_valid = false;
        } else {
            a->robot_out = w.byte;
            a->robot_out_valid = true;
            a->robot_out_new = true;
        }
        break;
    }
    case TAM_COORD_SHUTDOWN: tam_begin_shutdown(a); break;
    case TAM_COORD_GET_DIAG: tam_send_diag(a); break;
    default: /* CURRENT_STATE / DIAGNOSTICS go the other way */ a->counters[TAM_DIAG_C_UNKNOWN_TYPE]++; break;
    }
}

void tam_begin_shutdown(tam_app_t *a)
{
    if (a->phase == TAM_PHASE_SHUTDOWN || a->phase == TAM_PHASE_OFF) {
        return;
    }
    a->robot_out_valid = false;
    a->report_forced = true;
    a->last_report_ms = a->now_ms - TAM_REPORT_MIN_GAP_MS;
    if (a->have_coord) {
        send_state(a);
    }
    a->phase = TAM_PHASE_SHUTDOWN;
    a->deadline_ms = a->now_ms + TAM_SHUTDOWN_DELAY_MS;
}

/* ---- sensing ---- */
void tam_app_barriers(tam_app_t *a, bool front_blocked, bool back_blocked, uint32_t now_ms)
{
    a->now_ms = now_ms;
    if (!tam_presence_sample(&a->presence, front_blocked, back_blocked)) {
        return;
    }
    if (!a->presence.present) {
        /* the robot left: the dialogue is over; count it if it was unfinished */
        if (a->robot_out_valid && a->robot_out != TAM_ROBOT_DONE && a->robot_out != TAM_ROBOT_RIGHT &&
            a->robot_out != TAM_ROBOT_WRONG) {
            a->counters[TAM_DIAG_C_ROBOT_LEFT]++;
        }
        a->robot_out_valid = false;
    }
}

void tam_app_battery(tam_app_t *a, uint16_t mv, uint32_t now_ms)
{
    a->now_ms = now_ms;
    a->battery_mv = mv;
    if (mv < TAM_BATTERY_PLAUSIBLE_MV) {
        a->battery_off_run = 0u; /* a broken divider never powers the TAM off */
        return;
    }
    if (mv < TAM_BATTERY_WARN_MV) {
        a->battery_low = true;
    } else if (mv > TAM_BATTERY_WARN_CLEAR_MV) {
        a->battery_low = false;
    }
    if (mv < TAM_BATTERY_OFF_MV) {
        if (++a->battery_off_run >= TAM_BATTERY_OFF_SAMPLES) {
            tam_begin_shutdown(a);
        }
    } else {
        a->battery_off_run = 0u;
    }
}

/* ---- robot link ---- */
void tam_app_ir_edge(tam_app_t *a, uint32_t t, uint8_t level)
{
    if (a->io->ir_busy(a->io->ctx)) {
        /* our own word is going out: what the receiver sees now is not the robot */
        a->ir.level = level ? 1u : 0u;
        tam_ir_sampler_reset(&a->ir, &a->ir_dec, t);
        return;
    }
    tam_ir_sampler_edge(&a->ir, &a->ir_dec, t, level);
}

void tam_app_ir_advance(tam_app_t *a, uint32_t t_now)
{
    uint8_t b;
    if (a->io->ir_busy(a->io->ctx)) {
        tam_ir_sampler_reset(&a->ir, &a->ir_dec, t_now);
        return;
    }
    tam_ir_sampler_advance(&a->ir, &a->ir_dec, t_now);
    if (tam_ir_sampler_take(&a->ir, &b)) {
        a->robot_in = b;
        a->robot_count++;
    }
}

static void ir_step(tam_app_t *a)
{
    if (!a->presence.present || !a->robot_out_valid || a->phase == TAM_PHASE_OFF) {
        return;
    }
    if ((a->robot_out_new || tam_due(a->now_ms, a->ir_last_ms + TAM_IR_REPEAT_MS)) &&
        !a->io->ir_busy(a->io->ctx)) {
        a->io->ir_send(a->io->ctx, a->robot_out);
        a->robot_out_new = false;
        a->ir_last_ms = a->now_ms;
    }
}

void tam_app_step(tam_app_t *a, uint32_t now_ms)
{
    a->now_ms = now_ms;
    tam_xbee_step(a);
    ir_step(a);
    reports_step(a);
    if (a->phase == TAM_PHASE_SHUTDOWN && tam_due(now_ms, a->deadline_ms)) {
        uint8_t buf[TLC59116_MAX_WRITE];
        uint8_t n = tlc59116_build_outputs_off(buf);
        leds_write(a, buf, n);
        n = tlc59116_build_sleep(buf);
        leds_write(a, buf, n);
        a->phase = TAM_PHASE_OFF;
        a->io->power_off(a->io->ctx);
    }
}
