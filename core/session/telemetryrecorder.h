#pragma once
// Records the robot's telemetry while one plan runs, in plan time, for the engineering
// screen's measured-vs-planned view: the firmware's commanded angles and the IMU's specific
// force in m/s². A STOP, fault or disconnect ends the recording without a result.

#include "common/gravity.h"
#include "compare/measuredsample.h"
#include "link/robotlink.h"

#include <QObject>
#include <QVector>

#include <optional>

namespace spoonbot::session {

//! [m/s^2] per [mg] of the IMU.
inline constexpr double kMs2PerMg = kGravityMS2 / 1000.0;

//! One telemetry report as a measured sample at plan time `tS` [s].
MeasuredSample toMeasuredSample(const link::Telemetry &telemetry, double tS);

class TelemetryRecorder : public QObject
{
    Q_OBJECT

public:
    explicit TelemetryRecorder(link::RobotLink &link, QObject *parent = nullptr);

    //! Records the plan the link runs next (call right after RobotLink::execute()).
    void recordNextPlan();
    bool recording() const { return m_recording; }

signals:
    //! The recorded plan finished; one sample per STATUS while it played, the last at its end.
    void recorded(const QVector<spoonbot::MeasuredSample> &samples);

private:
    void onTelemetry(const link::Telemetry &telemetry);
    void discard();

    bool m_recording = false;
    bool m_finished = false;         //!< the plan ended; the STATUS that ended it is still to come
    std::optional<double> m_playedS; //!< [s] plan time the link reported since the last STATUS
    QVector<MeasuredSample> m_samples;
};

} // namespace spoonbot::session
