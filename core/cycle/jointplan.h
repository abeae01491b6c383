#pragma once
// A multi-segment joint trajectory: segments one after another, each with a phase name
// ("to_bowl", "approach", "segment_2"...), so a UI can show progress and a caller can ask
// phaseAt(t). Outside [0, duration] the plan holds its first / last configuration at rest.

#include "common/error.h"
#include "common/types.h"
#include "cycle/cartesianpiece.h"
#include "cycle/holdpiece.h"
#include "cycle/quinticpiece.h"
#include "trajectory/trajectory.h"

#include <string>
#include <variant>
#include <vector>

namespace spoonbot {

//! How one segment moves: a smooth-through quintic, a single-segment profile (stop mode),
//! a Cartesian path, or standing still.
using SegmentMotion = std::variant<QuinticPiece, Trajectory, CartesianPiece, HoldPiece>;

struct PlanSegment
{
    std::string phase;     //!< name of the phase this segment belongs to
    double startS = 0.0;   //!< [s] from the start of the plan
    double durationS = 0.0; //!< [s]
    bool carrying = false; //!< the spoon carries food: tilt and spill matter here
    SegmentMotion motion;
};

//! One phase: a run of consecutive segments with the same name.
struct PhaseSpan
{
    std::string phase;
    double startS = 0.0;    //!< [s]
    double durationS = 0.0; //!< [s]
};

class JointPlan
{
public:
    //! Appends a segment starting where the plan ends now.
    void append(std::string phase, SegmentMotion motion, bool carrying = false);
    //! Appends every segment of `other`, shifted to start where this plan ends.
    void append(const JointPlan &other);

    double durationS() const { return m_durationS; } //!< [s]
    bool empty() const { return m_segments.empty(); }
    const std::vector<PlanSegment> &segments() const { return m_segments; }

    //! All joints at tS [s]; held at rest outside [0, duration].
    JointState at(double tS) const;
    //! Index of the segment that contains tS [s] (the later one at a join), clamped.
    int segmentIndexAt(double tS) const;
    //! Phase name at tS [s] (clamped to the plan).
    const std::string &phaseAt(double tS) const;
    //! The phases in order with their time spans.
    std::vector<PhaseSpan> phases() const;

    //! Samples at k / rateHz from 0 plus the end itself; InvalidArgument for a rate that is
    //! not finite and > 0 or would give more than Trajectory::kMaxSamples samples.
    Result<std::vector<TimedJointState>> sample(double rateHz) const;

private:
    std::vector<PlanSegment> m_segments;
    double m_durationS = 0.0;
};

//! Local time in a segment's own motion.
JointState motionAt(const SegmentMotion &motion, double localS);
double motionDurationS(const SegmentMotion &motion);

} // namespace spoonbot
