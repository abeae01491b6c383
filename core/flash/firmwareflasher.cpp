#include "flash/firmwareflasher.h"

#include "ports/portdiscovery.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

namespace spoonbot::flash {

namespace {

//! The bootloader's baud rate on the Mega 2560 (stk500v2 "wiring" protocol) [baud].
constexpr int kBootloaderBaud = 115200;

VoidResult checkHexFile(const QString &hexPath)
{
    if (hexPath.isEmpty())
        return Error{ErrorCode::Io, "no firmware file given and none is installed"};
    QFile file(hexPath);
    if (!file.exists())
        return Error{ErrorCode::Io, QStringLiteral("firmware file %1 does not exist").arg(hexPath).toStdString()};
    if (!file.open(QIODevice::ReadOnly))
        return Error{ErrorCode::Io,
                     QStringLiteral("cannot read firmware file %1: %2").arg(hexPath, file.errorString()).toStdString()};
    const QByteArray start = file.read(64).trimmed();
    if (!start.startsWith(':')) {
        return Error{ErrorCode::Io, QStringLiteral("firmware file %1 is not Intel HEX (it must start with ':')")
                                        .arg(hexPath)
                                        .toStdString()};
    }
    return Done{};
}

} // namespace

FirmwareFlasher::FirmwareFlasher(QObject *parent) : QObject(parent)
{
    m_process.setProcessChannelMode(QProcess::MergedChannels);
    m_timeout.setSingleShot(true);
    connect(&m_process, &QProcess::readyRead, this, &FirmwareFlasher::onReadyRead);
    connect(&m_process, &QProcess::finished, this, &FirmwareFlasher::onProcessFinished);
    connect(&m_process, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
        if (error == QProcess::FailedToStart)
            fail(FlashFailure::ToolMissing,
                 QStringLiteral("avrdude could not be started: %1").arg(m_process.errorString()));
    });
    connect(&m_timeout, &QTimer::timeout, this, [this] {
        m_pendingFailure = FlashFailure::TimedOut;
        m_process.kill();
    });
}

FirmwareFlasher::~FirmwareFlasher()
{
    // Quietly: nobody listens any more, and a half-written board is reflashed next time.
    disconnect(&m_process, nullptr, this, nullptr);
    if (m_process.state() != QProcess::NotRunning) {
        m_process.kill();
        m_process.waitForFinished();
    }
}

QStringList FirmwareFlasher::avrdudeArguments(const QString &portPath, const QString &hexPath)
{
    return {QStringLiteral("-p"), QStringLiteral("m2560"), QStringLiteral("-c"), QStringLiteral("wiring"),
            QStringLiteral("-P"), portPath, QStringLiteral("-b"), QString::number(kBootloaderBaud),
            QStringLiteral("-D"), QStringLiteral("-U"), QStringLiteral("flash:w:%1:i").arg(hexPath)};
}

QString FirmwareFlasher::portPath(const QString &port)
{
    return port.contains(QLatin1Char('/')) ? port : QStringLiteral("/dev/") + port;
}

QStringList FirmwareFlasher::firmwareSearchPaths()
{
    const QString relative = QStringLiteral("spoonbot/firmware/") + QLatin1String(kFirmwareFileName);
    QStringList paths{QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../share/")
                                      + relative)};
    for (const QString &dir : QStandardPaths::standardLocations(QStandardPaths::GenericDataLocation)) {
        const QString path = QDir::cleanPath(dir + QLatin1Char('/') + relative);
        if (!paths.contains(path))
            paths << path;
    }
    return paths;
}

QString FirmwareFlasher::shippedFirmwarePath()
{
    for (const QString &path : firmwareSearchPaths()) {
        if (QFileInfo::exists(path))
            return path;
    }
    return {};
}

