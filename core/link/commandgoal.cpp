#include "link/commandgoal.h"

namespace spoonbot::link {

std::optional<proto::State> goalOf(proto::MsgType type)
{
    switch (type) {
    case proto::MsgType::Start: return proto::State::Running;
    case proto::MsgType::Pause: return proto::State::Paused;
    case proto::MsgType::Resume: return proto::State::Running;
    case proto::MsgType::Stop: return proto::State::Stopped;
    case proto::MsgType::Clear: return proto::State::Idle;
    default: return std::nullopt;
    }
}

QString typeName(proto::MsgType type)
{
    switch (type) {
    case proto::MsgType::Start: return QStringLiteral("START");
    case proto::MsgType::Pause: return QStringLiteral("PAUSE");
    case proto::MsgType::Resume: return QStringLiteral("RESUME");
    case proto::MsgType::Stop: return QStringLiteral("STOP");
    case proto::MsgType::Clear: return QStringLiteral("CLEAR");
    case proto::MsgType::Config: return QStringLiteral("CONFIG");
    case proto::MsgType::Setpoints: return QStringLiteral("SETPOINTS");
    default: return QStringLiteral("frame 0x%1").arg(static_cast<int>(type), 2, 16, QLatin1Char('0'));
    }
}

} // namespace spoonbot::link
