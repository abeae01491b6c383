#pragma once
// Writes meal log lines on a thread of its own, so a slow or full disk never holds up the
// GUI thread that streams the motion. The queue is bounded; the first failure (a full disk,
// a queue that overflowed) disables the writer and is reported once by failed().

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QThread>

#include <atomic>

namespace spoonbot::session {

//! Lines waiting to be written at most [lines]; beyond, logging stops rather than grow.
inline constexpr int kMealLogQueueLines = 256;

class MealLogWriter : public QObject
{
    Q_OBJECT

public:
    //! `maxBytes` bounds each log file (MealLogFile).
    explicit MealLogWriter(qint64 maxBytes, QObject *parent = nullptr);
    ~MealLogWriter() override;

    //! Queues `line` for the file at `path`; returns at once. Dropped once disabled.
    void append(const QString &path, const QByteArray &line);
    //! Waits until every queued line is written (tests, and before reading a log back).
    void waitForIdle();
    //! A write failed: nothing more is written by this writer (the next start tries again).
    bool disabled() const { return m_disabled; }

signals:
    //! The first failure, with the file and the OS reason.
    void failed(const QString &message);

private:
    void fail(const QString &message);

    qint64 m_maxBytes = 0; //!< [bytes]
    QThread m_thread;
    QObject *m_worker = nullptr; //!< lives in m_thread; the writes run as its events
    std::atomic<int> m_queued{0};
    bool m_disabled = false;
};

} // namespace spoonbot::session
