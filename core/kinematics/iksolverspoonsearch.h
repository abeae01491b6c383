#pragma once
// Inverse kinematics for spoon tip (x, y, z) + pitch on the T-R-R-R-R arm.
//
// Joint 1 turns the arm's vertical plane toward the target (atan2, every wrap and the
// reach-over-the-back choice that fits joint 1's limits). In that plane joints 2-5 meet three
// constraints (x, z, pitch) with four joints: one redundant degree of freedom, parameterised by
// lambda, the absolute angle of joint 4's link; for fixed lambda the rest is closed form.
//
// Criterion: among all solutions within the joint limits (hard constraints), minimise
//   cost(q) = sum_i ((q_i - seed_i) / range_i)^2
// where range_i = max_i - min_i. Without a seed, seed_i is the middle of joint i's range,
// which keeps the answer away from the limits. The 1-D search samples lambda every
// kLambdaStepDeg (at least two segments per interval) over the joint-5 window intersected with
// the two-link reach, then refines each local minimum (root of d cost / d lambda), each limit
// boundary the cost falls toward, and the limit on both sides of a minimum that lies beyond
// one. Minima closer together than one sample step can be missed; the pose itself is always
// exact.
//
// The seed's own lambda is tried first; then the segments are searched outward from the one
// whose cost lower bound is least, and a segment whose bound (joints 2-4 sum to lambda, joint 5
// is exact) cannot beat the best answer so far is skipped: pruning never changes the answer.
// Where the limit margin of infeasible samples peaks between two samples, a golden-section
// search looks for a feasible island narrower than one step.
// Every answer is checked by forward kinematics (residual in diagnostics()).

#include "common/error.h"
#include "common/types.h"
#include "kinematics/fksolverdh.h"
#include "kinematics/planarchain.h"
#include "kinematics/spoontarget.h"
#include "robot/robotmodel.h"

#include <optional>

namespace spoonbot {

class IkSolverSpoonSearch
{
public:
    //! [deg] coarse sampling step of the redundancy angle.
    static constexpr double kLambdaStepDeg = 7.5;
    //! [count] most segments of one lambda interval (a full turn needs 48).
    static constexpr int kMaxSegments = 64;
    //! [mm] and [deg]: an answer whose FK misses the target by more is refused (Singular).
    static constexpr double kResidualToleranceMm = 1e-6;
    static constexpr double kResidualToleranceDeg = 1e-6;

    explicit IkSolverSpoonSearch(const RobotModel &model);

    //! InvalidArgument if the model is not a T-R-R-R-R arm this solver handles (the reason names
    //! the DH or tool field); every cartToJnt() then returns it.
    const VoidResult &modelStatus() const { return m_modelStatus; }

    //! Joint angles [deg] that put the spoon at target. Errors: InvalidArgument (NaN input),
    //! OutOfReach, JointLimit (reachable only outside limits; names the joint), Singular.
    Result<JointVector> cartToJnt(const SpoonTarget &target, const std::optional<JointVector> &seedDeg = std::nullopt);

    const IkDiagnostics &diagnostics() const { return m_diagnostics; }

private:
    struct Best
    {
        double cost = 0.0;
        double q1Rad = 0.0;
        PlanarSample sample;
        bool found = false;
    };

    //! One (joint-1 choice, elbow) branch being searched.
    struct Step
    {
        const PlanarGoal &goal;
        int elbow = 1;
        double q1Rad = 0.0;
        double baseCost = 0.0;
    };

    //! Lower bound of the planar cost over a lambda range (no joint-1 part).
    struct CostBound
    {
        double seedLambdaRad = 0.0; //!< [rad] lambda of the seed's joints 2-4
        double sumWeight = 0.0;     //!< [1/rad^2] 1 / sum of 1/weight over joints 2-4
        double lambda5Rad = 0.0;    //!< [rad] lambda that puts joint 5 at its seed
        double weight5 = 0.0;       //!< [1/rad^2]
        double over(double lo, double hi) const;
    };

    //! The lambda samples of one interval: lambda(0) = lo ... lambda(segments) = hi.
    struct Grid
    {
        const PlanarGoal &goal;
        double q1Rad = 0.0;
        double baseCost = 0.0;
        double lo = 0.0, hi = 0.0; //!< [rad]
        int segments = 1;
        double lambda(int i) const { return i == segments ? hi : lo + (hi - lo) * i / segments; }
    };

    VoidResult checkModel(const RobotModel &model) const;
    PlanarGoal planarGoal(double sigma, double radialMm, const SpoonTarget &target, double pitchRad) const;
    double wristExcessMm(const PlanarGoal &goal) const;
    void searchPlane(const PlanarGoal &goal, double q1Rad, double baseCost, Best &best);
    void consider(const PlanarSample &s, double q1Rad, double baseCost, Best &best) const;
    CostBound costBound(const PlanarGoal &goal) const;
    const std::array<PlanarSample, 2> &gridSample(const Grid &grid, int i, Best &best);
    void searchSegment(const Grid &grid, int k, Best &best);
    PlanarSample evaluate(const Step &at, double lambdaRad);
    PlanarSample boundary(const Step &at, const PlanarSample &in, const PlanarSample &out);
    PlanarSample stationary(const Step &at, const PlanarSample &a, const PlanarSample &b);
    void refineBetween(const Step &at, const PlanarSample &p, const PlanarSample &c, Best &best);
    void searchIsland(const Step &at, const PlanarSample &a, const PlanarSample &b, Best &best);
    Error jointLimitError(const SpoonTarget &target) const;

    FkSolverDh m_fk;
    VoidResult m_modelStatus = Done{};
    PlanarChain m_chain;
    double m_q1MinRad = 0.0, m_q1MaxRad = 0.0, m_q1OffsetRad = 0.0, m_q1Weight = 0.0;
    double m_a1Mm = 0.0, m_d1Mm = 0.0;
    double m_planeSign = -1.0;   //!< sin(alpha1): frame-1 y is base z times this
    double m_toolXMm = 0.0, m_toolYMm = 0.0, m_toolAngleRad = 0.0; //!< spoon in frame 5
    double m_reachMaxMm = 0.0, m_reachMinMm = 0.0; //!< [mm] joints 2-4 chain reach
    std::array<double, kJointCount> m_midRad{};

    IkDiagnostics m_diagnostics;
    PlanarSample m_leastInfeasible; //!< for the JointLimit message
    //! Both elbows at each grid point of the interval being searched, evaluated on first use.
    std::array<std::array<PlanarSample, 2>, kMaxSegments + 1> m_grid{};
    std::array<bool, kMaxSegments + 1> m_gridDone{};
};

} // namespace spoonbot
