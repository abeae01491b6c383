// FirmwareFlasher against a fake avrdude: the exact command line, avrdude's failure texts
// read into causes, the checks made before avrdude runs, timeout and cancel.

#include "fakeavrdude.h"

#include "common/testmain.h"
#include "flash/avrdudeoutput.h"
#include "flash/firmwareflasher.h"

#include <QtTest/QTest>

#include <optional>

using spoonbot::VoidResult;
using spoonbot::flash::FirmwareFlasher;
using spoonbot::flash::FlashFailure;
using spoonbot::flash::FlashRequest;
using spoonbot::test::FakeAvrdude;

Q_DECLARE_METATYPE(spoonbot::flash::FlashFailure)

namespace {

struct Outcome
{
    std::optional<VoidResult> status;
    FlashFailure failure = FlashFailure::Other;
    QString output;
    int finishedCount = 0;
    QString message() const { return status && !*status ? QString::fromStdString(status->error().message) : QString(); }
};

//! Runs one flash with PATH = `path` and waits for finished() (status stays empty if it never came).
Outcome flash(const FlashRequest &request, const QByteArray &path, void (*whileRunning)(FirmwareFlasher &) = nullptr)
{
    const QByteArray savedPath = qgetenv("PATH");
    qputenv("PATH", path);
    FirmwareFlasher flasher;
    Outcome outcome;
    QObject::connect(&flasher, &FirmwareFlasher::output, [&](const QString &text) { outcome.output += text; });
    QObject::connect(&flasher, &FirmwareFlasher::finished, [&](const VoidResult &status) {
        outcome.status = status;
        ++outcome.finishedCount;
    });
    flasher.start(request);
    if (whileRunning && flasher.isRunning())
        whileRunning(flasher);
    (void)QTest::qWaitFor([&] { return outcome.status.has_value(); }, 60000); // the tests check status
    QCoreApplication::processEvents(); // a second finished() would arrive here
    qputenv("PATH", savedPath);
    outcome.failure = flasher.lastFailure();
    return outcome;
}

FlashRequest requestFor(const FakeAvrdude &fake)
{
    FlashRequest request;
    request.port = fake.portPath();
    request.hexPath = fake.hexPath();
    return request;
}

} // namespace

class TestFirmwareFlasher : public QObject
{
    Q_OBJECT

private slots:
    void commandLineIsTheMegaBootloaders()
    {
        QCOMPARE(FirmwareFlasher::avrdudeArguments(QStringLiteral("/dev/ttyACM0"), QStringLiteral("/x/fw.hex")),
                 (QStringList{"-p", "m2560", "-c", "wiring", "-P", "/dev/ttyACM0", "-b", "115200", "-D", "-U",
                              "flash:w:/x/fw.hex:i"}));
    }

    void portNamesBecomePaths_data()
    {
        QTest::addColumn<QString>("port");
        QTest::addColumn<QString>("path");
        QTest::newRow("short name") << "ttyACM0" << "/dev/ttyACM0";
        QTest::newRow("CH340") << "ttyUSB1" << "/dev/ttyUSB1";
        QTest::newRow("udev symlink") << "/dev/spoonbot" << "/dev/spoonbot";
        QTest::newRow("emulator pty") << "/tmp/simavr-uart0" << "/tmp/simavr-uart0";
    }
    void portNamesBecomePaths()
    {
        QFETCH(QString, port);
        QFETCH(QString, path);
        QCOMPARE(FirmwareFlasher::portPath(port), path);
    }

