/* tam_simavr.h: runs the real TAM firmware image (AVR ELF) in simavr and
 * plays its surroundings: the XBee on USART0, the light barriers and the
 * battery on the ADC, the TLC59116 LED driver as an I2C slave at 0x60, the
 * robot's IR on the input-capture pin (ICP1), and the TAM's IR LED captured
 * and decoded. C API (usable from C and C++), library target tsswarm_tam_simavr.
 *
 * Several instances may run in one process (each owns its avr_t; there is no
 * global state); a test interleaves them by calling tam_sim_run_us on each in
 * turn. Every run is bounded twice: by the simulated time asked for, and by a
 * wall-clock limit per call (a crashed or wedged simulation never blocks).
 *
 *   tam_sim_config_t cfg = tam_sim_default_config();   // ELF built by the host build
 *   cfg.network = 1;                                    // DIP switch
 *   char err[256];
 *   tam_sim_t *t = tam_sim_create(&cfg, err, sizeof err);
 *   tam_sim_run_us(t, 50000);                           // 50 ms of TAM time
 *   n = tam_sim_uart_recv(t, buf, sizeof buf);          // what the TAM sent the XBee
 *   tam_sim_uart_send(t, frame, len);                   // XBee -> TAM, at 9600 baud
 *   tam_sim_set_barriers(t, 0, 1);                      // a robot inside
 *   tam_sim_ir_send(t, 0x2A);                           // the robot's IR word
 *   tam_sim_ir_recv(t, bytes, cap);                     // words the TAM's IR LED sent
 *   tam_sim_tlc_output(t, 0);                           // LED channel 0 duty
 *   tam_sim_destroy(t);
 *
 * Timing model: simavr runs the AVR at 16 MHz; USART bytes are delivered one
 * per 1.04 ms (9600 baud); the robot's IR word is generated on a 0.1 ms grid
 * by the e-puck's own ircom encoder and the TAM's IR output is sampled every
 * 0.1 ms into the e-puck's ircom decoder (firmware/pic/logic).
 * Analog model: a barrier phototransistor reads TAM_SIM_AMBIENT_MV when its
 * barrier LED (PB0) is dark or its beam is blocked, and TAM_SIM_LIT_MV when
 * the LED is lit and the beam clear; the battery input (ADC7) reads half the
 * battery voltage; AVCC = 3.3 V.
 */
#ifndef TSSWARM_TESTS_TAM_SIMAVR_H
#define TSSWARM_TESTS_TAM_SIMAVR_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TAM_SIM_AMBIENT_MV 300u
#define TAM_SIM_LIT_MV 1800u
#define TAM_SIM_TLC_REGS 0x1Fu

typedef struct tam_sim tam_sim_t;

typedef struct {
    const char *elf_path;    /* the firmware image; tam_sim_default_elf() by default */
    uint8_t network;         /* DIP switch, 0..3 */
    uint16_t battery_mv;     /* battery voltage at start */
    double wall_timeout_s;   /* wall-clock limit of one tam_sim_run_us call */
    int tlc_present;         /* 0: nobody acknowledges address 0x60 */
} tam_sim_config_t;

/* The run result */
#define TAM_SIM_RUNNING 0      /* the time asked for has passed, firmware running */
#define TAM_SIM_STOPPED 1      /* the firmware stopped (sleep with interrupts off: powered off) */
#define TAM_SIM_CRASHED 2      /* simavr reports a crash */
#define TAM_SIM_WALL_TIMEOUT 3 /* the wall-clock limit of the call was reached */

/* Where the host build put the image (a compile definition of the library). */
const char *tam_sim_default_elf(void);
/* elf_path = tam_sim_default_elf(), network 0, 3900 mV, 20 s, LED driver present */
tam_sim_config_t tam_sim_default_config(void);

/* NULL on failure, with the reason (naming the file) in err. */
tam_sim_t *tam_sim_create(const tam_sim_config_t *cfg, char *err, size_t err_len);
void tam_sim_destroy(tam_sim_t *s);

/* Advance simulated time by `us` microseconds (or until the firmware stops or
 * crashes, or the wall-clock limit). Returns TAM_SIM_*; once STOPPED or
 * CRASHED, every later call returns the same at once. */
int tam_sim_run_us(tam_sim_t *s, uint64_t us);
uint64_t tam_sim_now_us(const tam_sim_t *s);
int tam_sim_state(const tam_sim_t *s);

/* ---- the XBee side of USART0 ---- */
/* Queue bytes for the TAM's RX; delivered at 9600 baud while time runs. */
void tam_sim_uart_send(tam_sim_t *s, const uint8_t *data, size_t len);
size_t tam_sim_uart_pending(const tam_sim_t *s);
/* Bytes the TAM transmitted since the last call (up to cap; the rest stay). */
size_t tam_sim_uart_recv(tam_sim_t *s, uint8_t *buf, size_t cap);
/* XBee reset line (PD4, active low): 1 while held in reset; pulses seen so far. */
int tam_sim_xbee_in_reset(const tam_sim_t *s);
uint32_t tam_sim_xbee_reset_pulses(const tam_sim_t *s);

/* ---- sensors ---- */
void tam_sim_set_barriers(tam_sim_t *s, int front_blocked, int back_blocked);
void tam_sim_set_battery_mv(tam_sim_t *s, uint16_t mv);

/* ---- the TLC59116 ---- */
void tam_sim_tlc_regs(const tam_sim_t *s, uint8_t regs[TAM_SIM_TLC_REGS]);
/* Effective duty (0..255) of output `channel` (0..15): PWM, LEDOUT mode, oscillator. */
uint8_t tam_sim_tlc_output(const tam_sim_t *s, uint8_t channel);
uint32_t tam_sim_tlc_transactions(const tam_sim_t *s);
void tam_sim_tlc_set_present(tam_sim_t *s, int present);

/* ---- robot -> TAM infrared (ICP1 = PD6) ---- */
/* Queue one ircom word; words go out back to back with the encoder's gap. */
void tam_sim_ir_send(tam_sim_t *s, uint8_t byte);
int tam_sim_ir_send_idle(const tam_sim_t *s);

/* ---- TAM -> robot infrared (IR LED, PD5) ---- */
typedef struct {
    uint64_t t_ns; /* simulated time of the edge */
    uint8_t level; /* 1 = LED on */
} tam_sim_edge_t;
/* Edges of the TAM's IR LED since the last call (up to cap; the rest stay;
 * at most 65536 are kept, older ones dropped). */
size_t tam_sim_ir_edges(tam_sim_t *s, tam_sim_edge_t *out, size_t cap);
/* Bytes the robot's ircom decoder got from the TAM's LED since the last call. */
size_t tam_sim_ir_recv(tam_sim_t *s, uint8_t *out, size_t cap);
/* Words the decoder rejected so far. */
uint32_t tam_sim_ir_rejected(const tam_sim_t *s);

/* ---- other outputs ---- */
/* Power latch (PB2): 1 while the TAM holds its power on. */
int tam_sim_power_on(const tam_sim_t *s);

#ifdef __cplusplus
}
#endif

#endif /* TSSWARM_TESTS_TAM_SIMAVR_H */
