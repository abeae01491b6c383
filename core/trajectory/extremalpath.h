#pragma once
// The farthest a joint can travel in a given time T from (v0, a0) to (vf, a = 0) under its
// velocity, acceleration and jerk limits (and, mirrored, the least far).
//
// Reachable end positions for one T form an interval (the limits are convex, the motion is
// linear in the jerk), so a move of distance d can end at T exactly when
// minDistance(T) <= d <= maxDistance(T). The farthest motion is the UDDU profile
//   +j up to a1 | hold a1 | -j through a = 0 at the peak velocity vp | cruise at vp |
//   -j down to a5 | hold a5 | +j up to 0,
// a one-parameter family ordered by T: a1 grows from its least value to aMax, then the hold
// at aMax grows until vp reaches vMax, then the cruise grows. For a1 < 0 (a braking start)
// the profile never crosses a = 0 and has no cruise. Along the family T rises strictly, so
// each T has one profile, solved in closed form per piece.

#include "trajectory/jerkprofile.h"

namespace spoonbot {

//! One joint's symmetric limits (all > 0).
struct JerkLimits
{
    double maxVelocityDegS = 0.0; //!< [deg/s]
    double maxAccelDegS2 = 0.0;   //!< [deg/s^2]
    double maxJerkDegS3 = 0.0;    //!< [deg/s^3]
};

class ExtremalPath
{
public:
    //! direction +1: farthest travel; -1: least (the mirror image). The start must be
    //! within the limits and able to stop short of the velocity limit (see validation).
    ExtremalPath(const JerkLimits &limits, double v0DegS, double a0DegS2, double vfDegS, int direction);

    //! Shortest T at which the goal velocity can be reached at all [s].
    double minDurationS() const { return m_tStartS; }

    //! One member of the family: its duration and its signed travel.
    struct Point
    {
        double durationS = 0.0; //!< [s]
        double distanceDeg = 0.0; //!< [deg]
    };
    //! The family before the cruise, in smooth branches ordered by T (a1 grows, then the
    //! hold at aMax; split where the second peak reaches -aMax). Along branch b, with
    //! u in [0, 1], travel times polynomialScale is a polynomial of degree <= kBranchDegree
    //! in u, so its turning points can be found exactly.
    static constexpr int kMaxBranches = 5;
    static constexpr int kBranchDegree = 6;
    struct BranchPoint
    {
        Point point;
        double polynomialScale = 1.0;
    };
    int branchCount() const { return m_branchCount; }
    BranchPoint branchPoint(int branch, double u) const;
    //! Where the cruise at the velocity limit begins; beyond it the travel changes by
    //! cruiseVelocityDegS() per second of duration.
    Point cruiseStart() const { return m_cruiseStart; }
    double cruiseVelocityDegS() const { return m_direction * m_lim.maxVelocityDegS; }

    //! Signed travel of the family's profile of duration T >= minDurationS() [deg].
    double distanceDeg(double durationS) const;
    //! The profile of duration T, starting at position 0.
    JerkProfile profile(double durationS) const;

private:
    //! Free parameters of one member in the mirrored (direction = +1) frame.
    struct Shape
    {
        double a1 = 0.0;  //!< first acceleration peak [deg/s^2]
        double t2 = 0.0;  //!< hold at a1 [s]
        double cruiseS = 0.0; //!< cruise at the peak velocity [s]
        //! The peak velocity is the goal velocity itself (the family's first member when the
        //! goal is above the start's reach): no second peak, set exactly rather than from a
        //! difference of velocities whose rounding the square root would magnify.
        bool landsOnGoal = false;
    };
    struct Phases
    {
        double t[7];
        double jerk[7]; //!< mirrored frame
    };

    Phases phases(const Shape &s) const;
    Shape shapeOf(bool holdsAMax, double parameter) const;
    static double total(const Phases &p);
    Shape shapeAt(double durationS) const;
    Shape solvePieceA(double durationS) const;
    Shape solvePieceB(double durationS) const;
    //! Of two candidate shapes, the one whose duration is closer to T.
    Shape closer(const Shape &x, const Shape &y, double durationS) const;
    double distanceOf(const Phases &p) const; //!< mirrored frame

    JerkLimits m_lim;
    double m_v0, m_a0, m_vf; //!< mirrored start and goal [deg/s, deg/s^2]
    int m_direction;
    Shape m_startShape, m_endAShape, m_cruiseShape;
    bool m_hasA = true;
    double m_tStartS = 0.0, m_tEndAS = 0.0, m_tCruiseS = 0.0;
    Point m_cruiseStart;
    //! How a branch's u maps to its shape parameter (a1 for piece A, the hold t2 for B).
    enum class BranchMap {
        Linear,     //!< parameter itself, linear in u
        Hyperbolic, //!< z = a1 + |a5| linear in u (a5^2 - a1^2 is constant without a hold)
        SquareRoot, //!< w = |a5| linear in u (t2 is quadratic in it without a hold)
    };
    struct Branch
    {
        bool holdsAMax = false; //!< piece B (parameter t2) rather than piece A (parameter a1)
        BranchMap map = BranchMap::Linear;
        double from = 0.0, to = 0.0; //!< mapped variable at u = 0 and u = 1
        double begin = 0.0, end = 0.0; //!< exact parameter at u = 0 and u = 1
    };
    void addBranches(bool holdsAMax, double begin, double end);
    double parameterOf(const Branch &b, double u) const;
    double m_k = 0.0; //!< a5^2 - a1^2 on piece A without a hold [deg^2/s^4]
    double m_wOffset = 0.0; //!< a5^2 - J A t2 on piece B without a hold [deg^2/s^4]
    Branch m_branches[kMaxBranches]{};
    int m_branchCount = 0;
};

} // namespace spoonbot
