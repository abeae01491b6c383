#include "trajectory/polynomialbasis.h"

#include "trajectory/peaksearch.h"

#include <Eigen/LU>

#include <cmath>

namespace spoonbot {

namespace {

using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

//! d^m/dtau^m of tau^k at tau = 1: k! / (k - m)!
long double fallingFactorial(int k, int m)
{
    long double value = 1.0L;
    for (int i = 0; i < m; ++i)
        value *= static_cast<long double>(k - i);
    return value;
}

LongMatrix boundaryMatrix(int order)
{
    const int n = order + 1;
    const int startCount = startConditionCount(order);
    LongMatrix a = LongMatrix::Zero(n, n);
    for (int m = 0; m < startCount; ++m)
        a(m, m) = fallingFactorial(m, m);
    for (int m = 0; m < endConditionCount(order); ++m) {
        for (int k = m; k < n; ++k)
            a(startCount + m, k) = fallingFactorial(k, m);
    }
    return a;
}

//! Peak factors from the tau^k coefficients of the unit rest-to-rest move.
RestPeakFactors restPeaksOf(const Eigen::VectorXd &c, int order)
{
    constexpr int kIntervals = 1024;
    const auto value = [&](double tau) {
        return evaluatePolynomial<double>([&](int k) { return c[k]; }, order, tau, 0.0);
    };
    RestPeakFactors f;
    f.velocity = findMaximum([&](double tau) { return std::abs(value(tau).d1); }, 0.0, 1.0, kIntervals).value;
    f.acceleration = findMaximum([&](double tau) { return std::abs(value(tau).d2); }, 0.0, 1.0, kIntervals).value;
    f.jerk = findMaximum([&](double tau) { return std::abs(value(tau).d3); }, 0.0, 1.0, kIntervals).value;
    return f;
}

} // namespace

const PolynomialBasis &PolynomialBasis::instance()
{
    static const PolynomialBasis basis;
    return basis;
}

PolynomialBasis::PolynomialBasis()
{
    for (int order = 1; order <= kMaxPolynomialOrder; ++order) {
        // Long double LU: the order-15 matrix has integer entries up to 15!/8!, and the
        // inverse is computed once, so spend the precision here.
        const LongMatrix inverse = boundaryMatrix(order).fullPivLu().inverse();
        m_inverse[static_cast<std::size_t>(order)] = inverse.cast<double>();

        // Unit move: position 1 at the end (row startCount), all rates zero.
        const Eigen::VectorXd unit = m_inverse[static_cast<std::size_t>(order)]
                                         .col(startConditionCount(order));
        m_restPeaks[static_cast<std::size_t>(order)] = restPeaksOf(unit, order);
    }
}

} // namespace spoonbot
