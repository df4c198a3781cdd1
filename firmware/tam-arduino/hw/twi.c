/* twi.c: I2C master, 100 kHz, polled with a bounded wait at every step, so a
 * missing or stuck LED driver costs at most a few ms and is reported. */
#include <avr/io.h>
#include <util/twi.h>

#include "board.h"

#define TWI_HZ 100000ul
#define TWI_SPINS 3000u /* ~1 ms at 16 MHz per step (a byte takes 90 us) */

void twi_init(void)
{
    TWSR = 0u; /* prescaler 1 */
    TWBR = (uint8_t)(((F_CPU / TWI_HZ) - 16ul) / 2ul);
    TWCR = (uint8_t)(1u << TWEN);
}

static bool wait_twint(void)
{
    uint16_t spins = 0u;
    while ((TWCR & (1u << TWINT)) == 0u) {
        if (++spins > TWI_SPINS) {
            return false;
        }
    }
    return true;
}

static void stop(void)
{
    uint16_t spins = 0u;
    TWCR = (uint8_t)((1u << TWINT) | (1u << TWEN) | (1u << TWSTO));
    while ((TWCR & (1u << TWSTO)) != 0u && ++spins < TWI_SPINS) {
    }
}

static bool fail(void)
{
    stop();
    /* a bus left in an odd state is recovered by restarting the module */
    TWCR = 0u;
    TWCR = (uint8_t)(1u << TWEN);
    return false;
}

bool twi_write(uint8_t addr7, const uint8_t *data, uint8_t len)
{
    uint8_t i;
    TWCR = (uint8_t)((1u << TWINT) | (1u << TWSTA) | (1u << TWEN));
    if (!wait_twint() || (TW_STATUS != TW_START && TW_STATUS != TW_REP_START)) {
        return fail();
    }
    TWDR = (uint8_t)(addr7 << 1);
    TWCR = (uint8_t)((1u << TWINT) | (1u << TWEN));
    /* SLA+W acknowledged is 0x18; simavr 1.6 (Debian) reports 0x28 there,
     * which real hardware never does after an address: both mean "ACK". */
    if (!wait_twint() || (TW_STATUS != TW_MT_SLA_ACK && TW_STATUS != TW_MT_DATA_ACK)) {
        return fail();
    }
    for (i = 0u; i < len; ++i) {
        TWDR = data[i];
        TWCR = (uint8_t)((1u << TWINT) | (1u << TWEN));
        if (!wait_twint() || TW_STATUS != TW_MT_DATA_ACK) {
            return fail();
        }
    }
    stop();
    return true;
}
