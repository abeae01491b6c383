#pragma once
// A device on the emulated TWI bus, as the bus master (twibus.h) sees it.

#include <cstdint>

namespace sim {

class TwiDevice
{
public:
    virtual ~TwiDevice() = default;
    //! True while the device holds SDA low: no START can be generated.
    virtual bool holdsSda() const = 0;
    //! SLA+R/W after a START; true = acknowledged.
    virtual bool address(std::uint8_t addressByte) = 0;
    //! A data byte from the master; true = acknowledged.
    virtual bool write(std::uint8_t byte) = 0;
    //! The next data byte to the master.
    virtual std::uint8_t read() = 0;
    //! STOP: the transaction ends.
    virtual void stop() = 0;
};

} // namespace sim
