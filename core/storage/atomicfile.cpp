#include "storage/atomicfile.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSaveFile>
#include <QtGlobal> // qt_error_string

#include <cerrno>

#include <fcntl.h>
#include <unistd.h>

namespace spoonbot {

namespace {

Error saveError(ErrorCode code, const QString &what, const QString &path, const QString &reason)
{
    return Error{code, QStringLiteral("cannot save %1 to %2: %3").arg(what, path, reason).toStdString()};
}

//! The error of a failed write or sync of the temp file, with errno `osError`.
Error osSaveError(int osError, const QString &what, const QString &path)
{
    const bool full = osError == ENOSPC || osError == EFBIG || osError == EDQUOT;
    return saveError(full ? ErrorCode::DiskFull : ErrorCode::Io, what, path, qt_error_string(osError));
}

//! Writes all of `bytes` to `fd`: 0, or the errno of the write that failed.
int writeAll(int fd, const QByteArray &bytes)
{
    qint64 writtenBytes = 0;
    while (writtenBytes < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.constData() + writtenBytes, static_cast<size_t>(bytes.size() - writtenBytes));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return n < 0 ? errno : EIO;
        writtenBytes += n;
    }
    return 0;
}

//! Makes the rename durable: 0, or the errno of the failing call.
int syncDirectoryOf(const QString &path)
{
    const QByteArray directory = QFile::encodeName(QFileInfo(path).absolutePath());
    const int fd = ::open(directory.constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return errno;
    const int result = ::fsync(fd) == 0 ? 0 : errno;
    ::close(fd);
    return result;
}

//! Removes the files of `directory` named `<target>.XXXXXX` where `<target>` matches the
//! regular expression `targetPattern`; the six characters are QSaveFile's random ones.
int removeStaleMatching(const QString &directory, const QString &targetPattern)
{
    const QRegularExpression stale(QStringLiteral("\\A(?:%1)\\.[A-Za-z0-9]{6}\\z").arg(targetPattern));
    QDir dir(directory);
    int removed = 0;
    for (const QString &name : dir.entryList(QDir::Files | QDir::Hidden)) {
        if (stale.match(name).hasMatch() && dir.remove(name))
            ++removed;
    }
    return removed;
}

} // namespace

VoidResult writeFileAtomically(const QString &path, const QByteArray &bytes, const QString &what)
{
    removeStaleSaveFiles(path);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return saveError(ErrorCode::Io, what, path, file.errorString());
    // Our own write(2) loop and fsync on the temp file, not QSaveFile::write(): commit()
    // loses a failed buffered flush and ignores a failed sync, then renames a truncated
    // file over the old one (Qt 6.4).
    int osError = writeAll(file.handle(), bytes);
    if (osError == 0 && ::fsync(file.handle()) != 0)
        osError = errno;
    if (osError != 0) {
        file.cancelWriting(); // the destructor removes the temp file
        return osSaveError(osError, what, path);
    }
    if (!file.commit())
        return saveError(ErrorCode::Io, what, path, file.errorString());
    if (const int dirError = syncDirectoryOf(path); dirError != 0) {
        const QString reason = QStringLiteral("the folder did not confirm the new file (%1)").arg(qt_error_string(dirError));
        return saveError(ErrorCode::Io, what, path, reason);
    }
    return Done{};
}

int removeStaleSaveFiles(const QString &path)
{
    const QFileInfo target(path);
    return removeStaleMatching(target.absolutePath(), QRegularExpression::escape(target.fileName()));
}

int removeStaleSaveFiles(const QString &directory, const QString &wildcard)
{
    return removeStaleMatching(directory, QRegularExpression::wildcardToRegularExpression(
                                              wildcard, QRegularExpression::UnanchoredWildcardConversion));
}

} // namespace spoonbot
