#include "session/mealtracker.h"

#include "session/mealjson.h"
#include "session/meallogfile.h"

#include <QDateTime>
#include <QUrl>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace spoonbot::session {

namespace {

//! How often an open meal is checked for its idle end [ms].
constexpr int kIdleCheckMs = 60 * 1000;

//! [deg] between the force the IMU feels and its z axis, the spoon's up-normal.
double imuTiltDeg(const std::array<int, 3> &accelMg)
{
    const Eigen::Vector3d f(accelMg[0], accelMg[1], accelMg[2]);
    if (f.norm() <= 0.0)
        return 0.0;
    return std::acos(std::clamp(f.z() / f.norm(), -1.0, 1.0)) * 180.0 / M_PI;
}

bool isStep(CaregiverPhase phase)
{
    const int n = stepNumber(phase);
    return n >= 1 && n <= kBitePhaseCount;
}

} // namespace

MealTracker::MealTracker(FeedingSession &session, link::RobotLink &link, QString directory,
                         std::function<qint64()> nowMs, QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_writer(kMealLogMaxBytes)
    , m_directory(std::move(directory))
    , m_clock(nowMs ? std::move(nowMs) : [] { return QDateTime::currentMSecsSinceEpoch(); })
{
    connect(&session, &FeedingSession::profileChanged, this, &MealTracker::onProfileChanged);
    connect(&session, &FeedingSession::biteStarted, this, &MealTracker::onBiteStarted);
    connect(&session, &FeedingSession::phaseChanged, this, &MealTracker::onPhaseChanged);
    connect(&session, &FeedingSession::stateChanged, this, &MealTracker::onStateChanged);
    connect(&session, &FeedingSession::stoppedBy, this, &MealTracker::onStopped);
    connect(&session, &FeedingSession::cycleFinished, this, [this] {
        if (m_bite)
            closeBite(true);
    });
    connect(&session, &FeedingSession::restingChanged, this, [this](bool resting) {
        if (!resting || !m_meal)
            return;
        ++m_meal->rests;
        m_writer.append(logPath(m_profile), restLine(m_meal->startMs, this->nowMs()));
        emit mealChanged();
    });
    connect(&link, &link::RobotLink::telemetry, this, &MealTracker::onTelemetry);
    connect(&m_writer, &MealLogWriter::failed, this, [this](const QString &reason) {
        emit loggingFailed(tr("The meal log is off (%1). Feeding works as before; this meal is not saved "
                              "from here on.").arg(reason));
    });
    connect(&m_idleTimer, &QTimer::timeout, this, &MealTracker::endIfIdle);
    m_idleTimer.start(kIdleCheckMs);
    const std::optional<UserProfile> &profile = m_session.profile();
    load(profile ? profile->name : QString());
}

void MealTracker::setClock(std::function<qint64()> nowMs) { m_clock = std::move(nowMs); }

QString MealTracker::logPath(const QString &profile) const
{
    return m_directory + QLatin1Char('/') + QString::fromLatin1(QUrl::toPercentEncoding(profile, " ")) + QStringLiteral(".jsonl");
}

void MealTracker::onProfileChanged()
{
    const std::optional<UserProfile> &profile = m_session.profile();
    const QString name = profile ? profile->name : QString();
    if (name == m_profile)
        return; // the same user, edited
    if (m_bite)
        closeBite(false);
    load(name);
}

void MealTracker::load(const QString &name)
{
    m_profile = name;
    m_meal.reset();
    m_past.clear();
    if (!name.isEmpty()) {
        m_writer.waitForIdle(); // chosen between meals: the lines of the last one are in
        if (Result<QByteArray> bytes = MealLogFile(logPath(name)).readAll(); bytes) {
            m_past = parseMealLog(*bytes, name).meals;
            // A meal left open (the program was closed or killed) goes on if it is recent.
            if (!m_past.empty() && !m_past.back().endMs) {
                MealRecord last = std::move(m_past.back());
                m_past.pop_back();
                const qint64 lastEndMs = last.bites.empty() ? last.startMs
                                                            : last.bites.back().startMs
                                                                  + std::llround(last.bites.back().durationS() * 1000.0);
                m_lastBiteEndMs = lastEndMs;
                if (nowMs() - last.lastFeedMs() < kMealIdleEndMs) {
                    m_meal = std::move(last);
                } else {
                    last.endMs = lastEndMs;
                    m_past.push_back(std::move(last));
                }
            }
        }
    }
    emit mealChanged();
}

void MealTracker::onBiteStarted(int bowl)
{
    const qint64 now = nowMs();
    if (m_meal && now - m_meal->lastFeedMs() >= kMealIdleEndMs)
        endMealAt(m_lastBiteEndMs);
    if (!m_meal) {
        m_meal = MealRecord{};
        m_meal->profile = m_profile;
        m_meal->startMs = now;
    }
    m_bite = BiteRecord{};
    m_bite->startMs = now;
    m_bite->bowl = bowl;
    m_phase = m_session.phase();
    m_phaseSinceMs = now;
    m_pauseSinceMs.reset();
    emit mealChanged();
}

void MealTracker::accrue(qint64 nowMs)
{
    if (m_bite && isStep(m_phase))
        m_bite->phaseS[static_cast<std::size_t>(stepNumber(m_phase) - 1)] += double(nowMs - m_phaseSinceMs) / 1000.0;
    m_phaseSinceMs = nowMs;
}

void MealTracker::onPhaseChanged(CaregiverPhase phase)
{
    if (!m_bite)
        return;
    accrue(nowMs());
    m_phase = phase;
}

void MealTracker::endPause(qint64 nowMs)
{
    if (!m_pauseSinceMs)
        return;
    m_bite->pauses.push_back({m_phase, double(nowMs - *m_pauseSinceMs) / 1000.0});
    m_pauseSinceMs.reset();
}

void MealTracker::onStateChanged(SessionState state)
{
    if (!m_bite)
        return;
    const qint64 now = nowMs();
    if (state == SessionState::Paused && !m_pauseSinceMs)
        m_pauseSinceMs = now;
    else if (state != SessionState::Paused)
        endPause(now);
    if (state == SessionState::Fault) {
        m_bite->stop = BiteStop{m_phase, StopSource::Firmware};
        closeBite(false);
    } else if (state == SessionState::NotConnected) {
        closeBite(false);
    }
}

void MealTracker::onStopped(StopSource source)
{
    if (!m_bite)
        return;
    m_bite->stop = BiteStop{m_phase, source};
    closeBite(false);
}

void MealTracker::onTelemetry(const link::Telemetry &telemetry)
{
    if (!m_bite || m_phase != CaregiverPhase::ToMouth || !telemetry.imuOk)
        return;
    const double tiltDeg = imuTiltDeg(telemetry.accelMg);
    m_bite->maxImuTiltDeg = std::max(m_bite->maxImuTiltDeg.value_or(0.0), tiltDeg);
}

void MealTracker::closeBite(bool completed)
{
    const qint64 now = nowMs();
    accrue(now);
    endPause(now);
    m_bite->completed = completed;
    if (!m_profile.isEmpty())
        m_writer.append(logPath(m_profile), biteLine(m_meal->startMs, *m_bite));
    m_meal->bites.push_back(std::move(*m_bite));
    m_bite.reset();
    m_phase = CaregiverPhase::None;
    m_lastBiteEndMs = now;
    emit mealChanged();
}

void MealTracker::endMeal()
{
    if (m_meal && !m_bite)
        endMealAt(nowMs());
}

void MealTracker::endMealAt(qint64 endMs)
{
    m_meal->endMs = endMs;
    m_writer.append(logPath(m_profile), endLine(m_meal->startMs, endMs));
    m_past.push_back(std::move(*m_meal));
    m_meal.reset();
    emit mealChanged();
}

void MealTracker::endIfIdle()
{
    if (m_meal && !m_bite && nowMs() - m_meal->lastFeedMs() >= kMealIdleEndMs)
        endMealAt(m_lastBiteEndMs);
}

} // namespace spoonbot::session
