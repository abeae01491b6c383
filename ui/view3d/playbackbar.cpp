#include "view3d/playbackbar.h"

#include "view3d/playbackclock.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>

#include <cmath>

namespace spoonbot {

PlaybackBar::PlaybackBar(QWidget *parent)
    : QWidget(parent)
    , m_clock(new PlaybackClock(this))
    , m_playButton(new QPushButton(this))
    , m_scrubber(new QSlider(Qt::Horizontal, this))
    , m_timeLabel(new QLabel(this))
{
    m_playButton->setAccessibleName(tr("Play or pause the plan"));
    m_playButton->setMinimumWidth(m_playButton->fontMetrics().horizontalAdvance(tr("Pause")) * 2);
    m_scrubber->setAccessibleName(tr("Plan time"));
    m_scrubber->setToolTip(tr("Drag to show the arm at any time of the plan"));
    m_scrubber->setSingleStep(kScrubberStepsPerS / 10);
    m_scrubber->setPageStep(kScrubberStepsPerS);
    m_timeLabel->setAccessibleName(tr("Plan time and duration"));
    // Wide enough for the longest label, so the scrubber does not jump while playing.
    m_timeLabel->setMinimumWidth(m_timeLabel->fontMetrics().horizontalAdvance(tr("%1 s / %2 s").arg("000.00", "000.00")));

    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_playButton);
    layout->addWidget(m_scrubber, 1);
    layout->addWidget(m_timeLabel);

    connect(m_playButton, &QPushButton::clicked, m_clock, &PlaybackClock::togglePlaying);
    connect(m_scrubber, &QSlider::valueChanged, this, [this](int steps) {
        m_clock->seek(static_cast<double>(steps) / kScrubberStepsPerS);
    });
    connect(m_scrubber, &QSlider::sliderPressed, m_clock, &PlaybackClock::pause);
    connect(m_clock, &PlaybackClock::timeChanged, this, &PlaybackBar::showTime);
    connect(m_clock, &PlaybackClock::playingChanged, this, &PlaybackBar::showPlaying);
    showPlaying(false);
    showTime(0.0);
}

void PlaybackBar::showTime(double tS)
{
    {
        // The scrubber follows the clock without seeking it back to a rounded time.
        const QSignalBlocker blocker(m_scrubber);
        m_scrubber->setRange(0, static_cast<int>(std::lround(m_clock->durationS() * kScrubberStepsPerS)));
        m_scrubber->setValue(static_cast<int>(std::lround(tS * kScrubberStepsPerS)));
    }
    m_timeLabel->setText(tr("%1 s / %2 s").arg(tS, 0, 'f', 2).arg(m_clock->durationS(), 0, 'f', 2));
}

void PlaybackBar::showPlaying(bool playing)
{
    m_playButton->setText(playing ? tr("Pause") : tr("Play"));
}

} // namespace spoonbot
