#pragma once
// A user profile on disk is a poses file (cycle/posesfile.h, schema_version 1) that the CLI
// can run as it is, plus one object the poses reader ignores:
//   "profile": { "name": "Anna", "taught": ["home", "bowl_1", "mouth"] }
// Poses not in "taught" are written as placeholders (the home pose, or zeros) and read back
// as not taught. A plain poses file without "profile" reads as fully taught.

#include "common/error.h"
#include "session/userprofile.h"

#include <QByteArray>
#include <QString>

namespace spoonbot::session {

//! ConfigInvalid naming the field, like parsePosesFile; `fallbackName` names a file without
//! "profile.name" (e.g. the file's base name).
Result<UserProfile> parseUserProfile(const QByteArray &json, const QString &fallbackName);

//! Indented JSON; parseUserProfile() gives it back.
QByteArray userProfileToJson(const UserProfile &profile);

} // namespace spoonbot::session
