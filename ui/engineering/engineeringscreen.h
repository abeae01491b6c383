#pragma once
// The engineering screen: choose a move (start/goal, duration or from limits, boundary
// conditions, optional via poses in stop or smooth mode), compare several profiles as
// q/v/a/jerk charts and a metrics table, export samples and charts, and after a run compare
// the measured telemetry with the plan. The planning itself lives in ComparisonModel.

#include "compare/measuredsample.h"
#include "link/executableplan.h"
#include "robot/robotmodel.h"

#include <QMap>
#include <QString>
#include <QVector>
#include <QWidget>

namespace spoonbot {

class ComparisonModel;
class CompareInputsPanel;
class CurveCharts;
class MetricsTable;
class MeasuredView;

class EngineeringScreen : public QWidget
{
    Q_OBJECT
public:
    explicit EngineeringScreen(const RobotModel &model, QWidget *parent = nullptr);
    ~EngineeringScreen() override;

    //! The model behind the screen (inputs, planned curves, metrics); owned by the screen.
    ComparisonModel &comparison() { return *m_comparison; }
    const CurveCharts &charts() const { return *m_charts; }
    const MetricsTable &metricsTable() const { return *m_metrics; }

public slots:
    //! Poses of the active user profile (name → joint angles [deg]) offered as start, goal and via.
    void setSavedPoses(const QMap<QString, JointVector> &posesDeg);
    //! Telemetry recorded while the last requested plan ran; shown against that plan.
    void setMeasured(const QVector<spoonbot::MeasuredSample> &samples);
    //! The paper's Table VII move: joint 5, -101 deg -> 0.5 deg in 6 s, parabolic, cubic, septic, nonic.
    void applyTableVIIPreset();

signals:
    //! The user asked to run the selected curve's plan on the robot.
    void executeRequested(const spoonbot::ExecutablePlan &plan);

private:
    ComparisonModel *m_comparison = nullptr;
    CompareInputsPanel *m_inputs = nullptr;
    CurveCharts *m_charts = nullptr;
    MetricsTable *m_metrics = nullptr;
    MeasuredView *m_measured = nullptr;
};

} // namespace spoonbot
