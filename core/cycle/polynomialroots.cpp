#include "cycle/polynomialroots.h"

#include <cmath>

namespace spoonbot {

namespace {

constexpr int kMaxNewtonSteps = 64;
constexpr double kRootTolerance = 1e-15; //!< bracket width at which a root is taken as found

//! Root of p in (lo, hi), where p(lo) and p(hi) have opposite signs: Newton steps, with a
//! bisection whenever a step would leave the shrinking bracket.
double bracketedRoot(const SmallPolynomial &p, const SmallPolynomial &dp, double lo, double hi, double fLo)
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

} // namespace

double SmallPolynomial::at(double x) const
{
    double value = 0.0;
    for (int k = degree; k >= 0; --k)
        value = value * x + c[static_cast<std::size_t>(k)];
    return value;
}

SmallPolynomial SmallPolynomial::derivative() const
{
    SmallPolynomial d;
    d.degree = degree > 0 ? degree - 1 : 0;
    for (int k = 1; k <= degree; ++k)
        d.c[static_cast<std::size_t>(k - 1)] = k * c[static_cast<std::size_t>(k)];
    return d;
}

RootList rootsInUnitInterval(const SmallPolynomial &p, const RootList &criticalPoints)
{
    RootList roots;
    if (p.degree == 0)
        return roots;
    const SmallPolynomial dp = p.derivative();
    double lo = 0.0;
    double fLo = p.at(lo);
    for (int k = 0; k <= criticalPoints.count; ++k) {
        const double hi = k < criticalPoints.count ? criticalPoints.x[static_cast<std::size_t>(k)] : 1.0;
        const double fHi = p.at(hi);
        if (roots.count < kMaxRootDegree) {
            if ((fLo < 0.0 && fHi > 0.0) || (fLo > 0.0 && fHi < 0.0))
                roots.x[static_cast<std::size_t>(roots.count++)] = bracketedRoot(p, dp, lo, hi, fLo);
            else if (fHi == 0.0 && hi < 1.0 && fLo != 0.0)
                roots.x[static_cast<std::size_t>(roots.count++)] = hi;
        }
        lo = hi;
        fLo = fHi;
    }
    return roots;
}

} // namespace spoonbot
