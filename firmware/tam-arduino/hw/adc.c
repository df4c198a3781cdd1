/* adc.c: blocking 10-bit conversions, AVCC reference, clk/128 = 125 kHz
 * (13 ADC clocks = 104 us per conversion); the wait is bounded. */
#include <avr/io.h>

#include "board.h"

void adc_init(void)
{
    ADMUX = (uint8_t)(1u << REFS0); /* AVCC */
    ADCSRA = (uint8_t)((1u << ADEN) | (1u << ADPS2) | (1u << ADPS1) | (1u << ADPS0));
    DIDR0 = 0x83u; /* ADC0, ADC1, ADC7: no digital input buffer */
}

uint16_t adc_read(uint8_t channel)
{
    uint16_t spins = 0u;
    ADMUX = (uint8_t)((1u << REFS0) | (channel & 0x07u));
    ADCSRA = (uint8_t)(ADCSRA | (1u << ADSC));
    while ((ADCSRA & (1u << ADSC)) != 0u) {
        if (++spins > 4000u) { /* > 1 ms: the ADC is stuck */
            return 0u;
        }
    }
    return ADC;
}
