// spoonbot-cli flash, run as a process with a fake avrdude on PATH: the command line it runs,
// the installed firmware as the default, exit codes and the advice it prints.

#include "fakeavrdude.h"

#include "common/testmain.h"

#include <QProcess>
#include <QtTest/QTest>

using spoonbot::test::FakeAvrdude;

namespace {

struct Run
{
    int exitCode = -1;
    QString out;
    QString err;
};

//! Runs spoonbot-cli with PATH = `path` and XDG_DATA_DIRS = `dataDirs` (no installed firmware
//! unless the test puts one there).
Run runCli(const QStringList &arguments, const QByteArray &path, const QString &dataDirs)
{
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("PATH"), QString::fromLocal8Bit(path));
    environment.insert(QStringLiteral("XDG_DATA_DIRS"), dataDirs);
    environment.insert(QStringLiteral("XDG_DATA_HOME"), dataDirs);
    QProcess process;
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(SPOONBOT_CLI_PATH), QStringList{QStringLiteral("flash")} + arguments);
    if (!process.waitForFinished(60000))
        qFatal("spoonbot-cli flash did not finish");
    return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}

} // namespace

class TestCliFlash : public QObject
{
    Q_OBJECT

private slots:
    void flashesTheGivenHexFile()
    {
        const FakeAvrdude fake("avrdude: 1 bytes of flash verified\n", 0);
        const Run run = runCli({"--port", fake.portPath(), "--hex", fake.hexPath()}, fake.path(), fake.dirPath());
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QCOMPARE(fake.arguments(), (QStringList{"-p", "m2560", "-c", "wiring", "-P", fake.portPath(), "-b", "115200",
                                                "-D", "-U", "flash:w:" + fake.hexPath() + ":i"}));
        QVERIFY(run.out.contains(QLatin1String("Flashed ") + fake.hexPath()));
        QVERIFY2(run.err.contains(QLatin1String("bytes of flash verified")), "avrdude's progress reaches stderr");
    }

    void defaultsToTheInstalledFirmware()
    {
        const FakeAvrdude fake({}, 0);
        QDir(fake.dirPath()).mkpath(QStringLiteral("share/spoonbot/firmware"));
        const QString installed = fake.filePath(QStringLiteral("share/spoonbot/firmware/spoonbot-firmware.hex"));
        FakeAvrdude::writeFile(installed, ":00000001FF\n");
        const Run run = runCli({"--port", fake.portPath()}, fake.path(), fake.filePath(QStringLiteral("share")));
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY2(fake.arguments().contains("flash:w:" + installed + ":i"), qPrintable(fake.arguments().join(' ')));
    }

    void failures_data()
    {
        QTest::addColumn<QStringList>("arguments"); // PORT and HEX are the fake's
        QTest::addColumn<QByteArray>("avrdudeStderr");
        QTest::addColumn<bool>("avrdudeOnPath");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("message");
        const QStringList normal{"--port", "PORT", "--hex", "HEX"};
        QTest::newRow("no --port") << QStringList{"--hex", "HEX"} << QByteArray() << true << 2 << "--port is required";
        QTest::newRow("sim") << QStringList{"--port", "sim", "--hex", "HEX"} << QByteArray() << true << 2
                             << "nothing to flash";
        QTest::newRow("no installed firmware") << QStringList{"--port", "PORT"} << QByteArray() << true << 2
                                               << "no installed firmware found";
        QTest::newRow("avrdude missing") << normal << QByteArray() << false << 1 << "sudo apt install avrdude";
        QTest::newRow("permission") << normal
                                    << QByteArray("avrdude: ser_open(): can't open device \"PORT\": Permission denied\n")
                                    << true << 1 << "sudo adduser $USER dialout";
        QTest::newRow("not in sync") << normal
                                     << QByteArray("avrdude: stk500_getsync() attempt 10 of 10: not in sync: resp=0x00\n")
                                     << true << 1 << "did not answer avrdude (not in sync)";
        QTest::newRow("busy") << normal
                              << QByteArray("avrdude: ser_open(): can't open device \"PORT\": Device or resource busy\n")
                              << true << 1 << "is busy";
    }
    void failures()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QByteArray, avrdudeStderr);
        QFETCH(bool, avrdudeOnPath);
        QFETCH(int, exitCode);
        QFETCH(QString, message);
        const FakeAvrdude fake(avrdudeStderr, avrdudeStderr.isEmpty() ? 0 : 1);
        for (QString &argument : arguments)
            argument.replace(QLatin1String("PORT"), fake.portPath()).replace(QLatin1String("HEX"), fake.hexPath());
        const Run run = runCli(arguments, avrdudeOnPath ? fake.path() : QByteArray("/nonexistent"), fake.dirPath());
        QCOMPARE(run.exitCode, exitCode);
        QVERIFY2(run.err.contains(message), qPrintable(run.err));
        QVERIFY(!run.out.contains(QLatin1String("Flashed")));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestCliFlash)
#include "tst_cli_flash.moc"
