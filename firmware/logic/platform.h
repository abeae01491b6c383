#pragma once
// What the portable firmware logic needs from the board. Implemented twice: by the AVR
// layer (firmware/avr/) and by the simulated robot on the host (core/link/), so both run
// the very same controller code.

#include <stdint.h>

namespace fw {

class Platform
{
public:
    //! Monotonic time since power-up [ms].
    virtual uint32_t millisNow() = 0;
    //! When the newest received byte arrived [ms]: host silence counts from a frame's last
    //! byte, not from when the main loop got to it (an IMU read may hold the loop for ms).
    virtual uint32_t lastByteMillis() = 0;

    //! Queue bytes for the host; never blocks. Returns false if they did not fit.
    virtual bool send(const uint8_t *data, uint16_t length) = 0;

    //! Free space in the transmit buffer [bytes].
    virtual uint16_t sendSpace() = 0;

    //! Capacity of the receive buffer [bytes]: advertised in HELLO as the host's
    //! flow-control window (bytes of unanswered frames in flight).
    virtual uint16_t receiveCapacity() = 0;

    //! Pulse width of servo `joint` from the next 20 ms frame on [0.5 us ticks];
    //! 0 = no pulse (servo unpowered, as at power-up).
    virtual void setServoPulse(uint8_t joint, uint16_t halfMicros) = 0;

    //! Keeps every servo at the pulse it is emitting now, until releasePulses(): widths set
    //! and not yet emitted are dropped. The board may latch such a hold by itself, sooner
    //! than the controller could (a STOP frame in the receive interrupt, the STOP button).
    virtual void holdPulses() = 0;
    virtual void releasePulses() = 0;
    //! True while a hold is in force, whoever latched it.
    virtual bool pulsesHeld() = 0;
    //! True when the widths set last reached the servos before any hold (false: dropped).
    virtual bool lastPulsesEmitted() = 0;

    //! The wired STOP button: true while pressed or its wire is cut, and until it has been
    //! released for the board's debounce time; false on a board without one.
    virtual bool stopButtonPressed() = 0;

    //! Latest accelerometer sample [mg] in the sensor frame; false when the IMU is
    //! missing or did not answer in time.
    virtual bool imuAccel(int16_t accelMg[3]) = 0;

    //! Persistent storage for settings (EEPROM on the board) [bytes].
    virtual void readSettings(uint16_t address, uint8_t *data, uint16_t length) = 0;
    virtual void writeSettings(uint16_t address, const uint8_t *data, uint16_t length) = 0;

protected:
    ~Platform() = default;
};

} // namespace fw
