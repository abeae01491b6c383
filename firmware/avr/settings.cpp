#include "settings.h"

#include "watchdog.h"

#include <avr/eeprom.h>

namespace board {

static_assert(kSettingsBytes == E2END + 1, "EEPROM size of the ATmega2560");

void settingsRead(uint16_t address, uint8_t *data, uint16_t length)
{
    for (uint16_t i = 0; i < length; ++i) {
        const uint32_t at = static_cast<uint32_t>(address) + i;
        data[i] = at < kSettingsBytes
                      ? eeprom_read_byte(reinterpret_cast<const uint8_t *>(static_cast<uint16_t>(at)))
                      : 0xFF;
    }
}

void settingsWrite(uint16_t address, const uint8_t *data, uint16_t length)
{
    for (uint16_t i = 0; i < length; ++i) {
        const uint32_t at = static_cast<uint32_t>(address) + i;
        if (at >= kSettingsBytes)
            return;
        eeprom_update_byte(reinterpret_cast<uint8_t *>(static_cast<uint16_t>(at)), data[i]);
        watchdogKick();
    }
}

} // namespace board
