#include "planoutput.h"

#include "jsonout.h"

#include <QJsonArray>
#include <QTextStream>

namespace spoonbot::cli {

QJsonObject metricsToJson(const PlanMetrics &m)
{
    QJsonObject durations;
    QJsonArray phases;
    for (const PhaseMetrics &p : m.phases) {
        const QString name = QString::fromStdString(p.phase);
        durations.insert(name, durations.value(name).toDouble() + p.durationS);
        phases.append(QJsonObject{{QStringLiteral("phase"), name},
                                  {QStringLiteral("duration_s"), p.durationS},
                                  {QStringLiteral("carrying"), p.carrying},
                                  {QStringLiteral("max_tip_speed_mm_s"), p.maxTipSpeedMmS},
                                  {QStringLiteral("max_tip_accel_mm_s2"), p.maxTipAccelMmS2},
                                  {QStringLiteral("max_tilt_deg"), p.maxTiltDeg},
                                  {QStringLiteral("max_spill_angle_deg"), p.maxSpillAngleDeg}});
    }
    QJsonArray violations;
    for (const LimitViolation &v : m.violations)
        violations.append(QString::fromStdString(v.toString()));
    return QJsonObject{{QStringLiteral("duration_s"), m.durationS},
                       {QStringLiteral("max_spill_angle_deg"), m.maxSpillAngleDeg},
                       {QStringLiteral("max_tilt_deg"), m.maxTiltDeg},
                       {QStringLiteral("max_velocity_jump"), m.maxVelocityJumpDegS},
                       {QStringLiteral("max_acceleration_jump"), m.maxAccelJumpDegS2},
                       {QStringLiteral("max_tip_speed_mm_s"), m.maxTipSpeedMmS},
                       {QStringLiteral("max_tip_accel_mm_s2"), m.maxTipAccelMmS2},
                       {QStringLiteral("peak_velocity_deg_s"), toJsonArray(m.peakVelocityDegS)},
                       {QStringLiteral("peak_acceleration_deg_s2"), toJsonArray(m.peakAccelDegS2)},
                       {QStringLiteral("peak_jerk_deg_s3"), toJsonArray(m.peakJerkDegS3)},
                       {QStringLiteral("phase_durations_s"), durations},
                       {QStringLiteral("phases"), phases},
                       {QStringLiteral("violations"), violations}};
}

QJsonObject planToJson(const JointPlan &plan, const std::vector<TimedJointState> &samples)
{
    QJsonArray phases;
    for (const PhaseSpan &span : plan.phases()) {
        phases.append(QJsonObject{{QStringLiteral("phase"), QString::fromStdString(span.phase)},
                                  {QStringLiteral("start_s"), span.startS},
                                  {QStringLiteral("duration_s"), span.durationS}});
    }
    QJsonArray rows;
    for (const TimedJointState &s : samples) {
        rows.append(QJsonObject{{QStringLiteral("t"), s.tS},
                                {QStringLiteral("phase"), QString::fromStdString(plan.phaseAt(s.tS))},
                                {QStringLiteral("q"), toJsonArray(s.state.q)},
                                {QStringLiteral("v"), toJsonArray(s.state.v)},
                                {QStringLiteral("a"), toJsonArray(s.state.a)},
                                {QStringLiteral("j"), toJsonArray(s.state.j)}});
    }
    return QJsonObject{{QStringLiteral("duration_s"), plan.durationS()},
                       {QStringLiteral("phases"), phases},
                       {QStringLiteral("samples"), rows}};
}

void printPlanCsv(const JointPlan &plan, const std::vector<TimedJointState> &samples)
{
    QTextStream out(stdout);
    out << "t,phase";
    for (const char *name : {"q", "v", "a", "j"}) {
        for (int j = 1; j <= kJointCount; ++j)
            out << ',' << name << j;
    }
    out << '\n';
    for (const TimedJointState &s : samples) {
        out << QString::number(s.tS, 'g', 12) << ',' << QString::fromStdString(plan.phaseAt(s.tS));
        for (const JointVector *values : {&s.state.q, &s.state.v, &s.state.a, &s.state.j}) {
            for (int j = 0; j < kJointCount; ++j)
                out << ',' << QString::number((*values)[j], 'g', 12);
        }
        out << '\n';
    }
}

} // namespace spoonbot::cli
