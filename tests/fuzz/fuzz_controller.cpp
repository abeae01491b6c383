// libFuzzer target: programs of host frames, raw bytes and passing time (controllerops.h)
// run the portable controller (firmware/logic) on the test board, and after every byte,
// every millisecond and every servo tick the rules of PROTOCOL.md are checked:
// - one reply per delimited frame, echoing seq and type when the frame is intact;
// - state changes only as the state table allows, by an ACKed command or host silence;
// - commanded angles change only at a RUNNING tick, by at most the slew limit, inside the
//   angle limits; pulses follow the calibration and step no more than the slew allows;
// - STOP, PAUSE, FAULT and IDLE hold; RUNNING never outlives 300 ms of host silence.
// A broken rule prints which and traps, so libFuzzer keeps the input.

#include "controllerops.h"
#include "fakeplatform.h"
#include "logic/controller.h"
#include "logic/safety.h"
#include "logic/servo.h"
#include "logic/settings.h"
#include "protocol/frameencoder.h"
#include "protocol/messages.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

using proto::MsgType;
using proto::State;
using spoonbot::fuzz::Op;

void require(bool condition, const char *rule)
{
    if (condition)
        return;
    std::fprintf(stderr, "controller rule broken: %s\n", rule);
    __builtin_trap();
}

//! The state an ACKed host command leads to (PROTOCOL.md, States).
State afterAck(uint8_t type, State before)
{
    switch (static_cast<MsgType>(type)) {
    case MsgType::Start: return before == State::Idle ? State::Running : before;
    case MsgType::Pause: return before == State::Running ? State::Paused : before;
    case MsgType::Resume: return before == State::Paused ? State::Running : before;
    case MsgType::Stop: return State::Stopped;
    case MsgType::Clear: return before == State::Running ? before : State::Idle;
    default: return before;
    }
}

//! Largest pulse change per frame the slew limit allows [0.5 us ticks]: the step in
//! angle times the scale, plus one tick of rounding.
uint32_t maxPulseStep(const proto::JointConfig &config)
{
    const uint32_t step = static_cast<uint32_t>(fw::safety_maxStepCdeg(config));
    return (config.usPerDegX100 * step + 4999) / 5000 + 1;
}

class Harness
{
public:
    //! Powers the board up, its EEPROM blank or holding a valid settings block.
    explicit Harness(bool storedSettings);

    void run(const uint8_t *data, size_t size);

private:
    struct Snapshot
    {
        State state = State::Idle;
        std::array<int16_t, proto::kJointCount> commandedCdeg{};
        std::array<uint16_t, proto::kJointCount> pulses{};
        size_t replies = 0;
        int refusedSends = 0;
    };
    Snapshot snapshot();
    void feed(uint8_t byte);
    void checkFrame(const Snapshot &before, const Snapshot &after, proto::FrameDecoder::Result result);
    void millisecond();
    void tick();
    bool heardWithinMs(uint32_t ms) const { return m_heard && m_platform.nowMs - m_heardMs < ms; }

    spoonbot::test::FakePlatform m_platform;
    fw::Controller m_controller{m_platform};
    proto::FrameDecoder m_shadow; //!< decodes what the controller is fed
    Snapshot m_atBoundary;        //!< after the last delimiter or time step
    bool m_heard = false;         //!< an intact host frame arrived
    uint32_t m_heardMs = 0;       //!< [ms] when the last one did
    std::array<uint16_t, proto::kJointCount> m_lastTickPulses{}; //!< [0.5 us]
};

Harness::Harness(bool storedSettings)
{
    if (storedSettings) {
        fw::settings_t settings;
        fw::settings_defaults(settings);
        fw::settings_store(m_platform, settings);
    }
    m_controller.begin();
    m_atBoundary = snapshot();
}

Harness::Snapshot Harness::snapshot()
{
    Snapshot s;
    s.state = m_controller.state();
    for (uint8_t j = 0; j < proto::kJointCount; ++j)
        s.commandedCdeg[j] = m_controller.commandedCdeg(j);
    s.pulses = m_platform.pulses;
    s.replies = m_platform.replies.size();
    s.refusedSends = m_platform.refusedSends;
    return s;
}

