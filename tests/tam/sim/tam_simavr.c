/* tam_simavr.c: the simavr harness of the TAM firmware (tam_simavr.h). */
#define _POSIX_C_SOURCE 200809L
#include "tam_simavr.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <avr_adc.h>
#include <avr_ioport.h>
#include <avr_timer.h>
#include <avr_twi.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_irq.h>
#include <sim_time.h>

#include "pic/ircom_decoder.h"
#include "pic/ircom_encoder.h"
#include "tlc59116_model.h"

#define TAM_SIM_FREQ 16000000u
#define CYCLES_PER_UART_BYTE 16667u /* 10 bits at 9600 baud */
#define CYCLES_PER_IR_TICK 1600u    /* 0.1 ms */
#define EDGE_KEEP 65536u

#ifndef TSSWARM_TAM_ELF_PATH
#define TSSWARM_TAM_ELF_PATH ""
#endif

typedef struct {
    uint8_t *buf;
    size_t cap, head, len;
} bytes_q;

static int q_push(bytes_q *q, uint8_t b)
{
    if (q->len == q->cap) {
        size_t ncap = q->cap ? 2u * q->cap : 256u;
        uint8_t *n = (uint8_t *)malloc(ncap);
        size_t i;
        if (!n) {
            return 0;
        }
        for (i = 0; i < q->len; ++i) {
            n[i] = q->buf[(q->head + i) % q->cap];
        }
        free(q->buf);
        q->buf = n;
        q->cap = ncap;
        q->head = 0;
    }
    q->buf[(q->head + q->len) % q->cap] = b;
    q->len++;
    return 1;
}
static int q_pop(bytes_q *q, uint8_t *b)
{
    if (q->len == 0) {
        return 0;
    }
    *b = q->buf[q->head];
    q->head = (q->head + 1u) % q->cap;
    q->len--;
    return 1;
}

struct tam_sim {
    avr_t *avr;
    elf_firmware_t *fw; /* kept: simavr may point into its symbol table */
    tam_sim_config_t cfg;
    int state;
    /* USART */
    bytes_q uart_in, uart_out;
    avr_irq_t *uart_input;
    /* ports */
    int xbee_reset_low;
    uint32_t reset_pulses;
    int barrier_led;
    int power;
    int ir_out;
    /* sensors */
    int front_blocked, back_blocked;
    uint16_t battery_mv;
    avr_irq_t *adc_in;
    /* TLC59116 */
    tlc_model_t tlc;
    int tlc_present;
    int tlc_selected;
    avr_irq_t *twi_irq; /* our own pair: [0] = to the AVR, [1] = from it */
    /* robot IR in */
    ircom_enc_t robot_enc;
    int robot_level;
    avr_irq_t *icp_pin;
    /* TAM IR out */
    tam_sim_edge_t *edges;
    size_t edge_head, edge_len;
    ircom_dec_t robot_dec;
    bytes_q ir_bytes;
};

static void set_err(char *err, size_t len, const char *fmt, const char *a)
{
    if (err && len) {
        snprintf(err, len, fmt, a);
    }
}

const char *tam_sim_default_elf(void) { return TSSWARM_TAM_ELF_PATH; }

tam_sim_config_t tam_sim_default_config(void)
{
    tam_sim_config_t c;
    c.elf_path = tam_sim_default_elf();
    c.network = 0;
    c.battery_mv = 3900;
    c.wall_timeout_s = 20.0;
    c.tlc_present = 1;
    return c;
}

/* ---- callbacks ---- */
static void on_uart_out(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    q_push(&((tam_sim_t *)param)->uart_out, (uint8_t)value);
}

static avr_cycle_count_t uart_feed(avr_t *avr, avr_cycle_count_t when, void *param)
{
    tam_sim_t *s = (tam_sim_t *)param;
    uint8_t b;
    (void)avr;
    if (q_pop(&s->uart_in, &b)) {
        avr_raise_irq(s->uart_input, b);
    }
    return when + CYCLES_PER_UART_BYTE;
}

static void record_edge(tam_sim_t *s, int level)
{
    size_t slot;
    if (s->edge_len == EDGE_KEEP) {
        s->edge_head = (s->edge_head + 1u) % EDGE_KEEP;
        s->edge_len--;
    }
    slot = (s->edge_head + s->edge_len) % EDGE_KEEP;
    s->edges[slot].t_ns = (uint64_t)avr_cycles_to_nsec(s->avr, s->avr->cycle);
    s->edges[slot].level = (uint8_t)level;
    s->edge_len++;
}

