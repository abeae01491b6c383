#pragma once
// Standing still at one joint configuration for a while (the dwell at the mouth).

#include "common/types.h"
#include "trajectory/trajectory.h"

namespace spoonbot {

class HoldPiece
{
public:
    HoldPiece(const JointVector &qDeg, double durationS) : m_qDeg(qDeg), m_durationS(durationS) {}

    double durationS() const { return m_durationS; } //!< [s]
    JointState at(double) const
    {
        JointState s;
        s.q = m_qDeg;
        return s;
    }
    JointSample jointAt(int joint, double) const { return JointSample{m_qDeg[joint], 0.0, 0.0, 0.0}; }

private:
    JointVector m_qDeg = JointVector::Zero(); //!< [deg]
    double m_durationS = 0.0;                 //!< [s]
};

} // namespace spoonbot