    void diagnosesAvrdudeOutput_data()
    {
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("stderrText");
        QTest::addColumn<FlashFailure>("failure");
        QTest::addColumn<QString>("advice");
        QTest::newRow("permission") << 1
            << "avrdude: ser_open(): can't open device \"/dev/ttyACM0\": Permission denied\n"
            << FlashFailure::PermissionDenied << "dialout";
        QTest::newRow("busy") << 1
            << "avrdude: ser_open(): can't open device \"/dev/ttyACM0\": Device or resource busy\n"
            << FlashFailure::PortBusy << "another program";
        QTest::newRow("unplugged") << 1
            << "avrdude: ser_open(): can't open device \"/dev/ttyACM0\": No such file or directory\n"
            << FlashFailure::PortMissing << "plugged in";
        QTest::newRow("stk500 not in sync") << 1
            << "avrdude: stk500_recv(): programmer is not responding\n"
               "avrdude: stk500_getsync() attempt 10 of 10: not in sync: resp=0x00\n"
            << FlashFailure::NoAnswer << "reset button";
        QTest::newRow("wiring timeout") << 1
            << "avrdude: stk500v2_ReceiveMessage(): timeout\n"
               "avrdude: stk500v2_getsync(): timeout communicating with programmer\n"
            << FlashFailure::NoAnswer << "bootloader";
        QTest::newRow("Uno on the port") << 1
            << "avrdude: Device signature = 0x1e950f (probably m328p)\n"
               "avrdude: Expected signature for ATmega2560 is 1E 98 01\n"
               "         Double check chip, or use -F to override this check.\n"
            << FlashFailure::WrongBoard << "0x1e950f";
        QTest::newRow("verify") << 1
            << "avrdude: verification error, first mismatch at byte 0x0100\n         0x0c != 0xff\n"
               "avrdude: verification error; content mismatch\n"
            << FlashFailure::VerifyFailed << "flash again";
        // "No such file" of the input file is not an unplugged board.
        QTest::newRow("hex vanished") << 1
            << "avrdude: can't open input file /x/fw.hex: No such file or directory\n"
               "avrdude: read from file '/x/fw.hex' failed\n"
            << FlashFailure::FirmwareMissing << "/x/fw.hex";
        QTest::newRow("unknown") << 3 << "avrdude: something odd happened\n\n"
            << FlashFailure::Other << "exit code 3 on /dev/ttyACM0: something odd happened";
        // Retries that then succeeded: the exit code decides.
        QTest::newRow("success after retry") << 0
            << "avrdude: stk500v2_getsync(): timeout communicating with programmer\n"
               "avrdude: 23456 bytes of flash verified\n"
            << FlashFailure::None << "";
    }
    void diagnosesAvrdudeOutput()
    {
        QFETCH(int, exitCode);
        QFETCH(QString, stderrText);
        QFETCH(FlashFailure, failure);
        QFETCH(QString, advice);
        const auto diagnosis = spoonbot::flash::diagnoseAvrdude(exitCode, stderrText, QStringLiteral("/dev/ttyACM0"),
                                                               QStringLiteral("/x/fw.hex"));
        QCOMPARE(spoonbot::flash::flashFailureName(diagnosis.failure), spoonbot::flash::flashFailureName(failure));
        QVERIFY2(diagnosis.message.contains(advice), qPrintable(diagnosis.message));
        if (failure != FlashFailure::None)
            QVERIFY2(diagnosis.message.contains(QLatin1String("/dev/ttyACM0")) || failure == FlashFailure::FirmwareMissing,
                     qPrintable(diagnosis.message));
    }

    void flashesWithTheExactArguments()
    {
        const FakeAvrdude fake("avrdude: 1 bytes of flash written\navrdude: 1 bytes of flash verified\n", 0);
        const Outcome outcome = flash(requestFor(fake), fake.path());
        QVERIFY2(outcome.status && *outcome.status, qPrintable(outcome.message()));
        QCOMPARE(outcome.finishedCount, 1);
        QCOMPARE(int(outcome.failure), int(FlashFailure::None));
        QCOMPARE(fake.arguments(), FirmwareFlasher::avrdudeArguments(fake.portPath(), fake.hexPath()));
        QVERIFY(outcome.output.contains(QLatin1String("bytes of flash verified")));
    }

    void avrdudeFailureIsDiagnosed_data()
    {
        QTest::addColumn<QByteArray>("stderrText");
        QTest::addColumn<FlashFailure>("failure");
        QTest::newRow("not in sync")
            << QByteArray("avrdude: stk500_getsync() attempt 10 of 10: not in sync: resp=0x00\n") << FlashFailure::NoAnswer;
        QTest::newRow("denied") << QByteArray("avrdude: ser_open(): can't open device \"x\": Permission denied\n")
                                << FlashFailure::PermissionDenied;
    }
    void avrdudeFailureIsDiagnosed()
    {
        QFETCH(QByteArray, stderrText);
        QFETCH(FlashFailure, failure);
        const FakeAvrdude fake(stderrText, 1);
        const Outcome outcome = flash(requestFor(fake), fake.path());
        QVERIFY(outcome.status && !*outcome.status);
        QCOMPARE(outcome.finishedCount, 1);
        QCOMPARE(spoonbot::flash::flashFailureName(outcome.failure), spoonbot::flash::flashFailureName(failure));
        QVERIFY2(outcome.message().contains(fake.portPath()), qPrintable(outcome.message()));
        QCOMPARE(outcome.status->error().code, spoonbot::ErrorCode::Io);
    }

