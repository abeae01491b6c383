#pragma once
// A normalised move s(tau) from 0 to 1 on tau in [0, 1] made of segments of constant
// acceleration: LSPB (steps between blends). The S-curve has per-joint jerk profiles of its
// own (otgplanner.h).
//
// Synchronisation: every joint follows the same shape, q = q0 + Delta * s(t / T), so all
// joints start, blend and stop together and a joint's peaks are |Delta| * peak(s^(m)) / T^m.
// The shape is the time-optimal one of the most constrained "virtual joint" (the largest
// |Delta| / limit of each rate over the joints), so the slowest joint touches its limits
// and every other joint stays below its own. A longer given duration stretches the shape.

#include "trajectory/polynomialbasis.h"

#include <array>

namespace spoonbot {

class JerkShape
{
public:
    //! Trapezoidal velocity, blends of blendFraction (0 < f <= 0.5) of the duration each.
    static JerkShape lspb(double blendFraction);

    //! s and its tau-derivatives; tau is clamped to [0, 1].
    PolynomialValue<double> at(double tau) const;

private:
    struct Segment
    {
        double tau0 = 0.0;  //!< start of the segment
        double s0 = 0.0;    //!< s at tau0
        double v0 = 0.0;    //!< ds/dtau at tau0
        double a0 = 0.0;    //!< d2s/dtau2, constant over the segment (steps between them)
    };

    //! Appends a segment of `length` with acceleration a0; s and v continue.
    void append(double length, double a0);

    std::array<Segment, 3> m_segments{};
    int m_count = 0;
    double m_lastLength = 0.0; //!< length of the last appended segment
};

//! A shape plus the shortest duration at which the most constrained joint touches its limits.
struct NormalisedShape
{
    JerkShape shape;
    double minDurationS = 0.0; //!< [s]
};

//! kvS = max |Delta| / vMax [s], kaS2 = max |Delta| / aMax [s^2] over the joints (0 = no motion).
NormalisedShape lspbForLimits(double kvS, double kaS2);

} // namespace spoonbot
