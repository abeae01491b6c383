// The Arduino Mega 2560 firmware: the board modules under the portable fw::Controller.
// The main loop never blocks: host bytes go to the controller as they arrive, each
// 20 ms PWM frame gives exactly one servoTick() and one IMU sample, and the watchdog
// guards against a stall.

#include "avrplatform.h"
#include "clock.h"
#include "imu.h"
#include "serial.h"
#include "servo.h"
#include "stopbutton.h"
#include "watchdog.h"

#include "logic/controller.h"

#include <avr/interrupt.h>

namespace {

board::AvrPlatform g_platform;
fw::Controller g_controller(g_platform);

} // namespace

int main()
{
    board::clockInit();
    board::serialInit();
    board::servoInit();
    board::stopButtonInit();
    board::imuInit();
    sei();
    board::watchdogEnable();
    g_controller.begin();

    for (;;) {
        int16_t byte;
        while ((byte = board::serialRead()) >= 0)
            g_controller.receive(static_cast<uint8_t>(byte));
        if (board::servoTakeFrame()) {
            g_controller.servoTick();
            // Right after the tick, so even a bus timeout (missing sensor) cannot delay
            // a tick past the point where its pulse widths are applied (servo.h).
            board::imuPoll(board::clockMillis());
        }
        g_controller.poll();
        board::watchdogKick();
    }
}
