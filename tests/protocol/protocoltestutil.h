#pragma once
// Helpers shared by the protocol tests: encode a frame into a byte vector, feed a stream
// to a decoder and collect the results.

#include "protocol/framedecoder.h"
#include "protocol/frameencoder.h"

#include <cstdint>
#include <vector>

namespace spoonbot::test {

struct DecodedFrame
{
    bool ok = false;
    proto::Code error = proto::Code::Ok;
    uint8_t type = 0;
    uint8_t seq = 0;
    std::vector<uint8_t> body;
};

inline std::vector<uint8_t> encode(proto::MsgType type, uint8_t seq, const std::vector<uint8_t> &body)
{
    std::vector<uint8_t> wire(proto::kMaxWireFrameBytes);
    const uint16_t length = proto::encodeFrame(type, seq, body.data(),
                                               static_cast<uint8_t>(body.size()), wire.data(),
                                               static_cast<uint16_t>(wire.size()));
    wire.resize(length);
    return wire;
}

template <typename Message>
std::vector<uint8_t> encodeMessage(const Message &message, uint8_t seq)
{
    std::vector<uint8_t> wire(proto::kMaxWireFrameBytes);
    wire.resize(proto::encodeMessage(message, seq, wire.data(), static_cast<uint16_t>(wire.size())));
    return wire;
}

//! Every result (frame or error) the decoder gives for `stream`, in order.
inline std::vector<DecodedFrame> decodeAll(proto::FrameDecoder &decoder, const std::vector<uint8_t> &stream)
{
    std::vector<DecodedFrame> results;
    for (uint8_t byte : stream) {
        const auto result = decoder.feed(byte);
        if (result == proto::FrameDecoder::Result::Pending)
            continue;
        DecodedFrame d;
        d.ok = result == proto::FrameDecoder::Result::FrameReady;
        d.error = decoder.error();
        if (d.ok) {
            d.type = decoder.frame().type;
            d.seq = decoder.frame().seq;
            d.body.assign(decoder.frame().body, decoder.frame().body + decoder.frame().bodyLength);
        }
        results.push_back(d);
    }
    return results;
}

inline bool containsTripleBang(const std::vector<uint8_t> &wire)
{
    for (size_t i = 0; i + 2 < wire.size(); ++i)
        if (wire[i] == 0x21 && wire[i + 1] == 0x21 && wire[i + 2] == 0x21)
            return true;
    return false;
}

} // namespace spoonbot::test
