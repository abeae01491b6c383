// Nothing saved is ever lost: each of the four savers (profile, poses file, robot file, curve
// export), in a helper process, against a full disk, a read-only directory and SIGKILL at
// random moments. After each, the file holds its old or its new content byte for byte, it
// loads, the failure is reported with the file and the reason, and no temp file stays behind.

#include "common/testmain.h"
#include "savers.h"

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <chrono>
#include <csignal>
#include <random>
#include <thread>

#include <unistd.h>

using namespace spoonbot;

namespace {

constexpr int kFileSizeLimitBytes = 1024; //!< [bytes] as in safesavehelper.cpp
constexpr int kHelperTimeoutMs = 10000;

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList filesIn(const QString &dir) { return QDir(dir).entryList(QDir::Files | QDir::Hidden, QDir::Name); }

struct HelperRun
{
    int exitCode = -1;
    QString output;
};

HelperRun runHelper(const test::Saver &saver, const QString &dir, const char *mode)
{
    QProcess helper;
    helper.start(QStringLiteral(SAFESAVE_HELPER), {saver.name, dir, QString::fromLatin1(mode)});
    if (!helper.waitForFinished(kHelperTimeoutMs) || helper.exitStatus() != QProcess::NormalExit)
        return {};
    return {helper.exitCode(), QString::fromLocal8Bit(helper.readAllStandardOutput()).trimmed()};
}

void addSaverRows()
{
    QTest::addColumn<QString>("saver");
    for (const test::Saver &s : test::savers())
        QTest::newRow(qPrintable(s.name)) << s.name;
}

} // namespace

