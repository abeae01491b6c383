#pragma once
// Root of a continuous function inside a sign-change bracket, to the last bit: the Illinois
// variant of false position (superlinear), with a bisection whenever the bracket shrinks
// too slowly. Header-only, no heap.

#include <algorithm>
#include <cmath>

namespace spoonbot {

//! x in [lo, hi] with f(x) = 0 (or the bracket at rounding width); fLo = f(lo) and
//! fHi = f(hi) must have opposite signs (or one be zero).
template <typename F>
double bracketedRoot(F &&f, double lo, double hi, double fLo, double fHi)
{
    if (fLo == 0.0)
        return lo;
    if (fHi == 0.0)
        return hi;
    int side = 0; // which end stayed last time (Illinois halves its value)
    for (int i = 0; i < 200; ++i) {
        const double width = hi - lo;
        if (width <= 2.0 * 2.3e-16 * std::max(std::abs(lo), std::abs(hi)))
            break;
        double x = (lo * fHi - hi * fLo) / (fHi - fLo);
        // Bisect every fourth step or when false position stalls at an end.
        if (i % 4 == 3 || !(x > lo && x < hi))
            x = lo + width / 2.0;
        const double fx = f(x);
        if (fx == 0.0)
            return x;
        if ((fx < 0.0) == (fLo < 0.0)) {
            lo = x;
            fLo = fx;
            if (side == -1)
                fHi /= 2.0;
            side = -1;
        } else {
            hi = x;
            fHi = fx;
            if (side == 1)
                fLo /= 2.0;
            side = 1;
        }
    }
    return std::abs(fLo) < std::abs(fHi) ? lo : hi;
}

} // namespace spoonbot
