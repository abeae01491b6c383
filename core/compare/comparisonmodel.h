#pragma once
// The engineering screen's state without widgets: the input, the planned curves, and a
// short debounce so that typing into a spin box replans once, not once per key.

#include "compare/comparisonplanner.h"

#include <QObject>
#include <QTimer>

namespace spoonbot {

class ComparisonModel : public QObject
{
    Q_OBJECT
public:
    explicit ComparisonModel(const RobotModel &model, QObject *parent = nullptr);

    const RobotModel &robot() const { return m_robot; }
    const ComparisonInput &input() const { return m_input; }
    const std::vector<ComparisonCurve> &curves() const { return m_curves; }
    //! Wall time of the last replan, planning and measuring all curves [ms].
    double lastReplanMs() const { return m_lastReplanMs; }

    //! A new robot (limits, kinematics): replans kReplanDebounceMs later.
    void setRobot(const RobotModel &model);
    //! Stores the input and replans kReplanDebounceMs after the last call.
    void setInput(const ComparisonInput &input);
    //! Replans at once (the debounce is cancelled) and emits replanned().
    void replanNow();

    static constexpr int kReplanDebounceMs = 30; //!< [ms]

signals:
    void replanned();

private:
    RobotModel m_robot;
    ComparisonPlanner m_planner;
    ComparisonInput m_input;
    std::vector<ComparisonCurve> m_curves;
    QTimer m_debounce;
    double m_lastReplanMs = 0.0;
};

} // namespace spoonbot
