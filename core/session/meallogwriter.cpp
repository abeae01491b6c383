#include "session/meallogwriter.h"

#include "session/meallogfile.h"

#include <QCoreApplication>

namespace spoonbot::session {

MealLogWriter::MealLogWriter(qint64 maxBytes, QObject *parent)
    : QObject(parent)
    , m_maxBytes(maxBytes)
{
    m_thread.setObjectName(QStringLiteral("meal log"));
    m_worker = new QObject;
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread.start(QThread::LowPriority);
}

MealLogWriter::~MealLogWriter()
{
    QMetaObject::invokeMethod(m_worker, [] {}, Qt::BlockingQueuedConnection); // the queued lines first
    m_thread.quit();
    m_thread.wait();
}

void MealLogWriter::append(const QString &path, const QByteArray &line)
{
    if (m_disabled)
        return;
    if (m_queued.load() >= kMealLogQueueLines) {
        fail(tr("the meal log cannot keep up with the disk: %1").arg(path));
        return;
    }
    ++m_queued;
    const qint64 maxBytes = m_maxBytes;
    QMetaObject::invokeMethod(m_worker, [this, path, line, maxBytes] {
        const VoidResult written = MealLogFile(path, maxBytes).append(line);
        --m_queued;
        if (!written) {
            const QString reason = QString::fromStdString(written.error().message);
            QMetaObject::invokeMethod(this, [this, reason] { fail(reason); }, Qt::QueuedConnection);
        }
    }, Qt::QueuedConnection);
}

void MealLogWriter::waitForIdle()
{
    QMetaObject::invokeMethod(m_worker, [] {}, Qt::BlockingQueuedConnection);
    QCoreApplication::sendPostedEvents(this); // deliver a failure the writes reported
}

void MealLogWriter::fail(const QString &message)
{
    if (m_disabled)
        return;
    m_disabled = true;
    emit failed(message);
}

} // namespace spoonbot::session
