#pragma once
// Polynomials in normalised time tau = t / T on [0, 1]. The boundary matrix A then depends
// only on the order, so its inverse is computed once per order (thread-safe, at first use)
// and a plan is one small product: c = A^-1 b for all joints at once, no heap.

#include "common/types.h"
#include "trajectory/profilespec.h"

#include <Eigen/Core>

#include <array>

namespace spoonbot {

inline constexpr int kMaxCoefficients = kMaxPolynomialOrder + 1;

//! Row k = coefficient of tau^k for every joint (rows = order + 1, fixed capacity).
using CoefficientMatrix = Eigen::Matrix<double, Eigen::Dynamic, kJointCount, Eigen::RowMajor,
                                        kMaxCoefficients, kJointCount>;
using BasisMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor,
                                  kMaxCoefficients, kMaxCoefficients>;

//! Peaks of |d^m s / d tau^m| of the rest-to-rest polynomial s (0 -> 1); a joint moving
//! Delta in T peaks at factor * |Delta| / T^m (velocity 1.875 for quintic, ...).
struct RestPeakFactors
{
    double velocity = 0.0;
    double acceleration = 0.0;
    double jerk = 0.0;
};

//! Value and first three tau-derivatives of a polynomial.
template <typename Scalar>
struct PolynomialValue
{
    Scalar p, d1, d2, d3;
};

//! Horner with derivatives. `row(k)` returns the tau^k coefficient (a double or a JointVector).
template <typename Scalar, typename Row>
PolynomialValue<Scalar> evaluatePolynomial(const Row &row, int order, double tau, const Scalar &zero)
{
    PolynomialValue<Scalar> r{zero, zero, zero, zero};
    for (int k = order; k >= 0; --k) {
        r.d3 = r.d3 * tau + r.d2;
        r.d2 = r.d2 * tau + r.d1;
        r.d1 = r.d1 * tau + r.p;
        r.p = r.p * tau + row(k);
    }
    r.d2 *= 2.0;
    r.d3 *= 6.0;
    return r;
}

class PolynomialBasis
{
public:
    //! The process-wide basis, built on first use (C++11 static initialisation is thread-safe).
    static const PolynomialBasis &instance();

    //! A^-1 for `order` (1..kMaxPolynomialOrder): rows of A are the start conditions
    //! 0..startConditionCount-1 at tau = 0, then the end conditions at tau = 1.
    const BasisMatrix &inverse(int order) const { return m_inverse[static_cast<std::size_t>(order)]; }
    const RestPeakFactors &restPeaks(int order) const { return m_restPeaks[static_cast<std::size_t>(order)]; }

private:
    PolynomialBasis();

    std::array<BasisMatrix, kMaxCoefficients> m_inverse{};
    std::array<RestPeakFactors, kMaxCoefficients> m_restPeaks{};
};

} // namespace spoonbot
