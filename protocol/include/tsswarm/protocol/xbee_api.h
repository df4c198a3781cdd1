/* xbee_api.h: the XBee (DigiMesh) API frame layer, API mode 2 (escaped).
 * Plain C99, static inline, uint8_t-based, explicit big-endian byte order (the
 * XBee's): the same bytes on the ATmega1284P (TAM firmware) and on x86/ARM (the
 * coordinator). docs/protocols/xbee.md.
 *
 * Wire: 0x7E | length (2 bytes BE, frame-data bytes only) | frame data (byte 0
 * = type) | checksum = 0xFF - (sum of frame data & 0xFF). After the delimiter
 * every 0x7E, 0x7D, 0x11, 0x13 (length and checksum included) is sent as 0x7D,
 * b ^ 0x20.
 *
 * API (names are stable; the coordinator calls them):
 *   xb_checksum(data, len)                      checksum of frame data
 *   xb_needs_escape(b)                          1 for the four special bytes
 *   xb_encode(out, cap, fd, len)                frame data -> escaped wire bytes;
 *                                               returns the count, 0 if it does not fit
 *   xb_decoder_init(d) / xb_decoder_push(d, b)  byte-at-a-time decoder; push returns 1
 *                                               when d->buf[0..d->len) holds a frame
 *   xb_build_*(out, cap, ...)                   frame data of one type; returns its
 *                                               length, 0 if it does not fit (cap)
 *   xb_parse_*(fd, len, &v)                     1 if fd is a well-formed frame of that
 *                                               type (pointers in v point into fd)
 *   xb_parse_node(p, len, &n)                   the ND / DN response payload
 *   xb_addr64_from_u64 / xb_addr64_to_u64 / xb_addr64_equal
 *
 * Decoder counters (uint16_t, wrap): frames, bad_checksum, oversize (length 0 or
 * > XB_MAX_FRAME_DATA), bad_escape (0x7D followed by a byte that is not an
 * escaped special, or by 0x7E), truncated (a 0x7E arrived before the frame was
 * complete), dropped (bytes outside any frame). After any error the decoder
 * hunts for the next 0x7E; a 0x7E always starts a new frame.
 */
#ifndef TSSWARM_PROTOCOL_XBEE_API_H
#define TSSWARM_PROTOCOL_XBEE_API_H

#include <stddef.h>
#include <stdint.h>

#if defined(__cplusplus)
#define XB_STATIC_ASSERT(cond, name) static_assert(cond, #name)
#elif defined(__STDC_VERSION__) && __STDC_VERSION__ >= 201112L
#define XB_STATIC_ASSERT(cond, name) _Static_assert(cond, #name)
#else
#define XB_STATIC_ASSERT(cond, name) typedef char xb_static_assert_##name[(cond) ? 1 : -1]
#endif

#define XB_START ((uint8_t)0x7E)
#define XB_ESCAPE ((uint8_t)0x7D)
#define XB_XON ((uint8_t)0x11)
#define XB_XOFF ((uint8_t)0x13)
#define XB_ESCAPE_XOR ((uint8_t)0x20)

/* Largest frame data (type byte included) the decoder accepts and the builders
 * produce. A DigiMesh unicast carries at most 73 RF bytes (NP); 0x90 adds 12. */
#define XB_MAX_FRAME_DATA 128u
/* Wire bytes of a frame with `n` frame-data bytes, worst case (all escaped). */
#define XB_ENCODED_MAX(n) (1u + 2u * (2u + (unsigned)(n) + 1u))

/* Frame types */
#define XB_T_AT_COMMAND ((uint8_t)0x08)
#define XB_T_AT_RESPONSE ((uint8_t)0x88)
#define XB_T_MODEM_STATUS ((uint8_t)0x8A)
#define XB_T_TX_REQUEST ((uint8_t)0x10)
#define XB_T_TX_STATUS ((uint8_t)0x8B)
#define XB_T_RX_PACKET ((uint8_t)0x90)

/* Frame layouts (offsets into frame data) */
#define XB_AT_OFF_FRAME_ID 1u
#define XB_AT_OFF_CMD 2u
#define XB_AT_OFF_PARAM 4u
#define XB_AT_HEADER_LEN 4u /* type, id, 2 command chars */

