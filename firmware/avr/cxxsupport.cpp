// The little C++ runtime the firmware needs without libstdc++: no heap, no exceptions.

#include <avr/interrupt.h>

// Called if a pure virtual function is ever reached (a bug): stop feeding the watchdog
// so the board resets into its safe power-up state (no servo pulses).
extern "C" void __cxa_pure_virtual()
{
    cli();
    for (;;) {
    }
}
