#include "compare/curveexport.h"

#include "storage/atomicfile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace spoonbot {
namespace {

constexpr const char *kColumnPrefixes[kCurveQuantityCount] = {"q", "v", "a", "j"};
constexpr const char *kColumnUnits[kCurveQuantityCount] = {"deg", "deg_s", "deg_s2", "deg_s3"};

//! JSON has no infinity: an unbounded peak is written as null.
QJsonValue finiteOrNull(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue();
}

QJsonObject jointSampleJson(const JointSample &s)
{
    return {{"q_deg", s.qDeg}, {"v_deg_s", s.vDegS}, {"a_deg_s2", s.aDegS2}, {"j_deg_s3", s.jDegS3}};
}

QJsonObject metricsJson(const CurveMetrics &metrics)
{
    QJsonArray joints;
    for (const CurveJointMetrics &j : metrics.joints)
        joints.append(QJsonObject{{"peak_velocity_deg_s", finiteOrNull(j.peakVelocityDegS)},
                                  {"peak_velocity_t_s", j.peakVelocityTS},
                                  {"peak_accel_deg_s2", finiteOrNull(j.peakAccelDegS2)},
                                  {"peak_jerk_deg_s3", finiteOrNull(j.peakJerkDegS3)},
                                  {"start", jointSampleJson(j.start)},
                                  {"middle", jointSampleJson(j.middle)},
                                  {"end", jointSampleJson(j.end)}});
    QJsonArray violations;
    for (const LimitViolation &v : metrics.violations)
        violations.append(QString::fromStdString(v.toString()));
    return {{"joints", joints},
            {"violations", violations},
            {"max_tip_speed_mm_s", metrics.maxTipSpeedMmS},
            {"max_tilt_deg", metrics.maxTiltDeg},
            {"max_spill_angle_deg", metrics.maxSpillAngleDeg}};
}

QJsonObject samplesJson(const ComparisonCurve &curve)
{
    QJsonArray times;
    for (const QPointF &p : curve.series[0][0])
        times.append(p.x());
    QJsonObject samples{{"t_s", times}};
    for (int k = 0; k < kCurveQuantityCount; ++k) {
        QJsonArray rows;
        for (qsizetype i = 0; i < curve.series[k][0].size(); ++i) {
            QJsonArray row;
            for (int j = 0; j < kJointCount; ++j)
                row.append(curve.series[k][j][i].y());
            rows.append(row);
        }
        samples.insert(QStringLiteral("%1_%2").arg(kColumnPrefixes[k], kColumnUnits[k]), rows);
    }
    return samples;
}

} // namespace

QByteArray curvesToCsv(const std::vector<ComparisonCurve> &curves)
{
    QByteArray csv = "curve,t_s";
    for (int k = 0; k < kCurveQuantityCount; ++k)
        for (int j = 1; j <= kJointCount; ++j)
            csv += QStringLiteral(",%1%2_%3").arg(kColumnPrefixes[k]).arg(j).arg(kColumnUnits[k]).toUtf8();
    csv += '\n';
    for (const ComparisonCurve &curve : curves) {
        for (qsizetype i = 0; i < curve.series[0][0].size(); ++i) {
            csv += curve.label.toUtf8() + ',' + QByteArray::number(curve.series[0][0][i].x(), 'g', 10);
            for (int k = 0; k < kCurveQuantityCount; ++k)
                for (int j = 0; j < kJointCount; ++j)
                    csv += ',' + QByteArray::number(curve.series[k][j][i].y(), 'g', 10);
            csv += '\n';
        }
    }
    return csv;
}

QByteArray curvesToJson(const std::vector<ComparisonCurve> &curves)
{
    QJsonArray array;
    for (const ComparisonCurve &curve : curves) {
        QJsonObject object{{"label", curve.label}};
        if (curve.error) {
            object.insert("error", QString::fromStdString(curve.error->toString()));
        } else {
            object.insert("duration_s", curve.plan.durationS());
            object.insert("metrics", metricsJson(curve.metrics));
            object.insert("samples", samplesJson(curve));
        }
        array.append(object);
    }
    return QJsonDocument(QJsonObject{{"schema", "spoonbot.compare/1"}, {"curves", array}}).toJson();
}

Status saveCurvesCsv(const std::vector<ComparisonCurve> &curves, const QString &path)
{
    return writeFileAtomically(path, curvesToCsv(curves), QStringLiteral("the curve export"));
}

Status saveCurvesJson(const std::vector<ComparisonCurve> &curves, const QString &path)
{
    return writeFileAtomically(path, curvesToJson(curves), QStringLiteral("the curve export"));
}

} // namespace spoonbot
