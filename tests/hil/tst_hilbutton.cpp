// The wired STOP button on the real firmware (emulated ATmega2560, avr/stopbutton.h): the
// harness opens and closes the button's contact in emulated time. Pressing it or cutting
// its wire holds within 1 ms of the edge, with the host frozen; bouncing never delays the
// hold; the hold stays latched until the button is released (debounced) AND the host
// sends CLEAR; pressed at power-on, the arm never moves. Hold times are printed.

#include "hiltestsupport.h"
#include "holdlatency.h"
#include "common/testmain.h"

using namespace spoonbot::test;

namespace {
constexpr double kFrameUs = 20000.0; //!< [us] servo period
constexpr double kBoundUs = 1000.0;  //!< [us] issue #16: hold within 1 ms
constexpr double kReleaseUs = 50000.0; //!< [us] the firmware's release debounce

bool buttonFlag(const proto::Status &s)
{
    return (s.flags & proto::kFlagStopButton) != 0;
}
} // namespace

class TestHilButton : public QObject
{
    Q_OBJECT

private slots:
    void cleanup() { m_session.reset(); }

    void pressHoldsWithinOneMillisecond_data();
    void pressHoldsWithinOneMillisecond();
    void bouncingReleaseIsDebouncedAndNeedsClear();
    void pressedAtPowerOnNeverMoves();

private:
    //! Starts, configures and streams a ramp that moves every frame.
    void startMoving();
    //! Opens the contact with `command`; returns the first edge's time [us], -1 if none.
    double press(const QByteArray &command);
    //! The session's reply to CLEAR.
    std::optional<proto::Nak> clearNak();

    std::unique_ptr<HilSession> m_session;
};

void TestHilButton::startMoving()
{
    HIL_START(m_session);
    QVERIFY(m_session->configureAll(roomyConfig()));
    m_session->setHeartbeat(true);
    QVERIFY(m_session->stream(ramp(int(m_session->hello().bufferSetpoints), 20), 0, 8));
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + 100000.0));
}

double TestHilButton::press(const QByteArray &command)
{
    const qsizetype edgesBefore = m_session->buttonEvents().size();
    m_session->command(command);
    if (!QTest::qWaitFor([&] { return m_session->buttonEvents().size() > edgesBefore; },
                         HilSession::kWaitMs))
        return -1.0;
    return m_session->buttonEvents()[edgesBefore].tUs;
}

std::optional<proto::Nak> TestHilButton::clearNak()
{
    const auto reply = m_session->waitReply(m_session->sendCommand(proto::MsgType::Clear));
    return reply ? unpackFrame<proto::Nak>(*reply) : std::nullopt;
}

void TestHilButton::pressHoldsWithinOneMillisecond_data()
{
    QTest::addColumn<QByteArray>("command");
    QTest::addColumn<double>("openForUs"); //!< [us] how long the contact stays open before CLEAR
    QTest::newRow("press") << QByteArray("button open") << 0.0;
    // Electrically a press that never ends: the open contact must keep it latched.
    QTest::newRow("wire cut") << QByteArray("button open") << 1e6;
    QTest::newRow("bouncing press, 7 edges 0.3 ms apart") << QByteArray("button bounce 7 300") << 0.0;
}

void TestHilButton::pressHoldsWithinOneMillisecond()
{
    QFETCH(QByteArray, command);
    QFETCH(double, openForUs);
    startMoving();
    if (QTest::currentTestFailed())
        return;
    m_session->setHeartbeat(false); // the host froze: the button alone must stop the arm
    const double edgeUs = press(command);
    QVERIFY(edgeUs > 0.0);
    QVERIFY(m_session->waitUntilUs(edgeUs + 5 * kFrameUs));
    const double lastNewUs = lastChangeUs(m_session->pwm()) - edgeUs;
    qInfo("STOP button edge -> start of the last frame with a new width: %.3f ms", lastNewUs / 1000.0);
    QVERIFY2(lastNewUs <= kBoundUs,
             qPrintable(QStringLiteral("a frame starting %1 ms after the edge had a new width")
                            .arg(lastNewUs / 1000.0)));
    QVERIFY2(lastNewUs > -kFrameUs - kBoundUs, "the arm was moving when the button was pressed");
    for (int j = 0; j < proto::kJointCount; ++j)
        QVERIFY(m_session->pulseAt(j, m_session->nowUs()) > 0.0); // held, not dropped
    m_session->setHeartbeat(true); // the host is back: STATUS comes while it is connected

    // STOPPED, reported, and CLEAR refused while the contact is open (a cut wire stays so).
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + openForUs));
    const auto stopped = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
        return s.state == proto::State::Stopped && buttonFlag(s);
    });
    QVERIFY(stopped);
    QCOMPARE(stopped->bufferFill, uint8_t{0});
    const auto refused = clearNak();
    QVERIFY(refused);
    QCOMPARE(refused->error, proto::Code::StopButton);
    QCOMPARE(refused->state, proto::State::Stopped);
}

