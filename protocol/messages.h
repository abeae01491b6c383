#pragma once
// Typed message bodies of PROTOCOL.md with pack (struct → little-endian body bytes) and
// unpack (body bytes → struct). pack returns the body length [bytes]; unpack returns false
// when the length does not match the type. Portable (avr-g++ gnu++14 and host).

#include "protocol/protocol.h"

#include <stdint.h>

namespace proto {

//! Host-to-firmware types (0x10 HELLO_REQUEST .. 0x18 HEARTBEAT).
bool isHostType(uint8_t type);

//! Body-less host commands: HELLO_REQUEST, START, PAUSE, RESUME, STOP, CLEAR, HEARTBEAT.
bool isEmptyCommand(MsgType type);

//! Checks that `length` body bytes fit `type` (SETPOINTS: count 1..8 and 3 + 10·count).
//! Ok, UnknownType, BadLength or BadCount.
Code checkBody(uint8_t type, const uint8_t *body, uint8_t length);

struct Hello
{
    static constexpr MsgType kType = MsgType::Hello;
    static constexpr uint8_t kBodyBytes = 16;
    uint8_t protocolVersion = kProtocolVersion;
    uint8_t firmwareMajor = 0;
    uint8_t firmwareMinor = 0;
    uint8_t firmwarePatch = 0;
    uint8_t jointCount = kJointCount;
    uint16_t bufferSetpoints = 0;     //!< [setpoints] ring capacity
    uint16_t bufferBytes = 0;         //!< [bytes] receive window
    uint8_t servoPeriodMs = kServoPeriodMs; //!< [ms]
    uint16_t hostTimeoutMs = kHostTimeoutMs; //!< [ms]
    uint8_t maxSetpointsPerFrame = kMaxSetpointsPerFrame;
    uint8_t configuredMask = 0;       //!< bit j = joint j configured
    uint16_t settingsCrc = 0;         //!< CRC of the stored settings block
    uint8_t pack(uint8_t *body) const;
    bool unpack(const uint8_t *body, uint8_t length);
};

//! Calibration and limits of one joint (CONFIG body without the joint byte).
struct JointConfig
{
    static constexpr uint8_t kBytes = 15;
    uint16_t zeroPulseUs = 1500;      //!< [us] pulse at joint angle 0
    uint16_t usPerDegX100 = 1000;     //!< [0.01 us/deg]
    int8_t direction = 1;             //!< +1 or -1
    uint16_t minPulseUs = 500;        //!< [us]
    uint16_t maxPulseUs = 2500;       //!< [us]
    int16_t minAngleCdeg = -9000;     //!< [0.01 deg]
    int16_t maxAngleCdeg = 9000;      //!< [0.01 deg]
    uint16_t maxVelocityCdegS = 6000; //!< [0.01 deg/s]
    uint8_t pack(uint8_t *out) const;
    void unpack(const uint8_t *in);   //!< reads kBytes
    bool operator==(const JointConfig &other) const;
};

//! What CONFIG carries and the firmware accepts (PROTOCOL.md); the host's robot-file
//! validation refuses a model outside them rather than change it on the way.
constexpr uint16_t kConfigPulseFloorUs = 400;
constexpr uint16_t kConfigPulseCeilingUs = 2600;
constexpr int16_t kConfigAngleBoundCdeg = 32000;     //!< ±320 deg: room for joints that turn past 180
constexpr uint16_t kConfigVelocityFloorCdegS = 50;   //!< one 0.01 deg step per 20 ms period
constexpr uint16_t kConfigVelocityCeilingCdegS = 60000;

//! Validates one joint's configuration (ranges of PROTOCOL.md): Ok or a Config* code.
Code checkJointConfig(const JointConfig &config);

struct Config
{
    static constexpr MsgType kType = MsgType::Config;
    static constexpr uint8_t kBodyBytes = 1 + JointConfig::kBytes;
    uint8_t joint = 0; //!< 0-based
    JointConfig config;
    uint8_t pack(uint8_t *body) const;
    bool unpack(const uint8_t *body, uint8_t length);
};

struct ConfigAck
{
    static constexpr MsgType kType = MsgType::ConfigAck;
    static constexpr uint8_t kBodyBytes = 4;
    uint8_t joint = 0;
    uint8_t configuredMask = 0;
    uint16_t settingsCrc = 0;
    uint8_t pack(uint8_t *body) const;
    bool unpack(const uint8_t *body, uint8_t length);
};

struct Setpoints
{
    static constexpr MsgType kType = MsgType::Setpoints;
    uint16_t firstSeq = 0;
    uint8_t count = 0; //!< 1..kMaxSetpointsPerFrame
    int16_t angleCdeg[kMaxSetpointsPerFrame][kJointCount] = {}; //!< [0.01 deg]
    uint8_t pack(uint8_t *body) const;
    bool unpack(const uint8_t *body, uint8_t length);
};

struct Ack
{
    static constexpr MsgType kType = MsgType::Ack;
    static constexpr uint8_t kBodyBytes = 5;
    uint8_t ackedType = 0;
    State state = State::Idle;
    uint8_t freeSetpoints = 0; //!< [setpoints]
    uint16_t nextSeq = 0;      //!< next setpoint sequence number expected
    uint8_t pack(uint8_t *body) const;
    bool unpack(const uint8_t *body, uint8_t length);
};

struct Nak
{
    static constexpr MsgType kType = MsgType::Nak;
    static constexpr uint8_t kBodyBytes = 7;
    uint8_t rejectedType = 0; //!< 0 when the frame did not decode
    Code error = Code::Ok;
    uint8_t joint = kNoJoint;
    State state = State::Idle;
    uint8_t freeSetpoints = 0; //!< [setpoints]
    uint16_t nextSeq = 0;
    uint8_t pack(uint8_t *body) const;
    bool unpack(const uint8_t *body, uint8_t length);
};

struct Status
{
    static constexpr MsgType kType = MsgType::Status;
    static constexpr uint8_t kBodyBytes = 45;
    State state = State::Idle;
    uint8_t flags = 0;          //!< kFlag* bits
    Code fault = Code::Ok;
    int16_t commandedCdeg[kJointCount] = {}; //!< [0.01 deg] after limits
    uint8_t bufferFill = 0;     //!< [setpoints]
    uint8_t freeSetpoints = 0;  //!< [setpoints]
    uint16_t lastApplied = 0;   //!< sequence number of the last setpoint played
    uint16_t nextSeq = 0;
    int16_t accelMg[3] = {};    //!< [mg] sensor frame
    uint16_t underruns = 0;
    uint16_t clamped = 0;
    uint16_t rateLimited = 0;
    uint16_t rxCrcErrors = 0;
    uint16_t rxFramingErrors = 0;
    uint16_t rxOverlong = 0;
    uint16_t rxMessageErrors = 0;
    uint16_t txDropped = 0;
    uint32_t uptimeMs = 0;      //!< [ms]
    uint8_t pack(uint8_t *body) const;
    bool unpack(const uint8_t *body, uint8_t length);
};

} // namespace proto
