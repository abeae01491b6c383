#pragma once
// Player module: the ring buffer of setpoints played one per servo tick, and the sequence
// numbers that make replayed or skipped batches detectable.

#include "protocol/messages.h"

#include <stdint.h>

namespace fw {

class Player
{
public:
    static const uint8_t kCapacity = 64; //!< [setpoints] 1.28 s at 20 ms

    //! Validates the whole batch (sequence, room) and appends it, or changes nothing.
    //! Ok, SeqReplay, SeqGap or BufferFull.
    proto::Code accept(const proto::Setpoints &batch);

    //! Takes the oldest setpoint into `angleCdeg` [0.01 deg]; false when empty.
    bool pop(int16_t angleCdeg[proto::kJointCount]);

    //! Drops everything; the next batch may start at any sequence number.
    void clear();

    uint8_t fill() const { return m_fill; }                  //!< [setpoints]
    uint8_t freeSpace() const { return static_cast<uint8_t>(kCapacity - m_fill); } //!< [setpoints]
    uint16_t nextSeq() const { return m_nextSeq; }
    uint16_t lastApplied() const { return m_lastApplied; }

private:
    int16_t m_ring[kCapacity][proto::kJointCount] = {};
    uint8_t m_head = 0;       //!< oldest entry
    uint8_t m_fill = 0;       //!< [setpoints]
    bool m_seqKnown = false;  //!< false until the first batch after clear()
    uint16_t m_nextSeq = 0;
    uint16_t m_lastApplied = 0;
};

} // namespace fw
