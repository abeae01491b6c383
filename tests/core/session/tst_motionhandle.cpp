// The handle of a motion (session/motion.h) on the simulated robot: it follows the played
// fraction, ends once — reached, stopped or failed, with the reason — and a refused plan
// gets no handle and leaves the last one as it was.

#include "common/testmain.h"
#include "core/link/simbench.h"
#include "link/executableplan.h"
#include "session/feedingsession.h"
#include "trajectory/planner.h"

#include <QSignalSpy>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

//! A 2 s quintic of joint 1 by `deltaDeg` from `fromDeg`.
ExecutablePlan moveFrom(const RobotModel &model, const JointVector &fromDeg, double deltaDeg)
{
    TrajectoryInput in;
    in.startDeg = fromDeg;
    in.goalDeg = fromDeg;
    in.goalDeg[0] += deltaDeg;
    in.profile = parseProfile("quintic").value();
    in.durationS = 2.0;
    in.limits = model.limits;
    return toExecutablePlan(planTrajectory(in).value());
}

} // namespace

class TestMotionHandle : public QObject
{
    Q_OBJECT

private slots:
    void aReachedMotionFollowsTheFirmwareToItsEnd()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        const ExecutablePlan plan = moveFrom(bench.model, session.holdingDeg(), 20.0);
        const auto motion = session.runPlan(plan);
        QVERIFY2(motion, motion ? "" : motion.error().message.c_str());
        const std::shared_ptr<const Motion> handle = *motion;
        QCOMPARE(session.motion(), handle);
        QCOMPARE(handle->outcome(), Motion::Outcome::Running);
        QCOMPARE(handle->durationS(), 2.0);
        QCOMPARE(handle->endDeg(), plan.at(2.0).q);
        std::vector<double> fractions;
        connect(handle.get(), &Motion::progressed, this, [&](double f) { fractions.push_back(f); });
        QSignalSpy ended(handle.get(), &Motion::ended);

        QVERIFY(bench.runUntil([&] { return ended.count() == 1; }, 5000));
        QCOMPARE(handle->outcome(), Motion::Outcome::Reached);
        QCOMPARE(handle->fraction(), 1.0);
        QVERIFY(handle->reason().isEmpty());
        QVERIFY2(fractions.size() >= 10, qPrintable(QString::number(fractions.size())));
        QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
        QVERIFY(fractions.front() < 0.1);
        QCOMPARE(session.holdingDeg(), handle->endDeg()); // the session knows where the arm is
        bench.run(1000);
        QCOMPARE(ended.count(), 1);
    }

    void aStoppedMotionSaysSo()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        const auto motion = session.runPlan(moveFrom(bench.model, session.holdingDeg(), 20.0));
        QVERIFY(motion);
        const std::shared_ptr<const Motion> handle = *motion;
        bench.run(800);
        QVERIFY(handle->fraction() > 0.1 && handle->fraction() < 0.9);
        session.stop();
        QCOMPARE(handle->outcome(), Motion::Outcome::Stopped);
        QVERIFY(handle->reason().contains(QStringLiteral("STOP")));
        const double fraction = handle->fraction();
        bench.run(3000);
        QCOMPARE(handle->outcome(), Motion::Outcome::Stopped);
        QCOMPARE(handle->fraction(), fraction);
    }

    void aLostLinkFailsTheMotionWithTheReason()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        const auto motion = session.runPlan(moveFrom(bench.model, session.holdingDeg(), 20.0));
        QVERIFY(motion);
        bench.run(500);
        bench.link.disconnectFrom();
        QCOMPARE((*motion)->outcome(), Motion::Outcome::Failed);
        QVERIFY(!(*motion)->reason().isEmpty());
    }

    void aRefusedPlanGetsNoHandle()
    {
        test::SimBench bench;
        FeedingSession session(bench.link, bench.model);
        QVERIFY(bench.connect());
        const auto first = session.runPlan(moveFrom(bench.model, session.holdingDeg(), 5.0));
        QVERIFY(first);
        QVERIFY(bench.runUntil([&] { return (*first)->outcome() == Motion::Outcome::Reached; }, 5000));

        JointVector away = session.holdingDeg();
        away[2] += 10.0;
        const auto refused = session.runPlan(moveFrom(bench.model, away, 5.0));
        QVERIFY(!refused);
        QVERIFY2(refused.error().message.find("must start within 0.5 deg") != std::string::npos,
                 refused.error().message.c_str());
        QCOMPARE(session.motion(), *first);
        QCOMPARE((*first)->outcome(), Motion::Outcome::Reached);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestMotionHandle)
#include "tst_motionhandle.moc"
