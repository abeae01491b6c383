#include "teach/jogpanel.h"

#include "plainwords.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeyEvent>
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
//! [ms] held this long, a tap becomes a hold.
constexpr int kHoldDelayMs = 400;
//! [ms] a held button repeats this often: each repeat refreshes the hold's deadman.
constexpr int kRepeatMs = 50;

//! The spoon direction of a jog key; empty for other keys.
std::optional<session::JogDirection> directionOfKey(int key)
{
    switch (key) {
    case Qt::Key_Up: return session::JogDirection::Up;
    case Qt::Key_Down: return session::JogDirection::Down;
    case Qt::Key_Left: return session::JogDirection::Left;
    case Qt::Key_Right: return session::JogDirection::Right;
    case Qt::Key_PageUp: return session::JogDirection::Away;
    case Qt::Key_PageDown: return session::JogDirection::Toward;
    default: return std::nullopt;
    }
}

} // namespace

JogPanel::JogPanel(const RobotModel &model, session::HoldJog::Hooks hooks, QWidget *parent)
    : QWidget(parent)
    , m_model(model)
    , m_pose(model.homeDeg)
{
    hooks.step = [this] { return holdStep(); };
    m_hold = std::make_unique<session::HoldJog>(std::move(hooks));
    connect(m_hold.get(), &session::HoldJog::holdEnded, this, [this](bool lost) {
        if (lost)
            m_held.reset(); // the release never came: the next press is a fresh step
    });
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
        // Held down, the button repeats pressed(): the first is one step, the rest keep the hold.
        button->setAutoRepeat(true);
        button->setAutoRepeatDelay(kHoldDelayMs);
        button->setAutoRepeatInterval(kRepeatMs);
        connect(button, &QPushButton::pressed, this, [this, direction] { pressJog(direction); });
        connect(button, &QPushButton::released, this, [this, button] {
            if (!button->isDown()) // not a repeat: the real release
                releaseJog();
        });
        m_spoonButtons[direction] = button;
    }
    m_step = new QComboBox(box);
    m_step->setAccessibleName(tr("Step size"));
    for (double mm : {1.0, 5.0, 10.0, 20.0})
        m_step->addItem(tr("%1 mm").arg(mm), mm);
    m_step->setCurrentIndex(1);
    box->setFocusPolicy(Qt::StrongFocus); // the arrow keys jog while the box has the focus
    box->installEventFilter(this);
    for (auto &[direction, button] : m_spoonButtons)
        button->installEventFilter(this);
    grid->addWidget(new QLabel(tr("Step:"), box), 1, 3, Qt::AlignRight);
    grid->addWidget(m_step, 1, 4);
    return box;
}

QPushButton *JogPanel::spoonButton(session::JogDirection direction) const { return m_spoonButtons.at(direction); }

void JogPanel::pressJog(session::JogDirection direction)
{
    if (m_held != direction) { // the first press: one chosen step (step mode)
        m_hold->release();
        m_held = direction;
        jog(direction);
    } else if (m_hold->holding()) {
        m_hold->refresh();
    } else {
        m_hold->press(); // still down after the first step: it becomes a hold
    }
}

void JogPanel::releaseJog()
{
    m_held.reset();
    m_hold->release();
}

bool JogPanel::holdStep()
{
    if (!m_held)
        return false;
    Result<JointVector> target = session::jogSpoon(m_model, m_pose, *m_held, session::kHoldStepMm);
    if (!target)
        return false;
    setPose(*target);
    emit targetChanged(*target);
    return true;
}

bool JogPanel::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease) {
        const auto *key = static_cast<QKeyEvent *>(event);
        if (const std::optional<session::JogDirection> direction = directionOfKey(key->key())) {
            if (event->type() == QEvent::KeyPress)
                pressJog(*direction); // auto-repeats keep the hold
            else if (!key->isAutoRepeat())
                releaseJog();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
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