#define XB_ATR_OFF_FRAME_ID 1u
#define XB_ATR_OFF_CMD 2u
#define XB_ATR_OFF_STATUS 4u
#define XB_ATR_OFF_DATA 5u
#define XB_ATR_HEADER_LEN 5u

#define XB_TX_OFF_FRAME_ID 1u
#define XB_TX_OFF_DEST64 2u
#define XB_TX_OFF_DEST16 10u
#define XB_TX_OFF_RADIUS 12u
#define XB_TX_OFF_OPTIONS 13u
#define XB_TX_OFF_DATA 14u
#define XB_TX_HEADER_LEN 14u

#define XB_TXS_OFF_FRAME_ID 1u
#define XB_TXS_OFF_DEST16 2u
#define XB_TXS_OFF_RETRIES 4u
#define XB_TXS_OFF_DELIVERY 5u
#define XB_TXS_OFF_DISCOVERY 6u
#define XB_TXS_LEN 7u

#define XB_RX_OFF_SRC64 1u
#define XB_RX_OFF_SRC16 9u
#define XB_RX_OFF_OPTIONS 11u
#define XB_RX_OFF_DATA 12u
#define XB_RX_HEADER_LEN 12u

#define XB_MS_OFF_STATUS 1u
#define XB_MS_LEN 2u

/* ND / DN response payload: MY(2) SH(4) SL(4) NI NUL [parent(2) type(1)
 * status(1) profile(2) manufacturer(2)] */
#define XB_NODE_OFF_MY 0u
#define XB_NODE_OFF_ADDR64 2u
#define XB_NODE_OFF_NI 10u
#define XB_NODE_TAIL_LEN 8u
#define XB_NI_MAX 20u

XB_STATIC_ASSERT(XB_AT_OFF_PARAM == XB_AT_OFF_CMD + 2u, xb_at_layout);
XB_STATIC_ASSERT(XB_ATR_OFF_DATA == XB_ATR_OFF_STATUS + 1u, xb_atr_layout);
XB_STATIC_ASSERT(XB_TX_OFF_DEST16 == XB_TX_OFF_DEST64 + 8u, xb_tx_layout_1);
XB_STATIC_ASSERT(XB_TX_OFF_DATA == XB_TX_OFF_OPTIONS + 1u, xb_tx_layout_2);
XB_STATIC_ASSERT(XB_TX_HEADER_LEN == XB_TX_OFF_DATA, xb_tx_layout_3);
XB_STATIC_ASSERT(XB_TXS_LEN == XB_TXS_OFF_DISCOVERY + 1u, xb_txs_layout);
XB_STATIC_ASSERT(XB_RX_OFF_SRC16 == XB_RX_OFF_SRC64 + 8u, xb_rx_layout_1);
XB_STATIC_ASSERT(XB_RX_OFF_DATA == XB_RX_OFF_OPTIONS + 1u, xb_rx_layout_2);
XB_STATIC_ASSERT(XB_NODE_OFF_NI == XB_NODE_OFF_ADDR64 + 8u, xb_node_layout);
XB_STATIC_ASSERT(XB_MAX_FRAME_DATA <= 0xFFFFu, xb_len_fits_u16);

/* Statuses */
#define XB_AT_STATUS_OK ((uint8_t)0)
#define XB_AT_STATUS_ERROR ((uint8_t)1)
#define XB_AT_STATUS_BAD_COMMAND ((uint8_t)2)
#define XB_AT_STATUS_BAD_PARAM ((uint8_t)3)
#define XB_DELIVERY_OK ((uint8_t)0x00)
#define XB_DELIVERY_NO_ACK ((uint8_t)0x01)
#define XB_DELIVERY_ROUTE_NOT_FOUND ((uint8_t)0x25)
#define XB_MODEM_HW_RESET ((uint8_t)0x00)
#define XB_MODEM_WDT_RESET ((uint8_t)0x01)
#define XB_DEST16_UNKNOWN ((uint16_t)0xFFFEu)

/* ---- 64-bit addresses: 8 bytes, most significant first ---- */
typedef struct {
    uint8_t b[8];
} xb_addr64_t;

