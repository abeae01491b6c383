// Fault injection between the link and the simulated robot (drop, corrupt, duplicate,
// delay, a cut cable) and robots that are not spoonbot firmware: no unintended motion,
// errors surfaced once, a reconnect restores a clean state.

#include "faultytransport.h"
#include "simbench.h"

#include "common/plannedmove.h"
#include "common/testmain.h"
#include "link/fixedpoint.h"
#include "protocol/frameencoder.h"

#include <QSignalSpy>
#include <QTimer>

#include <random>

using namespace spoonbot;
using namespace spoonbot::link;
using namespace spoonbot::sim;
using spoonbot::test::FaultRates;
using spoonbot::test::FaultyTransport;
using spoonbot::test::plannedMove;
using spoonbot::test::SimBench;

namespace {

JointVector target()
{
    JointVector q;
    q << 45.0, 120.0, 30.0, -20.0, -50.0;
    return q;
}

//! A bench whose transport goes through a FaultyTransport; `faults` is the live one.
struct FaultyBench
{
    explicit FaultyBench(std::uint32_t seed)
        : bench([this, seed](std::unique_ptr<Transport> inner) {
              auto faulty = std::make_unique<FaultyTransport>(
                  std::move(inner), [this] { return static_cast<qint64>(bench.robot->nowMs()); }, seed);
              faults = faulty.get();
              return faulty;
          })
    {
        bench.everyMs = [this] {
            if (faults)
                faults->pump();
        };
    }
    SimBench bench;
    FaultyTransport *faults = nullptr;
};

//! A "robot" that is not spoonbot firmware: silence, garbage, or a HELLO of another version.
class ForeignTransport : public Transport
{
public:
    enum class Kind { Silent, Garbage, OtherVersion };
    explicit ForeignTransport(Kind kind) : m_kind(kind) {}

    bool open(TransportFailure &, QString &) override
    {
        m_open = true;
        QTimer::singleShot(0, this, [this] { talk(); });
        return true;
    }
    void close() override { m_open = false; }
    bool isOpen() const override { return m_open; }
    void write(const QByteArray &bytes) override { written += bytes.size(); }

    int written = 0; //!< [bytes] the link sent

private:
    void talk()
    {
        if (!m_open)
            return;
        if (m_kind == Kind::Garbage) {
            QByteArray noise;
            for (int i = 0; i < 64; ++i)
                noise.append(static_cast<char>(m_random() & 0xFF));
            emit bytesReceived(noise);
            QTimer::singleShot(0, this, [this] { talk(); });
        } else if (m_kind == Kind::OtherVersion) {
            proto::Hello hello;
            hello.protocolVersion = static_cast<std::uint8_t>(proto::kProtocolVersion + 1);
            hello.bufferSetpoints = 64;
            hello.bufferBytes = 255;
            std::uint8_t wire[proto::kMaxWireFrameBytes];
            const auto length = proto::encodeMessage(hello, 0, wire, sizeof wire);
            emit bytesReceived(QByteArray(reinterpret_cast<const char *>(wire), length));
        }
    }

    Kind m_kind;
    bool m_open = false;
    std::mt19937 m_random{7};
};

} // namespace

