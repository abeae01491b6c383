#pragma once
// The time of a plan being played back: play/pause, seek, runs in wall-clock time and stops at
// the end. Widget-free, so tests and the playback bar share one behaviour.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace spoonbot {

class PlaybackClock : public QObject
{
    Q_OBJECT

public:
    static constexpr int kTickMs = 33; //!< [ms] frame interval while playing (~30 frames/s)

    explicit PlaybackClock(QObject *parent = nullptr);

    //! A new plan length [s] (negative or NaN becomes 0): pauses and seeks to 0 s.
    void setDuration(double durationS);
    double durationS() const { return m_durationS; } //!< [s]
    double timeS() const { return m_timeS; }         //!< [s] in [0, duration]
    bool isPlaying() const { return m_timer.isActive(); }

    //! Seeks to tS [s], clamped to [0, duration]; emits timeChanged if it moved.
    void seek(double tS);
    //! Starts from the current time (from 0 s if at the end); nothing happens without a plan.
    void play();
    void pause();
    void togglePlaying();

signals:
    void timeChanged(double tS);
    void playingChanged(bool playing);

private:
    void tick();

    QTimer m_timer;
    QElapsedTimer m_wallClock;
    double m_durationS = 0.0; //!< [s]
    double m_timeS = 0.0;     //!< [s]
    double m_lastWallS = 0.0; //!< [s] wall time of the last tick
};

} // namespace spoonbot
