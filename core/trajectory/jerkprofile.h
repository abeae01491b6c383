#pragma once
// One joint's motion as phases of constant jerk from a start state: the exact form of a
// jerk-limited profile. Every value, and every peak, follows in closed form from the phases.

#include <array>

namespace spoonbot {

//! Position, velocity and acceleration of one joint at one instant.
struct JerkState
{
    double positionDeg = 0.0; //!< [deg]
    double velocityDegS = 0.0; //!< [deg/s]
    double accelDegS2 = 0.0;   //!< [deg/s^2]
};

//! State after `durationS` of constant `jerkDegS3` from `s`.
JerkState advance(const JerkState &s, double jerkDegS3, double durationS);

struct JerkPhase
{
    double durationS = 0.0; //!< [s]
    double jerkDegS3 = 0.0; //!< [deg/s^3], constant over the phase
};

//! Largest magnitudes over a whole profile.
struct JerkPeaks
{
    double velocityDegS = 0.0; //!< [deg/s]
    double accelDegS2 = 0.0;   //!< [deg/s^2]
    double jerkDegS3 = 0.0;    //!< [deg/s^3]
};

class JerkProfile
{
public:
    //! Up to 7 phases for one extremal profile, 14 for a blend of two.
    static constexpr int kMaxPhases = 14;

    JerkProfile() = default;
    explicit JerkProfile(const JerkState &start) : m_start(start) {}

    //! Appends a phase; phases of zero duration are dropped.
    void append(double durationS, double jerkDegS3);

    //! (1 - weight) * a + weight * b, phase by phase on the union of their switch times.
    //! Both must start from the same state and last equally long (0 <= weight <= 1).
    static JerkProfile blend(const JerkProfile &a, const JerkProfile &b, double weight);

    //! The same path run `factor` times slower: phases factor times longer, start rates and
    //! jerks divided by factor^order (a rest start stays at rest). factor > 0.
    JerkProfile timeScaled(double factor) const;

    const JerkState &start() const { return m_start; }
    double durationS() const; //!< [s]
    int phaseCount() const { return m_count; }
    const JerkPhase &phase(int i) const { return m_phases[static_cast<std::size_t>(i)]; }

    //! State at time t [s], clamped to [0, durationS()].
    JerkState at(double tS) const;
    //! Jerk at time t [s] (of the phase that starts at or before t).
    double jerkAt(double tS) const;
    JerkState end() const;
    //! Exact peaks: acceleration is linear within a phase, velocity peaks where it crosses 0.
    JerkPeaks peaks() const;

private:
    JerkState m_start;
    std::array<JerkPhase, kMaxPhases> m_phases{};
    int m_count = 0;
};

} // namespace spoonbot