static inline xb_addr64_t xb_addr64_from_u64(uint64_t v)
{
    xb_addr64_t a;
    uint8_t i;
    for (i = 0u; i < 8u; ++i) {
        a.b[7u - i] = (uint8_t)((v >> (8u * i)) & 0xFFu);
    }
    return a;
}
static inline uint64_t xb_addr64_to_u64(const xb_addr64_t *a)
{
    uint64_t v = 0u;
    uint8_t i;
    for (i = 0u; i < 8u; ++i) {
        v = (v << 8) | (uint64_t)a->b[i];
    }
    return v;
}
static inline int xb_addr64_equal(const xb_addr64_t *x, const xb_addr64_t *y)
{
    uint8_t i;
    for (i = 0u; i < 8u; ++i) {
        if (x->b[i] != y->b[i]) {
            return 0;
        }
    }
    return 1;
}
static inline void xb_put_u16be(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)((v >> 8) & 0xFFu);
    p[1] = (uint8_t)(v & 0xFFu);
}
static inline uint16_t xb_get_u16be(const uint8_t *p)
{
    return (uint16_t)(((uint16_t)p[0] << 8) | (uint16_t)p[1]);
}

/* ---- checksum and escaping ---- */
static inline uint8_t xb_checksum(const uint8_t *data, uint16_t len)
{
    uint8_t sum = 0u;
    uint16_t i;
    for (i = 0u; i < len; ++i) {
        sum = (uint8_t)(sum + data[i]);
    }
    return (uint8_t)(0xFFu - sum);
}
static inline int xb_needs_escape(uint8_t b)
{
    return b == XB_START || b == XB_ESCAPE || b == XB_XON || b == XB_XOFF;
}
/* Appends b (escaped if needed) at out[*pos]; 0 if it does not fit. */
static inline int xb_put_escaped(uint8_t *out, size_t cap, size_t *pos, uint8_t b)
{
    if (xb_needs_escape(b)) {
        if (*pos + 2u > cap) {
            return 0;
        }
        out[(*pos)++] = XB_ESCAPE;
        out[(*pos)++] = (uint8_t)(b ^ XB_ESCAPE_XOR);
    } else {
        if (*pos + 1u > cap) {
            return 0;
        }
        out[(*pos)++] = b;
    }
    return 1;
}
/* Frame data (len 1..XB_MAX_FRAME_DATA) -> wire bytes; returns their count, 0
 * if len is out of range or they do not fit in cap (XB_ENCODED_MAX(len) always does). */
static inline size_t xb_encode(uint8_t *out, size_t cap, const uint8_t *fd, uint16_t len)
{
    size_t pos = 0u;
    uint16_t i;
    if (len == 0u || len > XB_MAX_FRAME_DATA || cap < 1u) {
        return 0u;
    }
    out[pos++] = XB_START;
    if (!xb_put_escaped(out, cap, &pos, (uint8_t)(len >> 8)) ||
        !xb_put_escaped(out, cap, &pos, (uint8_t)(len & 0xFFu))) {
        return 0u;
    }
    for (i = 0u; i < len; ++i) {
        if (!xb_put_escaped(out, cap, &pos, fd[i])) {
            return 0u;
        }
    }
    if (!xb_put_escaped(out, cap, &pos, xb_checksum(fd, len))) {
        return 0u;
    }
    return pos;
}

/* ---- decoder ---- */
#define XB_DEC_HUNT 0u
#define XB_DEC_LEN_HI 1u
#define XB_DEC_LEN_LO 2u
#define XB_DEC_DATA 3u
#define XB_DEC_CHECKSUM 4u

typedef struct {
    uint8_t buf[XB_MAX_FRAME_DATA]; /* the last complete frame's data */
    uint16_t len;                   /* its length (valid after push returned 1) */
    uint16_t pos;
    uint16_t want;
    uint8_t state;
    uint8_t escaped; /* the previous byte was 0x7D */
    uint16_t frames;
    uint16_t bad_checksum;
    uint16_t oversize;
    uint16_t bad_escape;
    uint16_t truncated;
    uint16_t dropped;
} xb_decoder_t;