void TestHilButton::bouncingReleaseIsDebouncedAndNeedsClear()
{
    startMoving();
    if (QTest::currentTestFailed())
        return;
    QVERIFY(press("button open") > 0.0);
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + 100000.0));

    // Released with 39 edges 5 ms apart (190 ms): the pin is low between them, but each
    // edge restarts the debounce, so CLEAR is refused until 50 ms after the last one.
    constexpr int kEdges = 39;
    const double firstUs = press("button bounce 39 5000");
    QVERIFY(firstUs > 0.0);
    const qint64 clearByte = m_session->bytesSent();
    const auto early = m_session->waitReply(m_session->sendCommand(proto::MsgType::Clear));
    QVERIFY(early);
    const double lastEdgeUs = firstUs + (kEdges - 1) * 5000.0;
    const double clearUs = m_session->earliestArrivalUs(clearByte);
    QVERIFY2(clearUs < lastEdgeUs, "CLEAR must reach the board during the bounce");
    const auto nak = unpackFrame<proto::Nak>(*early);
    QVERIFY2(nak && nak->error == proto::Code::StopButton,
             qPrintable(QStringLiteral("CLEAR %1 ms into the bouncing release was accepted")
                            .arg((clearUs - firstUs) / 1000.0)));
    QVERIFY(m_session->waitUntilUs(lastEdgeUs + kReleaseUs + kFrameUs));
    QVERIFY(m_session->buttonEvents().last().open == false);

    // Released, but still latched: nothing moves until the host clears.
    const auto released = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
        return !buttonFlag(s);
    });
    QVERIFY(released);
    QCOMPARE(released->state, proto::State::Stopped);
    const auto start = m_session->waitReply(m_session->sendCommand(proto::MsgType::Start));
    QVERIFY(start && unpackFrame<proto::Nak>(*start));
    const auto cleared = m_session->waitReply(m_session->sendCommand(proto::MsgType::Clear));
    QVERIFY(cleared && unpackFrame<proto::Ack>(*cleared));
    const double clearedUs = m_session->nowUs();
    QVERIFY(m_session->stream(ramp(16, 20), 0, 8));
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + 100000.0));
    QVERIFY2(lastChangeUs(m_session->pwm()) > clearedUs, "moves again after release and CLEAR");
}

void TestHilButton::pressedAtPowerOnNeverMoves()
{
    m_session = std::make_unique<HilSession>();
    QString why;
    if (!m_session->start(&why, {QStringLiteral("--button-open")}))
        QFAIL(qPrintable(why));
    const auto stopped = m_session->waitStatus(0, [](const proto::Status &s) {
        return s.state == proto::State::Stopped && buttonFlag(s);
    });
    QVERIFY(stopped);
    QVERIFY(!(stopped->flags & proto::kFlagServosPowered));
    const auto refused = clearNak();
    QVERIFY(refused);
    QCOMPARE(refused->error, proto::Code::StopButton);
    const auto start = m_session->waitReply(m_session->sendCommand(proto::MsgType::Start));
    QVERIFY(start);
    const auto nak = unpackFrame<proto::Nak>(*start);
    QVERIFY(nak);
    QCOMPARE(nak->error, proto::Code::Stopped);
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + 200000.0));
    for (const PwmEvent &e : m_session->pwm())
        QCOMPARE(e.pulseUs, 0.0); // not one pulse: the servos stay unpowered

    // Released: CLEAR then works, as after any STOP.
    QVERIFY(press("button closed") > 0.0);
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + kReleaseUs + kFrameUs));
    const auto cleared = m_session->waitReply(m_session->sendCommand(proto::MsgType::Clear));
    QVERIFY(cleared && unpackFrame<proto::Ack>(*cleared));
}

SPOONBOT_TEST_MAIN_CORE(TestHilButton)
#include "tst_hilbutton.moc"
