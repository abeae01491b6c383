// Writes the decoder fuzzer's seed corpus: one file per message type, encoded by the real
// encoder, plus a stream of several frames and a frame with every escaped byte.

#include "protocol/frameencoder.h"
#include "protocol/messages.h"

#include <cstdio>
#include <string>
#include <vector>

namespace {

bool writeFile(const std::string &path, const std::vector<uint8_t> &bytes)
{
    FILE *file = std::fopen(path.c_str(), "wb");
    if (!file)
        return false;
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    return std::fclose(file) == 0 && ok;
}

template <typename Message>
std::vector<uint8_t> frameOf(const Message &message, uint8_t seq)
{
    std::vector<uint8_t> wire(proto::kMaxWireFrameBytes);
    wire.resize(proto::encodeMessage(message, seq, wire.data(), uint16_t(wire.size())));
    return wire;
}

std::vector<uint8_t> emptyFrame(proto::MsgType type, uint8_t seq)
{
    std::vector<uint8_t> wire(proto::kMaxWireFrameBytes);
    wire.resize(proto::encodeFrame(type, seq, nullptr, 0, wire.data(), uint16_t(wire.size())));
    return wire;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <corpus directory>\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[1];
    proto::Setpoints setpoints;
    setpoints.firstSeq = 0x217D;
    setpoints.count = proto::kMaxSetpointsPerFrame;
    for (auto &pose : setpoints.angleCdeg)
        for (auto &angle : pose)
            angle = 0x2100;
    proto::Status status;
    status.commandedCdeg[0] = 0x7D21;
    status.uptimeMs = 0x21212121;
    proto::Config config;
    config.joint = 4;
    config.config.direction = -1;

    std::vector<std::pair<std::string, std::vector<uint8_t>>> files = {
        {"hello", frameOf(proto::Hello(), 1)},
        {"config", frameOf(config, 2)},
        {"configack", frameOf(proto::ConfigAck(), 3)},
        {"setpoints", frameOf(setpoints, 0x21)},
        {"ack", frameOf(proto::Ack(), 5)},
        {"nak", frameOf(proto::Nak(), 6)},
        {"status", frameOf(status, 7)},
        {"start", emptyFrame(proto::MsgType::Start, 8)},
        {"stop", emptyFrame(proto::MsgType::Stop, 0x7D)},
    };
    std::vector<uint8_t> stream;
    for (const auto &file : files)
        stream.insert(stream.end(), file.second.begin(), file.second.end());
    files.emplace_back("stream", stream);
    for (const auto &file : files) {
        if (file.second.empty() || !writeFile(dir + "/" + file.first, file.second)) {
            std::fprintf(stderr, "cannot write %s/%s\n", dir.c_str(), file.first.c_str());
            return 1;
        }
    }
    return 0;
}
