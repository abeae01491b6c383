// libFuzzer target: arbitrary bytes into the streaming decoder. Every frame it accepts
// must unpack as its type and survive pack → encode → decode unchanged; ASan/UBSan catch
// any out-of-bounds access or undefined arithmetic on the way.

#include "protocol/framedecoder.h"
#include "protocol/frameencoder.h"
#include "protocol/messages.h"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace {

void require(bool condition)
{
    if (!condition)
        __builtin_trap();
}

template <typename Message>
void checkRoundTrip(const proto::Frame &frame)
{
    Message message;
    require(message.unpack(frame.body, frame.bodyLength));
    uint8_t wire[proto::kMaxWireFrameBytes];
    const uint16_t length = proto::encodeMessage(message, frame.seq, wire, sizeof wire);
    require(length > 0 && length <= proto::maxWireBytes(frame.bodyLength));
    for (uint16_t i = 0; i + 1 < length; ++i)
        require(wire[i] != 0x00 && wire[i] != 0x21);
    proto::FrameDecoder again;
    for (uint16_t i = 0; i + 1 < length; ++i)
        require(again.feed(wire[i]) == proto::FrameDecoder::Result::Pending);
    require(again.feed(wire[length - 1]) == proto::FrameDecoder::Result::FrameReady);
    require(again.frame().type == frame.type && again.frame().seq == frame.seq);
    require(again.frame().bodyLength == frame.bodyLength);
    require(std::memcmp(again.frame().body, frame.body, frame.bodyLength) == 0);
}

void checkFrame(const proto::Frame &frame)
{
    switch (static_cast<proto::MsgType>(frame.type)) {
    case proto::MsgType::Hello: checkRoundTrip<proto::Hello>(frame); break;
    case proto::MsgType::Config: checkRoundTrip<proto::Config>(frame); break;
    case proto::MsgType::ConfigAck: checkRoundTrip<proto::ConfigAck>(frame); break;
    case proto::MsgType::Setpoints: checkRoundTrip<proto::Setpoints>(frame); break;
    case proto::MsgType::Ack: checkRoundTrip<proto::Ack>(frame); break;
    case proto::MsgType::Nak: checkRoundTrip<proto::Nak>(frame); break;
    case proto::MsgType::Status: checkRoundTrip<proto::Status>(frame); break;
    default: require(proto::isEmptyCommand(static_cast<proto::MsgType>(frame.type))
                     && frame.bodyLength == 0);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    proto::FrameDecoder decoder;
    for (size_t i = 0; i < size; ++i) {
        const proto::FrameDecoder::Result result = decoder.feed(data[i]);
        if (result == proto::FrameDecoder::Result::FrameReady)
            checkFrame(decoder.frame());
        else if (result == proto::FrameDecoder::Result::Error)
            require(decoder.error() != proto::Code::Ok);
    }
    return 0;
}
