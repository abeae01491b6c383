#include "logic/player.h"

#include "protocol/sequence.h"

namespace fw {

proto::Code Player::accept(const proto::Setpoints &batch)
{
    if (m_seqKnown) {
        const proto::Code order = proto::checkSequence(m_nextSeq, batch.firstSeq);
        if (order != proto::Code::Ok)
            return order;
    }
    if (batch.count > freeSpace())
        return proto::Code::BufferFull;
    for (uint8_t k = 0; k < batch.count; ++k) {
        const uint8_t slot = static_cast<uint8_t>((m_head + m_fill) % kCapacity);
        for (uint8_t j = 0; j < proto::kJointCount; ++j)
            m_ring[slot][j] = batch.angleCdeg[k][j];
        ++m_fill;
    }
    m_seqKnown = true;
    m_nextSeq = static_cast<uint16_t>(batch.firstSeq + batch.count);
    return proto::Code::Ok;
}

bool Player::pop(int16_t angleCdeg[proto::kJointCount])
{
    if (m_fill == 0)
        return false;
    for (uint8_t j = 0; j < proto::kJointCount; ++j)
        angleCdeg[j] = m_ring[m_head][j];
    m_head = static_cast<uint8_t>((m_head + 1) % kCapacity);
    --m_fill;
    m_lastApplied = static_cast<uint16_t>(m_nextSeq - m_fill - 1);
    return true;
}

void Player::clear()
{
    m_head = 0;
    m_fill = 0;
    m_seqKnown = false;
}

} // namespace fw