static inline void xb_decoder_init(xb_decoder_t *d)
{
    uint16_t i;
    for (i = 0u; i < XB_MAX_FRAME_DATA; ++i) {
        d->buf[i] = 0u;
    }
    d->len = 0u;
    d->pos = 0u;
    d->want = 0u;
    d->state = XB_DEC_HUNT;
    d->escaped = 0u;
    d->frames = 0u;
    d->bad_checksum = 0u;
    d->oversize = 0u;
    d->bad_escape = 0u;
    d->truncated = 0u;
    d->dropped = 0u;
}

/* One wire byte; returns 1 when a frame with a good checksum is complete in
 * d->buf[0..d->len). */
static inline int xb_decoder_push(xb_decoder_t *d, uint8_t b)
{
    if (b == XB_START) {
        if (d->state != XB_DEC_HUNT) {
            d->truncated++;
        }
        d->state = XB_DEC_LEN_HI;
        d->escaped = 0u;
        d->want = 0u;
        d->pos = 0u;
        return 0;
    }
    if (d->state == XB_DEC_HUNT) {
        d->dropped++;
        return 0;
    }
    if (d->escaped) {
        d->escaped = 0u;
        b = (uint8_t)(b ^ XB_ESCAPE_XOR);
        if (!xb_needs_escape(b)) {
            d->bad_escape++;
            d->state = XB_DEC_HUNT;
            return 0;
        }
    } else if (b == XB_ESCAPE) {
        d->escaped = 1u;
        return 0;
    }
    switch (d->state) {
    case XB_DEC_LEN_HI:
        d->want = (uint16_t)((uint16_t)b << 8);
        d->state = XB_DEC_LEN_LO;
        return 0;
    case XB_DEC_LEN_LO:
        d->want = (uint16_t)(d->want | b);
        if (d->want == 0u || d->want > XB_MAX_FRAME_DATA) {
            d->oversize++;
            d->state = XB_DEC_HUNT;
            return 0;
        }
        d->pos = 0u;
        d->state = XB_DEC_DATA;
        return 0;
    case XB_DEC_DATA:
        d->buf[d->pos++] = b;
        if (d->pos == d->want) {
            d->state = XB_DEC_CHECKSUM;
        }
        return 0;
    default: /* XB_DEC_CHECKSUM */
        d->state = XB_DEC_HUNT;
        if (xb_checksum(d->buf, d->want) != b) {
            d->bad_checksum++;
            return 0;
        }
        d->len = d->want;
        d->frames++;
        return 1;
    }
}

