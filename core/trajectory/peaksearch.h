#pragma once
// Largest value of a 1-D function on an interval: dense sampling, then golden-section
// refinement of every sampled local maximum that could be the global one. Exact for the
// piecewise-smooth shapes of this library (polynomials up to order 15, blends, cycloids).

#include <cmath>

namespace spoonbot {

struct Extremum
{
    double value = 0.0; //!< largest f found
    double t = 0.0;     //!< where it occurs (argument unit of f)
};

namespace peaksearch {
inline constexpr int kMaxIntervals = 2048;       //!< sample buffer on the stack
inline constexpr int kGoldenIterations = 48;      //!< shrinks a grid step by 1e-10
inline constexpr double kCandidateFraction = 0.9; //!< sampled local maxima below this share of the best are skipped
} // namespace peaksearch

//! Refines a maximum of f known to lie in [a, b] (unimodal there, plateaus allowed).
template <typename F>
Extremum refineMaximum(const F &f, double a, double b)
{
    constexpr double kInvPhi = 0.6180339887498949;
    double x1 = b - kInvPhi * (b - a);
    double x2 = a + kInvPhi * (b - a);
    double f1 = f(x1);
    double f2 = f(x2);
    for (int i = 0; i < peaksearch::kGoldenIterations; ++i) {
        if (f1 < f2) {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + kInvPhi * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - kInvPhi * (b - a);
            f1 = f(x1);
        }
    }
    return f1 >= f2 ? Extremum{f1, x1} : Extremum{f2, x2};
}

//! max f on [t0, t1] sampled at intervals + 1 points (intervals is clamped to
//! 2..kMaxIntervals); a NaN sample is returned as the result.
template <typename F>
Extremum findMaximum(const F &f, double t0, double t1, int intervals)
{
    const int n = intervals < 2 ? 2 : (intervals > peaksearch::kMaxIntervals ? peaksearch::kMaxIntervals : intervals);
    const double step = (t1 - t0) / n;
    const auto at = [&](int i) { return i == n ? t1 : t0 + step * i; };

    double samples[peaksearch::kMaxIntervals + 1];
    Extremum best{-INFINITY, t0};
    for (int i = 0; i <= n; ++i) {
        samples[i] = f(at(i));
        if (std::isnan(samples[i]))
            return Extremum{samples[i], at(i)};
        if (samples[i] > best.value)
            best = Extremum{samples[i], at(i)};
    }
    const double threshold = best.value - (1.0 - peaksearch::kCandidateFraction) * std::abs(best.value);
    for (int i = 0; i <= n; ++i) {
        // Plateaus count once, at their rising edge.
        const bool rising = i == 0 || samples[i] > samples[i - 1];
        const bool notFalling = i == n || samples[i] >= samples[i + 1];
        if (!rising || !notFalling || samples[i] < threshold)
            continue;
        const Extremum refined = refineMaximum(f, at(i > 0 ? i - 1 : 0), at(i < n ? i + 1 : n));
        if (refined.value > best.value)
            best = refined;
    }
    return best;
}

} // namespace spoonbot