class TestLinkFaults : public QObject
{
    Q_OBJECT

private slots:
    void faultsNeverMoveTheRobotOffThePlan_data()
    {
        QTest::addColumn<double>("drop");
        QTest::addColumn<double>("corrupt");
        QTest::addColumn<double>("duplicate");
        QTest::addColumn<double>("delay");
        QTest::newRow("dropped bytes") << 0.003 << 0.0 << 0.0 << 0.0;
        QTest::newRow("corrupted bytes") << 0.0 << 0.003 << 0.0 << 0.0;
        QTest::newRow("duplicated bytes") << 0.0 << 0.0 << 0.003 << 0.0;
        QTest::newRow("delayed chunks") << 0.0 << 0.0 << 0.0 << 0.05;
        QTest::newRow("everything") << 0.002 << 0.002 << 0.002 << 0.02;
    }
    void faultsNeverMoveTheRobotOffThePlan()
    {
        QFETCH(double, drop);
        QFETCH(double, corrupt);
        QFETCH(double, duplicate);
        QFETCH(double, delay);
        FaultyBench f(spoonbot::test::propertySeed());
        SimBench &bench = f.bench;
        QVERIFY(bench.connect());
        const FaultRates rates{drop, corrupt, duplicate, delay, 150}; // past the 100 ms reply timeout
        f.faults->setRates(rates, rates);

        const ExecutablePlan plan = plannedMove(bench.model, bench.model.homeDeg, target(), 4.0);
        const std::vector<JointVector> samples = samplePositions(plan, 0.02);
        // Every pose the firmware commands must be a plan setpoint, never going back.
        std::size_t reached = 0;
        bool offPlan = false;
        QObject::connect(bench.robot.get(), &SimulatedRobot::servoTicked, [&] {
            if (!bench.robot->servosPowered())
                return;
            const JointVector q = bench.robot->commandedDeg();
            std::size_t k = reached;
            while (k < samples.size() && (q - samples[k].unaryExpr([](double v) { return fromCdeg(toCdeg(v)); }))
                                                 .cwiseAbs()
                                                 .maxCoeff()
                                             > 1e-9)
                ++k;
            if (k == samples.size())
                offPlan = true;
            else
                reached = k;
        });
        QSignalSpy finished(&bench.link, &RobotLink::finished);
        QVERIFY(bench.link.execute(plan).ok());
        bench.runUntil([&] { return finished.count() == 1 || bench.link.state() == LinkState::Faulted
                                    || bench.link.state() == LinkState::Disconnected; },
                       12000);
        QVERIFY(!offPlan);
        QVERIFY(f.faults->faultsInjected() > 0);
        const LinkCounters host = bench.link.counters();
        const Telemetry fw = bench.link.lastTelemetry();
        const int surfaced = host.naks + host.replyTimeouts + host.rxCrcErrors + host.rxFramingErrors
                             + host.rxMessageErrors + fw.fwRxCrcErrors + fw.fwRxFramingErrors + fw.fwRxMessageErrors;
        QVERIFY2(surfaced > 0, "injected faults must show in the counters");
        qInfo("faults injected %d; naks %d, reply timeouts %d, host crc %d, resent setpoints %d, finished %d, "
              "state %s, fw fault %s",
              f.faults->faultsInjected(), host.naks, host.replyTimeouts, host.rxCrcErrors, host.resentSetpoints,
              int(finished.count()), qPrintable(stateName(bench.link.state())), proto::codeName(fw.fault));

        // A clean reconnect restores a known state and plans run again.
        f.faults->setRates(FaultRates{}, FaultRates{});
        bench.link.disconnectFrom();
        bench.run(100);
        QVERIFY(bench.connect());
        QSignalSpy again(&bench.link, &RobotLink::finished);
        QVERIFY(bench.link.execute(plannedMove(bench.model, bench.robot->commandedDeg(), bench.model.homeDeg, 2.0)).ok());
        QVERIFY(bench.runUntil([&] { return again.count() == 1; }, 4000));
        QCOMPARE(again.first().first().value<PlanSummary>().planUnderruns, 0);
    }

