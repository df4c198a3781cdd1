/* tam_coord.h: the messages between a TAM and the coordinator, carried as the
 * data of XBee transmit (0x10) / receive (0x90) frames (xbee_api.h). Byte 0 is
 * the type. Plain C99, static inline, uint8_t-based, multi-byte fields big-endian
 * (the XBee's order). docs/protocols/tam-coordinator.md.
 *
 *   TAM -> coordinator
 *     0 CURRENT_STATE  R G B | present 0/1 | battery mV (2, BE) | last robot byte
 *                      | EXT: robot byte count (mod 256) | EXT: flags
 *                      (original: 8 bytes; ours: 10; the parser accepts both)
 *     1 DIAGNOSTICS    EXT: firmware version, reset cause, fault counters
 *   coordinator -> TAM
 *    10 SET_LEDS       r g b            -> the TAM answers with CURRENT_STATE
 *    12 WRITE_ROBOT    byte             (original) repeated to the robot by IR
 *                      byte flags       EXT: flags bit 0 SILENCE = stop sending
 *    13 SHUTDOWN       (no content)     power off
 *    14 GET_DIAG       EXT              -> the TAM answers with DIAGNOSTICS
 *
 * API (names are stable; the coordinator calls them):
 *   tam_coord_pack_state / _unpack_state, tam_coord_pack_diag / _unpack_diag,
 *   tam_coord_pack_set_leds / _unpack_set_leds,
 *   tam_coord_pack_write_robot / tam_coord_pack_silence_robot / _unpack_write_robot,
 *   tam_coord_pack_shutdown, tam_coord_pack_get_diag,
 *   tam_coord_check(p, len): TAM_COORD_OK / _EMPTY / _BAD_LENGTH / _UNKNOWN_TYPE / _BAD_FLAGS.
 * pack_* write into out (at least the message's TAM_COORD_*_LEN bytes) and return
 * the length; unpack_* return 1 if p[0..len) is a well-formed message of the type.
 */
#ifndef TSSWARM_PROTOCOL_TAM_COORD_H
#define TSSWARM_PROTOCOL_TAM_COORD_H

#include <stdint.h>

#include "tsswarm/protocol/xbee_api.h"

#define TAM_COORD_CURRENT_STATE ((uint8_t)0)
#define TAM_COORD_DIAGNOSTICS ((uint8_t)1)
#define TAM_COORD_SET_LEDS ((uint8_t)10)
#define TAM_COORD_WRITE_ROBOT ((uint8_t)12)
#define TAM_COORD_SHUTDOWN ((uint8_t)13)
#define TAM_COORD_GET_DIAG ((uint8_t)14)

/* The coordinator's XBee node identifier (NI), which a TAM looks for. */
#define TAM_COORD_NODE_ID "COORD"

/* CURRENT_STATE */
#define TAM_STATE_OFF_R 1u
#define TAM_STATE_OFF_G 2u
#define TAM_STATE_OFF_B 3u
#define TAM_STATE_OFF_PRESENT 4u
#define TAM_STATE_OFF_BATTERY 5u /* mV, big-endian */
#define TAM_STATE_OFF_ROBOT_BYTE 7u
#define TAM_STATE_ORIGINAL_LEN 8u
#define TAM_STATE_OFF_ROBOT_COUNT 8u /* EXT: bytes received from the robot, mod 256 */
#define TAM_STATE_OFF_FLAGS 9u       /* EXT */
#define TAM_STATE_LEN 10u
#define TAM_STATE_FLAG_BATTERY_LOW ((uint8_t)0x01) /* below the warning threshold */
#define TAM_STATE_FLAG_BOOT ((uint8_t)0x02)        /* no command received since reset */
#define TAM_STATE_FLAG_IR_SENDING ((uint8_t)0x04)  /* a robot byte is being repeated */