    void missingAvrdudeSaysHowToInstall()
    {
        const FakeAvrdude fake({}, 0);
        const QTemporaryDir empty;
        const Outcome outcome = flash(requestFor(fake), empty.path().toLocal8Bit());
        QCOMPARE(spoonbot::flash::flashFailureName(outcome.failure), "tool_missing");
        QVERIFY2(outcome.message().contains(QLatin1String("sudo apt install avrdude")), qPrintable(outcome.message()));
        QVERIFY(fake.arguments().isEmpty());
    }

    void requestIsCheckedBeforeAvrdudeRuns_data()
    {
        QTest::addColumn<QString>("port"); // @PORT@, @HEX@ and @DIR@ are the fake's
        QTest::addColumn<QString>("hex");
        QTest::addColumn<FlashFailure>("failure");
        QTest::addColumn<QString>("message");
        QTest::newRow("no port") << "" << "@HEX@" << FlashFailure::InvalidRequest << "no port";
        QTest::newRow("simulated robot") << "sim" << "@HEX@" << FlashFailure::InvalidRequest << "nothing to flash";
        QTest::newRow("unplugged") << "@DIR@/ttyGONE" << "@HEX@" << FlashFailure::PortMissing << "@DIR@/ttyGONE does not exist";
        QTest::newRow("no hex") << "@PORT@" << "@DIR@/none.hex" << FlashFailure::FirmwareMissing << "@DIR@/none.hex does not exist";
        QTest::newRow("not hex") << "@PORT@" << "@DIR@/stderr.txt" << FlashFailure::FirmwareMissing << "not Intel HEX";
        QTest::newRow("no hex given") << "@PORT@" << "" << FlashFailure::FirmwareMissing << "no firmware file";
    }
    void requestIsCheckedBeforeAvrdudeRuns()
    {
        QFETCH(QString, port);
        QFETCH(QString, hex);
        QFETCH(FlashFailure, failure);
        QFETCH(QString, message);
        const FakeAvrdude fake("not a hex file\n", 0);
        const auto expand = [&](QString text) {
            return text.replace(QLatin1String("@HEX@"), fake.hexPath())
                .replace(QLatin1String("@PORT@"), fake.portPath())
                .replace(QLatin1String("@DIR@"), fake.dirPath());
        };
        FlashRequest request;
        request.port = expand(port);
        request.hexPath = expand(hex);
        const Outcome outcome = flash(request, fake.path());
        QCOMPARE(outcome.finishedCount, 1);
        QCOMPARE(spoonbot::flash::flashFailureName(outcome.failure), spoonbot::flash::flashFailureName(failure));
        QVERIFY2(outcome.message().contains(expand(message)), qPrintable(outcome.message()));
        QVERIFY2(fake.arguments().isEmpty(), "avrdude must not run");
    }

    void hungAvrdudeIsStoppedAtTheTimeout()
    {
        const FakeAvrdude fake({}, 0, "exec sleep 60");
        FlashRequest request = requestFor(fake);
        request.timeoutMs = 300;
        const Outcome outcome = flash(request, fake.path());
        QCOMPARE(spoonbot::flash::flashFailureName(outcome.failure), "timed_out");
        QVERIFY2(outcome.message().contains(QLatin1String("within 0.3 s")), qPrintable(outcome.message()));
    }

    void cancelStopsAvrdude()
    {
        const FakeAvrdude fake({}, 0, "exec sleep 60");
        const Outcome outcome = flash(requestFor(fake), fake.path(), [](FirmwareFlasher &flasher) { flasher.cancel(); });
        QCOMPARE(outcome.finishedCount, 1);
        QCOMPARE(spoonbot::flash::flashFailureName(outcome.failure), "cancelled");
    }

    void shippedFirmwareIsFoundInTheDataDirectories()
    {
        const QTemporaryDir data;
        QDir(data.path()).mkpath(QStringLiteral("spoonbot/firmware"));
        const QString hex = data.filePath(QStringLiteral("spoonbot/firmware/spoonbot-firmware.hex"));
        FakeAvrdude::writeFile(hex, ":00000001FF\n");
        const QByteArray saved = qgetenv("XDG_DATA_DIRS");
        qputenv("XDG_DATA_DIRS", data.path().toLocal8Bit());
        const QStringList searched = FirmwareFlasher::firmwareSearchPaths();
        const QString found = FirmwareFlasher::shippedFirmwarePath();
        qputenv("XDG_DATA_DIRS", saved);
        QCOMPARE(found, hex);
        // An install's own share/ comes first, so the package's firmware wins over others.
        QCOMPARE(searched.first(), QDir::cleanPath(QCoreApplication::applicationDirPath()
                                                   + QStringLiteral("/../share/spoonbot/firmware/spoonbot-firmware.hex")));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestFirmwareFlasher)
#include "tst_firmwareflasher.moc"
