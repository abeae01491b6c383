#include "protocol/messages.h"

#include "protocol/bytes.h"

namespace proto {

bool isHostType(uint8_t type)
{
    return type >= static_cast<uint8_t>(MsgType::HelloRequest)
           && type <= static_cast<uint8_t>(MsgType::Heartbeat);
}

bool isEmptyCommand(MsgType type)
{
    switch (type) {
    case MsgType::HelloRequest:
    case MsgType::Start:
    case MsgType::Pause:
    case MsgType::Resume:
    case MsgType::Stop:
    case MsgType::Clear:
    case MsgType::Heartbeat:
        return true;
    default:
        return false;
    }
}

Code checkBody(uint8_t type, const uint8_t *body, uint8_t length)
{
    const MsgType t = static_cast<MsgType>(type);
    if (isEmptyCommand(t))
        return length == 0 ? Code::Ok : Code::BadLength;
    uint8_t expected = 0;
    switch (t) {
    case MsgType::Config: expected = Config::kBodyBytes; break;
    case MsgType::Hello: expected = Hello::kBodyBytes; break;
    case MsgType::Ack: expected = Ack::kBodyBytes; break;
    case MsgType::Nak: expected = Nak::kBodyBytes; break;
    case MsgType::ConfigAck: expected = ConfigAck::kBodyBytes; break;
    case MsgType::Status: expected = Status::kBodyBytes; break;
    case MsgType::Setpoints: {
        if (length < 3)
            return Code::BadLength;
        const uint8_t count = body[2];
        if (count == 0 || count > kMaxSetpointsPerFrame)
            return Code::BadCount;
        expected = static_cast<uint8_t>(3 + count * kSetpointBytes);
        break;
    }
    default:
        return Code::UnknownType;
    }
    return length == expected ? Code::Ok : Code::BadLength;
}

uint8_t Hello::pack(uint8_t *body) const
{
    ByteWriter w(body);
    w.u8(protocolVersion);
    w.u8(firmwareMajor);
    w.u8(firmwareMinor);
    w.u8(firmwarePatch);
    w.u8(jointCount);
    w.u16(bufferSetpoints);
    w.u16(bufferBytes);
    w.u8(servoPeriodMs);
    w.u16(hostTimeoutMs);
    w.u8(maxSetpointsPerFrame);
    w.u8(configuredMask);
    w.u16(settingsCrc);
    return w.length();
}

bool Hello::unpack(const uint8_t *body, uint8_t length)
{
    if (length != kBodyBytes)
        return false;
    ByteReader r(body);
    protocolVersion = r.u8();
    firmwareMajor = r.u8();
    firmwareMinor = r.u8();
    firmwarePatch = r.u8();
    jointCount = r.u8();
    bufferSetpoints = r.u16();
    bufferBytes = r.u16();
    servoPeriodMs = r.u8();
    hostTimeoutMs = r.u16();
    maxSetpointsPerFrame = r.u8();
    configuredMask = r.u8();
    settingsCrc = r.u16();
    return true;
}

uint8_t JointConfig::pack(uint8_t *out) const
{
    ByteWriter w(out);
    w.u16(zeroPulseUs);
    w.u16(usPerDegX100);
    w.i8(direction);
    w.u16(minPulseUs);
    w.u16(maxPulseUs);
    w.i16(minAngleCdeg);
    w.i16(maxAngleCdeg);
    w.u16(maxVelocityCdegS);
    return w.length();
}

void JointConfig::unpack(const uint8_t *in)
{
    ByteReader r(in);
    zeroPulseUs = r.u16();
    usPerDegX100 = r.u16();
    direction = r.i8();
    minPulseUs = r.u16();
    maxPulseUs = r.u16();
    minAngleCdeg = r.i16();
    maxAngleCdeg = r.i16();
    maxVelocityCdegS = r.u16();
}

bool JointConfig::operator==(const JointConfig &other) const
{
    return zeroPulseUs == other.zeroPulseUs && usPerDegX100 == other.usPerDegX100
        && direction == other.direction && minPulseUs == other.minPulseUs
        && maxPulseUs == other.maxPulseUs && minAngleCdeg == other.minAngleCdeg
        && maxAngleCdeg == other.maxAngleCdeg && maxVelocityCdegS == other.maxVelocityCdegS;
}

Code checkJointConfig(const JointConfig &c)
{
    if (c.minPulseUs < kConfigPulseFloorUs || c.maxPulseUs > kConfigPulseCeilingUs
        || c.minPulseUs >= c.maxPulseUs || c.zeroPulseUs < c.minPulseUs
        || c.zeroPulseUs > c.maxPulseUs)
        return Code::ConfigPulse;
    if (c.usPerDegX100 == 0)
        return Code::ConfigScale;
    if (c.direction != 1 && c.direction != -1)
        return Code::ConfigDirection;
    if (c.minAngleCdeg < -kConfigAngleBoundCdeg || c.maxAngleCdeg > kConfigAngleBoundCdeg
        || c.minAngleCdeg >= c.maxAngleCdeg)
        return Code::ConfigAngle;
    if (c.maxVelocityCdegS < kConfigVelocityFloorCdegS || c.maxVelocityCdegS > kConfigVelocityCeilingCdegS)
        return Code::ConfigVelocity;
    return Code::Ok;
}

uint8_t Config::pack(uint8_t *body) const
{
    body[0] = joint;
    return static_cast<uint8_t>(1 + config.pack(body + 1));
}

bool Config::unpack(const uint8_t *body, uint8_t length)
{
    if (length != kBodyBytes)
        return false;
    joint = body[0];
    config.unpack(body + 1);
    return true;
}

uint8_t ConfigAck::pack(uint8_t *body) const
{
    ByteWriter w(body);
    w.u8(joint);
    w.u8(configuredMask);
    w.u16(settingsCrc);
    return w.length();
}

bool ConfigAck::unpack(const uint8_t *body, uint8_t length)
{
    if (length != kBodyBytes)
        return false;
    ByteReader r(body);
    joint = r.u8();
    configuredMask = r.u8();
    settingsCrc = r.u16();
    return true;
}

uint8_t Setpoints::pack(uint8_t *body) const
{
    ByteWriter w(body);
    w.u16(firstSeq);
    w.u8(count);
    for (uint8_t k = 0; k < count && k < kMaxSetpointsPerFrame; ++k)
        for (uint8_t j = 0; j < kJointCount; ++j)
            w.i16(angleCdeg[k][j]);
    return w.length();
}

bool Setpoints::unpack(const uint8_t *body, uint8_t length)
{
    if (checkBody(static_cast<uint8_t>(kType), body, length) != Code::Ok)
        return false;
    ByteReader r(body);
    firstSeq = r.u16();
    count = r.u8();
    for (uint8_t k = 0; k < count; ++k)
        for (uint8_t j = 0; j < kJointCount; ++j)
            angleCdeg[k][j] = r.i16();
    return true;
}

uint8_t Ack::pack(uint8_t *body) const
{
    ByteWriter w(body);
    w.u8(ackedType);
    w.u8(static_cast<uint8_t>(state));
    w.u8(freeSetpoints);
    w.u16(nextSeq);
    return w.length();
}

bool Ack::unpack(const uint8_t *body, uint8_t length)
{
    if (length != kBodyBytes)
        return false;
    ByteReader r(body);
    ackedType = r.u8();
    state = static_cast<State>(r.u8());
    freeSetpoints = r.u8();
    nextSeq = r.u16();
    return true;
}

uint8_t Nak::pack(uint8_t *body) const
{
    ByteWriter w(body);
    w.u8(rejectedType);
    w.u8(static_cast<uint8_t>(error));
    w.u8(joint);
    w.u8(static_cast<uint8_t>(state));
    w.u8(freeSetpoints);
    w.u16(nextSeq);
    return w.length();
}

bool Nak::unpack(const uint8_t *body, uint8_t length)
{
    if (length != kBodyBytes)
        return false;
    ByteReader r(body);
    rejectedType = r.u8();
    error = static_cast<Code>(r.u8());
    joint = r.u8();
    state = static_cast<State>(r.u8());
    freeSetpoints = r.u8();
    nextSeq = r.u16();
    return true;
}

uint8_t Status::pack(uint8_t *body) const
{
    ByteWriter w(body);
    w.u8(static_cast<uint8_t>(state));
    w.u8(flags);
    w.u8(static_cast<uint8_t>(fault));
    for (uint8_t j = 0; j < kJointCount; ++j)
        w.i16(commandedCdeg[j]);
    w.u8(bufferFill);
    w.u8(freeSetpoints);
    w.u16(lastApplied);
    w.u16(nextSeq);
    for (uint8_t i = 0; i < 3; ++i)
        w.i16(accelMg[i]);
    w.u16(underruns);
    w.u16(clamped);
    w.u16(rateLimited);
    w.u16(rxCrcErrors);
    w.u16(rxFramingErrors);
    w.u16(rxOverlong);
    w.u16(rxMessageErrors);
    w.u16(txDropped);
    w.u32(uptimeMs);
    return w.length();
}

bool Status::unpack(const uint8_t *body, uint8_t length)
{
    if (length != kBodyBytes)
        return false;
    ByteReader r(body);
    state = static_cast<State>(r.u8());
    flags = r.u8();
    fault = static_cast<Code>(r.u8());
    for (uint8_t j = 0; j < kJointCount; ++j)
        commandedCdeg[j] = r.i16();
    bufferFill = r.u8();
    freeSetpoints = r.u8();
    lastApplied = r.u16();
    nextSeq = r.u16();
    for (uint8_t i = 0; i < 3; ++i)
        accelMg[i] = r.i16();
    underruns = r.u16();
    clamped = r.u16();
    rateLimited = r.u16();
    rxCrcErrors = r.u16();
    rxFramingErrors = r.u16();
    rxOverlong = r.u16();
    rxMessageErrors = r.u16();
    txDropped = r.u16();
    uptimeMs = r.u32();
    return true;
}

} // namespace proto
