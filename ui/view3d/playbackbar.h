#pragma once
// Play/pause, a scrubber and the time label of a plan; drives a PlaybackClock.

#include <QWidget>

class QLabel;
class QPushButton;
class QSlider;

namespace spoonbot {

class PlaybackClock;

class PlaybackBar : public QWidget
{
    Q_OBJECT

public:
    static constexpr int kScrubberStepsPerS = 100; //!< scrubber resolution [steps/s] (10 ms)

    explicit PlaybackBar(QWidget *parent = nullptr);

    PlaybackClock *clock() const { return m_clock; }
    QPushButton *playButton() const { return m_playButton; }
    QSlider *scrubber() const { return m_scrubber; }
    QLabel *timeLabel() const { return m_timeLabel; }

private:
    void showTime(double tS);
    void showPlaying(bool playing);

    PlaybackClock *m_clock = nullptr;
    QPushButton *m_playButton = nullptr;
    QSlider *m_scrubber = nullptr;
    QLabel *m_timeLabel = nullptr;
};

} // namespace spoonbot
