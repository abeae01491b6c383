#pragma once
// Bracketed 1-D searches, no allocation: root refinement (Illinois regula falsi, superlinear
// on smooth functions, never leaves the bracket) and golden-section maximisation.

#include <cmath>

namespace spoonbot {

//! Refines a root of f in the bracket (keep, other), f(keep) and f(other) of opposite sign
//! (f(keep) may be 0). Returns the end on keep's side when |other - keep| <= tol or after
//! maxIterations; `iterations` is increased by the evaluations made.
template <typename F>
double refineRoot(F &&f, double keep, double fKeep, double other, double fOther, double tol, int maxIterations,
                  int &iterations)
{
    const bool keepNonNegative = fKeep >= 0.0;
    int lastSide = 0; // +1 keep moved last, -1 other moved last
    for (int it = 0; it < maxIterations && std::abs(other - keep) > tol; ++it) {
        double x = other - fOther * (other - keep) / (fOther - fKeep);
        const bool inside = (x - keep) * (x - other) < 0.0;
        if (!inside)
            x = 0.5 * (keep + other);
        const double fx = f(x);
        ++iterations;
        if ((fx >= 0.0) == keepNonNegative) {
            keep = x;
            fKeep = fx;
            if (lastSide == 1)
                fOther *= 0.5; // Illinois: stop one end from sticking
            lastSide = 1;
        } else {
            other = x;
            fOther = fx;
            if (lastSide == -1)
                fKeep *= 0.5;
            lastSide = -1;
        }
    }
    return keep;
}

//! Golden-section search for a maximum of f in [lo, hi], stopping early once f >= stopAt.
//! Returns the best x seen; `iterations` is increased by the evaluations made.
template <typename F>
double maximizeGolden(F &&f, double lo, double hi, double stopAt, int maxIterations, int &iterations)
{
    constexpr double kInvPhi = 0.6180339887498949;
    double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    iterations += 2;
    for (int it = 0; it < maxIterations && f1 < stopAt && f2 < stopAt; ++it) {
        if (f1 < f2) {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + kInvPhi * (hi - lo);
            f2 = f(x2);
        } else {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - kInvPhi * (hi - lo);
            f1 = f(x1);
        }
        ++iterations;
    }
    return f1 >= f2 ? x1 : x2;
}

} // namespace spoonbot
