#include "session/profilestore.h"

#include "session/profilejson.h"
#include "storage/atomicfile.h"

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QUrl>

#include <algorithm>

namespace spoonbot::session {

namespace {

//! Largest profile file accepted [bytes]; a real one is ~2 KiB.
constexpr qint64 kMaxProfileFileBytes = 1024 * 1024;
const QString kSuffix = QStringLiteral(".json");

Error ioError(const QString &text) { return Error{ErrorCode::Io, text.toStdString()}; }

} // namespace

ProfileStore::ProfileStore(QString directory, QObject *parent)
    : QObject(parent)
    , m_directory(directory.isEmpty()
                      ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/profiles")
                      : std::move(directory))
{
    removeStaleSaveFiles(m_directory, QStringLiteral("*") + kSuffix);
}

QString ProfileStore::pathOf(const QString &name) const
{
    // Percent-encoding keeps any name a safe, reversible file name.
    return m_directory + QLatin1Char('/') + QString::fromLatin1(QUrl::toPercentEncoding(name, " ")) + kSuffix;
}

QStringList ProfileStore::names() const
{
    QStringList out;
    const QStringList files = QDir(m_directory).entryList({QStringLiteral("*.json")}, QDir::Files);
    for (const QString &file : files)
        out.append(QUrl::fromPercentEncoding(file.chopped(kSuffix.size()).toLatin1()));
    std::sort(out.begin(), out.end(), [](const QString &a, const QString &b) {
        return QString::compare(a, b, Qt::CaseInsensitive) < 0;
    });
    return out;
}

bool ProfileStore::contains(const QString &name) const { return QFile::exists(pathOf(name)); }

Result<UserProfile> ProfileStore::load(const QString &name) const
{
    const QString path = pathOf(name);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return ioError(tr("%1: cannot read: %2").arg(path, file.errorString()));
    if (file.size() > kMaxProfileFileBytes)
        return ioError(tr("%1: %2 bytes; a profile file has at most %3").arg(path).arg(file.size()).arg(kMaxProfileFileBytes));
    Result<UserProfile> profile = parseUserProfile(file.readAll(), name);
    if (!profile)
        return Error{profile.error().code, path.toStdString() + ": " + profile.error().message};
    UserProfile out = *profile;
    out.name = name; // the file name is the key; a stale name inside must not fork the profile
    return out;
}

VoidResult ProfileStore::save(const UserProfile &profile)
{
    if (profile.name.trimmed().isEmpty())
        return Error{ErrorCode::InvalidArgument, "profile name is empty; a profile needs a name"};
    if (contains(profile.name)) {
        if (Result<UserProfile> existing = load(profile.name); !existing) {
            return ioError(tr("%1 was kept and not replaced: %2. Rename or delete that file first.")
                               .arg(pathOf(profile.name), QString::fromStdString(existing.error().message)));
        }
    }
    if (!QDir().mkpath(m_directory))
        return ioError(tr("%1: cannot create the profile folder").arg(m_directory));
    const QString what = QStringLiteral("profile '%1'").arg(profile.name);
    if (VoidResult s = writeFileAtomically(pathOf(profile.name), userProfileToJson(profile), what); !s)
        return s;
    emit profilesChanged();
    return Done{};
}

VoidResult ProfileStore::checkNewName(const QString &name) const
{
    if (name.trimmed().isEmpty())
        return Error{ErrorCode::InvalidArgument, "profile name is empty; a profile needs a name"};
    if (contains(name))
        return Error{ErrorCode::InvalidArgument, "a profile named \"" + name.toStdString() + "\" exists already"};
    return Done{};
}

Result<UserProfile> ProfileStore::create(const QString &name)
{
    if (VoidResult s = checkNewName(name); !s)
        return s.error();
    UserProfile profile;
    profile.name = name;
    if (VoidResult s = save(profile); !s)
        return s.error();
    return profile;
}

VoidResult ProfileStore::rename(const QString &from, const QString &to)
{
    Result<UserProfile> profile = duplicate(from, to);
    if (!profile)
        return profile.error();
    return remove(from);
}

Result<UserProfile> ProfileStore::duplicate(const QString &from, const QString &to)
{
    if (VoidResult s = checkNewName(to); !s)
        return s.error();
    Result<UserProfile> profile = load(from);
    if (!profile)
        return profile.error();
    UserProfile copy = *profile;
    copy.name = to;
    if (VoidResult s = save(copy); !s)
        return s.error();
    return copy;
}

VoidResult ProfileStore::remove(const QString &name)
{
    if (!QFile::remove(pathOf(name)))
        return ioError(tr("%1: cannot delete").arg(pathOf(name)));
    emit profilesChanged();
    return Done{};
}

} // namespace spoonbot::session
