// Every case of the Ruckig reference file (tests/data/ruckig-5dof-durations.csv): the
// duration equals Ruckig's time-optimal one to 1e-9 relative, no limit is exceeded (exact
// peaks and dense samples), the goal is reached. The cases the planner refuses, and why,
// are listed in tests/data/otg-known-failures.txt; a listed case must still be refused
// with the listed error code, so the list cannot go stale silently.

#include "common/testmain.h"
#include "otgtestsupport.h"
#include "trajectory/otgcasefile.h"
#include "trajectory/otgplanner.h"

#include <QtTest/QTest>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace spoonbot;
using namespace spoonbot::test;

namespace {

constexpr double kDurationTolerance = 1e-9; //!< relative
constexpr double kLimitTolerance = 1e-9;    //!< relative
constexpr double kEndTolerance = 1e-9;      //!< see OtgCheck::endError
constexpr int kSamples = 400;               //!< per joint and case

//! case id -> error code name the planner must refuse it with.
std::map<std::string, std::string> knownFailures()
{
    std::map<std::string, std::string> out;
    std::ifstream file(SPOONBOT_OTG_KNOWN_FAILURES);
    std::string line;
    while (std::getline(file, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream row(line);
        std::string id, code;
        row >> id >> code;
        out[id] = code;
    }
    return out;
}

} // namespace

class TestOtgReference : public QObject
{
    Q_OBJECT

private slots:
    void everyCaseMatchesTheReference()
    {
        const Result<std::vector<OtgCase>> cases = readOtgCases(SPOONBOT_OTG_REFERENCE_CSV);
        QVERIFY2(cases.ok(), cases.error().toString().c_str());
        QCOMPARE(static_cast<int>(cases->size()), 3000);
        const std::map<std::string, std::string> known = knownFailures();
        std::map<std::string, int> passed, total, refused;
        QStringList failures;
        int shorter = 0;
        double worstDuration = 0.0;
        for (const OtgCase &c : *cases) {
            ++total[c.kind];
            const Result<OtgTrajectory> r = planOtg(c.input);
            const auto listed = known.find(c.id);
            if (listed != known.end()) {
                if (r.ok() || errorCodeName(r.error().code) != listed->second || r.error().joint < 0)
                    failures << QString("case %1 is listed as refused (%2) but %3")
                                    .arg(QString::fromStdString(c.id), QString::fromStdString(listed->second),
                                         r.ok() ? QString("plans") : QString::fromStdString(r.error().toString()));
                ++refused[c.kind];
                continue;
            }
            if (!r.ok()) {
                failures << QString("case %1: %2").arg(QString::fromStdString(c.id), QString::fromStdString(r.error().toString()));
                continue;
            }
            const double rel = (r->durationS() - c.referenceDurationS) / c.referenceDurationS;
            worstDuration = std::max(worstDuration, std::abs(rel));
            shorter += rel < 0.0 ? 1 : 0;
            const OtgCheck check = checkOtg(*r, c.input, kSamples);
            if (std::abs(rel) > kDurationTolerance || check.limitExcess > kLimitTolerance || check.endError > kEndTolerance
                || check.durationError > kDurationTolerance) {
                failures << QString("case %1 (%2): duration %3 s vs %4 s (rel %5), limit excess %6 (%7), end error %8")
                                .arg(QString::fromStdString(c.id), QString::fromStdString(c.kind))
                                .arg(r->durationS(), 0, 'g', 17).arg(c.referenceDurationS, 0, 'g', 17).arg(rel)
                                .arg(check.limitExcess).arg(QString::fromStdString(check.worst)).arg(check.endError);
                continue;
            }
            ++passed[c.kind];
        }
        for (const char *kind : {"rest", "moving", "through"})
            qInfo("%s: %d/%d match the reference, %d refused as listed", kind, passed[kind], total[kind], refused[kind]);
        qInfo("worst relative duration difference %.3g; %d durations below the reference by rounding", worstDuration, shorter);
        QVERIFY2(failures.isEmpty(), qPrintable(QString::number(failures.size()) + " failures:\n" + failures.mid(0, 20).join('\n')));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestOtgReference)
#include "tst_otgreference.moc"
