#include "protocol/protocol.h"

namespace proto {

const char *codeName(Code code)
{
    switch (code) {
    case Code::Ok: return "ok";
    case Code::FrameCrc: return "frame_crc";
    case Code::FrameCobs: return "frame_cobs";
    case Code::FrameOverlong: return "frame_overlong";
    case Code::FrameShort: return "frame_short";
    case Code::UnknownType: return "unknown_type";
    case Code::BadLength: return "bad_length";
    case Code::BadCount: return "bad_count";
    case Code::SeqReplay: return "seq_replay";
    case Code::SeqGap: return "seq_gap";
    case Code::BufferFull: return "buffer_full";
    case Code::NotConfigured: return "not_configured";
    case Code::Stopped: return "stopped";
    case Code::Faulted: return "faulted";
    case Code::Busy: return "busy";
    case Code::BadState: return "bad_state";
    case Code::BufferEmpty: return "buffer_empty";
    case Code::ConfigJoint: return "config_joint";
    case Code::ConfigPulse: return "config_pulse";
    case Code::ConfigScale: return "config_scale";
    case Code::ConfigDirection: return "config_direction";
    case Code::ConfigAngle: return "config_angle";
    case Code::ConfigVelocity: return "config_velocity";
    case Code::StopButton: return "stop_button";
    case Code::HostSilent: return "host_silent";
    }
    return "unknown";
}

} // namespace proto
