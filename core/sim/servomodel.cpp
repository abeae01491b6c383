#include "sim/servomodel.h"

#include <algorithm>
#include <cmath>

namespace spoonbot::sim {

void ServoModel::step(double targetDeg, double dtS)
{
    const double lagStepDeg = (targetDeg - m_angleDeg) * (1.0 - std::exp(-dtS / kServoTimeConstantS));
    const double maxStepDeg = kServoMaxSpeedDegS * dtS;
    m_angleDeg += std::clamp(lagStepDeg, -maxStepDeg, maxStepDeg);
}

} // namespace spoonbot::sim