static void on_portd(struct avr_irq_t *irq, uint32_t value, void *param)
{
    tam_sim_t *s = (tam_sim_t *)param;
    int level = value ? 1 : 0;
    if (irq->irq == 4) { /* PD4: XBee reset, active low */
        if (!level && !s->xbee_reset_low) {
            s->reset_pulses++;
        }
        s->xbee_reset_low = !level;
    } else if (irq->irq == 5) { /* PD5: IR LED */
        if (level != s->ir_out) {
            s->ir_out = level;
            record_edge(s, level);
        }
    }
}

static void on_portb(struct avr_irq_t *irq, uint32_t value, void *param)
{
    tam_sim_t *s = (tam_sim_t *)param;
    if (irq->irq == 0) {
        s->barrier_led = value ? 1 : 0;
    } else if (irq->irq == 2) {
        s->power = value ? 1 : 0;
    }
}

static void on_adc_trigger(struct avr_irq_t *irq, uint32_t value, void *param)
{
    tam_sim_t *s = (tam_sim_t *)param;
    union {
        avr_adc_mux_t mux;
        uint32_t v;
    } e;
    uint32_t mv = 0;
    (void)irq;
    e.v = value;
    if (e.mux.kind != ADC_MUX_SINGLE) {
        return;
    }
    switch (e.mux.src) {
    case 0: mv = (s->barrier_led && !s->front_blocked) ? TAM_SIM_LIT_MV : TAM_SIM_AMBIENT_MV; break;
    case 1: mv = (s->barrier_led && !s->back_blocked) ? TAM_SIM_LIT_MV : TAM_SIM_AMBIENT_MV; break;
    case 7: mv = s->battery_mv / 2u; break;
    default: return;
    }
    avr_raise_irq(s->adc_in + e.mux.src, mv);
}

static void on_twi(struct avr_irq_t *irq, uint32_t value, void *param)
{
    tam_sim_t *s = (tam_sim_t *)param;
    avr_twi_msg_irq_t v;
    (void)irq;
    v.u.v = value;
    if (getenv("TAM_SIM_TRACE_TWI")) {
        fprintf(stderr, "twi msg %02x addr %02x data %02x\n", v.u.twi.msg, v.u.twi.addr, v.u.twi.data);
    }
    if (v.u.twi.msg & TWI_COND_STOP) {
        s->tlc_selected = 0;
    }
    if (v.u.twi.msg & TWI_COND_START) {
        s->tlc_selected = 0;
        if (s->tlc_present && (v.u.twi.addr >> 1) == 0x60u && (v.u.twi.addr & 1u) == 0u) {
            s->tlc_selected = 1;
            tlc_model_start(&s->tlc);
            avr_raise_irq(s->twi_irq + TWI_IRQ_INPUT, avr_twi_irq_msg(TWI_COND_ACK, v.u.twi.addr, 1));
        }
    }
    if (s->tlc_selected && (v.u.twi.msg & TWI_COND_WRITE)) {
        tlc_model_write(&s->tlc, v.u.twi.data);
        avr_raise_irq(s->twi_irq + TWI_IRQ_INPUT, avr_twi_irq_msg(TWI_COND_ACK, v.u.twi.addr, 1));
    }
}

static void on_twi_status(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)param;
    if (getenv("TAM_SIM_TRACE_TWI")) {
        fprintf(stderr, "twi status %02x\n", value);
    }
}

static avr_cycle_count_t ir_tick(avr_t *avr, avr_cycle_count_t when, void *param)
{
    tam_sim_t *s = (tam_sim_t *)param;
    uint8_t lv;
    uint8_t b;
    (void)avr;
    /* robot -> TAM */
    lv = ircom_enc_tick(&s->robot_enc);
    if ((int)lv != s->robot_level) {
        s->robot_level = lv;
        avr_raise_irq(s->icp_pin, lv);
    }
    /* TAM -> robot */
    if (ircom_dec_sample(&s->robot_dec, (uint8_t)s->ir_out, &b)) {
        q_push(&s->ir_bytes, b);
    }
    return when + CYCLES_PER_IR_TICK;
}

/* simavr sleeps in real time while the AVR sleeps; we only want simulated time */
static void no_sleep(avr_t *avr, avr_cycle_count_t how_long)
{
    (void)avr;
    (void)how_long;
}

