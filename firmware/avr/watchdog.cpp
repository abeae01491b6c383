#include "watchdog.h"

#include <avr/io.h>
#include <avr/wdt.h>

namespace board {

void watchdogEnable()
{
    wdt_enable(WDTO_250MS);
}

void watchdogKick()
{
    wdt_reset();
}

} // namespace board

// After a watchdog reset the watchdog stays enabled with its shortest timeout (16 ms),
// which would reset the board again before main() runs its init. Disable it as the very
// first thing, before the C runtime clears .bss and runs constructors.
extern "C" void watchdogDisableEarly() __attribute__((naked, used, section(".init3")));
extern "C" void watchdogDisableEarly()
{
    MCUSR = 0;
    wdt_disable();
}
