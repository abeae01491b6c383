#pragma once
// Peaks of every joint quantity over one segment motion. A quintic piece's and a rest-to-rest
// polynomial trajectory's peaks are exact (extrema at roots of the derivative polynomials);
// other motions are sampled densely, then each sampled local maximum near the best one is
// refined by golden section (trajectory/peaksearch.h), so a peak between samples is found.

#include "cycle/jointplan.h"
#include "trajectory/metrics.h"

#include <array>

namespace spoonbot {

//! Sampling intervals per segment; a quintic has at most four extrema per quantity.
inline constexpr int kPeakIntervals = 32;

struct MotionPeaks
{
    std::array<Peak, kJointCount> highest{};      //!< signed max of q [deg], local time
    std::array<Peak, kJointCount> lowest{};       //!< signed min of q [deg], local time
    std::array<Peak, kJointCount> velocity{};     //!< max |v| [deg/s]
    std::array<Peak, kJointCount> acceleration{}; //!< max |a| [deg/s^2]
    std::array<Peak, kJointCount> jerk{};         //!< max |j| [deg/s^3]
};

//! Quantity order of PeakThresholds: signed max q, -min q, |v|, |a|, |j|.
inline constexpr int kPeakQuantities = 5;
//! Per quantity and joint: sampled local maxima below this are taken as sampled, not refined.
using PeakThresholds = std::array<JointVector, kPeakQuantities>;

//! Peaks with every candidate refined (those within 10 % of the sampled best); exact for a
//! quintic piece.
MotionPeaks scanMotionPeaks(const SegmentMotion &motion);
//! Peaks where only candidates at or above `refineAbove` are refined: cheap when a caller
//! only needs to know whether a limit is crossed. A quintic piece is always exact.
MotionPeaks scanMotionPeaks(const SegmentMotion &motion, const PeakThresholds &refineAbove);

//! The peaks of the same motion run k > 0 times slower (QuinticPiece::stretched): positions
//! unchanged, v / k, a / k^2, j / k^3, every time times k.
MotionPeaks stretchedPeaks(const MotionPeaks &peaks, double k);

} // namespace spoonbot
