// MealTracker on the simulated robot, stepped on an emulated clock: a meal of ten bites
// with pauses, an Esc stop, a firmware stop and a rest, checked in memory and in the log on disk;
// a restarted program goes on with the open meal; End meal and 30 min without Feed end it;
// a full disk turns the log off and Feed goes on.

#include "common/filesizelimit.h"
#include "common/testmain.h"
#include "core/link/simbench.h"
#include "sessionposes.h"
#include "session/mealjson.h"
#include "session/meallogfile.h"
#include "session/mealtracker.h"

#include <QSignalSpy>
#include <QTemporaryDir>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

//! Emulated time a whole gentle cycle needs at most [ms].
constexpr int kCycleBudgetMs = 120000;
//! 2026-12-20 09:00 UTC [ms since the epoch]: where the emulated clock starts.
constexpr qint64 kMealEpochMs = 1797757200000;

//! One session, its meal log in a temp folder, all on one emulated clock.
struct MealBench
{
    MealBench()
        : session(bench.link, bench.model)
        , tracker(session, bench.link, dir.path(), [this] { return now(); })
    {
    }
    qint64 now() const { return kMealEpochMs + offsetMs + qint64(bench.robot->nowMs()); }

    //! Feeds `bowl`, waits `atMouthMs` at the mouth, presses Done and waits until home.
    bool feedWaitDone(int bowl, int atMouthMs)
    {
        QSignalSpy finished(&session, &FeedingSession::cycleFinished);
        if (!session.feed(bowl).ok())
            return false;
        if (!bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, kCycleBudgetMs))
            return false;
        bench.run(atMouthMs);
        session.done();
        return bench.runUntil([&] { return finished.count() == 1; }, kCycleBudgetMs);
    }
    //! Pauses once `phase` is reached, for `pausedMs`, then continues.
    bool pauseIn(CaregiverPhase phase, int pausedMs)
    {
        if (!bench.runUntil([&] { return session.phase() == phase; }, kCycleBudgetMs))
            return false;
        bench.run(200);
        session.pause();
        if (!bench.runUntil([&] { return session.state() == SessionState::Paused; }, 1000))
            return false;
        bench.run(pausedMs);
        session.resume();
        return bench.runUntil([&] { return session.state() == SessionState::Moving; }, 1000);
    }
    //! After a stop: clears it, takes the spoon back and waits until it is home.
    bool clearAndTakeBack()
    {
        bench.run(500);
        session.clearStop();
        if (!bench.runUntil([&] { return session.state() == SessionState::Ready; }, 2000))
            return false;
        QSignalSpy finished(&session, &FeedingSession::cycleFinished);
        return session.takeSpoonBack().ok() && bench.runUntil([&] { return finished.count() == 1; }, kCycleBudgetMs);
    }

    QTemporaryDir dir;
    test::SimBench bench;
    FeedingSession session;
    MealTracker tracker;
    qint64 offsetMs = 0; //!< [ms] added to the emulated clock: skips idle time
};

//! [ms] of the ten bites' waits at the mouth.
int atMouthMs(int bite) { return 1000 + 100 * bite; }

} // namespace

