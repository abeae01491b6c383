#include "cycle/feedingcycle.h"

#include "common/numberformat.h"
#include "cycle/planmetrics.h"

#include <array>
#include <cmath>

namespace spoonbot {

namespace {

//! Jerk limit of the approach and retreat lines per unit of their acceleration limit [1/s].
constexpr double kApproachJerkPerAccel = 10.0;
//! A way back shorter than this [mm] needs no line: the spoon is already clear.
constexpr double kMinBackLineMm = 0.5;
//! Samples per segment when measuring the tip speed and acceleration of a joint leg.
constexpr int kTipSamples = 24;
//! Share of g sin(max spill angle) a carrying leg may accelerate the tip with.
constexpr double kSpillMargin = 0.9;

//! The legs are timed for this share of the tip-speed cap, so the speed between the samples
//! of tipPeaks (its estimate is off by far less) never exceeds the cap.
constexpr double kTipSpeedMargin = 0.995;

struct TipPeaks
{
    double speedMmS = 0.0;
    double accelMmS2 = 0.0;
};

//! Exact tip velocity J(q) v [mm/s] of a joint state.
Eigen::Vector3d tipVelocityMmS(const JacobianSolverDh &jacobian, const JointState &s)
{
    SpoonJacobian J;
    jacobian.jntToJac(s.q, J);
    return J.topRows<3>() * (s.v * (kPi / 180.0));
}

//! Tip speed (exact at kTipSamples + 1 times per segment, the largest refined at the vertex
//! of the parabola through it and its neighbours) and tip acceleration (central differences
//! of those velocities) of a joint plan.
TipPeaks tipPeaks(const JointPlan &plan, const JacobianSolverDh &jacobian)
{
    TipPeaks peaks;
    for (const PlanSegment &segment : plan.segments()) {
        const double h = segment.durationS / kTipSamples;
        std::array<Eigen::Vector3d, kTipSamples + 1> v;
        std::array<double, kTipSamples + 1> speed{};
        int best = 0;
        for (int k = 0; k <= kTipSamples; ++k) {
            const auto u = static_cast<std::size_t>(k);
            v[u] = tipVelocityMmS(jacobian, motionAt(segment.motion, k * h));
            speed[u] = v[u].norm();
            if (speed[u] > speed[static_cast<std::size_t>(best)])
                best = k;
            if (k >= 2)
                peaks.accelMmS2 = std::max(peaks.accelMmS2, (v[u] - v[u - 2]).norm() / (2.0 * h));
        }
        peaks.speedMmS = std::max(peaks.speedMmS, speed[static_cast<std::size_t>(best)]);
        if (best > 0 && best < kTipSamples) {
            const auto u = static_cast<std::size_t>(best);
            const double curvature = speed[u - 1] - 2.0 * speed[u] + speed[u + 1];
            if (curvature < 0.0) {
                const double offset = 0.5 * (speed[u - 1] - speed[u + 1]) / curvature;
                const JointState s = motionAt(segment.motion, (best + offset) * h);
                peaks.speedMmS = std::max(peaks.speedMmS, tipVelocityMmS(jacobian, s).norm());
            }
        }
    }
    return peaks;
}

//! The leg run k >= 1 times slower. Quintic pieces are stretched exactly (the same path with
//! v / k, a / k^2, j / k^3, so the limits they kept still hold and need no new check); other
//! profiles are planned again with the longer times (and checked again by planVia).
Result<JointPlan> slowed(const JointPlan &leg, ViaInput in, double k)
{
    JointPlan out;
    for (const PlanSegment &segment : leg.segments()) {
        const auto *quintic = std::get_if<QuinticPiece>(&segment.motion);
        if (!quintic) {
            in.durationsS.clear();
            for (const PlanSegment &s : leg.segments())
                in.durationsS.push_back(s.durationS * k);
            return planVia(in);
        }
        out.append(segment.phase, quintic->stretched(k), segment.carrying);
    }
    return out;
}

//! Tip limits of the approach and retreat lines (and of the way back after a stop).
PathLimits approachLimits(const CycleParameters &p)
{
    return PathLimits{p.approachSpeedMmS, p.approachAccelMmS2, p.approachAccelMmS2 * kApproachJerkPerAccel};
}

Error prefixed(const char *what, const Error &e)
{
    return Error{e.code, std::string(what) + ": " + e.message, e.joint};
}

VoidResult validate(const FeedingPoses &poses, const CycleParameters &p)
{
    const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
    if (poses.bowls.empty())
        return Error{ErrorCode::InvalidArgument, "bowls: none given; at least one is needed"};
    if (p.bowl < 0 || p.bowl >= static_cast<int>(poses.bowls.size())) {
        return Error{ErrorCode::InvalidArgument, "bowl " + std::to_string(p.bowl + 1) + " does not exist; there are "
                                                     + std::to_string(poses.bowls.size())};
    }
    const BowlPose &bowl = poses.bowls[static_cast<std::size_t>(p.bowl)];
    if (!(std::isfinite(bowl.dipDepthMm) && bowl.dipDepthMm >= 0.0))
        return Error{ErrorCode::InvalidArgument, "dip_depth_mm is " + formatNumber(bowl.dipDepthMm, 6) + " mm; must be >= 0"};
    if (!(std::isfinite(bowl.scoopLengthMm) && bowl.scoopLengthMm >= 0.0)) {
        return Error{ErrorCode::InvalidArgument,
                     "scoop_length_mm is " + formatNumber(bowl.scoopLengthMm, 6) + " mm; must be >= 0"};
    }
    if (!positive(p.approachDistanceMm)) {
        return Error{ErrorCode::InvalidArgument,
                     "approach distance is " + formatNumber(p.approachDistanceMm, 6) + " mm; must be > 0"};
    }
    if (!positive(p.approachSpeedMmS))
        return Error{ErrorCode::InvalidArgument, "approach speed is " + formatNumber(p.approachSpeedMmS, 6) + " mm/s; must be > 0"};
    if (!positive(p.approachAccelMmS2)) {
        return Error{ErrorCode::InvalidArgument,
                     "approach acceleration is " + formatNumber(p.approachAccelMmS2, 6) + " mm/s^2; must be > 0"};
    }
    if (!(std::isfinite(p.dwellS) && p.dwellS >= 0.0))
        return Error{ErrorCode::InvalidArgument, "dwell is " + formatNumber(p.dwellS, 6) + " s; must be >= 0"};
    if (!(positive(p.maxSpillAngleDeg) && p.maxSpillAngleDeg < 90.0)) {
        return Error{ErrorCode::InvalidArgument,
                     "max spill angle is " + formatNumber(p.maxSpillAngleDeg, 6) + " deg; must be in (0, 90)"};
    }
    if (!positive(p.maxTiltDeg))
        return Error{ErrorCode::InvalidArgument, "max tilt is " + formatNumber(p.maxTiltDeg, 6) + " deg; must be > 0"};
    if (!stopsAtRest(p.profile)) {
        return Error{ErrorCode::Infeasible, "profile " + toString(p.profile)
                                                + " does not start and end at rest; a feeding cycle needs one that does"};
    }
    return Done{};
}

//! Unit horizontal direction of the spoon handle (its heading).
Eigen::Vector3d heading(const SpoonPose &pose)
{
    Eigen::Vector3d forward = pose.T_base_tool.linear().col(0);
    forward.z() = 0.0;
    return forward.normalized();
}

} // namespace

bool isCarryingPhase(const std::string &phase)
{
    const std::optional<CyclePhase> p = cyclePhaseFromName(phase);
    return p == CyclePhase::Lift || p == CyclePhase::Transit || p == CyclePhase::Approach || p == CyclePhase::Dwell;
}

StopPlace stopPlaceOf(const std::string &phase)
{
    const std::optional<CyclePhase> p = cyclePhaseFromName(phase);
    if (p == CyclePhase::Dip || p == CyclePhase::Scoop || p == CyclePhase::Lift)
        return StopPlace::InBowl;
    if (p == CyclePhase::Approach || p == CyclePhase::Dwell || p == CyclePhase::Retreat)
        return StopPlace::OnApproach;
    return StopPlace::Free;
}

FeedingCyclePlanner::FeedingCyclePlanner(const RobotModel &model)
    : m_model(model)
    , m_lines(model)
    , m_ik(model)
    , m_jacobian(model)
{
}

Result<JointVector> FeedingCyclePlanner::resolve(const TaughtPose &pose, const char *name, const JointVector &seedDeg)
{
    if (pose.jointsDeg)
        return *pose.jointsDeg;
    Result<JointVector> q = m_ik.cartToJnt(pose.tip, seedDeg);
    if (!q)
        return prefixed(name, q.error());
    return q;
}

Result<JointVector> FeedingCyclePlanner::level(const JointVector &taughtDeg, const char *name)
{
    const SpoonPose pose = m_lines.ik().fk().jntToSpoon(taughtDeg);
    const double levelPitchDeg = std::abs(pose.pitchDeg) > 90.0 ? 180.0 : 0.0;
    Result<JointVector> q = m_lines.ik().cartToJnt(SpoonTarget{pose.tipMm, levelPitchDeg}, taughtDeg);
    if (!q)
        return Error{q.error().code, std::string(name) + " with the spoon level: " + q.error().message, q.error().joint};
    return q;
}

VoidResult FeedingCyclePlanner::line(JointPlan &plan, CyclePhase phase, const JointVector &startDeg,
                                 const Eigen::Vector3d &goalMm, const ProfileSpec &profile, const PathLimits &limits,
                                 JointVector &endDeg)
{
    CartesianLineInput in;
    in.startDeg = startDeg;
    in.goalMm = goalMm;
    in.profile = profile;
    in.limits = limits;
    in.name = phaseName(phase);
    Result<CartesianPiece> piece = m_lines.planLine(in);
    if (!piece)
        return piece.error();
    endDeg = piece->nodesDeg().back();
    plan.append(in.name, std::move(piece).value(), isCarryingPhase(in.name));
    return Done{};
}

VoidResult FeedingCyclePlanner::joints(JointPlan &plan, CyclePhase phase, const JointVector &fromDeg,
                                   const JointVector &toDeg, const CycleParameters &parameters)
{
    ViaInput in;
    in.waypointsDeg = {fromDeg, toDeg};
    in.mode = parameters.mode;
    in.profile = parameters.profile;
    in.limits = m_scaledLimits;
    in.phase = phaseName(phase);
    in.carrying = isCarryingPhase(in.phase);
    Result<JointPlan> leg = planVia(in);
    if (!leg)
        return prefixed(phaseName(phase), leg.error());
    // A uniform time stretch k divides tip speed by k and tip acceleration by k^2.
    const TipPeaks tip = tipPeaks(*leg, m_jacobian);
    const double allowedAccelMmS2 =
        kSpillMargin * kGravityMS2 * 1000.0 * std::sin(degToRad(parameters.maxSpillAngleDeg));
    const double allowedSpeedMmS = kTipSpeedMargin * speedSettings(parameters.preset).legTipSpeedMmS;
    double stretch = std::max(1.0, tip.speedMmS / allowedSpeedMmS);
    if (in.carrying)
        stretch = std::max(stretch, std::sqrt(tip.accelMmS2 / allowedAccelMmS2));
    if (stretch > 1.0) {
        leg = slowed(*leg, in, stretch);
        if (!leg)
            return prefixed(phaseName(phase), leg.error());
    }
    plan.append(*leg);
    return Done{};
}

VoidResult FeedingCyclePlanner::prepare(const FeedingPoses &poses, const CycleParameters &p)
{
    if (VoidResult valid = validate(poses, p); !valid)
        return valid;
    const SpeedSettings speed = speedSettings(p.preset);
    m_scaledLimits = m_model.limits;
    for (JointLimits &l : m_scaledLimits) {
        l.maxVelocityDegS *= speed.jointLimitFraction;
        l.maxAccelDegS2 *= speed.jointLimitFraction;
        l.maxJerkDegS3 *= speed.jointLimitFraction;
    }
    m_lines.setJointLimits(m_scaledLimits);
    return Done{};
}

Result<FeedingCyclePlanner::Targets> FeedingCyclePlanner::targets(const FeedingPoses &poses, const CycleParameters &p)
{
    const BowlPose &bowl = poses.bowls[static_cast<std::size_t>(p.bowl)];
    const FkSolverDh &fk = m_lines.ik().fk();
    Targets t;
    Result<JointVector> home = resolve(poses.home, "home", m_model.homeDeg);
    if (!home)
        return home.error();
    t.homeDeg = *home;
    Result<JointVector> bowlTaught = resolve(bowl.above, "bowl", *home);
    if (!bowlTaught)
        return bowlTaught.error();
    Result<JointVector> above = level(*bowlTaught, "bowl");
    if (!above)
        return above.error();
    t.aboveDeg = *above;
    Result<JointVector> mouthTaught = resolve(poses.mouth, "mouth", *above);
    if (!mouthTaught)
        return mouthTaught.error();
    Result<JointVector> mouth = level(*mouthTaught, "mouth");
    if (!mouth)
        return mouth.error();
    t.mouthPose = fk.jntToSpoon(*mouth);
    t.approachMm = t.mouthPose.tipMm - p.approachDistanceMm * heading(t.mouthPose);
    Result<JointVector> approachStart =
        m_lines.ik().cartToJnt(SpoonTarget{t.approachMm, t.mouthPose.pitchDeg}, *mouth);
    if (!approachStart)
        return prefixed("approach start", approachStart.error());
    t.approachStartDeg = *approachStart;
    return t;
}

Result<FeedingPlan> FeedingCyclePlanner::plan(const FeedingPoses &poses, const CycleParameters &p)
{
    if (VoidResult ready = prepare(poses, p); !ready)
        return ready.error();
    Result<Targets> t = targets(poses, p);
    if (!t)
        return t.error();
    const SpeedSettings speed = speedSettings(p.preset);
    const PathLimits approach = approachLimits(p);
    const BowlPose &bowl = poses.bowls[static_cast<std::size_t>(p.bowl)];

    FeedingPlan out;
    JointPlan &plan = out.plan;
    if (VoidResult s = joints(plan, CyclePhase::ToBowl, t->homeDeg, t->aboveDeg, p); !s)
        return s.error();
    JointVector q = t->aboveDeg;
    const Eigen::Vector3d down(0.0, 0.0, -bowl.dipDepthMm);
    const SpoonPose abovePose = m_lines.ik().fk().jntToSpoon(t->aboveDeg);
    if (bowl.dipDepthMm > 0.0) {
        if (VoidResult s = line(plan, CyclePhase::Dip, q, abovePose.tipMm + down, p.profile, speed.bowlPath, q); !s)
            return s.error();
    }
    const Eigen::Vector3d scoopEndMm = abovePose.tipMm + down + bowl.scoopLengthMm * heading(abovePose);
    if (bowl.scoopLengthMm > 0.0) {
        if (VoidResult s = line(plan, CyclePhase::Scoop, q, scoopEndMm, p.profile, speed.bowlPath, q); !s)
            return s.error();
    }
    if (bowl.dipDepthMm > 0.0) {
        if (VoidResult s = line(plan, CyclePhase::Lift, q, scoopEndMm - down, p.profile, speed.bowlPath, q); !s)
            return s.error();
    }
    if (VoidResult s = joints(plan, CyclePhase::Transit, q, t->approachStartDeg, p); !s)
        return s.error();
    if (VoidResult s = line(plan, CyclePhase::Approach, t->approachStartDeg, t->mouthPose.tipMm, p.profile, approach, q); !s)
        return s.error();

    JointPlan retreat;
    JointVector back = q;
    if (VoidResult s = line(retreat, CyclePhase::Retreat, q, t->approachMm, p.profile, approach, back); !s)
        return s.error();
    if (VoidResult s = joints(retreat, CyclePhase::Return, back, t->homeDeg, p); !s)
        return s.error();
    if (p.dwellS > 0.0) {
        plan.append(phaseName(CyclePhase::Dwell), HoldPiece(q, p.dwellS), true);
        plan.append(retreat);
    } else {
        out.afterContinue = std::move(retreat);
    }
    return out;
}

Result<JointPlan> FeedingCyclePlanner::planBack(const FeedingPoses &poses, const CycleParameters &p,
                                                const JointVector &fromDeg, StopPlace place)
{
    if (VoidResult ready = prepare(poses, p); !ready)
        return ready.error();
    Result<Targets> t = targets(poses, p);
    if (!t)
        return t.error();
    const Eigen::Vector3d tipMm = m_lines.ik().fk().jntToSpoon(fromDeg).tipMm;
    JointPlan out;
    JointVector q = fromDeg;
    if (place != StopPlace::Free) {
        // Out the way the spoon came: up out of the food, or back along the approach line.
        const double aboveZMm = m_lines.ik().fk().jntToSpoon(t->aboveDeg).tipMm.z();
        const bool inBowl = place == StopPlace::InBowl;
        const Eigen::Vector3d clearMm = inBowl ? Eigen::Vector3d(tipMm.x(), tipMm.y(), aboveZMm) : t->approachMm;
        if ((clearMm - tipMm).norm() > kMinBackLineMm) {
            const CyclePhase phase = inBowl ? CyclePhase::Lift : CyclePhase::Retreat;
            if (VoidResult s = line(out, phase, fromDeg, clearMm, p.profile, approachLimits(p), q); !s)
                return s.error();
        }
    }
    if (VoidResult s = joints(out, CyclePhase::Return, q, t->homeDeg, p); !s)
        return s.error();
    return out;
}

} // namespace spoonbot
