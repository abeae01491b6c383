#include "logic/settings.h"

#include "protocol/crc16.h"

namespace fw {

void settings_defaults(settings_t &settings)
{
    for (uint8_t j = 0; j < proto::kJointCount; ++j)
        settings.joints[j] = proto::JointConfig();
}

uint16_t settings_serialize(const settings_t &settings, uint8_t *out)
{
    uint16_t at = 0;
    out[at++] = static_cast<uint8_t>(kSettingsMagic & 0xFF);
    out[at++] = static_cast<uint8_t>(kSettingsMagic >> 8);
    out[at++] = kSettingsVersion;
    for (uint8_t j = 0; j < proto::kJointCount; ++j)
        at = static_cast<uint16_t>(at + settings.joints[j].pack(out + at));
    const uint16_t crc = proto::crc16(out, at);
    out[at++] = static_cast<uint8_t>(crc & 0xFF);
    out[at] = static_cast<uint8_t>(crc >> 8);
    return crc;
}

uint16_t settings_crc(const settings_t &settings)
{
    uint8_t image[kSettingsBytes];
    return settings_serialize(settings, image);
}

bool settings_load(Platform &platform, settings_t &settings)
{
    uint8_t image[kSettingsBytes];
    platform.readSettings(kSettingsAddress, image, kSettingsBytes);
    const uint16_t payload = kSettingsBytes - proto::kCrcBytes;
    const uint16_t stored = static_cast<uint16_t>(
        image[payload] | (static_cast<uint16_t>(image[payload + 1]) << 8));
    const bool intact = image[0] == (kSettingsMagic & 0xFF) && image[1] == (kSettingsMagic >> 8)
        && image[2] == kSettingsVersion && proto::crc16(image, payload) == stored;
    settings_t loaded;
    bool valid = intact;
    for (uint8_t j = 0; valid && j < proto::kJointCount; ++j) {
        loaded.joints[j].unpack(image + 3 + j * proto::JointConfig::kBytes);
        valid = proto::checkJointConfig(loaded.joints[j]) == proto::Code::Ok;
    }
    if (valid)
        settings = loaded;
    else
        settings_defaults(settings);
    return valid;
}

uint16_t settings_store(Platform &platform, const settings_t &settings)
{
    uint8_t image[kSettingsBytes];
    const uint16_t crc = settings_serialize(settings, image);
    platform.writeSettings(kSettingsAddress, image, kSettingsBytes);
    return crc;
}

} // namespace fw
