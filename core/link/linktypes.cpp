#include "link/linktypes.h"

namespace spoonbot::link {

QString stateName(LinkState state)
{
    switch (state) {
    case LinkState::Disconnected: return QStringLiteral("disconnected");
    case LinkState::Connecting: return QStringLiteral("connecting");
    case LinkState::Ready: return QStringLiteral("ready");
    case LinkState::Starting: return QStringLiteral("starting");
    case LinkState::Running: return QStringLiteral("running");
    case LinkState::Paused: return QStringLiteral("paused");
    case LinkState::Stopped: return QStringLiteral("stopped");
    case LinkState::Faulted: return QStringLiteral("faulted");
    }
    return QStringLiteral("unknown");
}

} // namespace spoonbot::link
