#include "mpu6050.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sim {

namespace {

constexpr std::uint8_t kAddress = 0x68;
constexpr std::uint8_t kRegSmplrtDiv = 0x19;
constexpr std::uint8_t kRegConfig = 0x1A;
constexpr std::uint8_t kRegGyroConfig = 0x1B;
constexpr std::uint8_t kRegAccelConfig = 0x1C;
constexpr std::uint8_t kRegAccelXoutH = 0x3B;
constexpr std::uint8_t kRegTempOutH = 0x41;
constexpr std::uint8_t kRegGyroXoutH = 0x43;
constexpr std::uint8_t kRegPwrMgmt1 = 0x6B;
constexpr std::uint8_t kRegPwrMgmt2 = 0x6C;
constexpr std::uint8_t kRegWhoAmI = 0x75;
constexpr std::uint8_t kSleepBit = 0x40;
constexpr std::uint8_t kDeviceResetBit = 0x80;
constexpr std::uint8_t kDataFirst = kRegAccelXoutH, kDataLast = kRegGyroXoutH + 5;

//! The datasheet's noise densities: accel [g/sqrt(Hz)], gyro [deg/s/sqrt(Hz)].
constexpr double kAccelNoiseGPerRtHz = 400e-6;
constexpr double kGyroNoiseDegSPerRtHz = 0.005;
//! DLPF bandwidth for DLPF_CFG 0..7 [Hz] (register 26 table; 7 is reserved: 260/256).
constexpr double kAccelBandwidthHz[8] = {260, 184, 94, 44, 21, 10, 5, 260};
constexpr double kGyroBandwidthHz[8] = {256, 188, 98, 42, 20, 10, 5, 256};
constexpr double kTemperatureC = 25.0;

} // namespace

Mpu6050::Mpu6050(Mode mode, std::uint32_t noiseSeed) : m_mode(mode), m_rng(noiseSeed)
{
    reset();
}

void Mpu6050::reset()
{
    m_regs.fill(0);
    m_regs[kRegPwrMgmt1] = kSleepBit; // powers up asleep
    m_regs[kRegWhoAmI] = kAddress;
}

bool Mpu6050::address(std::uint8_t addressByte)
{
    m_selected = (addressByte >> 1) == kAddress && (m_mode == Mode::Present || m_mode == Mode::Nak);
    if (!m_selected)
        return false;
    const bool reading = addressByte & 1;
    m_pointerNext = !reading;
    if (reading)
        m_shadow = m_regs;
    return true;
}

bool Mpu6050::write(std::uint8_t byte)
{
    if (!m_selected || m_mode == Mode::Nak)
        return false;
    if (std::exchange(m_pointerNext, false))
        m_pointer = byte & 0x7F;
    else
        writeRegister(m_pointer++ & 0x7F, byte);
    return true;
}

std::uint8_t Mpu6050::read()
{
    if (!m_selected || m_mode == Mode::Nak)
        return 0xFF; // nobody drives SDA: the pull-up reads ones
    const std::uint8_t address = m_pointer++ & 0x7F;
    return address >= kDataFirst && address <= kDataLast ? m_shadow[address] : m_regs[address];
}

void Mpu6050::writeRegister(std::uint8_t address, std::uint8_t value)
{
    switch (address) {
    case kRegPwrMgmt1:
        if (value & kDeviceResetBit)
            reset();
        else
            m_regs[address] = value;
        return;
    case kRegSmplrtDiv:
    case kRegConfig:
    case kRegGyroConfig:
    case kRegAccelConfig:
    case kRegPwrMgmt2:
        m_regs[address] = value;
        return;
    default:
        return; // read-only or not modelled: the sensor ignores it
    }
}

void Mpu6050::store(std::uint8_t firstRegister, double value, double lsbPerUnit)
{
    const long raw = std::clamp(std::lround(value * lsbPerUnit), -32768L, 32767L);
    const auto word = static_cast<std::uint16_t>(static_cast<std::int16_t>(raw));
    m_regs[firstRegister] = static_cast<std::uint8_t>(word >> 8);
    m_regs[firstRegister + 1] = static_cast<std::uint8_t>(word & 0xFF);
}

void Mpu6050::measure(const std::array<double, 3> &accelG, const std::array<double, 3> &gyroDegS)
{
    if (m_regs[kRegPwrMgmt1] & kSleepBit)
        return; // asleep: the data registers keep what they held
    const int dlpf = m_regs[kRegConfig] & 0x07;
    std::normal_distribution<double> accelNoise(0.0, kAccelNoiseGPerRtHz * std::sqrt(kAccelBandwidthHz[dlpf]));
    std::normal_distribution<double> gyroNoise(0.0, kGyroNoiseDegSPerRtHz * std::sqrt(kGyroBandwidthHz[dlpf]));
    // AFS_SEL / FS_SEL (bits 4:3) halve the resolution at each step up in range.
    const double accelLsbPerG = 16384.0 / (1 << ((m_regs[kRegAccelConfig] >> 3) & 3));
    const double gyroLsbPerDegS = 131.0 / (1 << ((m_regs[kRegGyroConfig] >> 3) & 3));
    for (std::uint8_t axis = 0; axis < 3; ++axis) {
        store(static_cast<std::uint8_t>(kRegAccelXoutH + 2 * axis), accelG[axis] + accelNoise(m_rng), accelLsbPerG);
        store(static_cast<std::uint8_t>(kRegGyroXoutH + 2 * axis), gyroDegS[axis] + gyroNoise(m_rng), gyroLsbPerDegS);
    }
    store(kRegTempOutH, kTemperatureC - 36.53, 340.0); // T = raw / 340 + 36.53 degC
}

} // namespace sim
