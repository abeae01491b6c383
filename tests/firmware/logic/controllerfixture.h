#pragma once
// Drives a fw::Controller on a FakePlatform the way the host would: frames in, replies
// out, one servoTick() + poll() per 20 ms of fake time.

#include "fakeplatform.h"
#include "logic/controller.h"
#include "protocol/frameencoder.h"
#include "protocol/messages.h"

#include <array>
#include <vector>

namespace spoonbot::test {

using Pose = std::array<int16_t, proto::kJointCount>; //!< [0.01 deg]

class ControllerFixture
{
public:
    ControllerFixture() { controller.begin(); }

    //! Feeds raw wire bytes; returns the replies they caused.
    std::vector<Reply> feed(const std::vector<uint8_t> &wire)
    {
        const size_t before = platform.replies.size();
        for (uint8_t b : wire)
            controller.receive(b);
        return {platform.replies.begin() + long(before), platform.replies.end()};
    }

    std::vector<Reply> send(proto::MsgType type, const std::vector<uint8_t> &body = {})
    {
        std::vector<uint8_t> wire(proto::kMaxWireFrameBytes);
        wire.resize(proto::encodeFrame(type, ++m_seq, body.data(), uint8_t(body.size()),
                                       wire.data(), uint16_t(wire.size())));
        return feed(wire);
    }

    //! Seq of the last frame send() encoded.
    uint8_t lastSeq() const { return m_seq; }

    template <typename Message>
    std::vector<Reply> sendMessage(const Message &message)
    {
        std::vector<uint8_t> body(proto::kMaxBodyBytes);
        body.resize(message.pack(body.data()));
        return send(Message::kType, body);
    }

    //! Sends CONFIG for every joint with `config`; true if all were acknowledged.
    bool configureAll(const proto::JointConfig &config = proto::JointConfig())
    {
        bool ok = true;
        for (uint8_t j = 0; j < proto::kJointCount; ++j) {
            proto::Config message;
            message.joint = j;
            message.config = config;
            const auto replies = sendMessage(message);
            ok = ok && replies.size() == 1 && replies[0].type == uint8_t(proto::MsgType::ConfigAck);
        }
        return ok;
    }

    std::vector<Reply> sendSetpoints(uint16_t firstSeq, const std::vector<Pose> &poses)
    {
        proto::Setpoints batch;
        batch.firstSeq = firstSeq;
        batch.count = uint8_t(poses.size());
        for (size_t k = 0; k < poses.size(); ++k)
            for (uint8_t j = 0; j < proto::kJointCount; ++j)
                batch.angleCdeg[k][j] = poses[k][j];
        return sendMessage(batch);
    }

    //! Advances `count` servo periods.
    void tick(int count = 1)
    {
        for (int i = 0; i < count; ++i) {
            platform.nowMs += proto::kServoPeriodMs;
            controller.servoTick();
            controller.poll();
        }
    }

    Pose commanded() const
    {
        Pose pose{};
        for (uint8_t j = 0; j < proto::kJointCount; ++j)
            pose[j] = controller.commandedCdeg(j);
        return pose;
    }

    std::vector<Reply> repliesOfType(proto::MsgType type) const
    {
        std::vector<Reply> out;
        for (const auto &r : platform.replies)
            if (r.type == uint8_t(type))
                out.push_back(r);
        return out;
    }

    FakePlatform platform;
    fw::Controller controller{platform};

private:
    uint8_t m_seq = 0;
};

inline proto::Nak nakOf(const Reply &reply)
{
    proto::Nak nak;
    nak.unpack(reply.body.data(), uint8_t(reply.body.size()));
    return nak;
}

inline proto::Ack ackOf(const Reply &reply)
{
    proto::Ack ack;
    ack.unpack(reply.body.data(), uint8_t(reply.body.size()));
    return ack;
}

inline Pose uniform(int16_t cdeg) { return {cdeg, cdeg, cdeg, cdeg, cdeg}; }

inline const uint8_t kNak = uint8_t(proto::MsgType::Nak);
inline const uint8_t kAck = uint8_t(proto::MsgType::Ack);

inline bool isNak(const std::vector<Reply> &replies, proto::Code code)
{
    return replies.size() == 1 && replies[0].type == kNak && nakOf(replies[0]).error == code;
}

inline bool isAck(const std::vector<Reply> &replies)
{
    return replies.size() == 1 && replies[0].type == kAck;
}

//! A fast joint: ±90 deg, 600 deg/s (12 deg per tick).
inline proto::JointConfig fastJoint()
{
    proto::JointConfig c;
    c.maxVelocityCdegS = 60000;
    return c;
}

inline proto::Status lastStatus(const ControllerFixture &f)
{
    const auto statuses = f.repliesOfType(proto::MsgType::Status);
    proto::Status s;
    if (!statuses.empty())
        s.unpack(statuses.back().body.data(), uint8_t(statuses.back().body.size()));
    return s;
}

} // namespace spoonbot::test
