#include "protocol/sequence.h"

namespace proto {

Code checkSequence(uint16_t expected, uint16_t first)
{
    const uint16_t ahead = static_cast<uint16_t>(first - expected);
    if (ahead == 0)
        return Code::Ok;
    return ahead >= 0x8000u ? Code::SeqReplay : Code::SeqGap;
}

} // namespace proto
