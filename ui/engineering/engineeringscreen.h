#pragma once
// The engineering screen: choose a move (start/goal, duration or from limits, boundary
// conditions, optional via poses in stop or smooth mode), compare several profiles as
// q/v/a/jerk charts and a metrics table, export samples and charts, and after a run compare
// the measured telemetry with the plan. The planning itself lives in ComparisonModel.

#include "common/error.h"
#include "compare/measuredsample.h"
#include "cycle/jointplan.h"
#include "link/executableplan.h"
#include "robot/robotmodel.h"

#include <QMap>
#include <QString>
#include <QVector>
#include <QWidget>

#include <functional>
#include <optional>

class QComboBox;
class QLabel;
class QPushButton;
class QTabWidget;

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
    const MeasuredView &measuredView() const { return *m_measured; }
    CompareInputsPanel &inputs() { return *m_inputs; }
    //! The line that says what the screen did last (planned, ran, refused, exported).
    QString statusText() const;

    //! The charted samples of every curve as spoonbot.samples/1 CSV / JSON; Io on failure.
    VoidResult exportCsv(const QString &path) const;
    VoidResult exportJson(const QString &path) const;
    //! The four charts as one picture, PNG or SVG by the path's suffix: as on screen without
    //! the hover read-out, the PNG at kChartPictureScale times the screen's pixels.
    VoidResult exportCharts(const QString &path);

    static constexpr int kChartPictureScale = 2; //!< device pixel ratio of exported pictures

public slots:
    //! Poses of the active user profile (name → joint angles [deg]) offered as start, goal and via.
    void setSavedPoses(const QMap<QString, JointVector> &posesDeg);
    //! A new robot model: joint ranges and limits, and the curves planned again with it.
    void setModel(const RobotModel &model);
    //! Telemetry recorded while the last requested plan ran; shown against that plan.
    void setMeasured(const QVector<spoonbot::MeasuredSample> &samples);
    //! What became of the last executeRequested(): ok, or why the robot refused it (the link's
    //! or the session's error); a plan that does not start where the arm is offers Move to start.
    void showRunResult(const spoonbot::VoidResult &result);
    //! What became of the last moveToStartRequested(): refused, or the arm is on its way.
    void showMoveToStartResult(const spoonbot::VoidResult &result);
    //! The arm reached the start of the chosen curve: Run can follow.
    void showAtStart();
    //! The paper's Table VII move: joint 5, -101 deg -> 0.5 deg in 6 s, parabolic, cubic, septic, nonic.
    void applyTableVIIPreset();

signals:
    //! The user asked to run the selected curve's plan on the robot.
    void executeRequested(const spoonbot::ExecutablePlan &plan);
    //! The user asked to move the arm gently to the first pose of the chosen curve [deg].
    void moveToStartRequested(const spoonbot::JointVector &startDeg);

private:
    QWidget *buildActions();
    void showCurves();
    void requestExecution();
    //! The plan of the curve chosen to run, if it planned.
    const JointPlan *chosenPlan() const;
    //! Asks for a file, proposing "<profiles>-<date>.<suffix>", and writes it with `write`.
    void exportWithDialog(const QString &filter, const QString &suffix, const std::function<VoidResult(const QString &)> &write);
    void report(const VoidResult &status, const QString &done);

    ComparisonModel *m_comparison = nullptr;
    CompareInputsPanel *m_inputs = nullptr;
    CurveCharts *m_charts = nullptr;
    MetricsTable *m_metrics = nullptr;
    MeasuredView *m_measured = nullptr;
    QTabWidget *m_tabs = nullptr;
    QComboBox *m_runCurve = nullptr;
    QPushButton *m_run = nullptr;
    QPushButton *m_moveToStart = nullptr;
    QLabel *m_status = nullptr;
    std::optional<JointPlan> m_executedPlan; //!< what the last executeRequested() carried
    QString m_exportDir;                     //!< where the last export went; the dialog opens there
};

} // namespace spoonbot
