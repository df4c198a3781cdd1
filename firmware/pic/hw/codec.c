/* codec.c: see codec.h. */
#include "codec.h"

#include "board.h"
#include "p30f6014a_regs.h"
#include "pic/si3000.h"
#include "pic/tone_pcm.h"
#include "xc16_compat.h"

#define DCI_PRIORITY 3u /* below Timer1 and the UART: a late frame only repeats 0 */
#define DCI_WORDS_PER_FRAME 2u
#define DCI_WORD_BITS 16u
/* BCG = FCY / (2 * rate * words * bits) - 1 = 14745600 / 460800 - 1 = 31 */
#define DCI_BCG ((uint16_t)(BOARD_FCY_HZ / (2uL * TONE_PCM_RATE_HZ * DCI_WORDS_PER_FRAME * DCI_WORD_BITS) - 1uL))

#define AUDIO_ON_BIT (1u << 0) /* RF0: audio power and, pulsed low, the Si3000 reset */

static tone_pcm_t g_pcm; /* written by the main loop only with the DCI interrupt masked */

static void spin(uint16_t n)
{
    volatile uint16_t i;
    for (i = 0u; i < n; ++i) {
    }
}

/* Sends the register set-up of logic/si3000.c, polled: the DCI sends one
 * 16-bit word per frame sync (COFSG = 0), two words per buffer (TXBUF0 = the
 * primary word with the request bit, TXBUF1 = the control word, which the
 * codec takes from the following frame). TMPTY = both moved to the shadow
 * registers, so the next pair can be written. */
static void codec_setup(void)
{
    si3000_config_t cfg;
    si3000_setup_t seq;
    uint16_t primary;
    uint16_t secondary;
    uint16_t guard;
    si3000_default_config(&cfg);
    if (!si3000_setup_init(&seq, &cfg)) {
        return; /* cannot happen with the defaults */
    }
    /* Audio power on, settle (the e-puck library waits ~10000 loops), then a
     * reset pulse of >= 5 us (74 cycles; the loop takes several per turn). */
    LATF = (uint16_t)(LATF | AUDIO_ON_BIT);
    spin(10000u);
    LATF = (uint16_t)(LATF & (uint16_t)~AUDIO_ON_BIT);
    spin(100u);
    LATF = (uint16_t)(LATF | AUDIO_ON_BIT);
    DCICON2 = (uint16_t)((1u << DCICON2_BLEN_SHIFT) | (0u << DCICON2_COFSG_SHIFT) |
                         ((DCI_WORD_BITS - 1u) << DCICON2_WS_SHIFT));
    DCICON3 = DCI_BCG;
    TSCON = 1u;
    RSCON = 0u;
    (void)si3000_setup_next(&seq, &primary, &secondary);
    TXBUF(0) = primary;
    TXBUF(1) = secondary;
    DCICON1 = (uint16_t)(DCICON1_DCIEN | DCICON1_CSCKE);
    for (;;) {
        bool more = si3000_setup_next(&seq, &primary, &secondary);
        for (guard = 0u; (DCISTAT & DCISTAT_TMPTY) == 0u && guard < 60000u; ++guard) {
        }
        if (!more) {
            break;
        }
        TXBUF(0) = primary;
        TXBUF(1) = secondary;
    }
    /* The last pair is in the shadow registers: two word times (~140 us at
     * 14400 frames/s) until it is out, with margin. */
    spin(3000u);
    DCICON1 = 0u;
}

void codec_init(void)
{
    DCICON1 = 0u; /* off while configuring */
    codec_setup();
    tone_pcm_init(&g_pcm, (uint16_t)TONE_PCM_RATE_HZ);
    DCICON2 = (uint16_t)((0u << DCICON2_BLEN_SHIFT) |                         /* 1 word per interrupt */
                         ((DCI_WORDS_PER_FRAME - 1u) << DCICON2_COFSG_SHIFT) |
                         ((DCI_WORD_BITS - 1u) << DCICON2_WS_SHIFT));
    DCICON3 = DCI_BCG;
    TSCON = 1u; /* transmit in slot 0 only */
    RSCON = 0u; /* the microphone path is not used */
    TXBUF0 = 0u;
    IPC10 = (uint16_t)((IPC10 & (uint16_t)~(IPC_MASK << IPC10_DCIIP_SHIFT)) |
                       (uint16_t)(DCI_PRIORITY << IPC10_DCIIP_SHIFT));
    IFS2 = (uint16_t)(IFS2 & (uint16_t)~BIT_DCI);
    IEC2 = (uint16_t)(IEC2 | BIT_DCI);
    /* master (CSCKD = COFSD = 0), sample on the rising edge, zeros on underflow,
     * multi-channel frame sync (COFSM = 00) */
    DCICON1 = (uint16_t)(DCICON1_DCIEN | DCICON1_CSCKE);
}

void codec_tone(uint16_t hz, uint16_t ms)
{
    IEC2 = (uint16_t)(IEC2 & (uint16_t)~BIT_DCI);
    tone_pcm_start(&g_pcm, hz, ms, (int16_t)CODEC_AMPLITUDE);
    IEC2 = (uint16_t)(IEC2 | BIT_DCI);
}

HW_ISR(_DCIInterrupt)
{
    /* The Si3000 reads bit 0 of the primary word as "secondary frame follows":
     * keep it 0 (the 15-bit DAC sample is bits 15..1). */
    int16_t s = tone_pcm_next(&g_pcm);
    IFS2 = (uint16_t)(IFS2 & (uint16_t)~BIT_DCI);
    TXBUF0 = (uint16_t)((uint16_t)s & 0xFFFEu);
}
