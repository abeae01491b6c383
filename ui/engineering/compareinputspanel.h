#pragma once
// Everything the engineer chooses: start and goal, via poses, duration or "from limits",
// profiles, boundary rates and which joints to show. Emits changed() on any edit.

#include "compare/comparisoninput.h"
#include "robot/robotmodel.h"

#include <QMap>
#include <QWidget>

#include <array>

class QCheckBox;
class QDoubleSpinBox;
class QListWidget;
class QPushButton;

namespace spoonbot {

class BoundaryEditor;
class JointVectorEditor;
class ProfilePicker;

class CompareInputsPanel : public QWidget
{
    Q_OBJECT
public:
    explicit CompareInputsPanel(const RobotModel &model, QWidget *parent = nullptr);

    ComparisonInput input() const;
    //! Shows `input` in the controls without emitting changed() (via poses are cleared).
    void setInput(const ComparisonInput &input);
    //! Joint ranges of a new robot model.
    void setModel(const RobotModel &model);
    std::array<bool, kJointCount> shownJoints() const;
    void setShownJoints(const std::array<bool, kJointCount> &shown);
    void setSavedPoses(const QMap<QString, JointVector> &posesDeg);

    QPushButton *tableVIIButton() const { return m_tableVII; }

signals:
    void changed();
    //! Only the shown joints changed: no replan needed.
    void shownJointsChanged();

private:
    QWidget *buildTiming();
    QWidget *buildVia();
    QWidget *buildJoints();

    JointVectorEditor *m_start = nullptr;
    JointVectorEditor *m_goal = nullptr;
    ProfilePicker *m_profiles = nullptr;
    BoundaryEditor *m_boundary = nullptr;
    QDoubleSpinBox *m_duration = nullptr;
    QCheckBox *m_fromLimits = nullptr;
    QListWidget *m_via = nullptr;
    QCheckBox *m_smooth = nullptr;
    std::array<QCheckBox *, kJointCount> m_shown{};
    QPushButton *m_tableVII = nullptr;
    QMap<QString, JointVector> m_posesDeg;
};

} // namespace spoonbot
