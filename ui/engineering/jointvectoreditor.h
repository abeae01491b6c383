#pragma once
// Five joint angles in degrees within the joint limits, typed or picked from a saved pose.

#include "common/types.h"
#include "robot/robotmodel.h"

#include <QGroupBox>
#include <QMap>

#include <array>

class QComboBox;
class QDoubleSpinBox;

namespace spoonbot {

class JointVectorEditor : public QGroupBox
{
    Q_OBJECT
public:
    JointVectorEditor(const QString &title, const RobotModel &model, QWidget *parent = nullptr);

    JointVector valueDeg() const;
    //! Sets the angles without emitting changed() [deg].
    void setValueDeg(const JointVector &valueDeg);
    //! The joints' ranges from a new robot model (the values are kept, clamped to them).
    void setLimits(const RobotModel &model);
    //! Offers these poses in the pose box; "typed" stays the first entry.
    void setSavedPoses(const QMap<QString, JointVector> &posesDeg);

signals:
    void changed();

private:
    void applyPose(int index);

    QComboBox *m_pose = nullptr;
    std::array<QDoubleSpinBox *, kJointCount> m_spins{};
    QMap<QString, JointVector> m_posesDeg;
};

} // namespace spoonbot