/* DIAGNOSTICS (EXT) */
#define TAM_DIAG_OFF_VERSION 1u
#define TAM_DIAG_OFF_RESET_CAUSE 2u /* MCUSR at boot */
#define TAM_DIAG_OFF_COUNTERS 3u    /* TAM_DIAG_COUNTERS x uint16 BE, wrapping */
#define TAM_DIAG_C_XB_BAD_CHECKSUM 0u
#define TAM_DIAG_C_XB_OVERSIZE 1u
#define TAM_DIAG_C_XB_BAD_ESCAPE 2u
#define TAM_DIAG_C_XB_TRUNCATED 3u
#define TAM_DIAG_C_UNKNOWN_TYPE 4u  /* unknown XBee frame or message types */
#define TAM_DIAG_C_BAD_MESSAGE 5u   /* wrong length or flags */
#define TAM_DIAG_C_TX_FAILED 6u     /* transmit status != 0, or none in time */
#define TAM_DIAG_C_DISCOVERY 7u     /* coordinator look-ups that failed */
#define TAM_DIAG_C_ROBOT_LEFT 8u    /* robot left mid-dialogue */
#define TAM_DIAG_C_IR_REJECTED 9u   /* ircom words rejected (sync/check/noise) */
#define TAM_DIAG_C_IR_WORDS 10u     /* ircom words accepted */
#define TAM_DIAG_C_UART_OVERRUN 11u /* UART receive bytes lost */
#define TAM_DIAG_C_I2C_FAILED 12u   /* LED driver writes not acknowledged */
#define TAM_DIAG_COUNTERS 13u
#define TAM_DIAG_LEN (TAM_DIAG_OFF_COUNTERS + 2u * TAM_DIAG_COUNTERS)

/* SET_LEDS */
#define TAM_SET_LEDS_OFF_R 1u
#define TAM_SET_LEDS_OFF_G 2u
#define TAM_SET_LEDS_OFF_B 3u
#define TAM_SET_LEDS_LEN 4u

/* WRITE_ROBOT */
#define TAM_WRITE_OFF_BYTE 1u
#define TAM_WRITE_ORIGINAL_LEN 2u
#define TAM_WRITE_OFF_FLAGS 2u
#define TAM_WRITE_LEN 3u
#define TAM_WRITE_FLAG_SILENCE ((uint8_t)0x01)

#define TAM_SHUTDOWN_LEN 1u
#define TAM_GET_DIAG_LEN 1u
#define TAM_COORD_MAX_LEN TAM_DIAG_LEN

XB_STATIC_ASSERT(TAM_STATE_OFF_ROBOT_BYTE == TAM_STATE_OFF_BATTERY + 2u, tam_state_layout_1);
XB_STATIC_ASSERT(TAM_STATE_ORIGINAL_LEN == TAM_STATE_OFF_ROBOT_BYTE + 1u, tam_state_layout_2);
XB_STATIC_ASSERT(TAM_STATE_LEN == TAM_STATE_OFF_FLAGS + 1u, tam_state_layout_3);
XB_STATIC_ASSERT(TAM_DIAG_LEN == 29u, tam_diag_len);
XB_STATIC_ASSERT(TAM_SET_LEDS_LEN == TAM_SET_LEDS_OFF_B + 1u, tam_set_leds_layout);
XB_STATIC_ASSERT(TAM_WRITE_LEN == TAM_WRITE_OFF_FLAGS + 1u, tam_write_layout);
XB_STATIC_ASSERT(TAM_COORD_MAX_LEN + XB_RX_HEADER_LEN <= XB_MAX_FRAME_DATA, tam_coord_fits_frame);

typedef struct {
    uint8_t r, g, b;
    uint8_t present;
    uint16_t battery_mv;
    uint8_t robot_byte;
    uint8_t robot_count; /* 0 from an original 8-byte state */
    uint8_t flags;       /* 0 from an original 8-byte state */
    uint8_t extended;    /* 1 if the 10-byte form was parsed */
} tam_state_msg_t;

typedef struct {
    uint8_t version;
    uint8_t reset_cause;
    uint16_t counters[TAM_DIAG_COUNTERS];
} tam_diag_msg_t;

typedef struct {
    uint8_t byte;
    uint8_t silence; /* 1: stop sending (byte ignored) */
} tam_write_msg_t;

#define TAM_COORD_OK 0
#define TAM_COORD_EMPTY 1
#define TAM_COORD_BAD_LENGTH 2
#define TAM_COORD_UNKNOWN_TYPE 3
#define TAM_COORD_BAD_FLAGS 4

