#include "teach/jogpanel.h"

#include "plainwords.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace spoonbot {

namespace {

//! Slider ticks per degree (0.1 deg resolution).
constexpr int kTicksPerDeg = 10;

} // namespace

JogPanel::JogPanel(const RobotModel &model, QWidget *parent)
    : QWidget(parent)
    , m_model(model)
    , m_pose(model.homeDeg)
{
    auto *joints = new QGroupBox(tr("Joints [°]"), this);
    auto *grid = new QGridLayout(joints);
    for (int j = 0; j < kJointCount; ++j) {
        auto *slider = new QSlider(Qt::Horizontal, joints);
        auto *spin = new QDoubleSpinBox(joints);
        slider->setAccessibleName(tr("Joint %1 slider").arg(j + 1));
        spin->setAccessibleName(tr("Joint %1 angle in degrees").arg(j + 1));
        spin->setDecimals(1);
        spin->setSuffix(tr(" °"));
        spin->setKeyboardTracking(false);
        spin->setMinimumWidth(100);
        grid->addWidget(new QLabel(tr("Joint %1").arg(j + 1), joints), j, 0);
        grid->addWidget(slider, j, 1);
        grid->addWidget(spin, j, 2);
        m_sliders[static_cast<std::size_t>(j)] = slider;
        m_spins[static_cast<std::size_t>(j)] = spin;
        // The slider emits on release (and on keys), so a drag sends one gentle move.
        slider->setTracking(false);
        connect(slider, &QSlider::valueChanged, this,
                [this, j](int ticks) { setJoint(j, static_cast<double>(ticks) / kTicksPerDeg); });
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, j](double deg) { setJoint(j, deg); });
    }
    grid->setColumnStretch(1, 1);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(joints);
    layout->addWidget(buildTaskButtons());
    setModel(model);
}

QWidget *JogPanel::buildTaskButtons()
{
    auto *box = new QGroupBox(tr("Move the spoon (kept level)"), this);
    auto *grid = new QGridLayout(box);
    struct Button
    {
        QString text;
        session::JogDirection direction;
        int row, column;
    };
    const Button buttons[] = {
        {tr("Up"), session::JogDirection::Up, 0, 1},          {tr("Down"), session::JogDirection::Down, 2, 1},
        {tr("Left"), session::JogDirection::Left, 1, 0},      {tr("Right"), session::JogDirection::Right, 1, 2},
        {tr("Away"), session::JogDirection::Away, 0, 3},      {tr("Toward"), session::JogDirection::Toward, 2, 3},
    };
    for (const Button &b : buttons) {
        auto *button = new QPushButton(b.text, box);
        button->setAccessibleName(tr("Spoon %1").arg(b.text));
        button->setMinimumSize(90, 44);
        grid->addWidget(button, b.row, b.column);
        const session::JogDirection direction = b.direction;
        connect(button, &QPushButton::clicked, this, [this, direction] { jog(direction); });
    }
    m_step = new QComboBox(box);
    m_step->setAccessibleName(tr("Step size"));
    for (double mm : {1.0, 5.0, 10.0, 20.0})
        m_step->addItem(tr("%1 mm").arg(mm), mm);
    m_step->setCurrentIndex(1);
    grid->addWidget(new QLabel(tr("Step:"), box), 1, 3, Qt::AlignRight);
    grid->addWidget(m_step, 1, 4);
    return box;
}

void JogPanel::setModel(const RobotModel &model)
{
    m_model = model;
    for (int j = 0; j < kJointCount; ++j) {
        const JointLimits &l = model.limits[static_cast<std::size_t>(j)];
        QSignalBlocker b1(m_sliders[static_cast<std::size_t>(j)]);
        QSignalBlocker b2(m_spins[static_cast<std::size_t>(j)]);
        m_sliders[static_cast<std::size_t>(j)]->setRange(static_cast<int>(std::ceil(l.minDeg * kTicksPerDeg)),
                                                         static_cast<int>(std::floor(l.maxDeg * kTicksPerDeg)));
        m_spins[static_cast<std::size_t>(j)]->setRange(l.minDeg, l.maxDeg);
    }
    setPose(m_pose);
}

void JogPanel::setPose(const JointVector &qDeg)
{
    m_pose = qDeg;
    for (int j = 0; j < kJointCount; ++j) {
        QSignalBlocker b1(m_sliders[static_cast<std::size_t>(j)]);
        QSignalBlocker b2(m_spins[static_cast<std::size_t>(j)]);
        m_sliders[static_cast<std::size_t>(j)]->setValue(static_cast<int>(std::lround(qDeg[j] * kTicksPerDeg)));
        m_spins[static_cast<std::size_t>(j)]->setValue(qDeg[j]);
    }
}

void JogPanel::setJoint(int joint, double deg)
{
    if (std::abs(m_pose[joint] - deg) < 1e-9)
        return;
    JointVector target = m_pose;
    target[joint] = deg;
    setPose(target);
    emit targetChanged(target);
}

void JogPanel::jog(session::JogDirection direction)
{
    Result<JointVector> target = session::jogSpoon(m_model, m_pose, direction, m_step->currentData().toDouble());
    if (!target) {
        // At full stretch Up or Down brings the spoon back within reach.
        const bool stretched = target.error().code == ErrorCode::OutOfReach && direction == session::JogDirection::Away;
        emit jogRefused(plainMoveError(target.error(), stretched ? tr("Try Up or Down first.")
                                                                 : tr("Try another direction or a smaller step.")),
                        QString::fromStdString(target.error().message));
        return;
    }
    setPose(*target);
    emit targetChanged(*target);
}

} // namespace spoonbot
