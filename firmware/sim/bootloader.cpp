#include "bootloader.h"

#include <sim_avr.h>
#include <sim_hex.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace sim {

bool loadBootloader(avr_t *avr, const std::string &hexPath)
{
    ihex_chunk_p chunks = nullptr;
    const int count = read_ihex_chunks(hexPath.c_str(), &chunks);
    if (count <= 0) {
        std::fprintf(stderr, "spoonbot-sim: cannot read the bootloader %s\n", hexPath.c_str());
        return false;
    }
    uint32_t start = UINT32_MAX;
    bool fits = true;
    for (int i = 0; i < count; ++i) {
        const ihex_chunk_t &chunk = chunks[i];
        if (chunk.baseaddr + chunk.size > avr->flashend + 1) {
            fits = false;
            break;
        }
        std::memcpy(avr->flash + chunk.baseaddr, chunk.data, chunk.size);
        start = std::min(start, chunk.baseaddr);
    }
    free_ihex_chunks(chunks);
    if (!fits) {
        std::fprintf(stderr, "spoonbot-sim: the bootloader %s does not fit the flash\n", hexPath.c_str());
        return false;
    }
    avr->reset_pc = start;
    avr->pc = start;
    return true;
}

} // namespace sim
