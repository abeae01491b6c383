#pragma once
// An InvenSense MPU6050 at TWI address 0x68 (AD0 low): the register file the datasheet
// gives for WHO_AM_I, PWR_MGMT_1/2, SMPLRT_DIV, CONFIG, GYRO_CONFIG, ACCEL_CONFIG and the
// ACCEL/TEMP/GYRO data, in the scale the config registers select, with the datasheet's
// white noise (accel 400 ug/sqrt(Hz), gyro 0.005 deg/s/sqrt(Hz) over the DLPF bandwidth).
// A burst read sees one sample, as the sensor's shadow registers give. Faults for the
// tests: absent (the address is not acknowledged), NAKing (the address is, no data byte
// is) and SDA held low (no START can be made).

#include "twidevice.h"

#include <array>
#include <cstdint>
#include <random>

namespace sim {

class Mpu6050 : public TwiDevice
{
public:
    enum class Mode { Present, Absent, Nak, HoldSdaLow };

    Mpu6050(Mode mode, std::uint32_t noiseSeed);

    //! A new true measurement: specific force [g] and angular rate [deg/s] in the sensor
    //! frame. Stored with noise unless the sensor sleeps.
    void measure(const std::array<double, 3> &accelG, const std::array<double, 3> &gyroDegS);

    bool holdsSda() const override { return m_mode == Mode::HoldSdaLow; }
    bool address(std::uint8_t addressByte) override;
    bool write(std::uint8_t byte) override;
    std::uint8_t read() override;
    void stop() override { m_selected = false; }

private:
    void reset();
    void writeRegister(std::uint8_t address, std::uint8_t value);
    void store(std::uint8_t firstRegister, double value, double lsbPerUnit);

    Mode m_mode;
    std::mt19937 m_rng;
    std::array<std::uint8_t, 128> m_regs{};
    std::array<std::uint8_t, 128> m_shadow{}; //!< the registers as this burst read sees them
    bool m_selected = false;
    bool m_pointerNext = false; //!< the next written byte is the register pointer
    std::uint8_t m_pointer = 0;
};

} // namespace sim
