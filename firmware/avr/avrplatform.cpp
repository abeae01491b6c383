#include "avrplatform.h"

#include "clock.h"
#include "imu.h"
#include "serial.h"
#include "servo.h"
#include "settings.h"
#include "stopbutton.h"

namespace board {

uint32_t AvrPlatform::millisNow()
{
    return clockMillis();
}

uint32_t AvrPlatform::lastByteMillis()
{
    return serialLastRxMillis();
}

bool AvrPlatform::send(const uint8_t *data, uint16_t length)
{
    return serialWrite(data, length);
}

uint16_t AvrPlatform::sendSpace()
{
    return serialTxSpace();
}

uint16_t AvrPlatform::receiveCapacity()
{
    return kSerialRxCapacityBytes;
}

void AvrPlatform::setServoPulse(uint8_t joint, uint16_t halfMicros)
{
    servoSetPulse(joint, halfMicros);
}

void AvrPlatform::holdPulses()
{
    servoHold();
}

void AvrPlatform::releasePulses()
{
    servoRelease();
}

bool AvrPlatform::pulsesHeld()
{
    return servoHeld();
}

bool AvrPlatform::lastPulsesEmitted()
{
    return servoLastApplied();
}

bool AvrPlatform::stopButtonPressed()
{
    return board::stopButtonPressed();
}

bool AvrPlatform::imuAccel(int16_t accelMg[3])
{
    return board::imuAccel(accelMg);
}

void AvrPlatform::readSettings(uint16_t address, uint8_t *data, uint16_t length)
{
    settingsRead(address, data, length);
}

void AvrPlatform::writeSettings(uint16_t address, const uint8_t *data, uint16_t length)
{
    settingsWrite(address, data, length);
}

} // namespace board
