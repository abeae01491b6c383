#include "session/meallogfile.h"

#include "storage/atomicfile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <cerrno>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace spoonbot::session {

namespace {

Error logError(int osError, const QString &path)
{
    const bool full = osError == ENOSPC || osError == EFBIG || osError == EDQUOT;
    return Error{full ? ErrorCode::DiskFull : ErrorCode::Io,
                 QStringLiteral("cannot write the meal log %1: %2").arg(path, qt_error_string(osError)).toStdString()};
}

//! The meal a log line belongs to; -1 if it has none.
qint64 mealOf(const QByteArray &line)
{
    return QJsonDocument::fromJson(line).object().value(QStringLiteral("meal")).toInteger(-1);
}

} // namespace

MealLogFile::MealLogFile(QString path, qint64 maxBytes)
    : m_path(std::move(path))
    , m_maxBytes(maxBytes)
{
}

VoidResult MealLogFile::append(const QByteArray &line)
{
    QDir().mkpath(QFileInfo(m_path).absolutePath());
    const QByteArray name = QFile::encodeName(m_path);
    const int fd = ::open(name.constData(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
        return logError(errno, m_path);
    struct stat before {};
    int failure = ::fstat(fd, &before) == 0 ? 0 : errno;
    qint64 written = 0;
    while (failure == 0 && written < line.size()) {
        const ssize_t n = ::write(fd, line.constData() + written, static_cast<size_t>(line.size() - written));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            failure = n < 0 ? errno : EIO;
        else
            written += n;
    }
    if (failure == 0 && ::fdatasync(fd) != 0)
        failure = errno;
    if (failure != 0 && written > 0) {
        // Cut the torn line off; should even that fail, the reader skips it.
        const int cut = ::ftruncate(fd, before.st_size);
        Q_UNUSED(cut)
    }
    ::close(fd);
    if (failure != 0)
        return logError(failure, m_path);
    return bound(static_cast<qint64>(before.st_size) + written);
}

Result<QByteArray> MealLogFile::readAll() const
{
    QFile file(m_path);
    if (!file.exists())
        return QByteArray();
    if (!file.open(QIODevice::ReadOnly))
        return Error{ErrorCode::Io, QStringLiteral("cannot read the meal log %1: %2").arg(m_path, file.errorString()).toStdString()};
    return file.readAll();
}

VoidResult MealLogFile::bound(qint64 sizeBytes)
{
    if (sizeBytes <= m_maxBytes)
        return Done{};
    Result<QByteArray> all = readAll();
    if (!all)
        return all.error();
    QList<QByteArray> lines = all->split('\n');
    qint64 keptBytes = all->size();
    qsizetype first = 0;
    qint64 droppedMeal = -1;
    // Drop the oldest lines until half is left, then the rest of the meal cut in two.
    while (first < lines.size() && (keptBytes > m_maxBytes / 2 || (droppedMeal >= 0 && mealOf(lines[first]) == droppedMeal))) {
        keptBytes -= lines[first].size() + 1;
        droppedMeal = mealOf(lines[first]);
        ++first;
    }
    QByteArray kept;
    for (qsizetype i = first; i < lines.size(); ++i) {
        if (!lines[i].isEmpty())
            kept += lines[i] + '\n';
    }
    return writeFileAtomically(m_path, kept, QStringLiteral("the meal log"));
}

} // namespace spoonbot::session
