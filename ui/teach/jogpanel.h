#pragma once
// Jogging: one slider + spin box per joint (degrees, within the limits) and task-space
// buttons that move the spoon up/down, left/right, toward/away, level. A tap (or an arrow
// key, Page Up/Down for away/toward) moves one chosen step; held, the spoon moves on in
// short steps until release (session::HoldJog: a hold whose repeats stop ends within its
// deadman). Emits the targets; the session moves the arm there gently.

#include "robot/robotmodel.h"
#include "session/holdjog.h"
#include "session/teachmath.h"

#include <QWidget>

#include <array>
#include <map>
#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace spoonbot {

class JogPanel : public QWidget
{
    Q_OBJECT

public:
    //! `hooks.step` is set here (a short step in the held direction); the caller gives
    //! readiness and dropping the queued step (the session's).
    JogPanel(const RobotModel &model, session::HoldJog::Hooks hooks, QWidget *parent = nullptr);

    void setModel(const RobotModel &model);
    //! Shows `qDeg` without emitting targetChanged().
    void setPose(const JointVector &qDeg);
    JointVector pose() const { return m_pose; }

    QDoubleSpinBox *jointSpin(int joint) const { return m_spins[static_cast<std::size_t>(joint)]; }
    //! Jogs the spoon one step (what the task-space buttons do).
    void jog(session::JogDirection direction);
    session::HoldJog &holdJog() { return *m_hold; }
    //! The spoon button of `direction`.
    QPushButton *spoonButton(session::JogDirection direction) const;

signals:
    void targetChanged(const spoonbot::JointVector &targetDeg);
    //! A task-space jog could not be solved: why in plain words, and the solver's exact message.
    void jogRefused(const QString &message, const QString &details);

private:
    void setJoint(int joint, double deg);
    //! A press, repeat or release of the jog input for `direction` (button or key).
    void pressJog(session::JogDirection direction);
    void releaseJog();
    bool holdStep();
    bool eventFilter(QObject *watched, QEvent *event) override;
    QWidget *buildTaskButtons();

    RobotModel m_model;
    JointVector m_pose = JointVector::Zero();
    std::array<QSlider *, kJointCount> m_sliders{};
    std::array<QDoubleSpinBox *, kJointCount> m_spins{};
    QComboBox *m_step = nullptr;
    std::map<session::JogDirection, QPushButton *> m_spoonButtons;
    std::unique_ptr<session::HoldJog> m_hold;
    std::optional<session::JogDirection> m_held; //!< the jog input down now
};

} // namespace spoonbot
