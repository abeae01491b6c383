#include "export/metricsexport.h"

#include "export/jsonrows.h"

#include <QByteArrayList>
#include <QJsonArray>

namespace spoonbot {
namespace {

QJsonObject jointSampleJson(const JointSample &s)
{
    return {{"q_deg", s.qDeg}, {"v_deg_s", s.vDegS}, {"a_deg_s2", s.aDegS2}, {"j_deg_s3", s.jDegS3}};
}

QJsonObject violationJson(const LimitViolation &v)
{
    return {{"joint", v.joint + 1},
            {"quantity", QLatin1String(quantityName(v.quantity))},
            {"value", jsonNumber(v.value)},
            {"limit", v.limit},
            {"unit", QLatin1String(unitOf(v.quantity))},
            {"t_s", v.tS},
            {"unbounded", v.unbounded},
            {"text", QString::fromStdString(v.toString())}};
}

//! The plan's phases with their own metrics where the plan has them (multi-segment plans).
QJsonArray phasesJson(const ComparisonCurve &curve)
{
    QJsonArray phases;
    const std::vector<PhaseSpan> spans = curve.plan.phases();
    for (std::size_t i = 0; i < spans.size(); ++i) {
        QJsonObject phase{{"phase", QString::fromStdString(spans[i].phase)},
                          {"start_s", spans[i].startS},
                          {"duration_s", spans[i].durationS}};
        if (i < curve.metrics.phases.size()) {
            const PhaseMetrics &m = curve.metrics.phases[i];
            phase.insert("carrying", m.carrying);
            phase.insert("max_tip_speed_mm_s", m.maxTipSpeedMmS);
            phase.insert("max_tip_accel_mm_s2", m.maxTipAccelMmS2);
            phase.insert("max_tilt_deg", m.maxTiltDeg);
            phase.insert("max_spill_angle_deg", m.maxSpillAngleDeg);
        }
        phases.append(phase);
    }
    return phases;
}

constexpr const char *kCsvColumns[] = {
    "curve", "joint", "duration_s", "peak_velocity_deg_s", "peak_velocity_t_s", "peak_acceleration_deg_s2",
    "peak_jerk_deg_s3", "v_start_deg_s", "v_middle_deg_s", "v_end_deg_s", "a_start_deg_s2", "a_middle_deg_s2",
    "a_end_deg_s2", "max_tilt_deg", "max_spill_angle_deg", "violations"};

} // namespace

QJsonObject curveHeadJson(const ComparisonCurve &curve)
{
    QJsonObject head{{"label", curve.label}};
    if (curve.profile)
        head.insert("profile", QString::fromStdString(toString(*curve.profile)));
    if (!curve.note.isEmpty())
        head.insert("note", curve.note);
    if (curve.error)
        head.insert("error", QString::fromStdString(curve.error->toString()));
    else
        head.insert("duration_s", curve.plan.durationS());
    return head;
}

QJsonObject curveMetricsJson(const ComparisonCurve &curve, const JointMask &shown)
{
    const CurveMetrics &m = curve.metrics;
    QJsonArray joints;
    for (int j = 0; j < kJointCount; ++j) {
        if (!shown[static_cast<std::size_t>(j)])
            continue;
        const CurveJointMetrics &jm = m.joints[static_cast<std::size_t>(j)];
        joints.append(QJsonObject{{"joint", j + 1},
                                  {"peak_velocity_deg_s", jsonNumber(jm.peakVelocityDegS)},
                                  {"peak_velocity_t_s", jm.peakVelocityTS},
                                  {"peak_acceleration_deg_s2", jsonNumber(jm.peakAccelDegS2)},
                                  {"peak_jerk_deg_s3", jsonNumber(jm.peakJerkDegS3)},
                                  {"start", jointSampleJson(jm.start)},
                                  {"middle", jointSampleJson(jm.middle)},
                                  {"end", jointSampleJson(jm.end)}});
    }
    QJsonArray violations;
    for (const LimitViolation &v : m.violations)
        violations.append(violationJson(v));
    QJsonObject durations;
    for (const PhaseSpan &span : curve.plan.phases()) {
        const QString name = QString::fromStdString(span.phase);
        durations.insert(name, durations.value(name).toDouble() + span.durationS);
    }
    return {{"joints", joints},
            {"violations", violations},
            {"phases", phasesJson(curve)},
            {"phase_durations_s", durations},
            {"max_tip_speed_mm_s", m.maxTipSpeedMmS},
            {"max_tip_accel_mm_s2", m.maxTipAccelMmS2},
            {"max_tilt_deg", m.maxTiltDeg},
            {"max_spill_angle_deg", m.maxSpillAngleDeg},
            {"max_velocity_jump_deg_s", m.maxVelocityJumpDegS},
            {"max_acceleration_jump_deg_s2", m.maxAccelJumpDegS2}};
}

QByteArray metricsToJson(const std::vector<ComparisonCurve> &curves, const JointMask &joints)
{
    QJsonArray array;
    for (const ComparisonCurve &curve : curves) {
        QJsonObject object = curveHeadJson(curve);
        if (curve.ok())
            object.insert("metrics", curveMetricsJson(curve, joints));
        array.append(object);
    }
    return toJsonRows({{"schema", QLatin1String(kMetricsSchema)}, {"units", metricsUnits()}, {"curves", array}});
}

QByteArray metricsToCsv(const std::vector<ComparisonCurve> &curves, const JointMask &joints)
{
    QByteArrayList header;
    for (const char *column : kCsvColumns)
        header << column;
    QByteArray csv = header.join(',') + '\n';
    for (const ComparisonCurve &curve : curves) {
        if (!curve.ok())
            continue;
        const CurveMetrics &m = curve.metrics;
        for (int j = 0; j < kJointCount; ++j) {
            if (!joints[static_cast<std::size_t>(j)])
                continue;
            const CurveJointMetrics &jm = m.joints[static_cast<std::size_t>(j)];
            QStringList broken;
            for (const LimitViolation &v : m.violations)
                if (v.joint == j)
                    broken << QString::fromStdString(v.toString());
            const QByteArrayList row{csvText(curve.label), QByteArray::number(j + 1), csvNumber(curve.plan.durationS()),
                                     csvNumber(jm.peakVelocityDegS), csvNumber(jm.peakVelocityTS),
                                     csvNumber(jm.peakAccelDegS2), csvNumber(jm.peakJerkDegS3),
                                     csvNumber(jm.start.vDegS), csvNumber(jm.middle.vDegS), csvNumber(jm.end.vDegS),
                                     csvNumber(jm.start.aDegS2), csvNumber(jm.middle.aDegS2), csvNumber(jm.end.aDegS2),
                                     csvNumber(m.maxTiltDeg), csvNumber(m.maxSpillAngleDeg),
                                     csvText(broken.join(QStringLiteral("; ")))};
            csv += row.join(',') + '\n';
        }
    }
    return csv;
}

} // namespace spoonbot
