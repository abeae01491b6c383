// The meal CSV, exactly: header, one row per bite, ISO times, a stopped bite's phase and
// source, an empty tilt without IMU, a profile name with a comma quoted.

#include "common/testmain.h"
#include "session/mealcsv.h"

using namespace spoonbot;
using namespace spoonbot::session;

class TestMealCsv : public QObject
{
    Q_OBJECT

private slots:
    void bitesBecomeRows()
    {
        MealRecord meal;
        meal.profile = QStringLiteral("Anna, bed");
        meal.startMs = 1797757200000; // 2026-12-20T09:00:00Z
        BiteRecord first;
        first.startMs = meal.startMs;
        first.bowl = 0;
        first.completed = true;
        first.phaseS = {3.25, 4.0, 5.5, 2.126, 6.0};
        first.pauses = {{CaregiverPhase::ToMouth, 1.5}, {CaregiverPhase::Returning, 0.5}};
        first.maxImuTiltDeg = 7.26;
        BiteRecord second;
        second.startMs = meal.startMs + 61000;
        second.bowl = 2;
        second.phaseS = {3.0, 1.0, 0.0, 0.0, 0.0};
        second.stop = BiteStop{CaregiverPhase::Scooping, StopSource::StopButton};
        meal.bites = {first, second};

        const QByteArray expected =
            "profile,meal_start,bite,bite_start,bowl,completed,to_bowl_s,scooping_s,to_mouth_s,waiting_s,returning_s,"
            "waited_at_mouth_s,pauses,paused_s,stop_phase,stopped_by,max_imu_tilt_deg\r\n"
            "\"Anna, bed\",2026-12-20T09:00:00Z,1,2026-12-20T09:00:00Z,1,yes,3.25,4.00,5.50,2.13,6.00,2.13,2,2.00,,,7.3\r\n"
            "\"Anna, bed\",2026-12-20T09:00:00Z,2,2026-12-20T09:01:01Z,3,no,3.00,1.00,0.00,0.00,0.00,0.00,0,0.00,"
            "scooping,stop_button,\r\n";
        QCOMPARE(mealsToCsv({meal}), expected);
    }

    void noMealsIsTheHeaderAlone()
    {
        QCOMPARE(mealsToCsv({}), mealCsvColumns().join(QLatin1Char(',')).toUtf8() + "\r\n");
        QCOMPARE(mealCsvColumns().size(), 17);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestMealCsv)
#include "tst_mealcsv.moc"