/* ---- builders: frame data into out[0..cap); return length or 0 ---- */
static inline uint16_t xb_build_at_command(uint8_t *out, size_t cap, uint8_t frame_id, const char cmd[2],
                                           const uint8_t *param, uint8_t param_len)
{
    uint16_t n = (uint16_t)(XB_AT_HEADER_LEN + param_len);
    uint8_t i;
    if (n > XB_MAX_FRAME_DATA || cap < n) {
        return 0u;
    }
    out[0] = XB_T_AT_COMMAND;
    out[XB_AT_OFF_FRAME_ID] = frame_id;
    out[XB_AT_OFF_CMD] = (uint8_t)cmd[0];
    out[XB_AT_OFF_CMD + 1u] = (uint8_t)cmd[1];
    for (i = 0u; i < param_len; ++i) {
        out[XB_AT_OFF_PARAM + i] = param[i];
    }
    return n;
}
static inline uint16_t xb_build_at_response(uint8_t *out, size_t cap, uint8_t frame_id, const char cmd[2],
                                            uint8_t status, const uint8_t *data, uint8_t data_len)
{
    uint16_t n = (uint16_t)(XB_ATR_HEADER_LEN + data_len);
    uint8_t i;
    if (n > XB_MAX_FRAME_DATA || cap < n) {
        return 0u;
    }
    out[0] = XB_T_AT_RESPONSE;
    out[XB_ATR_OFF_FRAME_ID] = frame_id;
    out[XB_ATR_OFF_CMD] = (uint8_t)cmd[0];
    out[XB_ATR_OFF_CMD + 1u] = (uint8_t)cmd[1];
    out[XB_ATR_OFF_STATUS] = status;
    for (i = 0u; i < data_len; ++i) {
        out[XB_ATR_OFF_DATA + i] = data[i];
    }
    return n;
}
static inline uint16_t xb_build_tx_request(uint8_t *out, size_t cap, uint8_t frame_id, const xb_addr64_t *dest,
                                           uint8_t radius, uint8_t options, const uint8_t *data, uint8_t data_len)
{
    uint16_t n = (uint16_t)(XB_TX_HEADER_LEN + data_len);
    uint8_t i;
    if (n > XB_MAX_FRAME_DATA || cap < n) {
        return 0u;
    }
    out[0] = XB_T_TX_REQUEST;
    out[XB_TX_OFF_FRAME_ID] = frame_id;
    for (i = 0u; i < 8u; ++i) {
        out[XB_TX_OFF_DEST64 + i] = dest->b[i];
    }
    xb_put_u16be(&out[XB_TX_OFF_DEST16], XB_DEST16_UNKNOWN);
    out[XB_TX_OFF_RADIUS] = radius;
    out[XB_TX_OFF_OPTIONS] = options;
    for (i = 0u; i < data_len; ++i) {
        out[XB_TX_OFF_DATA + i] = data[i];
    }
    return n;
}
static inline uint16_t xb_build_tx_status(uint8_t *out, size_t cap, uint8_t frame_id, uint8_t retries,
                                          uint8_t delivery, uint8_t discovery)
{
    if (cap < XB_TXS_LEN) {
        return 0u;
    }
    out[0] = XB_T_TX_STATUS;
    out[XB_TXS_OFF_FRAME_ID] = frame_id;
    xb_put_u16be(&out[XB_TXS_OFF_DEST16], XB_DEST16_UNKNOWN);
    out[XB_TXS_OFF_RETRIES] = retries;
    out[XB_TXS_OFF_DELIVERY] = delivery;
    out[XB_TXS_OFF_DISCOVERY] = discovery;
    return (uint16_t)XB_TXS_LEN;
}
static inline uint16_t xb_build_rx_packet(uint8_t *out, size_t cap, const xb_addr64_t *src, uint8_t options,
                                          const uint8_t *data, uint8_t data_len)
{
    uint16_t n = (uint16_t)(XB_RX_HEADER_LEN + data_len);
    uint8_t i;
    if (n > XB_MAX_FRAME_DATA || cap < n) {
        return 0u;
    }
    out[0] = XB_T_RX_PACKET;
    for (i = 0u; i < 8u; ++i) {
        out[XB_RX_OFF_SRC64 + i] = src->b[i];
    }
    xb_put_u16be(&out[XB_RX_OFF_SRC16], XB_DEST16_UNKNOWN);
    out[XB_RX_OFF_OPTIONS] = options;
    for (i = 0u; i < data_len; ++i) {
        out[XB_RX_OFF_DATA + i] = data[i];
    }
    return n;
}
static inline uint16_t xb_build_modem_status(uint8_t *out, size_t cap, uint8_t status)
{
    if (cap < XB_MS_LEN) {
        return 0u;
    }
    out[0] = XB_T_MODEM_STATUS;
    out[XB_MS_OFF_STATUS] = status;
    return (uint16_t)XB_MS_LEN;
}
/* ND / DN response payload (without the optional tail when with_tail is 0). */
static inline uint16_t xb_build_node(uint8_t *out, size_t cap, uint16_t my, const xb_addr64_t *addr,
                                     const char *ni, int with_tail)
{
    uint16_t n = 0u;
    uint8_t i;
    while (ni[n] != '\0') {
        if (n >= XB_NI_MAX) {
            return 0u;
        }
        ++n;
    }
    n = (uint16_t)(XB_NODE_OFF_NI + n + 1u + (with_tail ? XB_NODE_TAIL_LEN : 0u));
    if (cap < n) {
        return 0u;
    }
    xb_put_u16be(&out[XB_NODE_OFF_MY], my);
    for (i = 0u; i < 8u; ++i) {
        out[XB_NODE_OFF_ADDR64 + i] = addr->b[i];
    }
    for (i = 0u; ni[i] != '\0'; ++i) {
        out[XB_NODE_OFF_NI + i] = (uint8_t)ni[i];
    }
    out[XB_NODE_OFF_NI + i] = 0u;
    if (with_tail) {
        uint16_t t = (uint16_t)(XB_NODE_OFF_NI + i + 1u);
        xb_put_u16be(&out[t], XB_DEST16_UNKNOWN); /* parent */
        out[t + 2u] = 1u;                         /* device type: router */
        out[t + 3u] = 0u;                         /* status */
        xb_put_u16be(&out[t + 4u], 0xC105u);      /* Digi profile */
        xb_put_u16be(&out[t + 6u], 0x101Eu);      /* Digi manufacturer */
    }
    return n;
}

