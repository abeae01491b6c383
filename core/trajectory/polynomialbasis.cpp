#include "trajectory/polynomialbasis.h"

#include "trajectory/peaksearch.h"

#include <Eigen/LU>

#include <cmath>

namespace spoonbot {

namespace {

using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

//! d^m/dtau^m of u^k at u = +-1 with u = 2 tau - 1: 2^m k! / (k - m)! (+-1)^(k - m)
long double derivativeAtEnd(int k, int m, bool atStart)
{
    long double value = 1.0L;
    for (int i = 0; i < m; ++i)
        value *= 2.0L * static_cast<long double>(k - i);
    return atStart && (k - m) % 2 != 0 ? -value : value;
}

LongMatrix boundaryMatrix(int order)
{
    const int n = order + 1;
    const int startCount = startConditionCount(order);
    LongMatrix a = LongMatrix::Zero(n, n);
    for (int m = 0; m < startCount; ++m) {
        for (int k = m; k < n; ++k)
            a(m, k) = derivativeAtEnd(k, m, true);
    }
    for (int m = 0; m < endConditionCount(order); ++m) {
        for (int k = m; k < n; ++k)
            a(startCount + m, k) = derivativeAtEnd(k, m, false);
    }
    return a;
}

//! Peak factors (tau-derivatives) from the u^k coefficients of the unit rest-to-rest move.
RestPeakFactors restPeaksOf(const Eigen::VectorXd &c, int order)
{
    constexpr int kIntervals = 1024;
    const auto value = [&](double u) {
        return evaluatePolynomial<double>([&](int k) { return c[k]; }, order, u, 0.0);
    };
    RestPeakFactors f; // d/dtau = 2 d/du
    f.velocity = 2.0 * findMaximum([&](double u) { return std::abs(value(u).d1); }, -1.0, 1.0, kIntervals).value;
    f.acceleration = 4.0 * findMaximum([&](double u) { return std::abs(value(u).d2); }, -1.0, 1.0, kIntervals).value;
    f.jerk = 8.0 * findMaximum([&](double u) { return std::abs(value(u).d3); }, -1.0, 1.0, kIntervals).value;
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
        // Long double LU: the order-15 matrix has integer entries up to 2^7 15!/8!, and the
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
