#include "session/mealjson.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <map>

namespace spoonbot::session {



namespace {

//! The caregiver step of array index `i` (0 = ToBowl).
CaregiverPhase stepAt(std::size_t i) { return static_cast<CaregiverPhase>(static_cast<int>(i) + 1); }

std::optional<CaregiverPhase> phaseFromKey(const QString &key)
{
    for (std::size_t i = 0; i < kBitePhaseCount; ++i) {
        if (phaseKey(stepAt(i)) == key)
            return stepAt(i);
    }
    return std::nullopt;
}

QByteArray line(const QJsonObject &object) { return QJsonDocument(object).toJson(QJsonDocument::Compact) + '\n'; }

std::optional<BiteRecord> biteFrom(const QJsonObject &o)
{
    BiteRecord bite;
    bite.startMs = o.value(QStringLiteral("start")).toInteger(-1);
    bite.bowl = o.value(QStringLiteral("bowl")).toInt(0) - 1;
    if (bite.startMs < 0 || bite.bowl < 0)
        return std::nullopt;
    bite.completed = o.value(QStringLiteral("completed")).toBool();
    const QJsonObject phases = o.value(QStringLiteral("phases_s")).toObject();
    for (std::size_t i = 0; i < kBitePhaseCount; ++i)
        bite.phaseS[i] = phases.value(phaseKey(stepAt(i))).toDouble();
    for (const QJsonValue &p : o.value(QStringLiteral("pauses")).toArray()) {
        const QJsonObject pause = p.toObject();
        bite.pauses.push_back({phaseFromKey(pause.value(QStringLiteral("phase")).toString()).value_or(CaregiverPhase::None),
                               pause.value(QStringLiteral("s")).toDouble()});
    }
    if (const QJsonObject stop = o.value(QStringLiteral("stop")).toObject(); !stop.isEmpty()) {
        bite.stop = BiteStop{phaseFromKey(stop.value(QStringLiteral("phase")).toString()).value_or(CaregiverPhase::None),
                             stopSourceFromKey(stop.value(QStringLiteral("by")).toString())
                                 .value_or(StopSource::Program)};
    }
    if (const QJsonValue tilt = o.value(QStringLiteral("max_imu_tilt_deg")); tilt.isDouble())
        bite.maxImuTiltDeg = tilt.toDouble();
    return bite;
}

} // namespace

QString phaseKey(CaregiverPhase phase)
{
    switch (phase) {
    case CaregiverPhase::ToBowl: return QStringLiteral("to_bowl");
    case CaregiverPhase::Scooping: return QStringLiteral("scooping");
    case CaregiverPhase::ToMouth: return QStringLiteral("to_mouth");
    case CaregiverPhase::Waiting: return QStringLiteral("waiting");
    case CaregiverPhase::Returning: return QStringLiteral("returning");
    case CaregiverPhase::None:
    case CaregiverPhase::Done: break;
    }
    return QStringLiteral("none");
}

QByteArray biteLine(qint64 mealStartMs, const BiteRecord &bite)
{
    QJsonObject phases;
    for (std::size_t i = 0; i < kBitePhaseCount; ++i)
        phases.insert(phaseKey(stepAt(i)), bite.phaseS[i]);
    QJsonArray pauses;
    for (const BitePause &p : bite.pauses)
        pauses.append(QJsonObject{{QStringLiteral("phase"), phaseKey(p.phase)}, {QStringLiteral("s"), p.durationS}});
    QJsonObject o{{QStringLiteral("type"), QStringLiteral("bite")},
                  {QStringLiteral("meal"), mealStartMs},
                  {QStringLiteral("start"), bite.startMs},
                  {QStringLiteral("bowl"), bite.bowl + 1},
                  {QStringLiteral("completed"), bite.completed},
                  {QStringLiteral("phases_s"), phases},
                  {QStringLiteral("pauses"), pauses}};
    if (bite.stop) {
        o.insert(QStringLiteral("stop"), QJsonObject{{QStringLiteral("phase"), phaseKey(bite.stop->phase)},
                                                     {QStringLiteral("by"), keyOf(bite.stop->by)}});
    }
    if (bite.maxImuTiltDeg)
        o.insert(QStringLiteral("max_imu_tilt_deg"), *bite.maxImuTiltDeg);
    return line(o);
}

QByteArray restLine(qint64 mealStartMs, qint64 atMs)
{
    return line({{QStringLiteral("type"), QStringLiteral("rest")}, {QStringLiteral("meal"), mealStartMs},
                 {QStringLiteral("at"), atMs}});
}

QByteArray endLine(qint64 mealStartMs, qint64 endMs)
{
    return line({{QStringLiteral("type"), QStringLiteral("end")}, {QStringLiteral("meal"), mealStartMs},
                 {QStringLiteral("end"), endMs}});
}

MealLogContents parseMealLog(const QByteArray &bytes, const QString &profile)
{
    MealLogContents contents;
    std::map<qint64, MealRecord> meals; // by start: sorted, and lines of one meal may interleave
    for (const QByteArray &text : bytes.split('\n')) {
        if (text.trimmed().isEmpty())
            continue;
        const QJsonObject o = QJsonDocument::fromJson(text).object();
        const qint64 mealMs = o.value(QStringLiteral("meal")).toInteger(-1);
        const QString type = o.value(QStringLiteral("type")).toString();
        std::optional<BiteRecord> bite = type == QLatin1String("bite") ? biteFrom(o) : std::nullopt;
        const qint64 endMs = o.value(QStringLiteral("end")).toInteger(-1);
        const bool known = (type == QLatin1String("bite") && bite) || type == QLatin1String("rest")
            || (type == QLatin1String("end") && endMs >= 0);
        if (mealMs < 0 || !known) {
            ++contents.skippedLines;
            continue;
        }
        MealRecord &meal = meals[mealMs];
        meal.profile = profile;
        meal.startMs = mealMs;
        if (bite)
            meal.bites.push_back(std::move(*bite));
        else if (type == QLatin1String("rest"))
            ++meal.rests;
        else
            meal.endMs = endMs;
    }
    for (auto &[start, meal] : meals)
        contents.meals.push_back(std::move(meal));
    return contents;
}

} // namespace spoonbot::session
