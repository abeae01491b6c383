#pragma once
// A bootloader in the emulated flash, as the Mega ships: its Intel HEX loaded where it
// was linked (the boot section, 0x3E000 for the Mega 2560's stk500v2 bootloader) and the
// reset vector moved there, as the programmed BOOTRST fuse does. An application then
// starts only through the bootloader, after its wait for a programmer.

#include <string>

struct avr_t;

namespace sim {

//! Loads `hexPath` and makes reset start at its lowest address; false (message on
//! stderr) if the file cannot be read or does not fit the flash.
bool loadBootloader(avr_t *avr, const std::string &hexPath);

} // namespace sim
