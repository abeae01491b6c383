#include "emulatorprocess.h"

#include <QTest>

namespace spoonbot::test {

EmulatorProcess::EmulatorProcess(const QString &elf, const QStringList &arguments)
{
    QObject::connect(&m_process, &QProcess::readyReadStandardOutput, [this] { read(); });
    m_process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    m_process.start(QStringLiteral(SPOONBOT_SIM_PATH), QStringList{elf, path()} + arguments);
}

bool EmulatorProcess::ready()
{
    return QTest::qWaitFor([this] { return m_pty; }, 20000);
}

void EmulatorProcess::kill()
{
    if (m_process.state() != QProcess::NotRunning) {
        m_process.kill();
        m_process.waitForFinished(3000);
    }
}

std::optional<double> EmulatorProcess::firstTxAfterUs(double tUs) const
{
    for (const double t : m_txUs)
        if (t > tUs)
            return t;
    return std::nullopt;
}

void EmulatorProcess::read()
{
    m_line += m_process.readAllStandardOutput();
    int end;
    while ((end = m_line.indexOf('\n')) >= 0) {
        const QList<QByteArray> f = m_line.left(end).split(' ');
        m_line.remove(0, end + 1);
        const QByteArray &kind = f.value(0);
        if (kind == "pty")
            m_pty = true;
        else if (kind == "rx" && f.size() >= 2)
            m_lastRxUs = f[1].toDouble() + f.value(2).toDouble() * kUartByteUs;
        else if (kind == "tx" && f.size() >= 2)
            m_txUs.append(f[1].toDouble());
        else if (kind == "pwm" && f.size() >= 4)
            m_pulses.add(f[1].toDouble(), f[2].toInt(), f[3].toDouble());
        else if (kind == "connect" && f.size() >= 2)
            m_opensUs.append(f[1].toDouble());
        else if (kind == "reset" && f.size() >= 2)
            m_startsUs.append(f[1].toDouble());
    }
}

} // namespace spoonbot::test
