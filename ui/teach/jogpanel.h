#pragma once
// Jogging: one slider + spin box per joint (degrees, within the limits) and task-space
// buttons that move the spoon up/down, left/right, toward/away with a chosen step, level.
// Emits the target; the session moves the arm there gently.

#include "robot/robotmodel.h"
#include "session/teachmath.h"

#include <QWidget>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace spoonbot {

class JogPanel : public QWidget
{
    Q_OBJECT

public:
    explicit JogPanel(const RobotModel &model, QWidget *parent = nullptr);

    void setModel(const RobotModel &model);
    //! Shows `qDeg` without emitting targetChanged().
    void setPose(const JointVector &qDeg);
    JointVector pose() const { return m_pose; }

    QDoubleSpinBox *jointSpin(int joint) const { return m_spins[static_cast<std::size_t>(joint)]; }
    //! Jogs the spoon one step (what the task-space buttons do).
    void jog(session::JogDirection direction);

signals:
    void targetChanged(const spoonbot::JointVector &targetDeg);
    //! A task-space jog could not be solved: why in plain words, and the solver's exact message.
    void jogRefused(const QString &message, const QString &details);

private:
    void setJoint(int joint, double deg);
    QWidget *buildTaskButtons();

    RobotModel m_model;
    JointVector m_pose = JointVector::Zero();
    std::array<QSlider *, kJointCount> m_sliders{};
    std::array<QDoubleSpinBox *, kJointCount> m_spins{};
    QComboBox *m_step = nullptr;
};

} // namespace spoonbot