/* Which error (if any) a message of len bytes has, by its type byte. */
static inline int tam_coord_check(const uint8_t *p, uint16_t len)
{
    if (len == 0u) {
        return TAM_COORD_EMPTY;
    }
    switch (p[0]) {
    case TAM_COORD_CURRENT_STATE:
        if (len != TAM_STATE_ORIGINAL_LEN && len != TAM_STATE_LEN) {
            return TAM_COORD_BAD_LENGTH;
        }
        return p[TAM_STATE_OFF_PRESENT] <= 1u ? TAM_COORD_OK : TAM_COORD_BAD_FLAGS;
    case TAM_COORD_DIAGNOSTICS: return len == TAM_DIAG_LEN ? TAM_COORD_OK : TAM_COORD_BAD_LENGTH;
    case TAM_COORD_SET_LEDS: return len == TAM_SET_LEDS_LEN ? TAM_COORD_OK : TAM_COORD_BAD_LENGTH;
    case TAM_COORD_WRITE_ROBOT:
        if (len == TAM_WRITE_ORIGINAL_LEN) {
            return TAM_COORD_OK;
        }
        if (len != TAM_WRITE_LEN) {
            return TAM_COORD_BAD_LENGTH;
        }
        return (p[TAM_WRITE_OFF_FLAGS] & (uint8_t)~TAM_WRITE_FLAG_SILENCE) == 0u ? TAM_COORD_OK
                                                                                : TAM_COORD_BAD_FLAGS;
    case TAM_COORD_SHUTDOWN: return len == TAM_SHUTDOWN_LEN ? TAM_COORD_OK : TAM_COORD_BAD_LENGTH;
    case TAM_COORD_GET_DIAG: return len == TAM_GET_DIAG_LEN ? TAM_COORD_OK : TAM_COORD_BAD_LENGTH;
    default: return TAM_COORD_UNKNOWN_TYPE;
    }
}

/* ---- CURRENT_STATE ---- */
static inline uint8_t tam_coord_pack_state(uint8_t *out, const tam_state_msg_t *v)
{
    out[0] = TAM_COORD_CURRENT_STATE;
    out[TAM_STATE_OFF_R] = v->r;
    out[TAM_STATE_OFF_G] = v->g;
    out[TAM_STATE_OFF_B] = v->b;
    out[TAM_STATE_OFF_PRESENT] = v->present ? 1u : 0u;
    xb_put_u16be(&out[TAM_STATE_OFF_BATTERY], v->battery_mv);
    out[TAM_STATE_OFF_ROBOT_BYTE] = v->robot_byte;
    out[TAM_STATE_OFF_ROBOT_COUNT] = v->robot_count;
    out[TAM_STATE_OFF_FLAGS] = v->flags;
    return (uint8_t)TAM_STATE_LEN;
}
static inline int tam_coord_unpack_state(const uint8_t *p, uint16_t len, tam_state_msg_t *v)
{
    if (tam_coord_check(p, len) != TAM_COORD_OK || p[0] != TAM_COORD_CURRENT_STATE) {
        return 0;
    }
    v->r = p[TAM_STATE_OFF_R];
    v->g = p[TAM_STATE_OFF_G];
    v->b = p[TAM_STATE_OFF_B];
    v->present = p[TAM_STATE_OFF_PRESENT];
    v->battery_mv = xb_get_u16be(&p[TAM_STATE_OFF_BATTERY]);
    v->robot_byte = p[TAM_STATE_OFF_ROBOT_BYTE];
    v->extended = len == TAM_STATE_LEN ? 1u : 0u;
    v->robot_count = v->extended ? p[TAM_STATE_OFF_ROBOT_COUNT] : 0u;
    v->flags = v->extended ? p[TAM_STATE_OFF_FLAGS] : 0u;
    return 1;
}

