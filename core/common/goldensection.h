#pragma once
// Golden-section search for the maximum of a function that is unimodal on an interval
// (plateaus allowed): the one copy the trajectory peak search and the IK's bracket search share.

#include "common/peak.h"

#include <cmath>

namespace spoonbot {

//! At most `steps` shrinking steps of [a, b] by 0.618 each, stopping early once f >= stopAt;
//! `evaluations`, if given, is increased by the calls of f made.
template <typename F>
Peak goldenSectionMaximum(const F &f, double a, double b, int steps, double stopAt = INFINITY,
                              int *evaluations = nullptr)
{
    constexpr double kInvPhi = 0.6180339887498949;
    double x1 = b - kInvPhi * (b - a);
    double x2 = a + kInvPhi * (b - a);
    double f1 = f(x1);
    double f2 = f(x2);
    int calls = 2;
    for (int i = 0; i < steps && f1 < stopAt && f2 < stopAt; ++i, ++calls) {
        if (f1 < f2) {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + kInvPhi * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - kInvPhi * (b - a);
            f1 = f(x1);
        }
    }
    if (evaluations)
        *evaluations += calls;
    return f1 >= f2 ? Peak{f1, x1} : Peak{f2, x2};
}

} // namespace spoonbot
