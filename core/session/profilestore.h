#pragma once
// User profiles, one JSON file each (profilejson.h) in a directory — by default
// <AppDataLocation>/profiles. Writes are atomic (writeFileAtomically); opening the store removes
// the temps a killed save left. A file that does not parse is reported and kept: save()
// refuses to replace it; only an explicit remove() deletes it.

#include "common/error.h"
#include "session/userprofile.h"

#include <QObject>
#include <QString>
#include <QStringList>

namespace spoonbot::session {

class ProfileStore : public QObject
{
    Q_OBJECT

public:
    //! `directory` empty = QStandardPaths::AppDataLocation + "/profiles".
    explicit ProfileStore(QString directory = {}, QObject *parent = nullptr);

    const QString &directory() const { return m_directory; }
    //! File of the profile named `name` (exists or not).
    QString pathOf(const QString &name) const;

    //! Names of all profile files, sorted case-insensitively (corrupt ones too).
    QStringList names() const;
    bool contains(const QString &name) const;

    //! Io if unreadable, ConfigInvalid naming the file and the field if it does not parse.
    Result<UserProfile> load(const QString &name) const;
    //! Writes atomically under profile.name: DiskFull or Io, old file kept, on failure. Refuses
    //! (Io, file kept) to replace a file that does not parse.
    VoidResult save(const UserProfile &profile);
    //! A new, untaught profile; InvalidArgument if the name is empty or taken.
    Result<UserProfile> create(const QString &name);
    //! InvalidArgument if `to` is empty or taken; the profile inside is renamed too.
    VoidResult rename(const QString &from, const QString &to);
    Result<UserProfile> duplicate(const QString &from, const QString &to);
    VoidResult remove(const QString &name);

signals:
    void profilesChanged();

private:
    VoidResult checkNewName(const QString &name) const;

    QString m_directory;
};

} // namespace spoonbot::session
