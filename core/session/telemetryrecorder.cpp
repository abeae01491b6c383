#include "session/telemetryrecorder.h"

namespace spoonbot::session {

MeasuredSample toMeasuredSample(const link::Telemetry &telemetry, double tS)
{
    MeasuredSample sample;
    sample.tS = tS;
    sample.setpointDeg = telemetry.commandedDeg;
    for (std::size_t i = 0; i < sample.accelMS2.size(); ++i)
        sample.accelMS2[i] = telemetry.accelMg[i] * kMs2PerMg;
    return sample; // the hobby servos report no angle: actualDeg stays empty
}

TelemetryRecorder::TelemetryRecorder(link::RobotLink &link, QObject *parent)
    : QObject(parent)
{
    // The link reports a STATUS's plan time (progress) and the plan's end (finished) before
    // the telemetry of that same STATUS.
    connect(&link, &link::RobotLink::progress, this, [this](double executedS, double, const QString &) {
        if (m_recording)
            m_playedS = executedS;
    });
    connect(&link, &link::RobotLink::finished, this, [this] {
        if (m_recording)
            m_finished = true;
    });
    connect(&link, &link::RobotLink::telemetry, this, &TelemetryRecorder::onTelemetry);
    connect(&link, &link::RobotLink::stopped, this, &TelemetryRecorder::discard);
    connect(&link, &link::RobotLink::disconnected, this, &TelemetryRecorder::discard);
    connect(&link, &link::RobotLink::stateChanged, this, [this](link::LinkState state) {
        if (state == link::LinkState::Faulted)
            discard();
    });
}

void TelemetryRecorder::recordNextPlan()
{
    discard();
    m_recording = true;
}

void TelemetryRecorder::onTelemetry(const link::Telemetry &telemetry)
{
    if (!m_recording)
        return;
    if (m_playedS) {
        m_samples.append(toMeasuredSample(telemetry, *m_playedS));
        m_playedS.reset();
    }
    if (m_finished) {
        const QVector<MeasuredSample> samples = m_samples;
        discard();
        emit recorded(samples);
    }
}

void TelemetryRecorder::discard()
{
    m_recording = false;
    m_finished = false;
    m_playedS.reset();
    m_samples.clear();
}

} // namespace spoonbot::session