VoidResult FirmwareFlasher::check(const FlashRequest &request, QString *avrdudePath)
{
    if (request.port.isEmpty()) {
        m_lastFailure = FlashFailure::InvalidRequest;
        return Error{ErrorCode::InvalidArgument, "no port given to flash"};
    }
    if (ports::isSimulatedPort(request.port)) {
        m_lastFailure = FlashFailure::InvalidRequest;
        return Error{ErrorCode::InvalidArgument,
                     "the simulated robot runs the firmware's logic inside spoonbot; there is nothing to flash"};
    }
    if (VoidResult hex = checkHexFile(request.hexPath); !hex) {
        m_lastFailure = FlashFailure::FirmwareMissing;
        return hex;
    }
    *avrdudePath = request.avrdude.contains(QLatin1Char('/'))
                       ? (QFileInfo(request.avrdude).isExecutable() ? request.avrdude : QString())
                       : QStandardPaths::findExecutable(request.avrdude);
    if (avrdudePath->isEmpty()) {
        m_lastFailure = FlashFailure::ToolMissing;
        return Error{ErrorCode::Io, QStringLiteral("%1 is not installed (not found on PATH); install it with: "
                                                   "sudo apt install avrdude")
                                        .arg(request.avrdude)
                                        .toStdString()};
    }
    if (!QFileInfo::exists(m_portPath)) {
        m_lastFailure = FlashFailure::PortMissing;
        return Error{ErrorCode::Io, QStringLiteral("port %1 does not exist; is the robot plugged in? "
                                                   "(spoonbot-cli ports lists the ports)")
                                        .arg(m_portPath)
                                        .toStdString()};
    }
    return Done{};
}

void FirmwareFlasher::start(const FlashRequest &request)
{
    if (isRunning()) {
        // The running flash goes on; only this request is refused.
        emit finished(Error{ErrorCode::InvalidArgument, "a flash is already running"});
        return;
    }
    m_portPath = portPath(request.port);
    m_hexPath = request.hexPath;
    m_stderr.clear();
    m_pendingFailure = FlashFailure::None;
    m_lastFailure = FlashFailure::None;
    m_timeoutMs = request.timeoutMs;
    QString avrdudePath;
    if (VoidResult ok = check(request, &avrdudePath); !ok) {
        emit finished(ok);
        return;
    }
    m_process.start(avrdudePath, avrdudeArguments(m_portPath, m_hexPath));
    if (isRunning()) // not when it failed to start (already reported)
        m_timeout.start(m_timeoutMs);
}

void FirmwareFlasher::cancel()
{
    if (!isRunning())
        return;
    m_pendingFailure = FlashFailure::Cancelled;
    m_process.kill();
}

bool FirmwareFlasher::isRunning() const
{
    return m_process.state() != QProcess::NotRunning;
}

void FirmwareFlasher::fail(FlashFailure failure, const QString &message)
{
    m_timeout.stop();
    m_lastFailure = failure;
    emit finished(Error{ErrorCode::Io, message.toStdString()});
}

void FirmwareFlasher::onReadyRead()
{
    const QString text = QString::fromLocal8Bit(m_process.readAll());
    m_stderr += text;
    emit output(text);
}

void FirmwareFlasher::onProcessFinished(int exitCode, QProcess::ExitStatus exitStatus)
{
    onReadyRead();
    if (m_pendingFailure == FlashFailure::TimedOut) {
        fail(FlashFailure::TimedOut, QStringLiteral("avrdude did not finish flashing %1 within %2 s and was stopped; "
                                                    "unplug the board, plug it in again and flash again")
                                         .arg(m_portPath)
                                         .arg(m_timeoutMs / 1000.0));
        return;
    }
    if (m_pendingFailure == FlashFailure::Cancelled) {
        fail(FlashFailure::Cancelled,
             QStringLiteral("flashing %1 was cancelled; the board may hold half-written firmware until it is flashed again")
                 .arg(m_portPath));
        return;
    }
    if (exitStatus == QProcess::CrashExit) {
        fail(FlashFailure::Other, QStringLiteral("avrdude crashed while flashing %1").arg(m_portPath));
        return;
    }
    const AvrdudeDiagnosis diagnosis = diagnoseAvrdude(exitCode, m_stderr, m_portPath, m_hexPath);
    if (diagnosis.failure != FlashFailure::None) {
        fail(diagnosis.failure, diagnosis.message);
        return;
    }
    m_timeout.stop();
    emit finished(Done{});
}

} // namespace spoonbot::flash
