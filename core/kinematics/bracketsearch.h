#pragma once
// Bracketed 1-D searches, no allocation: root refinement (Illinois regula falsi, superlinear
// on smooth functions, never leaves the bracket), cubic-interpolation minimisation and
// golden-section maximisation.

#include "common/goldensection.h"

#include <algorithm>
#include <cmath>
#include <utility>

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

//! Refines a minimum of a smooth f bracketed by a and b whose slopes dfA, dfB point inward
//! (f falls from a toward b and from b toward a). Each step takes the minimum of the cubic
//! through both ends' values and slopes, so it converges quadratically; a step that leaves the
//! bracket, or follows two steps that did not halve it, bisects. f(x) returns {value, slope}. Stops when |x - min| <= tol or once the end with
//! the flatter slope is within costTol of the minimum in value; returns that end.
template <typename F>
double minimizeCubic(F &&f, double a, double fA, double dfA, double b, double fB, double dfB, double tol,
                     double costTol, int maxIterations, int &iterations)
{
    if (a > b) {
        std::swap(a, b);
        std::swap(fA, fB);
        std::swap(dfA, dfB);
    }
    double width1 = INFINITY, width2 = INFINITY; //!< the bracket one and two steps ago
    for (int it = 0; it < maxIterations; ++it) {
        const double width = b - a;
        // A steep end (near a reach end the slope grows without bound) makes the cubic creep
        // from the other end: bisect whenever two steps did not halve the bracket.
        const bool bisect = width > 0.5 * width2;
        width2 = width1;
        width1 = width;
        // The slope is monotone in the bracket, so the flatter end misses the minimum in value by
        // at most its slope times the width.
        if (width <= tol || std::min(-dfA, dfB) * width <= costTol)
            break;
        const double d1 = dfA + dfB - 3.0 * (fB - fA) / width;
        const double d2 = std::sqrt(d1 * d1 - dfA * dfB);
        double x = b - width * (dfB + d2 - d1) / (dfB - dfA + 2.0 * d2);
        if (bisect || !(x > a && x < b))
            x = 0.5 * (a + b);
        const auto [fx, dfx] = f(x);
        ++iterations;
        if (!std::isfinite(dfx))
            break;
        if (dfx < 0.0) {
            a = x;
            fA = fx;
            dfA = dfx;
        } else {
            b = x;
            fB = fx;
            dfB = dfx;
        }
    }
    return -dfA <= dfB ? a : b;
}

//! Golden-section search for a maximum of f in [lo, hi], stopping early once f >= stopAt.
//! Returns the best x seen; `iterations` is increased by the evaluations made.
template <typename F>
double maximizeGolden(F &&f, double lo, double hi, double stopAt, int maxIterations, int &iterations)
{
    return goldenSectionMaximum(f, lo, hi, maxIterations, stopAt, &iterations).tS;
}

} // namespace spoonbot