void Harness::run(const uint8_t *data, size_t size)
{
    size_t at = 0;
    while (at < size) {
        const Op op = static_cast<Op>(data[at++] % spoonbot::fuzz::kOpCount);
        if (op == Op::Frame && at + 3 <= size) {
            const uint8_t type = data[at];
            const uint8_t seq = data[at + 1];
            const uint8_t length = static_cast<uint8_t>(data[at + 2] % (proto::kMaxBodyBytes + 1));
            at += 3;
            if (at + length > size)
                return;
            uint8_t wire[proto::kMaxWireFrameBytes];
            const uint16_t bytes = proto::encodeFrame(static_cast<MsgType>(type), seq, data + at, length,
                                                      wire, sizeof wire);
            at += length;
            for (uint16_t i = 0; i < bytes; ++i)
                feed(wire[i]);
        } else if (op == Op::Raw && at + 1 <= size) {
            const uint8_t length = data[at++];
            if (at + length > size)
                return;
            for (uint8_t i = 0; i < length; ++i)
                feed(data[at + i]);
            at += length;
        } else if (op == Op::Wait && at + 1 <= size) {
            for (int ms = 0; ms <= data[at]; ++ms)
                millisecond();
            ++at;
        } else if (op == Op::Board && at + 1 <= size) {
            m_platform.imuOk = (data[at] & spoonbot::fuzz::kBoardImu) != 0;
            m_platform.txSpace = (data[at] & spoonbot::fuzz::kBoardTxFull) != 0 ? 0 : 1024;
            ++at;
        } else {
            return;
        }
    }
}

void Harness::feed(uint8_t byte)
{
    // Checked at each delimiter against the last one: bytes inside a frame must do nothing
    // (no reply, no state, no motion), so any effect shows there.
    const proto::FrameDecoder::Result result = m_shadow.feed(byte);
    m_controller.receive(byte);
    if (result == proto::FrameDecoder::Result::Pending)
        return;
    const Snapshot after = snapshot();
    require(after.commandedCdeg == m_atBoundary.commandedCdeg, "bytes never move a joint");
    require(after.pulses == m_atBoundary.pulses, "bytes never change a pulse");
    checkFrame(m_atBoundary, after, result);
    m_atBoundary = after;
}

void Harness::checkFrame(const Snapshot &before, const Snapshot &after, proto::FrameDecoder::Result result)
{
    const bool dropped = after.refusedSends == before.refusedSends + 1;
    require(after.replies + (dropped ? 1 : 0) == before.replies + 1, "exactly one reply per frame");
    const proto::Frame &frame = m_shadow.frame();
    if (m_shadow.intact() && frame.type >= 0x10 && frame.type <= 0x18) {
        m_heard = true;
        m_heardMs = m_platform.nowMs;
    }
    const bool isStop = static_cast<MsgType>(frame.type) == MsgType::Stop;
    if (!m_shadow.intact() || (result == proto::FrameDecoder::Result::Error && !isStop))
        require(after.state == before.state, "a rejected frame changes no state (STOP is never rejected)");
    if (dropped) {
        require(after.state == before.state || after.state == afterAck(frame.type, before.state),
                "a command whose reply was dropped acts as if ACKed or not at all");
        return;
    }
    const spoonbot::test::Reply &reply = m_platform.replies.back();
    if (!m_shadow.intact()) {
        require(reply.type == static_cast<uint8_t>(MsgType::Nak) && reply.seq == 0
                    && reply.body.size() == proto::Nak::kBodyBytes && reply.body[0] == 0
                    && reply.body[1] == static_cast<uint8_t>(m_shadow.error()),
                "a damaged frame gets an anonymous NAK with the decoder's error");
        return;
    }
    require(reply.seq == frame.seq, "the reply to an intact frame echoes its seq");
    switch (static_cast<MsgType>(reply.type)) {
    case MsgType::Ack:
        require(reply.body[0] == frame.type, "ACK names the acked type");
        require(after.state == afterAck(frame.type, before.state), "an ACKed command's state change");
        return;
    case MsgType::Nak:
        require(reply.body[0] == frame.type, "NAK of an intact frame names its type");
        require(!isStop, "STOP is always accepted");
        require(after.state == before.state, "a NAKed frame changes no state");
        return;
    case MsgType::Hello:
        require(static_cast<MsgType>(frame.type) == MsgType::HelloRequest, "HELLO answers HELLO_REQUEST");
        break;
    case MsgType::ConfigAck:
        require(static_cast<MsgType>(frame.type) == MsgType::Config, "CONFIG_ACK answers CONFIG");
        require(before.state == State::Idle, "CONFIG only in IDLE");
        break;
    default:
        require(false, "a reply is ACK, NAK, HELLO or CONFIG_ACK");
    }
    require(after.state == before.state, "HELLO and CONFIG change no state");
}

