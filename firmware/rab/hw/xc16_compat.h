/* xc16_compat.h: every XC16-specific construct of firmware/rab/hw/, behind a
 * macro. With XC16 (__XC16__) they expand to the compiler's attributes and
 * builtins; with any other compiler (e.g. `clang --target=msp430
 * -fsyntax-only`, a 16-bit-int target, for syntax checks of hw/) they expand
 * to plain C that has the same types but does nothing special. This is the
 * only file of the board firmware with compiler conditionals. */
#ifndef RAB_XC16_COMPAT_H
#define RAB_XC16_COMPAT_H

#include <stdint.h>

#if defined(__XC16__)

/* Interrupt service routine: context saved by the compiler, no PSV use. */
#define RAB_ISR(name) void __attribute__((__interrupt__, __no_auto_psv__)) name(void)
/* Variable placed in DMA RAM (the ADC's DMA channel writes there). */
#define RAB_DMA_BUFFER __attribute__((__space__(dma), __aligned__(64))) /* 32 words, peripheral-indirect */
/* Offset of a DMA RAM variable, for DMAxSTA. */
#define RAB_DMA_OFFSET(var) ((uint16_t)__builtin_dmaoffset(&(var)))
/* Oscillator switch: the OSCCON unlock sequences are builtins. */
#define RAB_OSC_SWITCH(nosc)                                      \
    do {                                                          \
        __builtin_write_OSCCONH((uint8_t)(nosc));                 \
        __builtin_write_OSCCONL((uint8_t)((OSCCON & 0xFFu) | 1u)); \
    } while (0)
#define RAB_NOP() __builtin_nop()
/* Configuration words (#pragma config). */
#define RAB_PRAGMA(text) _Pragma(#text)

#else /* syntax-check build: same code, no effects */

#define RAB_ISR(name) void name(void)
#define RAB_DMA_BUFFER
#define RAB_DMA_OFFSET(var) ((uint16_t)(uintptr_t)&(var))
#define RAB_OSC_SWITCH(nosc)                                                                  \
    do {                                                                                      \
        OSCCON = (uint16_t)((OSCCON & 0xF8FFu) | ((uint16_t)((nosc) & 7u) << 8) | 1u); \
    } while (0)
#define RAB_NOP() ((void)0)
#define RAB_PRAGMA(text)

#endif

/* Prototype of an interrupt routine (the vector names are fixed by XC16). */
#define RAB_ISR_DECL(name) void name(void)

#endif /* RAB_XC16_COMPAT_H */
