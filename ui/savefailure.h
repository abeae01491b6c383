#pragma once
// The caregiver's words for why a save failed.

#include "common/error.h"

#include <QString>

namespace spoonbot {

//! "the disk is full" for DiskFull; otherwise the error's own message, without a final period.
QString plainSaveReason(const Error &error);

} // namespace spoonbot