tam_sim_t *tam_sim_create(const tam_sim_config_t *cfg, char *err, size_t err_len)
{
    static const char *twi_names[] = {"tam_sim.twi.in", "tam_sim.twi.out"};
    tam_sim_t *s;
    elf_firmware_t *fw;
    FILE *f;
    uint32_t flags = 0;
    int i;

    if (!cfg || !cfg->elf_path || !cfg->elf_path[0]) {
        set_err(err, err_len, "tam_sim: no firmware ELF path given%s", "");
        return NULL;
    }
    f = fopen(cfg->elf_path, "rb");
    if (!f) {
        set_err(err, err_len, "tam_sim: cannot open firmware ELF '%s'", cfg->elf_path);
        return NULL;
    }
    fclose(f);
    s = (tam_sim_t *)calloc(1, sizeof *s);
    fw = (elf_firmware_t *)calloc(1, sizeof *fw);
    if (!s || !fw) {
        free(s);
        free(fw);
        set_err(err, err_len, "tam_sim: out of memory%s", "");
        return NULL;
    }
    s->cfg = *cfg;
    s->edges = (tam_sim_edge_t *)calloc(EDGE_KEEP, sizeof *s->edges);
    if (!s->edges || elf_read_firmware(cfg->elf_path, fw) != 0) {
        set_err(err, err_len, "tam_sim: '%s' is not a readable AVR ELF", cfg->elf_path);
        free(fw);
        free(s->edges);
        free(s);
        return NULL;
    }
    s->avr = avr_make_mcu_by_name("atmega1284p");
    if (!s->avr) {
        set_err(err, err_len, "tam_sim: simavr has no atmega1284p core%s", "");
        free(fw->flash);
        free(fw);
        free(s->edges);
        free(s);
        return NULL;
    }
    avr_init(s->avr);
    s->avr->log = 0;
    s->avr->gdb_port = 0;
    s->avr->vcc = s->avr->avcc = s->avr->aref = 3300;
    strcpy(fw->mmcu, "atmega1284p");
    fw->frequency = TAM_SIM_FREQ;
    avr_load_firmware(s->avr, fw);
    s->fw = fw;
    s->avr->frequency = TAM_SIM_FREQ;
    s->avr->sleep = no_sleep;

    s->battery_mv = cfg->battery_mv;
    s->tlc_present = cfg->tlc_present;
    s->power = 0;
    s->ir_out = 0;
    tlc_model_init(&s->tlc);
    ircom_enc_init(&s->robot_enc);
    ircom_dec_init(&s->robot_dec);

    /* USART0 */
    avr_ioctl(s->avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~(uint32_t)AVR_UART_FLAG_STDIO;
    avr_ioctl(s->avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    s->uart_input = avr_io_getirq(s->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), on_uart_out, s);
    avr_cycle_timer_register(s->avr, CYCLES_PER_UART_BYTE, uart_feed, s);

    /* ports */
    for (i = 4; i <= 5; ++i) {
        avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_IOPORT_GETIRQ('D'), i), on_portd, s);
    }
    avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 0), on_portb, s);
    avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 2), on_portb, s);
    /* DIP switch: ON pulls the pin low (network bit set); OFF leaves the pull-up */
    {
        avr_ioport_external_t ext;
        ext.name = 'C';
        ext.mask = (1u << 2) | (1u << 3);
        ext.value = (uint8_t)(((cfg->network & 1u) ? 0u : (1u << 2)) | ((cfg->network & 2u) ? 0u : (1u << 3)));
        avr_ioctl(s->avr, AVR_IOCTL_IOPORT_SET_EXTERNAL('C'), &ext);
    }
    avr_raise_irq(avr_io_getirq(s->avr, AVR_IOCTL_IOPORT_GETIRQ('C'), 2), (cfg->network & 1u) ? 0 : 1);
    avr_raise_irq(avr_io_getirq(s->avr, AVR_IOCTL_IOPORT_GETIRQ('C'), 3), (cfg->network & 2u) ? 0 : 1);

    /* ADC */
    s->adc_in = avr_io_getirq(s->avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0);
    avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER), on_adc_trigger, s);

    /* TWI */
    s->twi_irq = avr_alloc_irq(&s->avr->irq_pool, 0, 2, twi_names);
    avr_irq_register_notify(s->twi_irq + TWI_IRQ_OUTPUT, on_twi, s);
    avr_connect_irq(s->twi_irq + TWI_IRQ_INPUT, avr_io_getirq(s->avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT));
    avr_connect_irq(avr_io_getirq(s->avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT), s->twi_irq + TWI_IRQ_OUTPUT);

    avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_STATUS), on_twi_status, s);
    /* ICP1 = PD6, driven low (dark) */
    s->icp_pin = avr_io_getirq(s->avr, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_IN_ICP);
    avr_raise_irq(avr_io_getirq(s->avr, AVR_IOCTL_IOPORT_GETIRQ('D'), 6), 0);
    avr_cycle_timer_register(s->avr, CYCLES_PER_IR_TICK, ir_tick, s);

    s->state = TAM_SIM_RUNNING;
    return s;
}

