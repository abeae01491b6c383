// Writes the controller fuzzer's seed corpus (controllerops.h): the traffic of the
// controller tests as programs: a feeding run with heartbeats, pause and STOP; START before
// and after CONFIG; a silent host; invalid, damaged and wrong-direction frames; replayed,
// skipped and overflowing batches; a reconnect (CLEAR, CONFIG again) while the servos
// hold; a full transmit buffer.

#include "controllerops.h"

#include "protocol/messages.h"

#include <cstdio>
#include <string>
#include <utility>

namespace {

using proto::MsgType;
using spoonbot::fuzz::OpWriter;

class Program
{
public:
    //! Starts with the board's power-up: a valid settings block stored, or blank EEPROM.
    explicit Program(bool storedSettings)
        : ops(storedSettings ? spoonbot::fuzz::kPowerUpStoredSettings : 0)
    {
    }
    template <typename Message>
    void send(const Message &message)
    {
        uint8_t body[proto::kMaxBodyBytes];
        const uint8_t length = message.pack(body);
        ops.frame(Message::kType, ++m_seq, std::vector<uint8_t>(body, body + length));
    }
    void command(MsgType type) { ops.frame(type, ++m_seq); }
    void configureAll()
    {
        for (uint8_t j = 0; j < proto::kJointCount; ++j) {
            proto::Config config;
            config.joint = j;
            config.config.maxVelocityCdegS = 9000;
            config.config.minAngleCdeg = static_cast<int16_t>(-4000 - 1000 * j);
            send(config);
        }
    }
    //! `count` setpoints from seq `first`, joint j at (j + 1) · 150 · k cdeg.
    void setpoints(uint16_t first, int count)
    {
        for (int k0 = 0; k0 < count; k0 += proto::kMaxSetpointsPerFrame) {
            proto::Setpoints batch;
            batch.firstSeq = static_cast<uint16_t>(first + k0);
            batch.count = static_cast<uint8_t>(count - k0 < 8 ? count - k0 : 8);
            for (uint8_t k = 0; k < batch.count; ++k)
                for (uint8_t j = 0; j < proto::kJointCount; ++j)
                    batch.angleCdeg[k][j] = static_cast<int16_t>((j + 1) * 150 * (k0 + k) - 3000);
            send(batch);
        }
    }
    //! `ms` of time with a HEARTBEAT every 100 ms [ms].
    void heartbeats(uint32_t ms)
    {
        for (uint32_t t = 0; t < ms; t += 100) {
            ops.wait(100);
            command(MsgType::Heartbeat);
        }
    }

    OpWriter ops;

private:
    uint8_t m_seq = 0;
};

Program feeding()
{
    Program p(true);
    p.ops.board(spoonbot::fuzz::kBoardImu);
    p.command(MsgType::HelloRequest);
    p.command(MsgType::Clear);
    p.setpoints(0, 16);
    p.command(MsgType::Start);
    p.heartbeats(300);
    p.command(MsgType::Pause);
    p.heartbeats(200);
    p.command(MsgType::Resume);
    p.setpoints(16, 8);
    p.heartbeats(300);
    p.command(MsgType::Stop);
    p.heartbeats(100);
    p.command(MsgType::Clear);
    return p;
}

Program configured()
{
    Program p(false);
    p.command(MsgType::Start); // NOT_CONFIGURED
    p.configureAll();
    p.setpoints(0, 8);
    p.command(MsgType::Start);
    p.heartbeats(200);
    return p;
}

Program silentHost()
{
    Program p(true);
    p.setpoints(1000, 16);
    p.command(MsgType::Start);
    p.ops.wait(400);
    p.command(MsgType::Start);
    p.command(MsgType::Clear);
    return p;
}

Program invalidFrames()
{
    Program p(true);
    p.setpoints(0, 8);
    p.command(MsgType::Start);
    p.ops.raw({0x05, 0x42, 0x43, 0x44, 0x45, 0x00});           // CRC
    p.ops.raw({0x03, 0x21, 0x21, 0x21, 0x00});                 // raw '!'
    p.ops.raw({0x7D, 0x03, 0x00, 0x00, 0x01, 0x00});           // bad escape, empty, short
    p.ops.frame(MsgType::Start, 40, {1});                      // BAD_LENGTH
    p.ops.frame(MsgType::Setpoints, 41, {0, 0, 9, 0, 0});      // BAD_COUNT
    p.ops.frame(static_cast<MsgType>(0x42), 42);               // unknown type
    p.send(proto::Status());                                   // firmware-to-host type
    p.ops.wait(60);
    return p;
}

Program batches()
{
    Program p(true);
    p.setpoints(100, 64);
    p.setpoints(100, 1);  // replay
    p.setpoints(180, 1);  // gap
    p.setpoints(164, 1);  // full
    p.command(MsgType::Start);
    p.heartbeats(100);
    p.setpoints(164, 4);
    p.heartbeats(1400);   // underrun
    return p;
}

Program reconnect()
{
    Program p(false);
    p.configureAll();
    p.setpoints(0, 8);
    p.command(MsgType::Start);
    p.heartbeats(200);
    p.command(MsgType::Clear); // BAD_STATE while RUNNING
    p.command(MsgType::Stop);
    p.command(MsgType::Clear);
    p.configureAll();
    p.setpoints(7, 8);
    p.command(MsgType::Start);
    p.heartbeats(200);
    return p;
}

Program txFull()
{
    Program p(true);
    p.ops.board(spoonbot::fuzz::kBoardTxFull);
    p.setpoints(0, 8);
    p.command(MsgType::Start);
    p.heartbeats(100);
    p.ops.board(spoonbot::fuzz::kBoardImu);
    p.heartbeats(100);
    return p;
}

bool writeFile(const std::string &path, const std::vector<uint8_t> &bytes)
{
    FILE *file = std::fopen(path.c_str(), "wb");
    if (!file)
        return false;
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    return std::fclose(file) == 0 && ok;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <corpus directory>\n", argv[0]);
        return 2;
    }
    const std::pair<const char *, Program> programs[] = {
        {"feeding", feeding()},   {"configured", configured()}, {"silent-host", silentHost()},
        {"invalid-frames", invalidFrames()}, {"batches", batches()}, {"reconnect", reconnect()},
        {"tx-full", txFull()},
    };
    for (const auto &program : programs) {
        const std::string path = std::string(argv[1]) + "/" + program.first;
        if (!writeFile(path, program.second.ops.bytes())) {
            std::fprintf(stderr, "cannot write %s\n", path.c_str());
            return 1;
        }
    }
    return 0;
}
