// Engineering screen speed: an input change replans 4 profiles x 5 joints and refills the
// charts and the metrics table (target <= 16 ms, one frame); then the same plus painting.

#include "common/testmain.h"

#include "compare/comparisonmodel.h"
#include "engineering/engineeringscreen.h"
#include "robot/robotconfig.h"

#include <QtTest/QtTest>

using namespace spoonbot;

class BenchEngineering : public QObject
{
    Q_OBJECT
private slots:
    void replanFourProfilesAndUpdateCharts()
    {
        EngineeringScreen screen(defaultRobotModel());
        ComparisonInput input = screen.comparison().input();
        QCOMPARE(input.profiles.size(), std::size_t(4));
        double durationS = 6.0;
        QBENCHMARK {
            durationS = durationS == 6.0 ? 5.5 : 6.0; // a real change every iteration
            input.durationS = durationS;
            screen.comparison().setInput(input);
            screen.comparison().replanNow(); // emits replanned: charts and table refill
        }
        qInfo("planning and measuring alone: %.2f ms", screen.comparison().lastReplanMs());
    }

    void replanAndPaint()
    {
        EngineeringScreen screen(defaultRobotModel());
        screen.resize(1280, 760);
        ComparisonInput input = screen.comparison().input();
        double durationS = 6.0;
        QBENCHMARK {
            durationS = durationS == 6.0 ? 5.5 : 6.0;
            input.durationS = durationS;
            screen.comparison().setInput(input);
            screen.comparison().replanNow();
            screen.grab(); // what the user sees: layout and paint of all four charts
        }
    }
};

SPOONBOT_TEST_MAIN_GUI(BenchEngineering)
#include "tst_bench_engineering.moc"
