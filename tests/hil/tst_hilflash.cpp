// Flashing through the Mega's own bootloader. spoonbot-sim runs Debian's stk500v2 Mega
// bootloader (arduino-core-avr) from the boot section over an erased application;
// `spoonbot-cli flash` drives Debian's avrdude through the pty, as through a real board;
// the MCU starts the new firmware; the host connects through the bootloader's wait after
// the open's reset and runs a feeding cycle on it. Times are printed for the record.

#include "emulatorprocess.h"
#include "common/testmain.h"

#include <QElapsedTimer>
#include <QProcess>

using spoonbot::test::EmulatorProcess;

namespace {

constexpr int kCliWaitMs = 180000; //!< [ms] wall; the emulator may run slower than real time

struct Cli
{
    int exitCode = -1;
    QString out, err;
    qint64 wallMs = 0;
};

Cli runCli(const QStringList &arguments)
{
    QProcess process;
    QElapsedTimer wall;
    wall.start();
    process.start(QStringLiteral(SPOONBOT_CLI_PATH), arguments);
    process.closeWriteChannel(); // run: Enter (or end of input) is Done at the mouth
    Cli cli;
    // The event loop must run meanwhile: it reads the emulator's report, which blocks the
    // emulator once its pipe is full.
    if (!QTest::qWaitFor([&] { return process.state() == QProcess::NotRunning; }, kCliWaitMs)) {
        process.kill();
        process.waitForFinished();
    }
    cli.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    cli.out = QString::fromUtf8(process.readAllStandardOutput());
    cli.err = QString::fromUtf8(process.readAllStandardError());
    cli.wallMs = wall.elapsed();
    return cli;
}

} // namespace

class TestHilFlash : public QObject
{
    Q_OBJECT

private slots:
    void flashesThroughTheBootloaderAndFeedsOnTheNewFirmware()
    {
        EmulatorProcess board(QStringLiteral("-"), {QStringLiteral("--bootloader"), QStringLiteral(SPOONBOT_BOOTLOADER_HEX)});
        QVERIFY(board.ready());

        const Cli flash = runCli({QStringLiteral("flash"), QStringLiteral("--port"), board.path(), QStringLiteral("--hex"),
                                  QStringLiteral(SPOONBOT_FIRMWARE_HEX)});
        QVERIFY2(flash.exitCode == 0, qPrintable(flash.err + flash.out));
        QVERIFY2(flash.err.contains(QStringLiteral("bytes of flash verified")) || flash.out.contains(QStringLiteral("bytes of flash verified")),
                 qPrintable(flash.err));
        // avrdude's open reset the MCU into the bootloader; leaving programming mode, the
        // bootloader jumps to the new application at address 0.
        QVERIFY(!board.opensUs().isEmpty());
        const double flashOpenUs = board.opensUs().last();
        const auto startedUs = [&](double afterUs) -> std::optional<double> {
            for (const double t : board.startsUs())
                if (t > afterUs)
                    return t;
            return std::nullopt;
        };
        QVERIFY(QTest::qWaitFor([&] { return startedUs(flashOpenUs).has_value(); }, 20000));
        qInfo("flash through the emulated bootloader: %.2f s emulated from avrdude's open to the new "
              "firmware's start, %.2f s wall for spoonbot-cli flash",
              (*startedUs(flashOpenUs) - flashOpenUs) / 1e6, flash.wallMs / 1000.0);

        const Cli run = runCli({QStringLiteral("run"), QStringLiteral("--port"), board.path(), QStringLiteral("--cycle"),
                                QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json"),
                                QStringLiteral("--preset"), QStringLiteral("fast")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err.right(800) + run.out));
        QVERIFY(run.err.contains(QStringLiteral("100.0 %")));
        QVERIFY(run.out.contains("underruns: 0\n"));
        QVERIFY(run.out.contains("crc_errors: 0\n"));
        // The host's open reset the MCU again; the bootloader waited for a programmer, then
        // started the firmware, whose HELLO the host took.
        QVERIFY(board.opensUs().last() > flashOpenUs);
        const double runOpenUs = board.opensUs().last();
        const auto appStart = startedUs(runOpenUs);
        const auto hello = appStart ? board.firstTxAfterUs(*appStart) : std::nullopt;
        QVERIFY(appStart && hello);
        const double windowMs = (*appStart - runOpenUs) / 1000.0;
        qInfo("bootloader window after the host's open: %.1f ms emulated; first byte of the firmware "
              "%.1f ms after the open",
              windowMs, (*hello - runOpenUs) / 1000.0);
        QVERIFY2(windowMs >= 500.0, qPrintable(QString::number(windowMs))); // not the 10-20 ms of a bare MCU
    }
};

SPOONBOT_TEST_MAIN_CORE(TestHilFlash)
#include "tst_hilflash.moc"
