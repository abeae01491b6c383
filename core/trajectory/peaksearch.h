#pragma once
// Largest value of a 1-D function on an interval: dense sampling, then golden-section
// refinement of every sampled local maximum that could be the global one. Exact for the
// piecewise-smooth shapes of this library (polynomials up to order 15, blends, cycloids).

#include "common/goldensection.h"

#include <cmath>

namespace spoonbot {

namespace peaksearch {
inline constexpr int kMaxIntervals = 2048;       //!< sample buffer on the stack
inline constexpr int kGoldenIterations = 48;      //!< shrinks a grid step by 1e-10
inline constexpr double kCandidateFraction = 0.9; //!< sampled local maxima below this share of the best are skipped
} // namespace peaksearch

//! Refines a maximum of f known to lie in [a, b] (unimodal there, plateaus allowed).
template <typename F>
Peak refineMaximum(const F &f, double a, double b)
{
    return goldenSectionMaximum(f, a, b, peaksearch::kGoldenIterations);
}

//! max f on [t0, t1] sampled at intervals + 1 points (intervals is clamped to
//! 2..kMaxIntervals); a NaN sample is returned as the result.
template <typename F>
Peak findMaximum(const F &f, double t0, double t1, int intervals)
{
    const int n = intervals < 2 ? 2 : (intervals > peaksearch::kMaxIntervals ? peaksearch::kMaxIntervals : intervals);
    const double step = (t1 - t0) / n;
    const auto at = [&](int i) { return i == n ? t1 : t0 + step * i; };

    double samples[peaksearch::kMaxIntervals + 1];
    Peak best{-INFINITY, t0};
    for (int i = 0; i <= n; ++i) {
        samples[i] = f(at(i));
        if (std::isnan(samples[i]))
            return Peak{samples[i], at(i)};
        if (samples[i] > best.value)
            best = Peak{samples[i], at(i)};
    }
    const double threshold = best.value - (1.0 - peaksearch::kCandidateFraction) * std::abs(best.value);
    for (int i = 0; i <= n; ++i) {
        // Plateaus count once, at their rising edge.
        const bool rising = i == 0 || samples[i] > samples[i - 1];
        const bool notFalling = i == n || samples[i] >= samples[i + 1];
        if (!rising || !notFalling || samples[i] < threshold)
            continue;
        const Peak refined = refineMaximum(f, at(i > 0 ? i - 1 : 0), at(i < n ? i + 1 : n));
        if (refined.value > best.value)
            best = refined;
    }
    return best;
}

} // namespace spoonbot
