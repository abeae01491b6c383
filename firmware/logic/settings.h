#pragma once
// Settings module: the calibration and limits of every joint, stored through
// Platform::readSettings/writeSettings as one block with a magic, a version and a CRC
// (layout in protocol/PROTOCOL.md). Blank or corrupt storage gives the defaults.

#include "logic/platform.h"
#include "protocol/messages.h"

#include <stdint.h>

namespace fw {

struct settings_t
{
    proto::JointConfig joints[proto::kJointCount];
};

const uint16_t kSettingsAddress = 0;
const uint16_t kSettingsMagic = 0x5342; //!< "BS" little-endian
const uint8_t kSettingsVersion = 1;
const uint16_t kSettingsBytes = 2 + 1 + proto::kJointCount * proto::JointConfig::kBytes + 2;

//! Built-in defaults (1500 us at 0 deg, 10 us/deg, ±90 deg, 60 deg/s); never enough to
//! move: the controller only moves with configured joints.
void settings_defaults(settings_t &settings);

//! Writes the storage image into `out` [kSettingsBytes]; returns its CRC.
uint16_t settings_serialize(const settings_t &settings, uint8_t *out);

//! CRC of the storage image (reported in HELLO and CONFIG_ACK).
uint16_t settings_crc(const settings_t &settings);

//! Loads the stored block. Returns true if it was intact and every joint valid; otherwise
//! `settings` holds the defaults and it returns false.
bool settings_load(Platform &platform, settings_t &settings);

//! Stores the block; returns its CRC.
uint16_t settings_store(Platform &platform, const settings_t &settings);

} // namespace fw
