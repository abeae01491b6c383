// What each planner phase name means: the caregiver's step, whether the spoon carries food,
// where a stop leaves it. Names that are no cycle phase mean nothing of these.

#include "common/testmain.h"
#include "cycle/feedingcycle.h"
#include "session/caregiverphase.h"

using namespace spoonbot;
using namespace spoonbot::session;

class TestCaregiverPhase : public QObject
{
    Q_OBJECT

private slots:
    void phaseNamesMap_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("step");
        QTest::addColumn<bool>("carrying");
        QTest::addColumn<int>("place");
        const auto row = [](const char *name, CaregiverPhase step, bool carrying, StopPlace place) {
            QTest::newRow(name) << QString::fromLatin1(name) << int(step) << carrying << int(place);
        };
        row("to_home", CaregiverPhase::ToBowl, false, StopPlace::Free);
        row("to_bowl", CaregiverPhase::ToBowl, false, StopPlace::Free);
        row("dip", CaregiverPhase::Scooping, false, StopPlace::InBowl);
        row("scoop", CaregiverPhase::Scooping, false, StopPlace::InBowl);
        row("lift", CaregiverPhase::Scooping, true, StopPlace::InBowl);
        row("transit", CaregiverPhase::ToMouth, true, StopPlace::Free);
        row("approach", CaregiverPhase::ToMouth, true, StopPlace::OnApproach);
        row("dwell", CaregiverPhase::Waiting, true, StopPlace::OnApproach);
        row("retreat", CaregiverPhase::Returning, false, StopPlace::OnApproach);
        row("return", CaregiverPhase::Returning, false, StopPlace::Free);
        row("segment_2", CaregiverPhase::None, false, StopPlace::Free);
        row("", CaregiverPhase::None, false, StopPlace::Free);
    }

    void phaseNamesMap()
    {
        QFETCH(QString, name);
        QFETCH(int, step);
        QFETCH(bool, carrying);
        QFETCH(int, place);
        const std::string phase = name.toStdString();
        QCOMPARE(int(caregiverPhaseOf(phase)), step);
        QCOMPARE(isCarryingPhase(phase), carrying);
        QCOMPARE(int(stopPlaceOf(phase)), place);
        const std::optional<CyclePhase> cycle = cyclePhaseFromName(phase);
        QCOMPARE(cycle.has_value(), step != int(CaregiverPhase::None));
        if (cycle)
            QCOMPARE(QString::fromLatin1(phaseName(*cycle)), name);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestCaregiverPhase)
#include "tst_caregiverphase.moc"
