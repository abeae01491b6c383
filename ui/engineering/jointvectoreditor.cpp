#include "engineering/jointvectoreditor.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>

namespace spoonbot {

JointVectorEditor::JointVectorEditor(const QString &title, const RobotModel &model, QWidget *parent)
    : QGroupBox(title, parent)
{
    auto *grid = new QGridLayout(this);
    m_pose = new QComboBox(this);
    m_pose->addItem(tr("typed angles"));
    m_pose->setAccessibleName(tr("%1 saved pose").arg(title));
    grid->addWidget(new QLabel(tr("Pose"), this), 0, 0);
    grid->addWidget(m_pose, 0, 1, 1, 4);
    for (int j = 0; j < kJointCount; ++j) {
        auto *spin = new QDoubleSpinBox(this);
        spin->setDecimals(1);
        spin->setSingleStep(1.0);
        spin->setSuffix(QStringLiteral("°"));
        spin->setKeyboardTracking(false);
        spin->setAccessibleName(tr("%1 joint %2 [deg]").arg(title).arg(j + 1));
        auto *label = new QLabel(tr("J%1").arg(j + 1), this);
        label->setBuddy(spin);
        grid->addWidget(label, 1, j);
        grid->addWidget(spin, 2, j);
        m_spins[static_cast<std::size_t>(j)] = spin;
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this] {
            m_pose->setCurrentIndex(0);
            emit changed();
        });
    }
    connect(m_pose, &QComboBox::activated, this, &JointVectorEditor::applyPose);
    setLimits(model);
    setValueDeg(model.homeDeg);
}

void JointVectorEditor::setLimits(const RobotModel &model)
{
    for (int j = 0; j < kJointCount; ++j) {
        const JointLimits &limits = model.limits[static_cast<std::size_t>(j)];
        QDoubleSpinBox *spin = m_spins[static_cast<std::size_t>(j)];
        const QSignalBlocker block(spin);
        spin->setRange(limits.minDeg, limits.maxDeg);
        spin->setToolTip(tr("Joint %1, %2° to %3°").arg(j + 1).arg(limits.minDeg).arg(limits.maxDeg));
    }
}

JointVector JointVectorEditor::valueDeg() const
{
    JointVector q;
    for (int j = 0; j < kJointCount; ++j)
        q[j] = m_spins[static_cast<std::size_t>(j)]->value();
    return q;
}

void JointVectorEditor::setValueDeg(const JointVector &valueDeg)
{
    for (int j = 0; j < kJointCount; ++j) {
        const QSignalBlocker block(m_spins[static_cast<std::size_t>(j)]);
        m_spins[static_cast<std::size_t>(j)]->setValue(valueDeg[j]);
    }
}

void JointVectorEditor::setSavedPoses(const QMap<QString, JointVector> &posesDeg)
{
    m_posesDeg = posesDeg;
    const QSignalBlocker block(m_pose);
    while (m_pose->count() > 1)
        m_pose->removeItem(1);
    for (auto it = posesDeg.cbegin(); it != posesDeg.cend(); ++it)
        m_pose->addItem(it.key());
}

void JointVectorEditor::applyPose(int index)
{
    if (index <= 0)
        return;
    setValueDeg(m_posesDeg.value(m_pose->itemText(index)));
    m_pose->setCurrentIndex(index);
    emit changed();
}

} // namespace spoonbot
