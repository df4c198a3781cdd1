/* tam_config.h: the TAM firmware's tunables (times in ms unless named
 * otherwise). Portable C99. docs/tam-firmware.md explains each choice. */
#ifndef TSSWARM_TAM_CONFIG_H
#define TSSWARM_TAM_CONFIG_H

#include <stdint.h>

#define TAM_FW_VERSION 1u

/* Light barriers (platform.md): one sample every 50 ms; 8 in a row decide. */
#define TAM_BARRIER_PERIOD_MS 50u
#define TAM_PRESENCE_SAMPLES 8u
/* A barrier is clear when its phototransistor reads at least this many ADC
 * counts more with its IR LED lit than dark (ambient). */
#define TAM_BARRIER_MIN_DELTA 100u

/* Robot link: the current byte is repeated every 200 ms while a robot is inside. */
#define TAM_IR_REPEAT_MS 200u
/* Input-capture clock: Timer1 at F_CPU / 8 = 2 MHz; one decoder sample =
 * 0.1 ms (the ircom tick, ircom.h) = 200 capture counts. */
#define TAM_ICP_COUNTS_PER_SAMPLE 200u

/* XBee boot and discovery */
#define TAM_XBEE_RESET_MS 20u          /* reset line held low */
#define TAM_XBEE_MODEM_WAIT_MS 1500u   /* wait for the modem status after reset */
#define TAM_AT_TIMEOUT_MS 1000u        /* wait for an AT response */
#define TAM_AT_RETRIES 3u              /* ID command tries before going on */
#define TAM_DN_TIMEOUT_MS 15000u       /* DN may take the network's NT (13 s default) */
#define TAM_DISCOVERY_BACKOFF_MIN_MS 1000u
#define TAM_DISCOVERY_BACKOFF_MAX_MS 30000u
/* DigiMesh network ID (AT ID) = base + DIP switch (0..3). */
#define TAM_NETWORK_ID_BASE 0x2A10u

/* State reports */
#define TAM_REPORT_PERIOD_MS 10000u
#define TAM_REPORT_MIN_GAP_MS 50u      /* changes closer than this are coalesced */
#define TAM_TX_STATUS_TIMEOUT_MS 5000u
#define TAM_TX_FAILS_TO_REDISCOVER 3u

/* Battery (one cell LiPo): sampled every second. */
#define TAM_BATTERY_PERIOD_MS 1000u
#define TAM_BATTERY_WARN_MV 3500u
#define TAM_BATTERY_WARN_CLEAR_MV 3600u
#define TAM_BATTERY_OFF_MV 3300u
#define TAM_BATTERY_OFF_SAMPLES 5u     /* consecutive samples below OFF */
#define TAM_BATTERY_PLAUSIBLE_MV 2000u /* below: sensor fault, never powers off */
#define TAM_SHUTDOWN_DELAY_MS 200u     /* last report goes out before power off */

#endif /* TSSWARM_TAM_CONFIG_H */
