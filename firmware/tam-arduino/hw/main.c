/* main.c: the TAM firmware's main loop on the ATmega1284P (plain avr-libc).
 * The logic is tam_app (portable, host-tested); this file wires it to the
 * drivers of board.h and the pins of pins.h. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>
#include <util/delay.h>

#include "board.h"
#include "pins.h"
#include "tam/presence.h"
#include "tam/tam_app.h"
#include "tam/tam_config.h"

/* MCUSR is saved before anything else (the bootloader may clear it too). */
uint8_t tam_reset_cause __attribute__((section(".noinit")));
void tam_save_reset_cause(void) __attribute__((naked, used, section(".init3")));
void tam_save_reset_cause(void)
{
    tam_reset_cause = MCUSR;
    MCUSR = 0u;
    wdt_disable();
}

static tam_app_t app;

static void io_uart_write(void *ctx, const uint8_t *data, uint16_t len)
{
    (void)ctx;
    if (!uart_tx_write(data, len)) {
        tam_app_count(&app, TAM_DIAG_C_TX_FAILED, 1u);
    }
}
static bool io_i2c_write(void *ctx, uint8_t addr7, const uint8_t *data, uint8_t len)
{
    (void)ctx;
    return twi_write(addr7, data, len);
}
static void io_xbee_reset(void *ctx, bool asserted)
{
    (void)ctx;
    if (asserted) {
        TAM_XBEE_RESET_PORT = (uint8_t)(TAM_XBEE_RESET_PORT & (uint8_t)~(1u << TAM_XBEE_RESET_BIT));
    } else {
        TAM_XBEE_RESET_PORT = (uint8_t)(TAM_XBEE_RESET_PORT | (1u << TAM_XBEE_RESET_BIT));
    }
}
static void io_ir_send(void *ctx, uint8_t byte)
{
    (void)ctx;
    ir_tx_push(byte);
}
static bool io_ir_busy(void *ctx)
{
    (void)ctx;
    return ir_tx_busy();
}
static void io_power_off(void *ctx)
{
    (void)ctx;
    ir_tx_off();
    TAM_BARRIER_LED_PORT = (uint8_t)(TAM_BARRIER_LED_PORT & (uint8_t)~(1u << TAM_BARRIER_LED_BIT));
    _delay_ms(20); /* the last UART bytes */
    cli();
    wdt_disable();
    TAM_POWER_PORT = (uint8_t)(TAM_POWER_PORT & (uint8_t)~(1u << TAM_POWER_BIT));
    set_sleep_mode(SLEEP_MODE_PWR_DOWN);
    sleep_enable();
    for (;;) {
        sleep_cpu(); /* on USB power the latch cannot cut it: stay asleep */
    }
}

static const tam_io_t io = {0, io_uart_write, io_i2c_write, io_xbee_reset, io_ir_send, io_ir_busy, io_power_off};

static uint8_t read_dip(void)
{
    uint8_t pins = TAM_DIP_PIN;
    uint8_t n = 0u;
    if ((pins & (1u << TAM_DIP_BIT0)) == 0u) {
        n = (uint8_t)(n | 1u);
    }
    if ((pins & (1u << TAM_DIP_BIT1)) == 0u) {
        n = (uint8_t)(n | 2u);
    }
    return n;
}

static void sample_barriers(uint32_t now)
{
    uint16_t amb_f;
    uint16_t amb_b;
    uint16_t lit_f;
    uint16_t lit_b;
    amb_f = adc_read(TAM_ADC_FRONT);
    amb_b = adc_read(TAM_ADC_BACK);
    TAM_BARRIER_LED_PORT = (uint8_t)(TAM_BARRIER_LED_PORT | (1u << TAM_BARRIER_LED_BIT));
    _delay_us(200); /* phototransistor rise time */
    lit_f = adc_read(TAM_ADC_FRONT);
    lit_b = adc_read(TAM_ADC_BACK);
    TAM_BARRIER_LED_PORT = (uint8_t)(TAM_BARRIER_LED_PORT & (uint8_t)~(1u << TAM_BARRIER_LED_BIT));
    tam_app_barriers(&app, tam_barrier_blocked(amb_f, lit_f), tam_barrier_blocked(amb_b, lit_b), now);
}

static uint16_t battery_mv(void)
{
    uint32_t adc = adc_read(TAM_ADC_BATTERY);
    return (uint16_t)((adc * TAM_ADC_REF_MV * TAM_BATTERY_DIVIDER) / 1024ul);
}

int main(void)
{
    uint32_t last_barrier;
    uint32_t last_battery;
    uint8_t network;

    TAM_POWER_PORT = (uint8_t)(TAM_POWER_PORT | (1u << TAM_POWER_BIT));
    TAM_POWER_DDR = (uint8_t)(TAM_POWER_DDR | (1u << TAM_POWER_BIT));
    TAM_XBEE_RESET_PORT = (uint8_t)(TAM_XBEE_RESET_PORT | (1u << TAM_XBEE_RESET_BIT));
    TAM_XBEE_RESET_DDR = (uint8_t)(TAM_XBEE_RESET_DDR | (1u << TAM_XBEE_RESET_BIT));
    TAM_BARRIER_LED_DDR = (uint8_t)(TAM_BARRIER_LED_DDR | (1u << TAM_BARRIER_LED_BIT));
    TAM_DIP_DDR = (uint8_t)(TAM_DIP_DDR & (uint8_t)~((1u << TAM_DIP_BIT0) | (1u << TAM_DIP_BIT1)));
    TAM_DIP_PORT = (uint8_t)(TAM_DIP_PORT | (1u << TAM_DIP_BIT0) | (1u << TAM_DIP_BIT1));

    uart_init();
    timers_init();
    adc_init();
    twi_init();
    sei();
    _delay_ms(1); /* pull-ups settle */
    network = read_dip();

    tam_app_init(&app, &io, network, tam_reset_cause, timers_ms());
    last_barrier = timers_ms();
    last_battery = last_barrier - TAM_BATTERY_PERIOD_MS;
    wdt_enable(WDTO_1S);
    set_sleep_mode(SLEEP_MODE_IDLE);

    for (;;) {
        uint32_t now = timers_ms();
        uint32_t cap_now;
        uint32_t edge;
        uint8_t b;
        uint16_t lost;

        while (uart_rx_pop(&b)) {
            tam_app_uart_byte(&app, b, now);
        }
        cap_now = timers_capture_now();
        while (timers_edge_pop(&edge)) {
            tam_app_ir_edge(&app, edge & ~1ul, (uint8_t)(edge & 1u));
        }
        tam_app_ir_advance(&app, cap_now);
        if ((uint32_t)(now - last_barrier) >= TAM_BARRIER_PERIOD_MS) {
            last_barrier += TAM_BARRIER_PERIOD_MS;
            sample_barriers(now);
        }
        if ((uint32_t)(now - last_battery) >= TAM_BATTERY_PERIOD_MS) {
            last_battery = now;
            tam_app_battery(&app, battery_mv(), now);
        }
        lost = uart_take_rx_lost();
        if (lost != 0u) {
            tam_app_count(&app, TAM_DIAG_C_UART_OVERRUN, lost);
        }
        lost = timers_take_edges_lost();
        if (lost != 0u) {
            tam_app_count(&app, TAM_DIAG_C_IR_REJECTED, lost);
        }
        tam_app_step(&app, now);
        wdt_reset();
        sleep_mode(); /* until the next interrupt (<= 0.1 ms: Timer0) */
    }
}