/* ---- DIAGNOSTICS ---- */
static inline uint8_t tam_coord_pack_diag(uint8_t *out, const tam_diag_msg_t *v)
{
    uint8_t i;
    out[0] = TAM_COORD_DIAGNOSTICS;
    out[TAM_DIAG_OFF_VERSION] = v->version;
    out[TAM_DIAG_OFF_RESET_CAUSE] = v->reset_cause;
    for (i = 0u; i < TAM_DIAG_COUNTERS; ++i) {
        xb_put_u16be(&out[TAM_DIAG_OFF_COUNTERS + 2u * i], v->counters[i]);
    }
    return (uint8_t)TAM_DIAG_LEN;
}
static inline int tam_coord_unpack_diag(const uint8_t *p, uint16_t len, tam_diag_msg_t *v)
{
    uint8_t i;
    if (len != TAM_DIAG_LEN || p[0] != TAM_COORD_DIAGNOSTICS) {
        return 0;
    }
    v->version = p[TAM_DIAG_OFF_VERSION];
    v->reset_cause = p[TAM_DIAG_OFF_RESET_CAUSE];
    for (i = 0u; i < TAM_DIAG_COUNTERS; ++i) {
        v->counters[i] = xb_get_u16be(&p[TAM_DIAG_OFF_COUNTERS + 2u * i]);
    }
    return 1;
}

/* ---- SET_LEDS ---- */
static inline uint8_t tam_coord_pack_set_leds(uint8_t *out, uint8_t r, uint8_t g, uint8_t b)
{
    out[0] = TAM_COORD_SET_LEDS;
    out[TAM_SET_LEDS_OFF_R] = r;
    out[TAM_SET_LEDS_OFF_G] = g;
    out[TAM_SET_LEDS_OFF_B] = b;
    return (uint8_t)TAM_SET_LEDS_LEN;
}
static inline int tam_coord_unpack_set_leds(const uint8_t *p, uint16_t len, uint8_t rgb[3])
{
    if (len != TAM_SET_LEDS_LEN || p[0] != TAM_COORD_SET_LEDS) {
        return 0;
    }
    rgb[0] = p[TAM_SET_LEDS_OFF_R];
    rgb[1] = p[TAM_SET_LEDS_OFF_G];
    rgb[2] = p[TAM_SET_LEDS_OFF_B];
    return 1;
}

/* ---- WRITE_ROBOT ---- */
/* The original 2-byte form: send `byte` to the robot (repeated while it is inside). */
static inline uint8_t tam_coord_pack_write_robot(uint8_t *out, uint8_t byte)
{
    out[0] = TAM_COORD_WRITE_ROBOT;
    out[TAM_WRITE_OFF_BYTE] = byte;
    return (uint8_t)TAM_WRITE_ORIGINAL_LEN;
}
/* EXT: stop sending to the robot (3-byte form with the SILENCE flag). */
static inline uint8_t tam_coord_pack_silence_robot(uint8_t *out)
{
    out[0] = TAM_COORD_WRITE_ROBOT;
    out[TAM_WRITE_OFF_BYTE] = 0u;
    out[TAM_WRITE_OFF_FLAGS] = TAM_WRITE_FLAG_SILENCE;
    return (uint8_t)TAM_WRITE_LEN;
}
static inline int tam_coord_unpack_write_robot(const uint8_t *p, uint16_t len, tam_write_msg_t *v)
{
    if (tam_coord_check(p, len) != TAM_COORD_OK || p[0] != TAM_COORD_WRITE_ROBOT) {
        return 0;
    }
    v->byte = p[TAM_WRITE_OFF_BYTE];
    v->silence = (len == TAM_WRITE_LEN && (p[TAM_WRITE_OFF_FLAGS] & TAM_WRITE_FLAG_SILENCE) != 0u) ? 1u : 0u;
    return 1;
}

/* ---- SHUTDOWN / GET_DIAG ---- */
static inline uint8_t tam_coord_pack_shutdown(uint8_t *out)
{
    out[0] = TAM_COORD_SHUTDOWN;
    return (uint8_t)TAM_SHUTDOWN_LEN;
}
static inline uint8_t tam_coord_pack_get_diag(uint8_t *out)
{
    out[0] = TAM_COORD_GET_DIAG;
    return (uint8_t)TAM_GET_DIAG_LEN;
}

#endif /* TSSWARM_PROTOCOL_TAM_COORD_H */