/* ---- parsers: 1 if fd[0..len) is a well-formed frame of the type ---- */
typedef struct {
    uint8_t frame_id;
    char cmd[2];
    const uint8_t *param;
    uint8_t param_len;
} xb_at_command_t;
typedef struct {
    uint8_t frame_id;
    char cmd[2];
    uint8_t status;
    const uint8_t *data;
    uint8_t data_len;
} xb_at_response_t;
typedef struct {
    uint8_t frame_id;
    xb_addr64_t dest;
    uint16_t dest16;
    uint8_t radius;
    uint8_t options;
    const uint8_t *data;
    uint8_t data_len;
} xb_tx_request_t;
typedef struct {
    uint8_t frame_id;
    uint16_t dest16;
    uint8_t retries;
    uint8_t delivery;
    uint8_t discovery;
} xb_tx_status_t;
typedef struct {
    xb_addr64_t src;
    uint16_t src16;
    uint8_t options;
    const uint8_t *data;
    uint8_t data_len;
} xb_rx_packet_t;
typedef struct {
    uint16_t my;
    xb_addr64_t addr;
    char ni[XB_NI_MAX + 1u]; /* NUL-terminated */
    uint8_t ni_len;
    int has_tail;
    uint16_t parent;
    uint8_t device_type;
    uint8_t status;
    uint16_t profile;
    uint16_t manufacturer;
} xb_node_t;

static inline int xb_parse_at_command(const uint8_t *fd, uint16_t len, xb_at_command_t *v)
{
    if (len < XB_AT_HEADER_LEN || len > XB_MAX_FRAME_DATA || fd[0] != XB_T_AT_COMMAND) {
        return 0;
    }
    v->frame_id = fd[XB_AT_OFF_FRAME_ID];
    v->cmd[0] = (char)fd[XB_AT_OFF_CMD];
    v->cmd[1] = (char)fd[XB_AT_OFF_CMD + 1u];
    v->param = &fd[XB_AT_OFF_PARAM];
    v->param_len = (uint8_t)(len - XB_AT_HEADER_LEN);
    return 1;
}
static inline int xb_parse_at_response(const uint8_t *fd, uint16_t len, xb_at_response_t *v)
{
    if (len < XB_ATR_HEADER_LEN || len > XB_MAX_FRAME_DATA || fd[0] != XB_T_AT_RESPONSE) {
        return 0;
    }
    v->frame_id = fd[XB_ATR_OFF_FRAME_ID];
    v->cmd[0] = (char)fd[XB_ATR_OFF_CMD];
    v->cmd[1] = (char)fd[XB_ATR_OFF_CMD + 1u];
    v->status = fd[XB_ATR_OFF_STATUS];
    v->data = &fd[XB_ATR_OFF_DATA];
    v->data_len = (uint8_t)(len - XB_ATR_HEADER_LEN);
    return 1;
}
static inline int xb_parse_tx_request(const uint8_t *fd, uint16_t len, xb_tx_request_t *v)
{
    uint8_t i;
    if (len < XB_TX_HEADER_LEN || len > XB_MAX_FRAME_DATA || fd[0] != XB_T_TX_REQUEST) {
        return 0;
    }
    v->frame_id = fd[XB_TX_OFF_FRAME_ID];
    for (i = 0u; i < 8u; ++i) {
        v->dest.b[i] = fd[XB_TX_OFF_DEST64 + i];
    }
    v->dest16 = xb_get_u16be(&fd[XB_TX_OFF_DEST16]);
    v->radius = fd[XB_TX_OFF_RADIUS];
    v->options = fd[XB_TX_OFF_OPTIONS];
    v->data = &fd[XB_TX_OFF_DATA];
    v->data_len = (uint8_t)(len - XB_TX_HEADER_LEN);
    return 1;
}
static inline int xb_parse_tx_status(const uint8_t *fd, uint16_t len, xb_tx_status_t *v)
{
    if (len != XB_TXS_LEN || fd[0] != XB_T_TX_STATUS) {
        return 0;
    }
    v->frame_id = fd[XB_TXS_OFF_FRAME_ID];
    v->dest16 = xb_get_u16be(&fd[XB_TXS_OFF_DEST16]);
    v->retries = fd[XB_TXS_OFF_RETRIES];
    v->delivery = fd[XB_TXS_OFF_DELIVERY];
    v->discovery = fd[XB_TXS_OFF_DISCOVERY];
    return 1;
}
static inline int xb_parse_rx_packet(const uint8_t *fd, uint16_t len, xb_rx_packet_t *v)
{
    uint8_t i;
    if (len < XB_RX_HEADER_LEN || len > XB_MAX_FRAME_DATA || fd[0] != XB_T_RX_PACKET) {
        return 0;
    }
    for (i = 0u; i < 8u; ++i) {
        v->src.b[i] = fd[XB_RX_OFF_SRC64 + i];
    }
    v->src16 = xb_get_u16be(&fd[XB_RX_OFF_SRC16]);
    v->options = fd[XB_RX_OFF_OPTIONS];
    v->data = &fd[XB_RX_OFF_DATA];
    v->data_len = (uint8_t)(len - XB_RX_HEADER_LEN);
    return 1;
}
static inline int xb_parse_modem_status(const uint8_t *fd, uint16_t len, uint8_t *status)
{
    if (len != XB_MS_LEN || fd[0] != XB_T_MODEM_STATUS) {
        return 0;
    }
    *status = fd[XB_MS_OFF_STATUS];
    return 1;
}
/* ND / DN response payload: 1 if p[0..len) holds MY, SH, SL and a NUL-terminated
 * NI of at most XB_NI_MAX characters, followed by nothing or by the full tail.
 * A DN response without NI (MY + SH + SL only, 10 bytes) parses too (ni = ""). */
