#pragma once
// A fake avrdude for the flashing tests: a shell script in a temporary directory that
// records its arguments, prints a given text on stderr and exits with a given code. Put
// dir() first on PATH and the flasher runs it instead of the real one.

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

namespace spoonbot::test {

class FakeAvrdude
{
public:
    //! `body` runs after the arguments are recorded (e.g. "exec sleep 30").
    FakeAvrdude(const QByteArray &stderrText, int exitCode, const QByteArray &body = {})
    {
        QDir(m_dir.path()).mkpath(QStringLiteral("bin"));
        QFile stderrFile(m_dir.filePath(QStringLiteral("stderr.txt")));
        stderrFile.open(QIODevice::WriteOnly);
        stderrFile.write(stderrText);
        QFile script(m_dir.filePath(QStringLiteral("bin/avrdude")));
        script.open(QIODevice::WriteOnly);
        script.write("#!/bin/sh\n"
                     "here=$(dirname \"$0\")/..\n"
                     "printf '%s\\n' \"$@\" > \"$here/args.txt\"\n"
                     "cat \"$here/stderr.txt\" >&2\n"
                     + body + "\nexit " + QByteArray::number(exitCode) + "\n");
        script.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        // A port that exists (the flasher checks) and a minimal Intel HEX file (EOF record).
        writeFile(portPath(), {});
        writeFile(hexPath(), ":00000001FF\n");
    }

    QString dirPath() const { return m_dir.path(); }
    QString binDir() const { return m_dir.filePath(QStringLiteral("bin")); }
    QString portPath() const { return m_dir.filePath(QStringLiteral("ttyFAKE0")); }
    QString hexPath() const { return m_dir.filePath(QStringLiteral("firmware.hex")); }
    QString filePath(const QString &name) const { return m_dir.filePath(name); }
    //! PATH with the fake first, then the system's (for sh, cat, sleep).
    QByteArray path() const { return binDir().toLocal8Bit() + ":/usr/bin:/bin"; }

    //! The arguments of the last run, one per element; empty if it never ran.
    QStringList arguments() const
    {
        QFile file(m_dir.filePath(QStringLiteral("args.txt")));
        if (!file.open(QIODevice::ReadOnly))
            return {};
        return QString::fromLocal8Bit(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    }

    static void writeFile(const QString &path, const QByteArray &content)
    {
        QFile file(path);
        file.open(QIODevice::WriteOnly);
        file.write(content);
    }

private:
    QTemporaryDir m_dir;
};

} // namespace spoonbot::test