    void aLostStopIsNotResentAfterANewerClear()
    {
        // STOP's reply is lost; a STATUS shows the stop, the user clears, and CLEAR's reply
        // marks the older STOP lost. Resending it then would stop the arm again behind the
        // user's back: only the newest state command may be resent.
        FaultyBench f(spoonbot::test::propertySeed());
        SimBench &bench = f.bench;
        QVERIFY(bench.connect());
        QSignalSpy statuses(&bench.link, &RobotLink::telemetry);
        QVERIFY(bench.runUntil([&] { return statuses.count() > 0; }, 200));
        bench.run(50); // half way to the next STATUS, so it comes before STOP's reply timeout
        FaultRates mute;
        mute.dropPerByte = 1.0;
        f.faults->setRates(FaultRates{}, mute);
        bench.link.stop();
        QVERIFY(bench.runUntil([&] { return bench.robot->firmwareState() == proto::State::Stopped; }, 10));
        bench.run(2);
        f.faults->setRates(FaultRates{}, FaultRates{});
        QVERIFY(bench.runUntil([&] { return bench.link.state() == LinkState::Stopped; }, 60));
        bench.link.clearFault();
        QVERIFY(bench.runUntil([&] { return bench.link.state() == LinkState::Ready; }, 60));
        bench.run(500);
        QCOMPARE(bench.robot->firmwareState(), proto::State::Idle);
        QCOMPARE(bench.link.state(), LinkState::Ready);
    }

    void aCutCableHoldsTheRobotAndDisconnectsOnce()
    {
        FaultyBench f(spoonbot::test::propertySeed());
        SimBench &bench = f.bench;
        QVERIFY(bench.connect());
        QSignalSpy disconnected(&bench.link, &RobotLink::disconnected);
        QSignalSpy errors(&bench.link, &RobotLink::errorOccurred);
        QVERIFY(bench.link.execute(plannedMove(bench.model, bench.model.homeDeg, target(), 4.0)).ok());
        bench.run(1500);
        f.faults->sever();
        const std::uint32_t cutMs = bench.robot->nowMs();
        QVERIFY(bench.runUntil([&] { return bench.robot->firmwareState() == proto::State::Fault; }, 400));
        const std::uint32_t holdMs = bench.robot->nowMs() - cutMs;
        qInfo("cable cut -> firmware holds after %u ms emulated", holdMs);
        QVERIFY(holdMs <= 300 + 20);
        const JointVector held = bench.robot->commandedDeg();
        bench.run(3000);
        QCOMPARE(bench.robot->commandedDeg(), held);
        QCOMPARE(disconnected.count(), 1);
        QCOMPARE(bench.link.state(), LinkState::Disconnected);
        QVERIFY2(errors.count() <= 2, qPrintable(QString::number(errors.count()))); // fault, then silence
    }

    void aPortWithoutSpoonbotFirmwareFailsClearly_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("expected");
        QTest::newRow("silent") << int(ForeignTransport::Kind::Silent) << int(LinkErrorKind::NoFirmware);
        QTest::newRow("garbage") << int(ForeignTransport::Kind::Garbage) << int(LinkErrorKind::NoFirmware);
        QTest::newRow("other protocol") << int(ForeignTransport::Kind::OtherVersion)
                                        << int(LinkErrorKind::VersionMismatch);
    }
    void aPortWithoutSpoonbotFirmwareFailsClearly()
    {
        QFETCH(int, kind);
        QFETCH(int, expected);
        qint64 clockMs = 0;
        ForeignTransport *port = nullptr;
        RobotLink link([&](const QString &) {
            auto t = std::make_unique<ForeignTransport>(ForeignTransport::Kind(kind));
            port = t.get();
            return t;
        });
        link.setClock([&] { return clockMs; });
        QSignalSpy errors(&link, &RobotLink::errorOccurred);
        QSignalSpy disconnected(&link, &RobotLink::disconnected);
        link.connectTo(QStringLiteral("/dev/ttyACM9"), defaultRobotModel());
        QCOMPARE(link.state(), LinkState::Connecting);
        for (; clockMs < 6000; clockMs += 10) {
            QCoreApplication::processEvents();
            link.service();
        }
        QCOMPARE(errors.count(), 1);
        QCOMPARE(int(errors.first().first().value<LinkError>().kind), expected);
        QCOMPARE(disconnected.count(), 1);
        QCOMPARE(link.state(), LinkState::Disconnected);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestLinkFaults)
#include "tst_linkfaults.moc"