void Harness::millisecond()
{
    ++m_platform.nowMs;
    const bool tickDue = m_platform.nowMs % proto::kServoPeriodMs == 0;
    if (tickDue)
        tick();
    // Between ticks a poll has nothing to do but time host silence: poll every millisecond
    // only in the servo period before the deadline (speed).
    else if (m_controller.state() != State::Running
             || heardWithinMs(proto::kHostTimeoutMs - proto::kServoPeriodMs))
        return;
    const Snapshot before = snapshot();
    m_controller.poll();
    const Snapshot after = snapshot();
    if (after.state != before.state)
        require(before.state == State::Running && after.state == State::Fault
                    && m_controller.fault() == proto::Code::HostSilent && !heardWithinMs(proto::kHostTimeoutMs),
                "between ticks only host silence changes the state, RUNNING to FAULT");
    require(after.state != State::Running || heardWithinMs(proto::kHostTimeoutMs),
            "RUNNING never outlives 300 ms of host silence");
    for (size_t i = before.replies; i < after.replies; ++i)
        require(m_platform.replies[i].type == static_cast<uint8_t>(MsgType::Status)
                    && heardWithinMs(proto::kLinkTimeoutMs),
                "unsolicited frames are STATUS, only while connected");
    require(after.commandedCdeg == before.commandedCdeg && after.pulses == before.pulses,
            "between ticks nothing moves");
    m_atBoundary = after;
}

void Harness::tick()
{
    const bool poweredBefore = m_controller.servosPowered();
    const Snapshot before = snapshot();
    m_controller.servoTick();
    const Snapshot after = snapshot();
    if (after.state != before.state)
        require(before.state == State::Running && after.state == State::Fault
                    && !heardWithinMs(proto::kHostTimeoutMs),
                "a tick changes the state only on host silence");
    require(after.state != State::Running || heardWithinMs(proto::kHostTimeoutMs),
            "no setpoint is played after 300 ms of host silence");
    for (uint8_t j = 0; j < proto::kJointCount; ++j) {
        const proto::JointConfig &config = m_controller.jointConfig(j);
        const int16_t was = before.commandedCdeg[j];
        const int16_t now = after.commandedCdeg[j];
        if (now != was) {
            require(before.state == State::Running && after.state == State::Running,
                    "only a RUNNING tick moves a joint (STOP, PAUSE, FAULT and IDLE hold)");
            require(now >= config.minAngleCdeg && now <= config.maxAngleCdeg, "commanded inside the angle limits");
            require(!poweredBefore || std::abs(now - was) <= fw::safety_maxStepCdeg(config),
                    "a step per tick within the slew limit");
        }
        const uint16_t pulse = m_platform.pulses[j];
        if (!m_controller.servosPowered()) {
            require(pulse == 0, "no pulse before the first played setpoint");
            continue;
        }
        require(pulse == fw::servo_pulseHalfUs(config, now), "the pulse follows the calibration");
        require(pulse >= 2 * config.minPulseUs && pulse <= 2 * config.maxPulseUs, "the pulse inside its range");
        const uint16_t previous = m_lastTickPulses[j];
        require(!poweredBefore || previous == 0
                    || static_cast<uint32_t>(std::abs(pulse - previous)) <= maxPulseStep(config),
                "a pulse step per frame within the slew limit");
    }
    m_lastTickPulses = m_platform.pulses;
    m_atBoundary = after;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    Harness harness((data[0] & spoonbot::fuzz::kPowerUpStoredSettings) != 0);
    harness.run(data + 1, size - 1);
    return 0;
}