static inline int xb_parse_node(const uint8_t *p, uint16_t len, xb_node_t *n)
{
    uint16_t i;
    uint16_t rest;
    if (len < XB_NODE_OFF_NI) {
        return 0;
    }
    n->my = xb_get_u16be(&p[XB_NODE_OFF_MY]);
    for (i = 0u; i < 8u; ++i) {
        n->addr.b[i] = p[XB_NODE_OFF_ADDR64 + i];
    }
    n->ni[0] = '\0';
    n->ni_len = 0u;
    n->has_tail = 0;
    n->parent = 0u;
    n->device_type = 0u;
    n->status = 0u;
    n->profile = 0u;
    n->manufacturer = 0u;
    if (len == XB_NODE_OFF_NI) {
        return 1;
    }
    for (i = 0u; XB_NODE_OFF_NI + i < len && p[XB_NODE_OFF_NI + i] != 0u; ++i) {
        if (i >= XB_NI_MAX) {
            return 0;
        }
        n->ni[i] = (char)p[XB_NODE_OFF_NI + i];
    }
    if (XB_NODE_OFF_NI + i >= len) {
        return 0; /* no terminating NUL */
    }
    n->ni[i] = '\0';
    n->ni_len = (uint8_t)i;
    rest = (uint16_t)(len - (XB_NODE_OFF_NI + i + 1u));
    if (rest == 0u) {
        return 1;
    }
    if (rest < XB_NODE_TAIL_LEN) {
        return 0;
    }
    {
        const uint8_t *t = &p[XB_NODE_OFF_NI + i + 1u];
        n->has_tail = 1;
        n->parent = xb_get_u16be(&t[0]);
        n->device_type = t[2];
        n->status = t[3];
        n->profile = xb_get_u16be(&t[4]);
        n->manufacturer = xb_get_u16be(&t[6]);
    }
    return 1; /* extra bytes after the tail (DD, RSSI with NO set) are ignored */
}

#endif /* TSSWARM_PROTOCOL_XBEE_API_H */
