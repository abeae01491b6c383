#include "mainwindow.h"

#include "caregiver/caregiverscreen.h"
#include "engineering/engineeringscreen.h"
#include "escapestop.h"
#include "kinematics/fksolverdh.h"
#include "ports/portdiscovery.h"
#include "plainwords.h"
#include "settings/settingsscreen.h"
#include "stopbar.h"
#include "teach/teachscreen.h"
#include "view3d/armview3d.h"

#include <QLayout>
#include <QScrollArea>
#include <QTabBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include <utility>

namespace spoonbot {

using session::SessionState;

namespace {

//! The dense screens (Teach, Engineering, Settings) scroll on a small display rather than
//! make the whole window (and with it the caregiver's screen) taller than the screen.
QScrollArea *scrollable(QWidget *page)
{
    auto *area = new QScrollArea;
    area->setFrameShape(QFrame::NoFrame);
    area->setWidgetResizable(true);
    area->setWidget(page);
    return area;
}

} // namespace

MainWindow::MainWindow(session::AppContext &context, QWidget *parent)
    : QMainWindow(parent)
    , m_context(context)
{
    setWindowTitle(tr("spoonbot"));
    const RobotModel &model = context.config().model();
    m_stopBar = new StopBar(this);
    m_caregiver = new CaregiverScreen(context.session(), context.meals(), this);
    m_teach = new TeachScreen(context, this);
    m_engineering = new EngineeringScreen(model, this);
    m_armView = new ArmView3D(model, this);
    m_settings = new SettingsScreen(context, this);

    m_tabs = new QTabWidget(this);
    m_tabs->setAccessibleName(tr("Screens"));
    m_tabs->addTab(m_caregiver, tr("Feed"));
    m_tabs->addTab(scrollable(m_teach), tr("Teach"));
    m_tabs->addTab(scrollable(m_engineering), tr("Engineering"));
    m_tabs->addTab(m_armView, tr("3D view"));
    m_tabs->addTab(scrollable(m_settings), tr("Settings"));
    QFont tabFont = m_tabs->tabBar()->font();
    tabFont.setPointSizeF(tabFont.pointSizeF() * 1.3);
    m_tabs->tabBar()->setFont(tabFont);

    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(6, 4, 6, 6);
    layout->setSpacing(4);
    layout->addWidget(m_stopBar);
    layout->addWidget(m_tabs, 1);
    setCentralWidget(central);

    session::FeedingSession &s = context.session();
    m_escape = new EscapeStop(this);
    connect(m_escape, &EscapeStop::stopRequested, &s, [&s] { s.stop(session::StopSource::EscKey); });
    connect(m_stopBar, &StopBar::stopClicked, &s, [&s] { s.stop(session::StopSource::StopButton); });
    connect(m_stopBar, &StopBar::clearClicked, &s, &session::FeedingSession::clearStop);
    connect(&s, &session::FeedingSession::stateChanged, this, &MainWindow::showState);
    connect(&s, &session::FeedingSession::stopButtonChanged, this, &MainWindow::showState);
    connect(&s, &session::FeedingSession::clearRefused, this,
            [this](const QString &reason) { m_stopBar->setStateText(reason, StatusSeverity::Fault); });
    connect(&s, &session::FeedingSession::phaseChanged, this, &MainWindow::showState);
    connect(&s, &session::FeedingSession::profileChanged, this, &MainWindow::showProfile);
    connect(&s, &session::FeedingSession::cycleStarted, this, [this] {
        const JointPlan plan = m_context.session().cyclePlan();
        m_armView->setPlan(plan.durationS(), [plan](double tS) { return plan.at(tS).q; });
    });
    connect(&context.link(), &link::RobotLink::stateChanged, this, &MainWindow::showConnection);
    connect(&context.link(), &link::RobotLink::telemetry, this,
            [this] { m_armView->setPose(m_context.session().livePoseDeg()); });
    connect(m_caregiver, &CaregiverScreen::profileEdited, this, [this](const session::UserProfile &p) {
        if (VoidResult saved = m_context.profiles().save(p); !saved)
            m_stopBar->setProfileText(tr("%1 (not saved: %2)").arg(p.name, plainSaveReason(saved.error())));
    });
    connect(m_engineering, &EngineeringScreen::executeRequested, this, [this](const ExecutablePlan &plan) {
        const auto started = m_context.session().runPlan(plan);
        const VoidResult result = started ? VoidResult(Done{}) : VoidResult(started.error());
        if (result)
            m_context.recorder().recordNextPlan();
        m_engineering->showRunResult(result);
    });
    connect(m_engineering, &EngineeringScreen::moveToStartRequested, this, [this](const JointVector &startDeg) {
        const VoidResult result = m_context.session().moveTo(startDeg);
        m_engineeringMove = result.ok();
        m_engineering->showMoveToStartResult(result);
    });
    connect(&s, &session::FeedingSession::moveFinished, this, [this] {
        if (std::exchange(m_engineeringMove, false))
            m_engineering->showAtStart();
    });
    connect(&context.link(), &link::RobotLink::errorOccurred, this, [this](const link::LinkError &error) {
        if (!endsConnection(error.kind))
            return;
        m_connectionError = plainLinkError(error, m_context.link().info().portName);
        m_stopBar->setConnectionDetails(error.message);
        showConnection();
    });
    connect(&context.recorder(), &session::TelemetryRecorder::recorded, m_engineering, &EngineeringScreen::setMeasured);
    connect(&context.config(), &RobotConfigStore::modelChanged, this,
            [this] {
                m_armView->setModel(m_context.config().model());
                m_engineering->setModel(m_context.config().model());
            });
    showConnection();
    showState();
    showProfile();
}

void MainWindow::fitTo(const QRect &availablePx)
{
    m_caregiver->setCompact(availablePx.height() < kCompactScreenHeightPx);
    // The new minimum sizes reach the window now, from the Feed screen out, not after the
    // resize was clamped to the old ones.
    for (QWidget *w = m_caregiver; w; w = w->parentWidget()) {
        if (QLayout *l = w->layout()) {
            l->invalidate();
            l->activate();
        }
    }
    resize(availablePx.size());
    move(availablePx.topLeft());
}

void MainWindow::showScreen(QWidget *screen)
{
    for (int i = 0; i < m_tabs->count(); ++i) {
        QWidget *page = m_tabs->widget(i);
        if (page == screen || page->isAncestorOf(screen))
            m_tabs->setCurrentIndex(i);
    }
}

void MainWindow::showConnection()
{
    const link::LinkInfo &info = m_context.link().info();
    const link::LinkState state = m_context.link().state();
    if (state != link::LinkState::Disconnected) {
        m_connectionError.clear();
        m_stopBar->setConnectionDetails({});
    }
    switch (state) {
    case link::LinkState::Disconnected:
        m_stopBar->setConnectionText(m_connectionError.isEmpty() ? tr("Not connected")
                                                                 : tr("Not connected. %1").arg(m_connectionError));
        break;
    case link::LinkState::Connecting: m_stopBar->setConnectionText(tr("Connecting…")); break;
    default:
        m_stopBar->setConnectionText(tr("%1 — firmware %2").arg(info.displayName, info.firmwareVersion));
        break;
    }
}

void MainWindow::showState()
{
    const session::FeedingSession &s = m_context.session();
    const SessionState state = s.state();
    QString text = session::displayName(state);
    StatusSeverity severity = StatusSeverity::Normal;
    switch (state) {
    case SessionState::Moving:
        // Teach and engineering moves have no caregiver phase: then the state alone.
        if (s.phase() != session::CaregiverPhase::None && s.phase() != session::CaregiverPhase::Done)
            text = tr("Moving — %1").arg(session::displayName(s.phase()));
        severity = StatusSeverity::Busy;
        break;
    case SessionState::Paused:
    case SessionState::WaitingForDone: severity = StatusSeverity::Warning; break;
    case SessionState::Stopped:
        text = tr("STOPPED — the arm holds still. Press Clear stop when it is safe.");
        severity = StatusSeverity::Fault;
        break;
    case SessionState::Fault:
        text = tr("Fault: %1").arg(s.faultReason());
        severity = StatusSeverity::Fault;
        break;
    case SessionState::NotConnected:
    case SessionState::Connecting: severity = StatusSeverity::Warning; break;
    case SessionState::Ready: break;
    }
    if (s.stopButtonPressed()) { // whatever else holds the arm, this must be released first
        text = tr("STOP button pressed on the robot — the arm holds still.");
        severity = StatusSeverity::Fault;
    }
    m_stopBar->setStateText(text, severity);
    m_stopBar->setLatched(state == SessionState::Stopped || state == SessionState::Fault);
}

void MainWindow::showProfile()
{
    const std::optional<session::UserProfile> &p = m_context.session().profile();
    m_stopBar->setProfileText(p ? p->name : tr("none chosen"));
    if (p) {
        // The 3D view marks where the spoon tip is taught to be above each bowl and at the mouth.
        const FkSolverDh fk(m_context.config().model());
        QMap<QString, JointVector> poses;
        std::vector<Eigen::Vector3d> bowlTipsMm;
        std::optional<Eigen::Vector3d> mouthTipMm;
        if (p->homeDeg)
            poses.insert(tr("Home"), *p->homeDeg);
        for (int b = 0; b < session::kBowlCount; ++b) {
            if (const auto &above = p->bowls[static_cast<std::size_t>(b)].above.jointsDeg) {
                poses.insert(tr("Bowl %1").arg(b + 1), *above);
                bowlTipsMm.push_back(fk.jntToSpoon(*above).tipMm);
            }
        }
        if (p->mouthDeg) {
            poses.insert(tr("Mouth"), *p->mouthDeg);
            mouthTipMm = fk.jntToSpoon(*p->mouthDeg).tipMm;
        }
        m_engineering->setSavedPoses(poses);
        m_armView->setMarkers(bowlTipsMm, mouthTipMm);
    }
}

} // namespace spoonbot
