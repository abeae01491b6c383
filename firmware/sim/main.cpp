// spoonbot-sim: runs the real firmware .elf on an emulated ATmega2560 at 16 MHz real
// time, bridges UART0 to a pty and reports servo pulses and UART traffic (eventlog.h).
//
//   spoonbot-sim FIRMWARE.elf PTY_LINK [--pwm-csv FILE] [--pulse-csv FILE] [--speed FACTOR]
//                [--robot FILE] [--imu present|absent|nak|sda-low] [--imu-seed N]
//                [--bootloader HEX]
//
// FIRMWARE.elf "-" leaves the application flash erased (a board with only a bootloader).
// With --bootloader, reset starts the bootloader (BOOTRST), which starts the application
// after its wait for a programmer; avrdude can flash through the pty as through a Mega.
//
// PTY_LINK is a symlink created to the pty, so several harnesses can run side by side.
// An MPU6050 sits on the TWI bus (mpu6050.h), moved by the emulated arm (spoonmotion.h)
// of the robot file given (default: the paper's arm).
// Runs until SIGTERM/SIGINT or until the firmware crashes.

#include "bootloader.h"
#include "configsniffer.h"
#include "eventlog.h"
#include "mpu6050.h"
#include "ptybridge.h"
#include "pwmrecorder.h"
#include "spoonmotion.h"
#include "twibus.h"
#include "wallclockpacer.h"

#include "robot/robotconfig.h"

#include <QString>

#include <avr_extint.h>
#include <sim_avr.h>
#include <sim_elf.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

namespace {

constexpr uint32_t kCpuHz = 16000000;
constexpr uint8_t kExternalInterrupts = 8; //!< INT0..INT7 of the ATmega2560
//! Instructions run between two looks at the pty and the wall clock (~0.1 ms at 16 MHz).
constexpr int kInstructionsPerSlice = 1000;

volatile std::sig_atomic_t g_stop = 0;

void onSignal(int)
{
    g_stop = 1;
}

struct Options
{
    std::string elfPath;
    std::string ptyLink;
    std::string pwmCsv;
    std::string pulseCsv;
    double speed = 1.0; //!< emulated seconds per wall second
    std::string robotPath; //!< empty: the default arm
    sim::Mpu6050::Mode imu = sim::Mpu6050::Mode::Present;
    std::uint32_t imuSeed = 1;
    std::string bootloaderPath; //!< empty: reset starts the application
};

bool parseImuMode(const std::string &text, sim::Mpu6050::Mode &mode)
{
    using Mode = sim::Mpu6050::Mode;
    if (text == "present") mode = Mode::Present;
    else if (text == "absent") mode = Mode::Absent;
    else if (text == "nak") mode = Mode::Nak;
    else if (text == "sda-low") mode = Mode::HoldSdaLow;
    else return false;
    return true;
}

bool parse(int argc, char **argv, Options &options)
{
    int positional = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--pwm-csv" && i + 1 < argc) {
            options.pwmCsv = argv[++i];
        } else if (arg == "--pulse-csv" && i + 1 < argc) {
            options.pulseCsv = argv[++i];
        } else if (arg == "--speed" && i + 1 < argc) {
            options.speed = std::atof(argv[++i]);
            if (!(options.speed > 0.0)) {
                std::fprintf(stderr, "spoonbot-sim: --speed is %s; must be > 0\n", argv[i]);
                return false;
            }
        } else if (arg == "--robot" && i + 1 < argc) {
            options.robotPath = argv[++i];
        } else if (arg == "--imu" && i + 1 < argc) {
            if (!parseImuMode(argv[++i], options.imu)) {
                std::fprintf(stderr, "spoonbot-sim: --imu is %s; must be present, absent, nak or sda-low\n", argv[i]);
                return false;
            }
        } else if (arg == "--bootloader" && i + 1 < argc) {
            options.bootloaderPath = argv[++i];
        } else if (arg == "--imu-seed" && i + 1 < argc) {
            options.imuSeed = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
        } else if (positional == 0) {
            options.elfPath = arg;
            ++positional;
        } else if (positional == 1) {
            options.ptyLink = arg;
            ++positional;
        } else {
            return false;
        }
    }
    return positional == 2;
}

} // namespace

