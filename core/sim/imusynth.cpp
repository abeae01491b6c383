#include "sim/imusynth.h"

#include "common/gravity.h"

namespace spoonbot::sim {

void ImuSynth::update(const JointVector &qDeg, double dtS)
{
    const Eigen::Isometry3d T_base_tool = m_fk.jntToCart(qDeg);
    m_tipMm[0] = m_tipMm[1];
    m_tipMm[1] = m_tipMm[2];
    m_tipMm[2] = T_base_tool.translation();
    m_samples = m_samples < 3 ? m_samples + 1 : 3;
    // Until three samples exist the arm is taken as still: gravity alone.
    const Eigen::Vector3d a_base_mmS2 = m_samples < 3 || dtS <= 0.0
        ? Eigen::Vector3d::Zero()
        : Eigen::Vector3d((m_tipMm[2] - 2.0 * m_tipMm[1] + m_tipMm[0]) / (dtS * dtS));
    const double gravityMmS2 = kGravityMS2 * 1000.0; // base z is up
    const Eigen::Vector3d g_base_mmS2(0.0, 0.0, -gravityMmS2);
    const Eigen::Vector3d f_tool_mmS2 = T_base_tool.rotation().transpose() * (a_base_mmS2 - g_base_mmS2);
    m_accelMg = f_tool_mmS2 * (1000.0 / gravityMmS2);
}

} // namespace spoonbot::sim
