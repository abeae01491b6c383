#include "metricstext.h"

#include <QStringList>

#include <cmath>

namespace spoonbot::cli {
namespace {

constexpr int kLabelWidth = 12;
constexpr int kNumberWidth = 10;

QString cell(double value, int decimals = 3)
{
    const QString text = std::isfinite(value) ? QString::number(value, 'f', decimals) : QStringLiteral("unbounded");
    return text.rightJustified(kNumberWidth);
}

} // namespace

void printMetricsText(QTextStream &out, const std::vector<ComparisonCurve> &curves, const JointMask &joints)
{
    QStringList header{QStringLiteral("curve").leftJustified(kLabelWidth), QStringLiteral("joint"),
                       QStringLiteral("T [s]").rightJustified(7)};
    for (const char *name : {"v(0)", "v(T/2)", "v(T)", "peak |v|", "a(0)", "a(T/2)", "a(T)", "peak |a|", "peak |j|"})
        header << QString::fromLatin1(name).rightJustified(kNumberWidth);
    out << header.join(QLatin1Char(' ')) << '\n';
    for (const ComparisonCurve &curve : curves) {
        for (int j = 0; j < kJointCount; ++j) {
            if (!joints[std::size_t(j)])
                continue;
            const CurveJointMetrics &m = curve.metrics.joints[std::size_t(j)];
            const QStringList row{curve.label.leftJustified(kLabelWidth), QString::number(j + 1).rightJustified(5),
                                  QString::number(curve.plan.durationS(), 'f', 3).rightJustified(7),
                                  cell(m.start.vDegS), cell(m.middle.vDegS), cell(m.end.vDegS), cell(m.peakVelocityDegS),
                                  cell(m.start.aDegS2), cell(m.middle.aDegS2), cell(m.end.aDegS2), cell(m.peakAccelDegS2),
                                  cell(m.peakJerkDegS3)};
            out << row.join(QLatin1Char(' ')) << '\n';
        }
    }
    out << "v in deg/s, a in deg/s^2, j in deg/s^3\n";
    for (const ComparisonCurve &curve : curves)
        for (const LimitViolation &v : curve.metrics.violations)
            out << "violation: " << curve.label << ": " << QString::fromStdString(v.toString()) << '\n';
}

} // namespace spoonbot::cli
