#include "cycle/minimumjerkspline.h"

#include <Eigen/LU>

#include <string>

namespace spoonbot {

namespace {

//! Jerk or snap at one end of a quintic Hermite piece as a linear form in its data:
//! value = delta * q1-q0 + v0 * v0 + a0 * a0 + v1 * v1 + a1 * a1.
struct EndForm
{
    double delta, v0, a0, v1, a1;
};

//! The four forms of a piece of duration h (derived from the Hermite coefficients).
struct PieceForms
{
    EndForm jerkStart, jerkEnd, snapStart, snapEnd;
};

PieceForms formsFor(double h)
{
    const double h2 = h * h;
    const double h3 = h2 * h;
    const double h4 = h3 * h;
    PieceForms f{};
    f.jerkStart = {60.0 / h3, -36.0 / h2, -9.0 / h, -24.0 / h2, 3.0 / h};
    f.jerkEnd = {60.0 / h3, -24.0 / h2, -3.0 / h, -36.0 / h2, 9.0 / h};
    f.snapStart = {-360.0 / h4, 192.0 / h3, 36.0 / h2, 168.0 / h3, -24.0 / h2};
    f.snapEnd = {360.0 / h4, -168.0 / h3, -24.0 / h2, -192.0 / h3, 36.0 / h2};
    return f;
}

} // namespace

Result<std::vector<QuinticPiece>> minimumJerkSpline(const std::vector<JointVector> &waypointsDeg,
                                                   const std::vector<double> &durationsS)
{
    const int n = static_cast<int>(durationsS.size());
    if (waypointsDeg.size() < 2 || waypointsDeg.size() != durationsS.size() + 1) {
        return Error{ErrorCode::InvalidArgument,
                     "a spline through " + std::to_string(waypointsDeg.size()) + " waypoints needs "
                         + std::to_string(waypointsDeg.size() > 0 ? waypointsDeg.size() - 1 : 0)
                         + " segment durations, got " + std::to_string(durationsS.size())};
    }
    for (int k = 0; k < n; ++k) {
        if (!(durationsS[static_cast<std::size_t>(k)] > 0.0)) {
            return Error{ErrorCode::InvalidArgument,
                         "duration of segment " + std::to_string(k + 1) + " must be > 0 s"};
        }
    }

    // Unknowns: v and a of interior knot m (1..n-1) at 2(m-1) and 2(m-1)+1.
    const int unknowns = 2 * (n - 1);
    std::vector<JointState> knots(static_cast<std::size_t>(n + 1));
    for (int m = 0; m <= n; ++m)
        knots[static_cast<std::size_t>(m)].q = waypointsDeg[static_cast<std::size_t>(m)];

    if (unknowns > 0) {
        Eigen::MatrixXd system = Eigen::MatrixXd::Zero(unknowns, unknowns);
        Eigen::Matrix<double, Eigen::Dynamic, kJointCount> rhs(unknowns, kJointCount);
        rhs.setZero();
        // Adds `sign * form` of the piece from knot k to k+1 to equation `row`.
        const auto add = [&](int row, int k, const EndForm &form, double sign) {
            const JointVector delta = waypointsDeg[static_cast<std::size_t>(k + 1)]
                - waypointsDeg[static_cast<std::size_t>(k)];
            rhs.row(row) -= sign * form.delta * delta.transpose();
            if (k >= 1) {
                system(row, 2 * (k - 1)) += sign * form.v0;
                system(row, 2 * (k - 1) + 1) += sign * form.a0;
            }
            if (k + 1 <= n - 1) {
                system(row, 2 * k) += sign * form.v1;
                system(row, 2 * k + 1) += sign * form.a1;
            }
        };
        for (int m = 1; m <= n - 1; ++m) {
            const PieceForms before = formsFor(durationsS[static_cast<std::size_t>(m - 1)]);
            const PieceForms after = formsFor(durationsS[static_cast<std::size_t>(m)]);
            const int jerkRow = 2 * (m - 1);
            const int snapRow = jerkRow + 1;
            add(jerkRow, m - 1, before.jerkEnd, 1.0);
            add(jerkRow, m, after.jerkStart, -1.0);
            add(snapRow, m - 1, before.snapEnd, 1.0);
            add(snapRow, m, after.snapStart, -1.0);
        }
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu(system);
        const Eigen::Matrix<double, Eigen::Dynamic, kJointCount> x = lu.solve(rhs);
        for (int m = 1; m <= n - 1; ++m) {
            knots[static_cast<std::size_t>(m)].v = x.row(2 * (m - 1)).transpose();
            knots[static_cast<std::size_t>(m)].a = x.row(2 * (m - 1) + 1).transpose();
        }
    }

    std::vector<QuinticPiece> pieces;
    pieces.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        pieces.emplace_back(knots[static_cast<std::size_t>(k)], knots[static_cast<std::size_t>(k + 1)],
                            durationsS[static_cast<std::size_t>(k)]);
    }
    return pieces;
}

} // namespace spoonbot
