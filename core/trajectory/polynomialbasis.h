#pragma once
// Polynomials in centred normalised time u = 2 t / T - 1 on [-1, 1]. The boundary matrix A
// then depends only on the order, so its inverse is computed once per order (thread-safe, at
// first use) and a plan is one small product: c = A^-1 b for all joints at once, no heap.
// Centring matters: in powers of t / T an order-15 polynomial has coefficients ~1e8 times
// its boundary values that cancel at the ends (1e-6 relative error in double); in powers of
// u they stay small and the ends are met to ~1e-12.

#include "common/types.h"
#include "trajectory/profilespec.h"

#include <Eigen/Core>

#include <array>

namespace spoonbot {

inline constexpr int kMaxCoefficients = kMaxPolynomialOrder + 1;

//! Row k = coefficient of u^k for every joint (rows = order + 1, fixed capacity).
using CoefficientMatrix = Eigen::Matrix<double, Eigen::Dynamic, kJointCount, Eigen::RowMajor,
                                        kMaxCoefficients, kJointCount>;
using BasisMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor,
                                  kMaxCoefficients, kMaxCoefficients>;

//! Peaks of |d^m s / d tau^m| (tau = t / T) of the rest-to-rest polynomial s (0 -> 1); a
//! joint moving Delta in T peaks at factor * |Delta| / T^m (velocity 1.875 for quintic, ...).
struct RestPeakFactors
{
    double velocity = 0.0;
    double acceleration = 0.0;
    double jerk = 0.0;
};

//! Value and first three derivatives of a polynomial (or shape) in its own variable.
template <typename Scalar>
struct PolynomialValue
{
    Scalar p, d1, d2, d3;
};

//! Horner with derivatives at x. `row(k)` returns the x^k coefficient (a double or a JointVector).
template <typename Scalar, typename Row>
PolynomialValue<Scalar> evaluatePolynomial(const Row &row, int order, double x, const Scalar &zero)
{
    PolynomialValue<Scalar> r{zero, zero, zero, zero};
    for (int k = order; k >= 0; --k) {
        r.d3 = r.d3 * x + r.d2;
        r.d2 = r.d2 * x + r.d1;
        r.d1 = r.d1 * x + r.p;
        r.p = r.p * x + row(k);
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
    //! d^m/dtau^m at u = -1 (m = 0..startConditionCount-1), then the end conditions at u = 1.
    const BasisMatrix &inverse(int order) const { return m_inverse[static_cast<std::size_t>(order)]; }
    const RestPeakFactors &restPeaks(int order) const { return m_restPeaks[static_cast<std::size_t>(order)]; }

private:
    PolynomialBasis();

    std::array<BasisMatrix, kMaxCoefficients> m_inverse{};
    std::array<RestPeakFactors, kMaxCoefficients> m_restPeaks{};
};

} // namespace spoonbot
