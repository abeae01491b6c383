#pragma once
// Everything the application's screens share, owned in one place: the robot configuration,
// the robot link, the user profiles, the feeding session and its meal log. main() builds one on the real
// ports and the simulated robot; tests build one on a stepped simulator.

#include "link/robotlink.h"
#include "link/transport.h"
#include "robot/robotconfigstore.h"
#include "session/feedingsession.h"
#include "session/mealtracker.h"
#include "session/profilestore.h"
#include "session/telemetryrecorder.h"

#include <QObject>

namespace spoonbot::session {

class AppContext : public QObject
{
    Q_OBJECT

public:
    //! `factory` empty = serial ports and a real-time simulated robot; `profileDirectory`
    //! empty = the default under AppDataLocation; the meal logs go to its "meals" folder.
    explicit AppContext(link::TransportFactory factory = {}, QString profileDirectory = {},
                        QObject *parent = nullptr);

    RobotConfigStore &config() { return m_config; }
    link::RobotLink &link() { return m_link; }
    ProfileStore &profiles() { return m_profiles; }
    FeedingSession &session() { return m_session; }
    MealTracker &meals() { return m_meals; }
    //! Records the telemetry of plans run from the engineering screen.
    TelemetryRecorder &recorder() { return m_recorder; }

    //! Connects to `portName` ("sim" or a device) with the current robot model.
    void connectTo(const QString &portName);

private:
    RobotConfigStore m_config;
    link::RobotLink m_link;
    ProfileStore m_profiles;
    FeedingSession m_session;
    MealTracker m_meals;
    TelemetryRecorder m_recorder;
};

} // namespace spoonbot::session
