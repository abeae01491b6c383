#include "session/mealcsv.h"

#include "session/mealjson.h"

#include <QDateTime>

#include <numeric>

namespace spoonbot::session {

namespace {

QString isoUtc(qint64 ms) { return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString(Qt::ISODate); }

QString seconds(double s) { return QString::number(s, 'f', 2); }

//! A field quoted when it holds a comma, a quote or a line break (RFC 4180).
QString field(const QString &text)
{
    if (!text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"')) && !text.contains(QLatin1Char('\n'))
        && !text.contains(QLatin1Char('\r')))
        return text;
    QString quoted = text;
    quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
    return QLatin1Char('"') + quoted + QLatin1Char('"');
}

} // namespace

QStringList mealCsvColumns()
{
    QStringList columns{QStringLiteral("profile"), QStringLiteral("meal_start"), QStringLiteral("bite"),
                        QStringLiteral("bite_start"), QStringLiteral("bowl"), QStringLiteral("completed")};
    for (int step = 1; step <= kBitePhaseCount; ++step)
        columns << phaseKey(static_cast<CaregiverPhase>(step)) + QStringLiteral("_s");
    columns << QStringLiteral("waited_at_mouth_s") << QStringLiteral("pauses") << QStringLiteral("paused_s")
            << QStringLiteral("stop_phase") << QStringLiteral("stopped_by") << QStringLiteral("max_imu_tilt_deg");
    return columns;
}

QByteArray mealsToCsv(const std::vector<MealRecord> &meals)
{
    QString out = mealCsvColumns().join(QLatin1Char(',')) + QStringLiteral("\r\n");
    for (const MealRecord &meal : meals) {
        int number = 0;
        for (const BiteRecord &bite : meal.bites) {
            QStringList row{field(meal.profile), isoUtc(meal.startMs), QString::number(++number), isoUtc(bite.startMs),
                            QString::number(bite.bowl + 1), bite.completed ? QStringLiteral("yes") : QStringLiteral("no")};
            for (double s : bite.phaseS)
                row << seconds(s);
            const double pausedS = std::accumulate(bite.pauses.begin(), bite.pauses.end(), 0.0,
                                                   [](double sum, const BitePause &p) { return sum + p.durationS; });
            row << seconds(bite.waitedAtMouthS()) << QString::number(bite.pauses.size()) << seconds(pausedS)
                << (bite.stop ? phaseKey(bite.stop->phase) : QString()) << (bite.stop ? keyOf(bite.stop->by) : QString())
                << (bite.maxImuTiltDeg ? QString::number(*bite.maxImuTiltDeg, 'f', 1) : QString());
            out += row.join(QLatin1Char(',')) + QStringLiteral("\r\n");
        }
    }
    return out.toUtf8();
}

} // namespace spoonbot::session
