#include "session/stopsource.h"

#include <array>
#include <utility>

namespace spoonbot::session {

namespace {

const std::array<std::pair<StopSource, const char *>, 4> kKeys{{
    {StopSource::StopButton, "stop_button"},
    {StopSource::EscKey, "esc"},
    {StopSource::Firmware, "firmware"},
    {StopSource::Program, "program"},
}};

} // namespace

QString keyOf(StopSource source)
{
    for (const auto &[s, key] : kKeys) {
        if (s == source)
            return QString::fromLatin1(key);
    }
    return {};
}

std::optional<StopSource> stopSourceFromKey(const QString &key)
{
    for (const auto &[s, k] : kKeys) {
        if (key == QLatin1String(k))
            return s;
    }
    return std::nullopt;
}

} // namespace spoonbot::session