class TestSafeSaves : public QObject
{
    Q_OBJECT

private slots:
    void fullDiskReportsAndKeepsTheOldFile_data() { addSaverRows(); }
    void fullDiskReportsAndKeepsTheOldFile()
    {
        QFETCH(QString, saver);
        const test::Saver &s = *test::saverNamed(saver);
        QVERIFY2(s.bytes(1).size() > kFileSizeLimitBytes, qPrintable(QString::number(s.bytes(1).size())));
        QTemporaryDir dir;
        QVERIFY(s.save(dir.path(), 0).ok());

        const HelperRun run = runHelper(s, dir.path(), "full-disk");
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.output.startsWith(QStringLiteral("disk_full: cannot save ")), qPrintable(run.output));
        QVERIFY2(run.output.endsWith(test::in(dir.path(), s.fileName) + QStringLiteral(": File too large")),
                 qPrintable(run.output));
        QCOMPARE(readAll(test::in(dir.path(), s.fileName)), s.bytes(0));
        QVERIFY(s.reopen(dir.path()).ok());
        QCOMPARE(filesIn(dir.path()), QStringList{s.fileName});
    }

    void readOnlyDirectoryReportsAndKeepsTheOldFile_data() { addSaverRows(); }
    void readOnlyDirectoryReportsAndKeepsTheOldFile()
    {
        // Root ignores permission bits, so the helper saves as 'nobody' when we are root; the
        // file itself stays writable to everyone: only the directory refuses the temp file.
        QFETCH(QString, saver);
        const test::Saver &s = *test::saverNamed(saver);
        QTemporaryDir top;
        const QString dir = top.filePath(QStringLiteral("store"));
        QVERIFY(QDir().mkpath(dir));
        QVERIFY(s.save(dir, 0).ok());
        const QString path = test::in(dir, s.fileName);
        const auto all = QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther;
        const auto enter = QFile::ExeOwner | QFile::ExeGroup | QFile::ExeOther;
        QVERIFY(QFile::setPermissions(path, all | QFile::WriteOwner | QFile::WriteGroup | QFile::WriteOther));
        QVERIFY(QFile::setPermissions(top.path(), all | enter | QFile::WriteOwner));
        QVERIFY(QFile::setPermissions(dir, all | enter));

        const HelperRun run = runHelper(s, dir, "read-only");
        QVERIFY(QFile::setPermissions(dir, all | enter | QFile::WriteOwner));
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.output.startsWith(QStringLiteral("io: cannot save ")), qPrintable(run.output));
        QVERIFY2(run.output.contains(path + QStringLiteral(": ")), qPrintable(run.output));
        QVERIFY2(run.output.contains(QStringLiteral("denied")), qPrintable(run.output));
        QCOMPARE(readAll(path), s.bytes(0));
        QVERIFY(s.reopen(dir).ok());
        QCOMPARE(filesIn(dir), QStringList{s.fileName});
    }

    void openRemovesOnlyStaleTempFiles_data() { addSaverRows(); }
    void openRemovesOnlyStaleTempFiles()
    {
        QFETCH(QString, saver);
        const test::Saver &s = *test::saverNamed(saver);
        QTemporaryDir dir;
        QVERIFY(s.save(dir.path(), 0).ok());
        const QStringList stale{s.fileName + QStringLiteral(".Ab12Cd"), s.fileName + QStringLiteral(".zzzzzz")};
        const QStringList kept{s.fileName + QStringLiteral(".bak"), s.fileName + QStringLiteral(".Ab12Cd7"),
                               s.fileName + QStringLiteral("~"), QStringLiteral("notes.txt"),
                               QStringLiteral("x") + s.fileName + QStringLiteral(".Ab12Cd").mid(1)};
        for (const QString &name : stale + kept) {
            QFile f(test::in(dir.path(), name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("partial");
        }
        QVERIFY(s.reopen(dir.path()).ok());
        QStringList expected = kept;
        expected.append(s.fileName);
        expected.sort();
        QCOMPARE(filesIn(dir.path()), expected);
    }

    void killDuringSaveLeavesOldOrNew_data() { addSaverRows(); }
    void killDuringSaveLeavesOldOrNew()
    {
        QFETCH(QString, saver);
        const test::Saver &s = *test::saverNamed(saver);
        QTemporaryDir dir;
        const QString path = test::in(dir.path(), s.fileName);
        const QByteArray contents[2] = {s.bytes(0), s.bytes(1)};
        QVERIFY(contents[0] != contents[1]);

        // Kill anywhere within about two saves after the helper starts its loop.
        QElapsedTimer timer;
        timer.start();
        constexpr int kTimedSaves = 4;
        for (int i = 0; i < kTimedSaves; ++i)
            QVERIFY(s.save(dir.path(), i % 2).ok());
        const auto saveUs = std::chrono::microseconds(timer.nsecsElapsed() / 1000 / kTimedSaves);
        std::mt19937 random(test::propertySeed());
        std::uniform_int_distribution<std::int64_t> delayUs(0, 2 * saveUs.count());

        // --cases is the number of kills of the whole table (200 by default), shared by the savers.
        const int kills = test::propertyCases() / static_cast<int>(test::savers().size());
        int endedAs[2] = {0, 0};
        int changed = 0; // kills after an odd number of completed saves
        int tempsLeft = 0;
        QByteArray before = readAll(path);
        for (int trial = 0; trial < kills; ++trial) {
            QProcess helper;
            helper.start(QStringLiteral(SAFESAVE_HELPER), {s.name, dir.path(), QStringLiteral("loop")});
            QVERIFY(helper.waitForReadyRead(kHelperTimeoutMs));
            std::this_thread::sleep_for(std::chrono::microseconds(delayUs(random)));
            ::kill(static_cast<pid_t>(helper.processId()), SIGKILL);
            QVERIFY(helper.waitForFinished(kHelperTimeoutMs));
            QVERIFY2(helper.exitStatus() == QProcess::CrashExit, qPrintable(helper.readAllStandardOutput()));

            const QByteArray now = readAll(path);
            QVERIFY2(now == contents[0] || now == contents[1],
                     qPrintable(QStringLiteral("trial %1: %2 bytes").arg(trial).arg(now.size())));
            ++endedAs[now == contents[0] ? 0 : 1];
            changed += now != before;
            tempsLeft += filesIn(dir.path()).size() - 1;
            QVERIFY2(s.reopen(dir.path()).ok(), qPrintable(QStringLiteral("trial %1").arg(trial)));
            QCOMPARE(filesIn(dir.path()), QStringList{s.fileName});
            before = readAll(path); // the curve export's reopen is a save
        }
        qInfo("%s: %d kills, one save %lld us, ended as variant 0: %d, variant 1: %d, changed: %d, temps left: %d",
              qPrintable(s.name), kills, static_cast<long long>(saveUs.count()), endedAs[0], endedAs[1], changed,
              tempsLeft);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestSafeSaves)
#include "tst_safesaves.moc"
