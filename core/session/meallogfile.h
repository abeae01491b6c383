#pragma once
// One profile's meal log on disk: JSON lines (mealjson.h), appended one whole line per
// write(2) with O_APPEND and synced, so a kill -9 or a power cut leaves every finished line
// intact. A failed write is cut back off, so no torn line stays. The file is bounded: past
// maxBytes it is rewritten atomically holding only the newest meals. Blocking: call it
// off the GUI thread (MealLogWriter does). No QObject.

#include "common/error.h"

#include <QByteArray>
#include <QString>

namespace spoonbot::session {

//! Default bound of one profile's meal log [bytes]: some thousand bites.
inline constexpr qint64 kMealLogMaxBytes = 1024 * 1024;

class MealLogFile
{
public:
    explicit MealLogFile(QString path, qint64 maxBytes = kMealLogMaxBytes);

    const QString &path() const { return m_path; }
    //! Appends `line` (one JSON line ending in '\n'): DiskFull when the disk or the file-size
    //! limit is full, Io otherwise; the message names the file and the OS reason.
    VoidResult append(const QByteArray &line);
    //! The whole file; empty if it does not exist yet, Io if it cannot be read.
    Result<QByteArray> readAll() const;

private:
    //! Keeps the newest whole meals, at most half of maxBytes, when the file outgrew maxBytes.
    VoidResult bound(qint64 sizeBytes);

    QString m_path;
    qint64 m_maxBytes = kMealLogMaxBytes; //!< [bytes]
};

} // namespace spoonbot::session
