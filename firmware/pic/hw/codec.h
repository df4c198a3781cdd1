/* codec.h: the e-puck's Si3000 voice-band codec on the DCI: speaker output.
 *
 * The DCI is the master (it drives CSCK and COFS): multi-channel frame sync
 * mode, 16-bit words, 2 words per frame (slot 0 carries the primary word with
 * the DAC sample, slot 1 is left for the codec's secondary/control frame), so
 * CSCK = FCY / (2 * (BCG + 1)) = 14745600 / 64 = 230400 Hz and the frame rate
 * is 230400 / 32 = 7200 Hz = TONE_PCM_RATE_HZ, exact. One interrupt per frame
 * refills TXBUF0 from logic/tone_pcm.c. Main-loop API.
 *
 * codec_init first powers the audio section (RF0 high), resets the Si3000
 * (RF0 pulsed low) and sends its register set-up (logic/si3000.c: PLL,
 * speaker and line drivers on, line out on, TX PGA 0 dB, speakers unmuted)
 * as control (secondary) frames, polled. It writes LATF, so main() calls it
 * before tick_init() starts the Timer1 interrupt that owns LATF afterwards.
 */
#ifndef TSSWARM_PIC_HW_CODEC_H
#define TSSWARM_PIC_HW_CODEC_H

#include <stdint.h>

#define CODEC_AMPLITUDE 8000 /* of 32767: square waves are loud */

void codec_init(void);
/* Plays hz for ms milliseconds (0 Hz or 0 ms: stop), replacing any tone. */
void codec_tone(uint16_t hz, uint16_t ms);

#endif /* TSSWARM_PIC_HW_CODEC_H */