int main(int argc, char **argv)
{
    Options options;
    if (!parse(argc, argv, options)) {
        std::fprintf(stderr,
                     "usage: spoonbot-sim FIRMWARE.elf PTY_LINK [--pwm-csv FILE] [--pulse-csv FILE]"
                     " [--speed FACTOR]\n"
                     "       [--robot FILE] [--imu present|absent|nak|sda-low] [--imu-seed N]\n"
                     "       [--bootloader HEX]\n");
        return 2;
    }

    elf_firmware_t firmware{};
    const bool erased = options.elfPath == "-";
    if (!erased && elf_read_firmware(options.elfPath.c_str(), &firmware) != 0) {
        std::fprintf(stderr, "spoonbot-sim: cannot read %s\n", options.elfPath.c_str());
        return 1;
    }
    avr_t *avr = avr_make_mcu_by_name("atmega2560");
    if (!avr) {
        std::fprintf(stderr, "spoonbot-sim: simavr lacks the atmega2560\n");
        return 1;
    }
    avr_init(avr);
    avr->frequency = kCpuHz;
    if (!erased)
        avr_load_firmware(avr, &firmware);
    avr->frequency = kCpuHz; // the .elf carries no .mmcu section to set it
    if (!options.bootloaderPath.empty() && !sim::loadBootloader(avr, options.bootloaderPath))
        return 1;
    // INT4/INT5 share pins 2/3 with servo outputs; simavr re-polls a low pin every few
    // cycles for the (unused, disabled) level-triggered interrupts, which slows the
    // emulation below real time. The firmware uses none (the STOP button's INT2 is
    // edge-triggered; this harness leaves its pin, D19, low: the button closed).
    for (uint8_t extint = 0; extint < kExternalInterrupts; ++extint)
        avr_extint_set_strict_lvl_trig(avr, extint, 0);

    sim::EventLog log;
    for (const auto &[path, opened] : {std::make_pair(options.pwmCsv, log.open(options.pwmCsv)),
                                       std::make_pair(options.pulseCsv, log.openPulses(options.pulseCsv))}) {
        if (!opened) {
            std::fprintf(stderr, "spoonbot-sim: cannot write %s\n", path.c_str());
            return 1;
        }
    }
    const auto model = options.robotPath.empty()
        ? spoonbot::Result<spoonbot::RobotModel>(spoonbot::defaultRobotModel())
        : spoonbot::loadRobotModel(QString::fromStdString(options.robotPath));
    if (!model) {
        std::fprintf(stderr, "spoonbot-sim: %s\n", model.error().message.c_str());
        return 1;
    }
    sim::PwmRecorder pwm(avr, log);
    sim::PtyBridge bridge(avr, log);
    sim::ConfigSniffer configs(avr);
    sim::Mpu6050 imu(options.imu, options.imuSeed);
    sim::TwiBus twi(avr, imu, log);
    sim::SpoonMotion arm(avr, *model, pwm, configs, imu);
    if (!pwm.attach() || !bridge.open(options.ptyLink, '0') || !configs.attach('0'))
        return 1;
    twi.attach();
    log.pty(bridge.slavePath());

    std::signal(SIGTERM, onSignal);
    std::signal(SIGINT, onSignal);
    sim::WallClockPacer pacer(kCpuHz, options.speed);
    const auto nowUs = [avr] { return static_cast<double>(avr->cycle) * 1e6 / kCpuHz; };

    while (!g_stop) {
        for (int i = 0; i < kInstructionsPerSlice; ++i) {
            const int state = avr_run(avr);
            if (state == cpu_Done || state == cpu_Crashed) {
                std::fprintf(stderr, "spoonbot-sim: firmware stopped (state %d) at %.1f us\n",
                             state, nowUs());
                return 1;
            }
            if (avr->pc == 0)
                log.reset(nowUs());
        }
        pwm.checkSilence();
        arm.advance();
        if (bridge.service(pacer.aheadMs(avr->cycle))) {
            avr_reset(avr);
            log.connect(nowUs());
        }
    }
    return 0;
}
