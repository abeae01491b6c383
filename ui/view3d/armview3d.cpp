#include "view3d/armview3d.h"

#include "view3d/armviewport.h"
#include "view3d/playbackbar.h"
#include "view3d/playbackclock.h"

#include <QHBoxLayout>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>
#include <string>

namespace spoonbot {

namespace {

constexpr int kPathSamples = 200; //!< tip path points drawn for a plan

} // namespace

ArmView3D::ArmView3D(const RobotModel &model, QWidget *parent)
    : QWidget(parent)
    , m_viewport(new ArmViewport(model, this))
    , m_playback(new PlaybackBar(this))
    , m_resetButton(new QPushButton(tr("Reset view"), this))
{
    setAccessibleName(tr("3D arm view and playback"));
    m_resetButton->setAccessibleName(tr("Reset the 3D view"));
    m_resetButton->setToolTip(tr("Back to the default camera (also: double-click the view, or Home)"));
    m_playback->setVisible(false);

    auto *controls = new QHBoxLayout;
    controls->addWidget(m_playback, 1);
    controls->addStretch(0);
    controls->addWidget(m_resetButton);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_viewport, 1);
    layout->addLayout(controls);

    connect(m_resetButton, &QPushButton::clicked, this, &ArmView3D::resetView);
    connect(m_playback->clock(), &PlaybackClock::timeChanged, this, &ArmView3D::showPlanAt);
}

void ArmView3D::setModel(const RobotModel &model)
{
    m_viewport->setModel(model);
}

void ArmView3D::setPose(const JointVector &qDeg)
{
    m_playback->clock()->pause();
    m_viewport->setPose(qDeg);
}

JointVector ArmView3D::pose() const
{
    return m_viewport->input().poseDeg;
}

void ArmView3D::setGhosts(const JointVector &startDeg, const JointVector &goalDeg)
{
    SceneInput input = m_viewport->input();
    input.ghostStartDeg = startDeg;
    input.ghostGoalDeg = goalDeg;
    m_viewport->setInput(input);
}

void ArmView3D::clearGhosts()
{
    SceneInput input = m_viewport->input();
    input.ghostStartDeg.reset();
    input.ghostGoalDeg.reset();
    m_viewport->setInput(input);
}

void ArmView3D::setMarkers(const std::vector<Eigen::Vector3d> &bowlTipsMm,
                           const std::optional<Eigen::Vector3d> &mouthTipMm)
{
    SceneInput input = m_viewport->input();
    input.bowlTipsMm = bowlTipsMm;
    input.mouthTipMm = mouthTipMm;
    m_viewport->setInput(input);
}

void ArmView3D::setPath(const std::vector<Eigen::Vector3d> &tipPathMm)
{
    SceneInput input = m_viewport->input();
    input.tipPathMm = tipPathMm;
    m_viewport->setInput(input);
}

VoidResult ArmView3D::setPlan(double durationS, PlanSampler sampler)
{
    if (!std::isfinite(durationS) || durationS <= 0.0)
        return Error{ErrorCode::InvalidArgument,
                     "plan duration is " + std::to_string(durationS) + " s; must be finite and > 0 s", -1};
    if (!sampler)
        return Error{ErrorCode::InvalidArgument, "plan sampler is empty; a plan needs joint angles over time", -1};

    m_sampler = std::move(sampler);
    SceneInput input = m_viewport->input();
    input.tipPathMm.clear();
    input.tipPathMm.reserve(kPathSamples + 1);
    for (int i = 0; i <= kPathSamples; ++i)
        input.tipPathMm.push_back(m_viewport->sceneBuilder().tipMm(m_sampler(durationS * i / kPathSamples)));
    input.ghostStartDeg = m_sampler(0.0);
    input.ghostGoalDeg = m_sampler(durationS);
    m_viewport->setInput(input);
    m_playback->setVisible(true);
    m_playback->clock()->setDuration(durationS);
    return Done{};
}

void ArmView3D::clearPlan()
{
    m_playback->clock()->setDuration(0.0);
    m_playback->setVisible(false);
    m_sampler = nullptr;
    SceneInput input = m_viewport->input();
    input.tipPathMm.clear();
    input.ghostStartDeg.reset();
    input.ghostGoalDeg.reset();
    m_viewport->setInput(input);
}

void ArmView3D::resetView()
{
    m_viewport->resetView();
}

void ArmView3D::showPlanAt(double tS)
{
    if (m_sampler)
        m_viewport->setPose(m_sampler(tS));
}

} // namespace spoonbot
