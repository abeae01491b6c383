#pragma once
// Writes spoonbot's firmware to an Arduino Mega 2560 by running avrdude (-c wiring, the
// Mega's stk500v2 bootloader). Widget-free: the command line and the GUI's connection
// settings use the same class. Checks what it can before starting avrdude (the file, the
// tool, the port), then reads avrdude's exit code and stderr into a FlashFailure and a
// message that says what to do. Never blocks: output() and finished() report.

#include "common/error.h"
#include "flash/avrdudeoutput.h"

#include <QObject>
#include <QProcess>
#include <QStringList>
#include <QTimer>

namespace spoonbot::flash {

//! Longest avrdude run before it is stopped [ms]; a Mega flashes in ~10 s, and avrdude gives
//! up on a silent board after ~10 attempts of ~1 s.
inline constexpr int kFlashTimeoutMs = 120000;
//! File name of the firmware the package installs in share/spoonbot/firmware/.
inline constexpr char kFirmwareFileName[] = "spoonbot-firmware.hex";

struct FlashRequest
{
    QString port;                                //!< "/dev/ttyACM0", "ttyACM0" or a pty path
    QString hexPath;                             //!< Intel HEX file to write
    QString avrdude = QStringLiteral("avrdude"); //!< program name (found on PATH) or path
    int timeoutMs = kFlashTimeoutMs;             //!< [ms]
};

class FirmwareFlasher : public QObject
{
    Q_OBJECT
public:
    explicit FirmwareFlasher(QObject *parent = nullptr);
    ~FirmwareFlasher() override;

    //! avrdude's arguments: -p m2560 -c wiring -P port -b 115200 -D -U flash:w:hex:i.
    static QStringList avrdudeArguments(const QString &portPath, const QString &hexPath);
    //! "ttyACM0" → "/dev/ttyACM0"; paths are kept.
    static QString portPath(const QString &port);
    //! Where the shipped firmware is looked for: next to the program (../share/spoonbot/
    //! firmware/, so an unpacked or relocated install works), then the XDG data directories.
    static QStringList firmwareSearchPaths();
    //! The first existing firmwareSearchPaths() entry; empty when none exists.
    static QString shippedFirmwarePath();

    //! Checks the request and starts avrdude. finished() follows exactly once, also when a
    //! check fails (then before start() returns).
    void start(const FlashRequest &request);
    //! Stops a running avrdude; finished() reports Cancelled.
    void cancel();
    bool isRunning() const;

    //! Why the last flash failed (None after a success).
    FlashFailure lastFailure() const { return m_lastFailure; }

signals:
    //! avrdude's progress text as it arrives (stdout and stderr).
    void output(const QString &text);
    //! Done{} after avrdude wrote and verified the firmware, else an Io error whose
    //! message names the port or file and says what to do (lastFailure() has the cause).
    void finished(const spoonbot::VoidResult &status);

private:
    VoidResult check(const FlashRequest &request, QString *avrdudePath);
    void fail(FlashFailure failure, const QString &message);
    void onProcessFinished(int exitCode, QProcess::ExitStatus exitStatus);
    void onReadyRead();

    QProcess m_process;
    QTimer m_timeout;
    QString m_portPath;
    QString m_hexPath;
    QString m_stderr;                //!< everything avrdude printed in this run
    FlashFailure m_pendingFailure = FlashFailure::None; //!< set by cancel() or the timeout
    FlashFailure m_lastFailure = FlashFailure::None;
    int m_timeoutMs = kFlashTimeoutMs; //!< [ms]
};

} // namespace spoonbot::flash
