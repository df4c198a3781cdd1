/* main.c: the dsPIC30F6014A firmware's entry point and main loop.
 *
 * Interrupts do the timing-critical work (tick.c: wheels, ircom transmit,
 * sensor sequencing; uart2.c: the link's bytes; adc.c: ircom receive). The
 * main loop moves data between them and the portable control logic
 * (logic/control_step.c), which implements the link protocol, the handshake,
 * the SENSOR period and the actuator watchdog.
 */
#include <stdint.h>

#include "adc.h"
#include "board.h"
#include "codec.h"
#include "pic/control_step.h"
#include "tick.h"
#include "uart2.h"
#include "xc16_compat.h"

#ifndef TSSWARM_PIC_BUILD_ID
#define TSSWARM_PIC_BUILD_ID 0uL /* set by the build, e.g. from the git hash */
#endif

/* Configuration words (values as in XC16's dsPIC30F headers). The e-puck's
 * serial bootloader does not program them; they matter when flashing with a
 * programmer. */
HW_CONFIG(FOSC, 0xFFF6); /* CSW_FSCM_OFF & XT_PLL8: 7.3728 MHz crystal x 8 */
HW_CONFIG(FWDT, 0x7FFF); /* WDT_OFF: the actuator watchdog is in software */

static control_t g_ctl;
static link_tx_t g_tx;

static void send_pending(void)
{
    /* all or nothing; if the ring is full the frames wait for the next loop */
    if (g_tx.len > 0u && uart2_write(g_tx.buf, g_tx.len)) {
        link_tx_clear(&g_tx);
    }
}

static void apply_outputs(void)
{
    const control_outputs_t *o = &g_ctl.out;
    uint8_t b;
    uint16_t hz;
    uint16_t ms;
    tick_set_wheels(o->left_sps, o->right_sps);
    board_set_ring_leds(o->ring_leds);
    board_set_front_led(o->front_led);
    board_set_body_led(o->body_led);
    tick_set_ircom_listen(o->ircom_listen);
    while (tick_ircom_room() && control_take_ircom_tx(&g_ctl, &b)) {
        (void)tick_ircom_push(b);
    }
    if (control_take_tone(&g_ctl, &hz, &ms)) {
        codec_tone(hz, ms); /* the speaker, through the Si3000 codec (hw/codec.c) */
    }
}

static void sample(control_sensors_t *s)
{
    uint8_t i;
    for (i = 0u; i < EPL_PROX_COUNT; ++i) {
        s->prox_ambient[i] = 0u;
        s->prox_lit[i] = 0u;
    }
    tick_take_sensors(s);
    s->battery_low = board_battery_low();
    s->ircom_tx_busy = tick_ircom_busy();
    s->ircom_errors = adc_ircom_errors();
    s->rx_overruns = uart2_rx_lost();
}

int main(void)
{
    static uint8_t rx[64];
    control_sensors_t s;
    board_init();
    adc_init();
    uart2_init();
    codec_init(); /* before tick_init: it writes LATF (RF0, audio power) */
    tick_init();
    control_init(&g_ctl, (uint32_t)TSSWARM_PIC_BUILD_ID);
    link_tx_init(&g_tx);
    control_announce(&g_ctl, &g_tx); /* tells the host we (re)booted */
    for (;;) {
        uint32_t now = tick_millis();
        uint16_t n = uart2_read(rx, (uint16_t)sizeof rx);
        uint8_t b;
        const control_sensors_t *sp = 0;
        control_rx(&g_ctl, rx, n, now, &g_tx);
        while (adc_ircom_pop(&b)) {
            control_ircom_received(&g_ctl, b);
        }
        if (control_sense_due(&g_ctl, now)) {
            sample(&s);
            sp = &s;
        }
        control_step(&g_ctl, now, sp, &g_tx);
        send_pending();
        apply_outputs();
        if (g_ctl.reboot_requested && g_tx.len == 0u && uart2_tx_idle()) {
            HW_RESET(); /* after the ACK left: the bootloader gets its ~1 s window */
        }
    }
}
