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
    //! The family before the cruise, in two smooth pieces: 0 grows a1 [deg/s^2], 1 grows the
    //! hold at aMax [s]. A piece whose parameter range is empty (begin == end) is absent.
    static constexpr int kPieces = 2;
    double pieceBegin(int piece) const { return m_pieceBegin[piece]; }
    double pieceEnd(int piece) const { return m_pieceEnd[piece]; }
    Point pointOf(int piece, double parameter) const;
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
    };
    struct Phases
    {
        double t[7];
        double jerk[7]; //!< mirrored frame
    };

    Phases phases(const Shape &s) const;
    Shape shapeOf(int piece, double parameter) const;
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
    double m_pieceBegin[kPieces]{};
    double m_pieceEnd[kPieces]{};
};

} // namespace spoonbot