class TestMealTracker : public QObject
{
    Q_OBJECT

private slots:
    void tenBiteMealWithPausesAndStopsIsLogged()
    {
        MealBench m;
        QVERIFY(m.bench.connect());
        m.session.setProfile(test::taughtProfile());
        QVERIFY(!m.tracker.currentMeal());
        const qint64 mealStartMs = m.now();
        for (int i = 0; i < 10; ++i) {
            const int bowl = i % 2;
            if (i == 2 || i == 4) {
                QVERIFY(m.session.feed(bowl).ok());
                QVERIFY(m.pauseIn(i == 2 ? CaregiverPhase::ToMouth : CaregiverPhase::ToBowl, 2000));
                QVERIFY(m.bench.runUntil([&] { return m.session.state() == SessionState::WaitingForDone; }, kCycleBudgetMs));
                m.bench.run(atMouthMs(i));
                QSignalSpy finished(&m.session, &FeedingSession::cycleFinished);
                m.session.done();
                if (i == 4)
                    QVERIFY(m.pauseIn(CaregiverPhase::Returning, 1500));
                QVERIFY(m.bench.runUntil([&] { return finished.count() == 1; }, kCycleBudgetMs));
            } else if (i == 6) { // Esc while scooping
                QVERIFY(m.session.feed(bowl).ok());
                QVERIFY(m.bench.runUntil([&] { return m.session.phase() == CaregiverPhase::Scooping; }, kCycleBudgetMs));
                m.session.stop(StopSource::EscKey);
                QVERIFY(m.clearAndTakeBack());
            } else if (i == 8) { // the firmware stops at the mouth on its own
                QVERIFY(m.session.feed(bowl).ok());
                QVERIFY(m.bench.runUntil([&] { return m.session.state() == SessionState::WaitingForDone; }, kCycleBudgetMs));
                m.bench.link.stop();
                QVERIFY(m.bench.runUntil([&] { return m.session.state() == SessionState::Stopped; }, 1000));
                QVERIFY(m.clearAndTakeBack());
            } else {
                QVERIFY(m.feedWaitDone(bowl, atMouthMs(i)));
            }
            if (i == 4) { // a rest after the fifth bite; the next Feed goes on with the meal
                QVERIFY(m.session.rest().ok());
                m.bench.run(5000);
            }
        }

        QVERIFY(m.tracker.currentMeal().has_value());
        const MealRecord meal = *m.tracker.currentMeal();
        QCOMPARE(meal.startMs, mealStartMs);
        QCOMPARE(meal.bites.size(), std::size_t(10));
        QCOMPARE(meal.completedBites(), 8);
        QCOMPARE(meal.stops(), 2);
        QCOMPARE(meal.bitesOf(0), 5);
        QCOMPARE(meal.bitesOf(1), 5);
        QCOMPARE(meal.rests, 1);
        QVERIFY(meal.minutes(m.now()) > 1.0);
        for (int i = 0; i < 10; ++i) {
            const BiteRecord &bite = meal.bites[std::size_t(i)];
            QCOMPARE(bite.bowl, i % 2);
            QVERIFY(i == 0 || bite.startMs > meal.bites[std::size_t(i - 1)].startMs);
            if (!bite.completed)
                continue;
            for (double s : bite.phaseS)
                QVERIFY2(s > 0.1, qPrintable(QStringLiteral("bite %1").arg(i)));
            // Waiting runs from arrival to Done (one link round trip either side).
            QVERIFY2(std::abs(bite.waitedAtMouthS() - atMouthMs(i) / 1000.0) < 0.1,
                     qPrintable(QString::number(bite.waitedAtMouthS())));
            QVERIFY(bite.maxImuTiltDeg.has_value()); // the simulated arm has an IMU
            QVERIFY2(*bite.maxImuTiltDeg > 0.0 && *bite.maxImuTiltDeg < 45.0, qPrintable(QString::number(*bite.maxImuTiltDeg)));
        }
        QCOMPARE(meal.bites[2].pauses.size(), std::size_t(1));
        QCOMPARE(meal.bites[2].pauses[0].phase, CaregiverPhase::ToMouth);
        QVERIFY(std::abs(meal.bites[2].pauses[0].durationS - 2.0) < 0.1);
        QCOMPARE(meal.bites[4].pauses.size(), std::size_t(2));
        QCOMPARE(meal.bites[4].pauses[0].phase, CaregiverPhase::ToBowl);
        QCOMPARE(meal.bites[4].pauses[1].phase, CaregiverPhase::Returning);
        QVERIFY(std::abs(meal.bites[4].pauses[1].durationS - 1.5) < 0.1);
        // A pause counts in its step's time: bite 2 took two seconds longer to the mouth.
        QVERIFY(meal.bites[2].phaseS[2] - meal.bites[0].phaseS[2] > 1.9);
        QVERIFY(!meal.bites[6].completed);
        QCOMPARE(meal.bites[6].stop->phase, CaregiverPhase::Scooping);
        QCOMPARE(meal.bites[6].stop->by, StopSource::EscKey);
        QCOMPARE(meal.bites[6].phaseS[2], 0.0); // it never left for the mouth
        QCOMPARE(meal.bites[8].stop->phase, CaregiverPhase::Waiting);
        QCOMPARE(meal.bites[8].stop->by, StopSource::Firmware);

        // The log on disk holds the same, line by line.
        m.tracker.flush();
        const MealLogContents onDisk =
            parseMealLog(MealLogFile(m.tracker.logPath(QStringLiteral("Anna"))).readAll().value(), QStringLiteral("Anna"));
        QCOMPARE(onDisk.skippedLines, 0);
        QCOMPARE(onDisk.meals.size(), std::size_t(1));
        QCOMPARE(onDisk.meals[0].startMs, meal.startMs);
        QVERIFY(!onDisk.meals[0].endMs);
        QCOMPARE(onDisk.meals[0].rests, 1);
        for (std::size_t i = 0; i < meal.bites.size(); ++i) {
            const BiteRecord &a = meal.bites[i];
            const BiteRecord &b = onDisk.meals[0].bites[i];
            QCOMPARE(b.startMs, a.startMs);
            QCOMPARE(b.bowl, a.bowl);
            QCOMPARE(b.completed, a.completed);
            QCOMPARE(b.phaseS, a.phaseS);
            QCOMPARE(b.pauses.size(), a.pauses.size());
            QCOMPARE(b.stop.has_value(), a.stop.has_value());
            QCOMPARE(b.maxImuTiltDeg, a.maxImuTiltDeg);
        }

        // The program restarted within 30 min: the same meal goes on.
        MealTracker restarted(m.session, m.bench.link, m.dir.path(), [&] { return m.now(); });
        QVERIFY(restarted.currentMeal().has_value());
        QCOMPARE(restarted.currentMeal()->bites.size(), std::size_t(10));
        QCOMPARE(restarted.currentMeal()->stops(), 2);
        QVERIFY(restarted.pastMeals().empty());
    }

