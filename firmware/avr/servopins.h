#pragma once
// Which Mega pin drives which joint. Shared by the firmware (servo.cpp) and the simavr
// harness (firmware/sim), so both always agree on the wiring.

#include <stdint.h>

namespace board {

struct ServoPin
{
    uint8_t arduinoPin; //!< number printed on the Mega board
    char port;          //!< AVR I/O port letter
    uint8_t bit;        //!< bit in that port
    char timer;         //!< 16-bit timer that generates the pulse
    char channel;       //!< its output-compare channel (OCnA/B/C)
};

//! Joint 0..4, in the order of the DH table.
constexpr ServoPin kServoPins[5] = {
    {2, 'E', 4, '3', 'B'},
    {3, 'E', 5, '3', 'C'},
    {5, 'E', 3, '3', 'A'},
    {11, 'B', 5, '1', 'A'},
    {12, 'B', 6, '1', 'B'},
};

} // namespace board
