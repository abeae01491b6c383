#include "kinematics/planarchain.h"

#include "common/types.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spoonbot {

namespace {

constexpr double kTwoPi = 2.0 * kPi;

//! What both elbow branches share at one lambda.
struct TwoLinkTarget
{
    double lambdaRad = 0.0;
    double cosL = 1.0, sinL = 0.0;
    double x = 0.0, y = 0.0;     //!< [mm] frame-3 origin (end of link a3), the two-link target
    double along = 0.0;           //!< [mm] elbow distance along the target direction
    double across = 0.0;          //!< [mm] elbow distance across it (>= 0)
    double distMm = 0.0;          //!< [mm] |target|
};

TwoLinkTarget twoLinkTarget(const PlanarChain &c, const PlanarGoal &g, double lambdaRad)
{
    TwoLinkTarget t;
    t.lambdaRad = lambdaRad;
    t.cosL = std::cos(lambdaRad);
    t.sinL = std::sin(lambdaRad);
    t.x = g.wristXMm - c.linkMm[2] * t.cosL;
    t.y = g.wristYMm - c.linkMm[2] * t.sinL;
    t.distMm = std::hypot(t.x, t.y);
    const double a2 = c.linkMm[0], a3 = c.linkMm[1];
    t.along = (t.distMm * t.distMm + a2 * a2 - a3 * a3) / (2.0 * t.distMm);
    t.across = std::sqrt(std::max(0.0, a2 * a2 - t.along * t.along));
    return t;
}

//! Margin of q in [lo, lo + 2pi) to [lo, hi]; `rising` tells whether it grows with q.
double limitMargin(double q, double lo, double hi, bool &rising)
{
    // Outside the limits the margin is minus the distance to the nearer one.
    if (q <= hi) {
        rising = q - lo < hi - q;
        return rising ? q - lo : hi - q;
    }
    rising = lo + kTwoPi - q < q - hi;
    return rising ? q - lo - kTwoPi : hi - q;
}

//! wrapFrom() for x within a few turns of lo, as the raw chain angles are: no fmod.
double wrapNear(double x, double lo)
{
    double r = x - lo;
    if (!(std::abs(r) < 4.0 * kTwoPi))
        return wrapFrom(x, lo);
    while (r < 0.0)
        r += kTwoPi;
    while (r >= kTwoPi)
        r -= kTwoPi;
    return lo + r;
}

PlanarSample finish(const PlanarChain &c, const PlanarGoal &g, const TwoLinkTarget &t, int elbow)
{
    PlanarSample s;
    s.lambdaRad = t.lambdaRad;
    if (t.distMm <= 0.0) {
        s.marginRad = -std::numeric_limits<double>::infinity();
        return s;
    }
    const double ux = t.x / t.distMm, uy = t.y / t.distMm;
    const double h = elbow * t.across;
    const double ex = t.along * ux - h * uy; // elbow point: a2 * (cos phi2, sin phi2)
    const double ey = t.along * uy + h * ux;
    const double phi2 = std::atan2(ey, ex);
    const double phi3 = std::atan2(t.y - ey, t.x - ex);

    const double raw[4] = {phi2 - c.offsetRad[0], phi3 - phi2 - c.offsetRad[1],
                           t.lambdaRad - phi3 - c.offsetRad[2], g.phi5Rad - t.lambdaRad - c.offsetRad[3]};
    s.marginRad = std::numeric_limits<double>::infinity();
    bool rising = true;
    for (int k = 0; k < 3; ++k) {
        s.qRad[k] = wrapNear(raw[k], c.minRad[k]);
        bool up = true;
        const double m = limitMargin(s.qRad[k], c.minRad[k], c.maxRad[k], up);
        if (m < s.marginRad) {
            s.marginRad = m;
            s.limitingJoint = k;
            rising = up;
        }
    }
    s.qRad[3] = std::clamp(raw[3], c.minRad[3], c.maxRad[3]);

    // d(phi2, phi3)/d lambda from dP3 = A dphi2 + B dphi3 (A, B: link vectors turned by 90 deg).
    const double ax = -ey, ay = ex;
    const double bx = -(t.y - ey), by = t.x - ex;
    const double dpx = c.linkMm[2] * t.sinL, dpy = -c.linkMm[2] * t.cosL;
    const double det = ax * by - ay * bx;
    const double dPhi2 = (dpx * by - dpy * bx) / det;
    const double dPhi3 = (ax * dpy - ay * dpx) / det;
    const double dq[4] = {dPhi2, dPhi3 - dPhi2, 1.0 - dPhi3, -1.0};
    s.dMargin = rising ? dq[s.limitingJoint] : -dq[s.limitingJoint];
    for (int k = 0; k < 4; ++k) {
        const double e = s.qRad[k] - g.seedRad[k];
        s.cost += c.weight[k] * e * e;
        s.dCost += 2.0 * c.weight[k] * e * dq[k];
    }
    if (!std::isfinite(s.dCost) || t.across <= 0.0)
        s.dCost = std::numeric_limits<double>::quiet_NaN();
    return s;
}

} // namespace

double wrapFrom(double x, double lo)
{
    double r = std::fmod(x - lo, kTwoPi);
    if (r < 0.0)
        r += kTwoPi;
    // -1e-17 + 2pi rounds to 2pi: that is lo itself, not the far end of the turn.
    return r >= kTwoPi ? lo : lo + r;
}

std::array<PlanarSample, 2> evaluatePlanar(const PlanarChain &chain, const PlanarGoal &goal, double lambdaRad)
{
    const TwoLinkTarget t = twoLinkTarget(chain, goal, lambdaRad);
    return {finish(chain, goal, t, 1), finish(chain, goal, t, -1)};
}

PlanarSample evaluatePlanar(const PlanarChain &chain, const PlanarGoal &goal, double lambdaRad, int elbow)
{
    return finish(chain, goal, twoLinkTarget(chain, goal, lambdaRad), elbow);
}

} // namespace spoonbot