    void endMealAndHalfAnHourWithoutFeedEndTheMeal()
    {
        MealBench m;
        QVERIFY(m.bench.connect());
        m.session.setProfile(test::taughtProfile());
        QSignalSpy changed(&m.tracker, &MealTracker::mealChanged);
        QVERIFY(m.feedWaitDone(0, 500));
        QVERIFY(changed.count() >= 2); // the bite began, the bite ended
        const qint64 firstEndMs = m.now();
        m.offsetMs += kMealIdleEndMs - 60000; // 29 min later: the same meal
        QVERIFY(m.feedWaitDone(1, 500));
        QCOMPARE(m.tracker.currentMeal()->bites.size(), std::size_t(2));
        QVERIFY(m.tracker.pastMeals().empty());
        const qint64 secondEndMs = m.now();
        QVERIFY(secondEndMs > firstEndMs);
        m.offsetMs += kMealIdleEndMs; // 30 min later: a new meal
        QVERIFY(m.feedWaitDone(0, 500));
        QCOMPARE(m.tracker.pastMeals().size(), std::size_t(1));
        QCOMPARE(m.tracker.pastMeals()[0].bites.size(), std::size_t(2));
        QCOMPARE(*m.tracker.pastMeals()[0].endMs, secondEndMs); // ended when its last bite did
        QCOMPARE(m.tracker.currentMeal()->bites.size(), std::size_t(1));

        m.tracker.endMeal();
        QVERIFY(!m.tracker.currentMeal());
        QCOMPARE(m.tracker.pastMeals().size(), std::size_t(2));
        QCOMPARE(*m.tracker.pastMeals()[1].endMs, m.now());
        m.tracker.flush();
        const MealLogContents onDisk =
            parseMealLog(MealLogFile(m.tracker.logPath(QStringLiteral("Anna"))).readAll().value(), QStringLiteral("Anna"));
        QCOMPARE(onDisk.meals.size(), std::size_t(2));
        QCOMPARE(onDisk.meals[0].endMs, m.tracker.pastMeals()[0].endMs);
        QCOMPARE(onDisk.meals[1].endMs, m.tracker.pastMeals()[1].endMs);

        // Another user has meals of their own; back to Anna, both of hers are there.
        m.session.setProfile(test::taughtProfile(QStringLiteral("Ben")));
        QVERIFY(m.tracker.pastMeals().empty());
        m.session.setProfile(test::taughtProfile());
        QCOMPARE(m.tracker.pastMeals().size(), std::size_t(2));
    }

    void fullDiskTurnsTheLogOffAndFeedGoesOn()
    {
        MealBench m;
        QVERIFY(m.bench.connect());
        m.session.setProfile(test::taughtProfile());
        QSignalSpy failed(&m.tracker, &MealTracker::loggingFailed);
        test::FileSizeLimit full(0);
        QVERIFY(full.active());
        QVERIFY(m.feedWaitDone(0, 500));
        m.tracker.flush();
        QCOMPARE(failed.count(), 1);
        QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("Anna.jsonl")));
        QVERIFY(!m.tracker.loggingEnabled());
        QVERIFY(m.feedWaitDone(1, 500)); // Feed works as before
        m.tracker.flush();
        QCOMPARE(failed.count(), 1);     // told once
        QCOMPARE(m.tracker.currentMeal()->bites.size(), std::size_t(2)); // still shown
    }
};

SPOONBOT_TEST_MAIN_CORE(TestMealTracker)
#include "tst_mealtracker.moc"