void tam_sim_destroy(tam_sim_t *s)
{
    if (!s) {
        return;
    }
    avr_free_irq(s->twi_irq, 2);
    avr_terminate(s->avr);
    free(s->avr);
    if (s->fw) {
        uint32_t i;
        for (i = 0; i < s->fw->symbolcount; ++i) {
            free(s->fw->symbol[i]);
        }
        free(s->fw->symbol);
        free(s->fw->flash);
        free(s->fw->eeprom);
        free(s->fw->fuse);
        free(s->fw->lockbits);
        free(s->fw);
    }
    free(s->uart_in.buf);
    free(s->uart_out.buf);
    free(s->ir_bytes.buf);
    free(s->edges);
    free(s);
}

static double wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int tam_sim_run_us(tam_sim_t *s, uint64_t us)
{
    avr_cycle_count_t target;
    double deadline;
    uint32_t n = 0;
    if (s->state == TAM_SIM_STOPPED || s->state == TAM_SIM_CRASHED) {
        return s->state;
    }
    target = s->avr->cycle + (avr_cycle_count_t)(us * (TAM_SIM_FREQ / 1000000u));
    deadline = wall_s() + (s->cfg.wall_timeout_s > 0 ? s->cfg.wall_timeout_s : 20.0);
    while (s->avr->cycle < target) {
        int st = avr_run(s->avr);
        if (st == cpu_Done) {
            s->state = TAM_SIM_STOPPED;
            return s->state;
        }
        if (st == cpu_Crashed) {
            s->state = TAM_SIM_CRASHED;
            return s->state;
        }
        if (++n >= 20000u) {
            n = 0;
            if (wall_s() > deadline) {
                return TAM_SIM_WALL_TIMEOUT;
            }
        }
    }
    return TAM_SIM_RUNNING;
}

uint64_t tam_sim_now_us(const tam_sim_t *s) { return s->avr->cycle / (TAM_SIM_FREQ / 1000000u); }
int tam_sim_state(const tam_sim_t *s) { return s->state; }

void tam_sim_uart_send(tam_sim_t *s, const uint8_t *data, size_t len)
{
    size_t i;
    for (i = 0; i < len; ++i) {
        q_push(&s->uart_in, data[i]);
    }
}
size_t tam_sim_uart_pending(const tam_sim_t *s) { return s->uart_in.len; }
size_t tam_sim_uart_recv(tam_sim_t *s, uint8_t *buf, size_t cap)
{
    size_t n = 0;
    while (n < cap && q_pop(&s->uart_out, &buf[n])) {
        ++n;
    }
    return n;
}
int tam_sim_xbee_in_reset(const tam_sim_t *s) { return s->xbee_reset_low; }
uint32_t tam_sim_xbee_reset_pulses(const tam_sim_t *s) { return s->reset_pulses; }

void tam_sim_set_barriers(tam_sim_t *s, int front_blocked, int back_blocked)
{
    s->front_blocked = front_blocked ? 1 : 0;
    s->back_blocked = back_blocked ? 1 : 0;
}
void tam_sim_set_battery_mv(tam_sim_t *s, uint16_t mv) { s->battery_mv = mv; }

void tam_sim_tlc_regs(const tam_sim_t *s, uint8_t regs[TAM_SIM_TLC_REGS])
{
    memcpy(regs, s->tlc.regs, TAM_SIM_TLC_REGS);
}
uint8_t tam_sim_tlc_output(const tam_sim_t *s, uint8_t channel)
{
    return channel < 16u ? tlc_model_output(&s->tlc, channel) : 0u;
}
uint32_t tam_sim_tlc_transactions(const tam_sim_t *s) { return s->tlc.transactions; }
void tam_sim_tlc_set_present(tam_sim_t *s, int present) { s->tlc_present = present ? 1 : 0; }

void tam_sim_ir_send(tam_sim_t *s, uint8_t byte) { (void)ircom_enc_push(&s->robot_enc, byte); }
int tam_sim_ir_send_idle(const tam_sim_t *s) { return !ircom_enc_busy(&s->robot_enc) && s->robot_enc.count == 0u; }

size_t tam_sim_ir_edges(tam_sim_t *s, tam_sim_edge_t *out, size_t cap)
{
    size_t n = 0;
    while (n < cap && s->edge_len > 0) {
        out[n++] = s->edges[s->edge_head];
        s->edge_head = (s->edge_head + 1u) % EDGE_KEEP;
        s->edge_len--;
    }
    return n;
}
size_t tam_sim_ir_recv(tam_sim_t *s, uint8_t *out, size_t cap)
{
    size_t n = 0;
    while (n < cap && q_pop(&s->ir_bytes, &out[n])) {
        ++n;
    }
    return n;
}
uint32_t tam_sim_ir_rejected(const tam_sim_t *s) { return s->robot_dec.errors; }
int tam_sim_power_on(const tam_sim_t *s) { return s->power; }
