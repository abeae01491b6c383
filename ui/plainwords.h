#pragma once
// The caregiver's words for what the core reports in an engineer's terms: link errors and
// refused moves and failed saves become a plain sentence; the exact message stays available
// as the details.

#include "common/error.h"
#include "link/linktypes.h"

#include <QString>

namespace spoonbot {

//! True for the errors that end or prevent a connection (not a refused plan or command).
bool endsConnection(link::LinkErrorKind kind);

//! Why a connection to `portName` failed or ended, in plain words ("No robot is plugged in at …").
QString plainLinkError(const link::LinkError &error, const QString &portName);

//! Why the arm cannot move as asked, in plain words; `hint` (may be empty) says what to try.
QString plainMoveError(const Error &error, const QString &hint = {});

//! "the disk is full" for DiskFull; otherwise the error's own message, without a final period.
QString plainSaveReason(const Error &error);

} // namespace spoonbot
