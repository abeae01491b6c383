#pragma once
// The one polynomial module: a fixed-capacity polynomial (Horner), its derivative, and its
// real roots on (0, 1). Between two neighbouring roots of p' the polynomial p is monotone,
// so it has at most one root there, bracketed by a sign change and found by safeguarded
// Newton; working down the derivative chain gives every root, exact to rounding, without
// sampling. The capacity is a template parameter, so a quintic's pieces stay small while the
// trajectory metrics take polynomials up to the highest order. Header-only, no heap, no Qt.

#include <array>
#include <cmath>
#include <cstddef>

namespace spoonbot {

//! c[0] + c[1] x + ... + c[degree] x^degree, degree < Capacity.
template <int Capacity>
struct Polynomial
{
    std::array<double, Capacity> c{};
    int degree = 0;

    double at(double x) const
    {
        double value = 0.0;
        for (int k = degree; k >= 0; --k)
            value = value * x + c[static_cast<std::size_t>(k)];
        return value;
    }

    //! The derivative (degree - 1, or the zero constant for a constant).
    Polynomial derivative() const
    {
        Polynomial d;
        d.degree = degree > 0 ? degree - 1 : 0;
        for (int k = 1; k <= degree; ++k)
            d.c[static_cast<std::size_t>(k - 1)] = k * c[static_cast<std::size_t>(k)];
        return d;
    }
};

//! Sorted roots in the open interval (0, 1): at most Capacity - 1.
template <int Capacity>
struct UnitRoots
{
    std::array<double, Capacity> x{};
    int count = 0;
};

namespace detail {

inline constexpr int kMaxNewtonSteps = 64;
inline constexpr double kRootTolerance = 1e-15; //!< bracket width at which a root is taken as found

//! Root of p in (lo, hi), where p(lo) and p(hi) have opposite signs: Newton steps, with a
//! bisection whenever a step would leave the shrinking bracket.
template <int Capacity>
double bracketedRoot(const Polynomial<Capacity> &p, const Polynomial<Capacity> &dp, double lo, double hi, double fLo)
{
    double x = 0.5 * (lo + hi);
    for (int i = 0; i < kMaxNewtonSteps && hi - lo > kRootTolerance; ++i) {
        const double f = p.at(x);
        if (f == 0.0)
            return x;
        if ((f < 0.0) == (fLo < 0.0))
            lo = x;
        else
            hi = x;
        const double slope = dp.at(x);
        double next = slope != 0.0 ? x - f / slope : lo;
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= kRootTolerance)
            return next;
        x = next;
    }
    return x;
}

} // namespace detail

//! Roots of p in (0, 1), given the sorted roots of p' there (its critical points). A
//! polynomial that is zero on a whole interval contributes no roots.
template <int Capacity>
UnitRoots<Capacity> rootsInUnitInterval(const Polynomial<Capacity> &p, const UnitRoots<Capacity> &criticalPoints)
{
    UnitRoots<Capacity> roots;
    if (p.degree == 0)
        return roots;
    const Polynomial<Capacity> dp = p.derivative();
    double lo = 0.0;
    double fLo = p.at(lo);
    for (int k = 0; k <= criticalPoints.count; ++k) {
        const double hi = k < criticalPoints.count ? criticalPoints.x[static_cast<std::size_t>(k)] : 1.0;
        const double fHi = p.at(hi);
        if (roots.count < Capacity) {
            if ((fLo < 0.0 && fHi > 0.0) || (fLo > 0.0 && fHi < 0.0))
                roots.x[static_cast<std::size_t>(roots.count++)] = detail::bracketedRoot(p, dp, lo, hi, fLo);
            else if (fHi == 0.0 && hi < 1.0 && fLo != 0.0)
                roots.x[static_cast<std::size_t>(roots.count++)] = hi;
        }
        lo = hi;
        fLo = fHi;
    }
    return roots;
}

} // namespace spoonbot
