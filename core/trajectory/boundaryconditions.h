#pragma once
// The state of every joint just before the segment starts and just after it ends, beyond
// position. All zero (the default) is rest-to-rest, which reproduces the paper.

#include "common/types.h"

namespace spoonbot {

//! Highest boundary derivative the struct carries (snap); higher ones are zero.
inline constexpr int kMaxBoundaryDerivative = 4;

struct BoundaryConditions
{
    JointVector v0 = JointVector::Zero(); //!< [deg/s]   start velocity
    JointVector vf = JointVector::Zero(); //!< [deg/s]   end velocity
    JointVector a0 = JointVector::Zero(); //!< [deg/s^2] start acceleration
    JointVector af = JointVector::Zero(); //!< [deg/s^2] end acceleration
    JointVector j0 = JointVector::Zero(); //!< [deg/s^3] start jerk
    JointVector jf = JointVector::Zero(); //!< [deg/s^3] end jerk
    JointVector s0 = JointVector::Zero(); //!< [deg/s^4] start snap
    JointVector sf = JointVector::Zero(); //!< [deg/s^4] end snap

    //! Derivative `order` (1 = v ... 4 = snap) at the start; zero above snap [deg/s^order].
    JointVector start(int order) const { return pick(order, v0, a0, j0, s0); }
    //! Derivative `order` (1 = v ... 4 = snap) at the end; zero above snap [deg/s^order].
    JointVector end(int order) const { return pick(order, vf, af, jf, sf); }

    bool isRest() const
    {
        return v0.isZero(0.0) && vf.isZero(0.0) && a0.isZero(0.0) && af.isZero(0.0)
            && j0.isZero(0.0) && jf.isZero(0.0) && s0.isZero(0.0) && sf.isZero(0.0);
    }

private:
    static JointVector pick(int order, const JointVector &v, const JointVector &a,
                            const JointVector &j, const JointVector &s)
    {
        switch (order) {
        case 1: return v;
        case 2: return a;
        case 3: return j;
        case 4: return s;
        default: return JointVector::Zero();
        }
    }
};

} // namespace spoonbot
