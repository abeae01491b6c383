#pragma once
// Atomic saves: after writeFileAtomically() returns, and after a crash, a kill or a full disk
// at any point inside it, the file holds either its old or its new content, never a mix.

#include "common/error.h"

#include <QByteArray>
#include <QString>

namespace spoonbot {

//! Writes `bytes` to a temp file `<path>.XXXXXX` beside `path` (every write(2) checked, then
//! fsync), renames it over `path` and fsyncs the directory. On failure the old file is
//! untouched and the error reads "cannot save <what> to <path>: <OS reason>": DiskFull when
//! the disk or the file-size limit is full, Io otherwise. Stale temps of `path` go first.
VoidResult writeFileAtomically(const QString &path, const QByteArray &bytes, const QString &what);

//! Removes the `<path>.XXXXXX` temp files that killed saves of `path` left [count removed].
int removeStaleSaveFiles(const QString &path);
//! The same for every file in `directory` whose name matches `wildcard`, e.g. "*.json".
int removeStaleSaveFiles(const QString &directory, const QString &wildcard);

} // namespace spoonbot
