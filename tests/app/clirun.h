#pragma once
// Runs the built spoonbot-cli (SPOONBOT_CLI_PATH) as a process and keeps what it said.

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>

namespace spoonbot::test {

struct CliRun
{
    int exitCode = -1;
    QByteArray out; //!< stdout
    QString err;    //!< stderr

    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

inline CliRun runCli(const QStringList &arguments)
{
    QProcess process;
    process.start(QStringLiteral(SPOONBOT_CLI_PATH), arguments);
    if (!process.waitForFinished(120000))
        qFatal("spoonbot-cli did not finish");
    return {process.exitCode(), process.readAllStandardOutput(), QString::fromUtf8(process.readAllStandardError())};
}

} // namespace spoonbot::test
