// The Meal panel of the Feed screen, driven through the real window on the simulated robot:
// it counts bites, bowls and stops as the caregiver feeds, End meal moves the meal to the
// past meals, and the CSV it exports holds one row per bite as the log recorded it. Rest
// shows one big Continue meal that feeds again.

#include "caregiver/caregiverscreen.h"
#include "caregiver/mealpanel.h"
#include "common/testmain.h"
#include "feedhelpers.h"
#include "session/mealcsv.h"
#include "stopbar.h"

#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>

using namespace spoonbot;
using session::SessionState;

namespace {

//! 2026-12-20 12:00 UTC [ms since the epoch]: where the emulated clock starts.
constexpr qint64 kEpochMs = 1797768000000;

} // namespace

class TestMealPanel : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void panelCountsTheMealAndExportsIt()
    {
        test::ExampleBench bench;
        start(bench);
        if (QTest::currentTestFailed())
            return;
        CaregiverScreen *screen = bench.window->caregiver();
        MealPanel *panel = screen->mealPanel();
        session::FeedingSession &session = bench.context.session();
        session::UserProfile profile = *session.profile();
        profile.parameters.dwellS = 0.0;
        session.setProfile(profile);
        QCOMPARE(panel->summaryLabel()->text(), QStringLiteral("No meal in progress: the first Feed starts one."));
        QVERIFY(!panel->endMealButton()->isEnabled());

        const auto feedAndDone = [&](int bowl) {
            screen->selectBowl(bowl);
            QSignalSpy finished(&session, &session::FeedingSession::cycleFinished);
            QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
            if (!bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, test::kCycleBudgetMs))
                return false;
            bench.run(800);
            QTest::mouseClick(screen->doneButton(), Qt::LeftButton);
            return bench.runUntil([&] { return finished.count() == 1; }, test::kCycleBudgetMs);
        };
        for (int i = 0; i < 3; ++i)
            QVERIFY(feedAndDone(0)); // the example profile has one bowl
        // The fourth bite is stopped with STOP in transit, then taken back.
        QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
        QVERIFY(!panel->endMealButton()->isEnabled()); // not while a bite runs
        QVERIFY(!panel->exportButton()->isEnabled());
        QVERIFY(bench.runUntil([&] { return session.phase() == session::CaregiverPhase::ToMouth; }, test::kCycleBudgetMs));
        QTest::mouseClick(bench.window->stopBar()->stopButton(), Qt::LeftButton);
        bench.run(500);
        QTest::mouseClick(bench.window->stopBar()->clearButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Ready; }, 2000));
        QSignalSpy finished(&session, &session::FeedingSession::cycleFinished);
        QVERIFY(session.takeSpoonBack().ok());
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, test::kCycleBudgetMs));

        const session::MealRecord meal = *bench.context.meals().currentMeal();
        const int minutes = static_cast<int>(meal.minutes(bench.context.meals().nowMs()));
        QCOMPARE(panel->summaryLabel()->text(),
                 QStringLiteral("Bites: 4 · %1 min\nbowl 1: 4\nStops: 1").arg(minutes));
        QVERIFY(panel->endMealButton()->isEnabled());
        QCOMPARE(panel->pastMeals()->count(), 0);

        QTest::mouseClick(panel->endMealButton(), Qt::LeftButton);
        QCOMPARE(panel->summaryLabel()->text(), QStringLiteral("No meal in progress: the first Feed starts one."));
        QCOMPARE(panel->pastMeals()->count(), 1);
        QVERIFY2(panel->pastMeals()->item(0)->text().endsWith(QStringLiteral(" min · bites: 4 · stops: 1")),
                 qPrintable(panel->pastMeals()->item(0)->text()));

        QTemporaryDir out;
        const QString csvPath = out.filePath(QStringLiteral("meals.csv"));
        QVERIFY(panel->exportCsv(csvPath).ok());
        QFile csv(csvPath);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = csv.readAll().split('\n');
        QCOMPARE(rows.size(), 6); // header, 4 bites, the empty rest after the last line break
        QCOMPARE(rows[0].trimmed(), session::mealCsvColumns().join(QLatin1Char(',')).toUtf8());
        const QList<QByteArray> stopped = rows[4].trimmed().split(',');
        QCOMPARE(stopped[2], QByteArray("4"));          // bite
        QCOMPARE(stopped[4], QByteArray("1"));          // bowl
        QCOMPARE(stopped[5], QByteArray("no"));         // completed
        QCOMPARE(stopped[14], QByteArray("to_mouth"));  // stop_phase
        QCOMPARE(stopped[15], QByteArray("stop_button"));
        QCOMPARE(rows[1].split(',')[5], QByteArray("yes"));
        QVERIFY(panel->statusLabel()->text().endsWith(QStringLiteral("meals.csv (meals: 1)")));
    }

    void restShowsContinueMealWhichFeeds()
    {
        test::ExampleBench bench;
        start(bench);
        if (QTest::currentTestFailed())
            return;
        CaregiverScreen *screen = bench.window->caregiver();
        session::FeedingSession &session = bench.context.session();
        QSignalSpy finished(&session, &session::FeedingSession::cycleFinished);
        QTest::mouseClick(screen->feedButton(), Qt::LeftButton); // the example dwells 2 s
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, test::kCycleBudgetMs));
        QVERIFY(screen->restButton()->isVisible());
        QVERIFY(!screen->continueMealButton()->isVisible());

        QTest::mouseClick(screen->restButton(), Qt::LeftButton);
        QVERIFY(session.resting());
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Ready; }, test::kCycleBudgetMs));
        QVERIFY(!screen->feedButton()->isVisible());
        QVERIFY(!screen->restButton()->isVisible());
        QVERIFY(screen->continueMealButton()->isVisible());
        QCOMPARE(screen->primaryAction(), screen->continueMealButton());
        QCOMPARE(QApplication::focusWidget(), screen->continueMealButton());
        QCOMPARE(screen->reasonLabel()->text(), QStringLiteral("Resting. Press Continue meal when the person is ready."));
        QVERIFY(screen->mealPanel()->summaryLabel()->text().endsWith(QStringLiteral("Stops: 0 · Rests: 1")));

        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
        QCOMPARE(session.state(), SessionState::Moving);
        QVERIFY(!session.resting());
        QVERIFY(screen->feedButton()->isVisible());
        QVERIFY(!screen->continueMealButton()->isVisible());
        QVERIFY(bench.runUntil([&] { return finished.count() == 2; }, test::kCycleBudgetMs));
        QCOMPARE(bench.context.meals().currentMeal()->bites.size(), std::size_t(2)); // one meal
    }

private:
    //! The main window on the simulated robot, its meal log on the robot's clock.
    static void start(test::ExampleBench &bench)
    {
        QVERIFY(bench.installed);
        bench.context.meals().setClock([&bench] { return kEpochMs + qint64(bench.robot->nowMs()); });
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
    }
};

SPOONBOT_TEST_MAIN_GUI(TestMealPanel)
#include "tst_mealpanel.moc"
