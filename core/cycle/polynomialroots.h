#pragma once
// Real roots of low-order polynomials on [0, 1], exact to rounding, for the extrema of the
// quintic pieces: between two neighbouring roots of p' the polynomial p is monotone, so it
// has at most one root there, bracketed by a sign change and found by safeguarded Newton.
// Working down the derivative chain (p'''' is linear) gives every root without sampling.

#include <array>

namespace spoonbot {

//! Largest degree handled (a quintic's first derivative).
inline constexpr int kMaxRootDegree = 4;

//! Polynomial c[0] + c[1] x + ... + c[degree] x^degree.
struct SmallPolynomial
{
    std::array<double, kMaxRootDegree + 1> c{};
    int degree = 0;

    double at(double x) const;
    //! The derivative (degree - 1, or the zero constant for a constant).
    SmallPolynomial derivative() const;
};

//! Sorted roots in the open interval (0, 1), at most kMaxRootDegree.
struct RootList
{
    std::array<double, kMaxRootDegree> x{};
    int count = 0;
};

//! Roots of p in (0, 1), given the sorted roots of p' there (its critical points). A
//! polynomial that is zero on a whole interval contributes no roots.
RootList rootsInUnitInterval(const SmallPolynomial &p, const RootList &criticalPoints);

} // namespace spoonbot
