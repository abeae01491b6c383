#include "engineering/compareinputspanel.h"

#include "engineering/boundaryeditor.h"
#include "engineering/jointvectoreditor.h"
#include "engineering/profilepicker.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace spoonbot {

CompareInputsPanel::CompareInputsPanel(const RobotModel &model, QWidget *parent) : QWidget(parent)
{
    auto *column = new QVBoxLayout(this);
    m_tableVII = new QPushButton(tr("Paper Table VII move (J5 −101° → 0.5°, 6 s)"), this);
    m_tableVII->setAccessibleName(tr("Load the paper's Table VII move"));
    column->addWidget(m_tableVII);

    m_start = new JointVectorEditor(tr("Start"), model, this);
    m_goal = new JointVectorEditor(tr("Goal"), model, this);
    column->addWidget(m_start);
    column->addWidget(m_goal);
    column->addWidget(buildVia());
    column->addWidget(buildTiming());
    m_profiles = new ProfilePicker(this);
    column->addWidget(m_profiles);
    auto *boundaryBox = new QGroupBox(tr("Boundary rates (single move)"), this);
    auto *boundaryLayout = new QVBoxLayout(boundaryBox);
    m_boundary = new BoundaryEditor(boundaryBox);
    m_boundary->setMinimumHeight(170);
    boundaryLayout->addWidget(m_boundary);
    column->addWidget(boundaryBox);
    column->addWidget(buildJoints());
    column->addStretch(1);

    for (JointVectorEditor *editor : {m_start, m_goal})
        connect(editor, &JointVectorEditor::changed, this, &CompareInputsPanel::changed);
    connect(m_profiles, &ProfilePicker::changed, this, &CompareInputsPanel::changed);
    connect(m_boundary, &BoundaryEditor::changed, this, &CompareInputsPanel::changed);
}

void CompareInputsPanel::setModel(const RobotModel &model)
{
    m_start->setLimits(model);
    m_goal->setLimits(model);
    emit changed();
}

QWidget *CompareInputsPanel::buildTiming()
{
    auto *box = new QGroupBox(tr("Duration"), this);
    auto *row = new QHBoxLayout(box);
    m_duration = new QDoubleSpinBox(box);
    m_duration->setRange(0.05, 120.0);
    m_duration->setDecimals(2);
    m_duration->setValue(6.0);
    m_duration->setSuffix(tr(" s"));
    m_duration->setKeyboardTracking(false);
    m_duration->setAccessibleName(tr("Duration [s]"));
    m_fromLimits = new QCheckBox(tr("From limits (shortest)"), box);
    m_fromLimits->setAccessibleName(tr("Duration from the joint limits"));
    row->addWidget(m_duration);
    row->addWidget(m_fromLimits);
    connect(m_duration, &QDoubleSpinBox::valueChanged, this, &CompareInputsPanel::changed);
    connect(m_fromLimits, &QCheckBox::toggled, this, [this](bool on) {
        m_duration->setEnabled(!on);
        emit changed();
    });
    return box;
}

QWidget *CompareInputsPanel::buildVia()
{
    auto *box = new QGroupBox(tr("Via saved poses (cycle: stop at each / smooth)"), this);
    auto *layout = new QVBoxLayout(box);
    m_via = new QListWidget(box);
    m_via->setAccessibleName(tr("Via poses"));
    m_via->setToolTip(tr("Checked poses are passed in list order between start and goal."));
    m_via->setMaximumHeight(80);
    m_smooth = new QCheckBox(tr("Also the smooth (min-jerk) path"), box);
    m_smooth->setChecked(true);
    m_smooth->setAccessibleName(tr("Compare the smooth path through the via poses"));
    layout->addWidget(m_via);
    layout->addWidget(m_smooth);
    connect(m_via, &QListWidget::itemChanged, this, &CompareInputsPanel::changed);
    connect(m_smooth, &QCheckBox::toggled, this, &CompareInputsPanel::changed);
    return box;
}

QWidget *CompareInputsPanel::buildJoints()
{
    auto *box = new QGroupBox(tr("Show joints"), this);
    auto *row = new QHBoxLayout(box);
    for (int j = 0; j < kJointCount; ++j) {
        auto *shown = new QCheckBox(tr("J%1").arg(j + 1), box);
        shown->setChecked(true);
        shown->setAccessibleName(tr("Show joint %1").arg(j + 1));
        row->addWidget(shown);
        m_shown[static_cast<std::size_t>(j)] = shown;
        connect(shown, &QCheckBox::toggled, this, &CompareInputsPanel::shownJointsChanged);
    }
    return box;
}

ComparisonInput CompareInputsPanel::input() const
{
    ComparisonInput input;
    input.startDeg = m_start->valueDeg();
    input.goalDeg = m_goal->valueDeg();
    for (int i = 0; i < m_via->count(); ++i) {
        const auto pose = m_posesDeg.constFind(m_via->item(i)->text());
        if (m_via->item(i)->checkState() == Qt::Checked && pose != m_posesDeg.cend())
            input.viaDeg.push_back(*pose);
    }
    if (!m_fromLimits->isChecked())
        input.durationS = m_duration->value();
    input.profiles = m_profiles->profiles();
    input.boundary = m_boundary->conditions();
    input.includeSmooth = m_smooth->isChecked();
    return input;
}

void CompareInputsPanel::setInput(const ComparisonInput &input)
{
    m_start->setValueDeg(input.startDeg);
    m_goal->setValueDeg(input.goalDeg);
    {
        const QSignalBlocker blockVia(m_via);
        for (int i = 0; i < m_via->count(); ++i)
            m_via->item(i)->setCheckState(Qt::Unchecked);
    }
    const QSignalBlocker blockLimits(m_fromLimits), blockDuration(m_duration), blockSmooth(m_smooth);
    m_fromLimits->setChecked(!input.durationS);
    m_duration->setEnabled(input.durationS.has_value());
    if (input.durationS)
        m_duration->setValue(*input.durationS);
    m_smooth->setChecked(input.includeSmooth);
    m_profiles->setProfiles(input.profiles);
    m_boundary->setConditions(input.boundary);
}

std::array<bool, kJointCount> CompareInputsPanel::shownJoints() const
{
    std::array<bool, kJointCount> shown{};
    for (std::size_t j = 0; j < shown.size(); ++j)
        shown[j] = m_shown[j]->isChecked();
    return shown;
}

void CompareInputsPanel::setShownJoints(const std::array<bool, kJointCount> &shown)
{
    for (std::size_t j = 0; j < shown.size(); ++j) {
        const QSignalBlocker block(m_shown[j]);
        m_shown[j]->setChecked(shown[j]);
    }
}

void CompareInputsPanel::setSavedPoses(const QMap<QString, JointVector> &posesDeg)
{
    m_posesDeg = posesDeg;
    m_start->setSavedPoses(posesDeg);
    m_goal->setSavedPoses(posesDeg);
    const QSignalBlocker block(m_via);
    m_via->clear();
    for (auto it = posesDeg.cbegin(); it != posesDeg.cend(); ++it) {
        auto *item = new QListWidgetItem(it.key(), m_via);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Unchecked);
    }
}

} // namespace spoonbot
