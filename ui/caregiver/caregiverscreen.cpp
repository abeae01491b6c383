#include "caregiver/caregiverscreen.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace spoonbot {

using session::CaregiverPhase;
using session::SessionState;

namespace {

constexpr int kFeedHeightPx = 150;
constexpr int kBowlHeightPx = 96;
//! Dwell choices at the mouth [s]; 0 = wait for Done.
constexpr std::array<double, 4> kDwellChoicesS{0.0, 2.0, 4.0, 6.0};

//! `bowl` wrapped into 0 .. kBowlCount - 1.
int wrappedBowl(int bowl) { return (bowl % session::kBowlCount + session::kBowlCount) % session::kBowlCount; }

QFont scaled(QFont font, double factor, bool bold = false)
{
    font.setPointSizeF(font.pointSizeF() * factor);
    font.setBold(bold);
    return font;
}

} // namespace

CaregiverScreen::CaregiverScreen(session::FeedingSession &session, QWidget *parent)
    : QWidget(parent)
    , m_session(session)
{
    setFocusPolicy(Qt::StrongFocus);
    m_bowlGroup = new QButtonGroup(this);
    auto *bowlRow = new QHBoxLayout;
    for (int b = 0; b < session::kBowlCount; ++b) {
        auto *button = new QPushButton(tr("Bowl %1").arg(b + 1), this);
        button->setCheckable(true);
        button->setAccessibleName(tr("Bowl %1").arg(b + 1));
        button->setMinimumHeight(kBowlHeightPx);
        button->setFont(scaled(font(), 2.0, true));
        button->setStyleSheet(QStringLiteral("QPushButton:checked { background: #1565c0; color: white; }"));
        m_bowlGroup->addButton(button, b);
        bowlRow->addWidget(button);
        m_bowls[static_cast<std::size_t>(b)] = button;
    }
    connect(m_bowlGroup, &QButtonGroup::idClicked, this, &CaregiverScreen::selectBowl);

    m_feed = new QPushButton(tr("Feed"), this);
    m_feed->setAccessibleName(tr("Feed"));
    m_feed->setToolTip(tr("Space or Enter"));
    m_feed->setMinimumHeight(kFeedHeightPx);
    m_feed->setFont(scaled(font(), 4.0, true));
    m_feed->setStyleSheet(QStringLiteral("QPushButton:enabled { background: #2e7d32; color: white; }"));
    connect(m_feed, &QPushButton::clicked, this, &CaregiverScreen::feed);

    m_done = new QPushButton(tr("Done"), this);
    m_done->setAccessibleName(tr("Done: take the spoon back"));
    m_done->setToolTip(tr("The person has eaten: the spoon goes back (Space or Enter)"));
    m_done->setMinimumHeight(kFeedHeightPx);
    m_done->setFont(scaled(font(), 4.0, true));
    m_done->setStyleSheet(QStringLiteral("QPushButton { background: #f9a825; }"));
    connect(m_done, &QPushButton::clicked, &m_session, &session::FeedingSession::done);

    auto *feedRow = new QHBoxLayout;
    feedRow->addWidget(m_feed, 2);
    feedRow->addWidget(m_done, 1);
    buildWayBack(feedRow);

    m_reason = new QLabel(this);
    m_reason->setAccessibleName(tr("Why Feed is not available"));
    m_reason->setWordWrap(true);
    m_reason->setFont(scaled(font(), 1.6));

    auto *stepsRow = new QHBoxLayout;
    const std::array<CaregiverPhase, 5> steps{CaregiverPhase::ToBowl, CaregiverPhase::Scooping, CaregiverPhase::ToMouth,
                                              CaregiverPhase::Waiting, CaregiverPhase::Returning};
    for (std::size_t i = 0; i < steps.size(); ++i) {
        auto *label = new QLabel(session::displayName(steps[i]), this);
        label->setAlignment(Qt::AlignCenter);
        label->setFont(scaled(font(), 1.4));
        label->setAccessibleName(tr("Step %1: %2").arg(i + 1).arg(label->text()));
        label->setMinimumHeight(40);
        stepsRow->addWidget(label);
        m_steps[i] = label;
    }
    m_progress = new QProgressBar(this);
    m_progress->setAccessibleName(tr("Progress of the feeding"));
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    m_progress->setMinimumHeight(28);

    m_pause = new QPushButton(tr("Pause"), this);
    m_pause->setAccessibleName(tr("Pause or continue"));
    m_pause->setMinimumHeight(64);
    m_pause->setFont(scaled(font(), 1.8, true));
    connect(m_pause, &QPushButton::clicked, this, &CaregiverScreen::togglePause);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(bowlRow);
    layout->addLayout(feedRow);
    layout->addWidget(m_reason);
    layout->addLayout(stepsRow);
    layout->addWidget(m_progress);
    layout->addWidget(m_pause);
    layout->addWidget(buildOptions());
    layout->addStretch(1);

    connect(&m_switch, &SwitchInput::activate, this, &CaregiverScreen::activate);
    connect(&m_switch, &SwitchInput::chooseNext, this, [this] { step(+1); });
    connect(&m_switch, &SwitchInput::choosePrevious, this, [this] { step(-1); });
    connect(&m_session, &session::FeedingSession::stateChanged, this, &CaregiverScreen::refresh);
    connect(&m_session, &session::FeedingSession::phaseChanged, this, &CaregiverScreen::showPhase);
    connect(&m_session, &session::FeedingSession::progressChanged, this,
            [this](double f) { m_progress->setValue(static_cast<int>(f * m_progress->maximum())); });
    // The switch keys mean the same whatever widget of the screen has the focus.
    installEventFilter(this);
    for (QWidget *child : findChildren<QWidget *>())
        child->installEventFilter(this);
    selectBowl(0);
    showPhase(m_session.phase());
}

void CaregiverScreen::buildWayBack(QHBoxLayout *row)
{
    // Offered instead of Feed after a stop left the spoon on its way (at the bowl, in
    // transit, at the mouth), until it is home again.
    const auto wayBackButton = [this, row](const QString &text, const QString &tip, int stretch,
                                           Status (session::FeedingSession::*how)()) {
        auto *button = new QPushButton(text, this);
        button->setAccessibleName(text);
        button->setToolTip(tip);
        button->setMinimumHeight(kFeedHeightPx);
        button->setFont(scaled(font(), 2.4, true));
        button->setVisible(false);
        row->addWidget(button, stretch);
        connect(button, &QPushButton::clicked, this, [this, how] {
            showOutcome((m_session.*how)(), tr("The spoon could not be brought back: %1"));
        });
        return button;
    };
    m_takeBack = wayBackButton(tr("Take the spoon back"),
                               tr("Slowly out the way it came, then home (Space or Enter)"), 2,
                               &session::FeedingSession::takeSpoonBack);
    m_goHome = wayBackButton(tr("Go home"), tr("Slowly straight home from where it stopped"), 1,
                             &session::FeedingSession::goHome);
}

QWidget *CaregiverScreen::buildOptions()
{
    auto *box = new QGroupBox(tr("Options"), this);
    box->setFont(scaled(font(), 1.3)); // the labels as large as the choices
    m_speed = new QComboBox(box);
    m_speed->setAccessibleName(tr("Speed"));
    m_speed->addItem(tr("Gentle (slow and calm)"), int(SpeedPreset::Gentle));
    m_speed->addItem(tr("Normal"), int(SpeedPreset::Normal));
    m_speed->addItem(tr("Fast"), int(SpeedPreset::Fast));
    m_dwell = new QComboBox(box);
    m_dwell->setAccessibleName(tr("At the mouth"));
    m_dwell->addItem(tr("Wait until I press Done"), kDwellChoicesS[0]);
    for (std::size_t i = 1; i < kDwellChoicesS.size(); ++i)
        m_dwell->addItem(tr("Wait %1 seconds, then return").arg(kDwellChoicesS[i]), kDwellChoicesS[i]);
    m_controls = new QComboBox(box);
    m_controls->setAccessibleName(tr("Controls"));
    m_controls->addItem(tr("Touch and keyboard (Space = Feed, arrows = bowl)"), int(SwitchMode::Keyboard));
    m_controls->addItem(tr("One switch: bowls light up in turn, press to feed"), int(SwitchMode::OneSwitchScan));
    m_controls->addItem(tr("Two switches: Space = next bowl, Enter = feed"), int(SwitchMode::TwoSwitch));
    for (QComboBox *combo : {m_speed, m_dwell, m_controls})
        combo->setFont(scaled(font(), 1.3));

    auto *form = new QFormLayout(box);
    form->addRow(tr("Speed:"), m_speed);
    form->addRow(tr("At the mouth:"), m_dwell);
    form->addRow(tr("Controls:"), m_controls);
    connect(m_speed, &QComboBox::activated, this, &CaregiverScreen::editProfile);
    connect(m_dwell, &QComboBox::activated, this, &CaregiverScreen::editProfile);
    connect(m_controls, &QComboBox::activated, this, [this] {
        m_switch.setMode(static_cast<SwitchMode>(m_controls->currentData().toInt()));
        focusPrimary();
    });
    return box;
}

void CaregiverScreen::selectBowl(int bowl)
{
    m_bowl = wrappedBowl(bowl);
    m_bowls[static_cast<std::size_t>(m_bowl)]->setChecked(true);
    m_lastError.clear();
    refresh();
}

void CaregiverScreen::step(int delta)
{
    const std::optional<session::UserProfile> &profile = m_session.profile();
    if (m_session.state() != SessionState::Ready || !profile)
        return;
    // The next taught bowl that way: a switch user never waits on a bowl Feed refuses.
    for (int k = 1; k <= session::kBowlCount; ++k) {
        const int bowl = wrappedBowl(m_bowl + k * delta);
        if (profile->bowlTaught(bowl)) {
            selectBowl(bowl);
            return;
        }
    }
}

void CaregiverScreen::feed() { showOutcome(m_session.feed(m_bowl), tr("Feed could not start: %1")); }

void CaregiverScreen::showOutcome(const Status &status, const QString &failedText)
{
    m_lastError = status ? QString() : failedText.arg(QString::fromStdString(status.error().message));
    refresh();
}

QPushButton *CaregiverScreen::primaryAction() const
{
    switch (m_session.state()) {
    case SessionState::WaitingForDone: return m_done;
    case SessionState::Paused: return m_pause;
    case SessionState::Ready:
        if (m_session.needsWayBack())
            return m_takeBack;
        return m_feed->isEnabled() ? m_feed : nullptr;
    default: return nullptr;
    }
}

void CaregiverScreen::activate()
{
    if (QPushButton *primary = primaryAction())
        primary->click();
}

void CaregiverScreen::focusPrimary()
{
    if (!isVisible())
        return; // another screen is in use; showEvent() catches up
    QPushButton *primary = primaryAction();
    // Without an action the screen itself holds the focus, so no option reacts to a key.
    (primary ? static_cast<QWidget *>(primary) : this)->setFocus(Qt::OtherFocusReason);
}

void CaregiverScreen::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    focusPrimary();
}

void CaregiverScreen::togglePause()
{
    if (m_session.state() == SessionState::Paused)
        m_session.resume();
    else
        m_session.pause();
}

void CaregiverScreen::editProfile()
{
    if (!m_session.profile())
        return;
    session::UserProfile profile = *m_session.profile();
    profile.parameters.preset = static_cast<SpeedPreset>(m_speed->currentData().toInt());
    profile.parameters.dwellS = m_dwell->currentData().toDouble();
    m_session.setProfile(profile);
    emit profileEdited(profile);
}

bool CaregiverScreen::eventFilter(QObject *watched, QEvent *event)
{
    const auto *widget = qobject_cast<QWidget *>(watched);
    // A combo's open list is a window of its own: there the keys choose in the list.
    if (event->type() == QEvent::KeyPress && widget && widget->window() == window()) {
        const auto *key = static_cast<QKeyEvent *>(event);
        if (key->modifiers() == Qt::NoModifier || key->modifiers() == Qt::KeypadModifier) {
            // A held switch repeats; it must not press Done the moment the spoon arrives.
            if (key->isAutoRepeat())
                return m_switch.actionFor(key->key()) != SwitchInput::Action::None;
            if (m_switch.handleKey(key->key()))
                return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void CaregiverScreen::refresh()
{
    const SessionState state = m_session.state();
    const std::optional<session::UserProfile> &profile = m_session.profile();
    const QString reason = m_session.feedBlockedReason(m_bowl);
    m_feed->setEnabled(reason.isEmpty());
    if (!m_lastError.isEmpty())
        m_reason->setText(m_lastError);
    else if (state == SessionState::WaitingForDone)
        m_reason->setText(tr("The spoon is at the mouth. Press Done when the person has eaten."));
    else if (!reason.isEmpty())
        m_reason->setText(reason);
    else
        m_reason->setText(tr("Ready. Press Feed for bowl %1.").arg(m_bowl + 1));
    for (int b = 0; b < session::kBowlCount; ++b) {
        QPushButton *button = m_bowls[static_cast<std::size_t>(b)];
        const bool taught = profile && profile->bowlTaught(b);
        button->setToolTip(taught ? tr("Bowl %1").arg(b + 1) : tr("Bowl %1 is not taught yet").arg(b + 1));
        button->setText(taught ? tr("Bowl %1").arg(b + 1) : tr("Bowl %1\n(not taught)").arg(b + 1));
    }
    m_done->setVisible(state == SessionState::WaitingForDone);
    const bool wayBack = state == SessionState::Ready && m_session.needsWayBack();
    m_feed->setVisible(!wayBack);
    m_takeBack->setVisible(wayBack);
    m_goHome->setVisible(wayBack);
    m_pause->setEnabled(state == SessionState::Moving || state == SessionState::Paused);
    m_pause->setText(state == SessionState::Paused ? tr("Continue") : tr("Pause"));
    m_switch.setScanning(state == SessionState::Ready);
    if (profile) {
        m_speed->setCurrentIndex(m_speed->findData(int(profile->parameters.preset)));
        const int dwell = m_dwell->findData(profile->parameters.dwellS);
        if (dwell >= 0)
            m_dwell->setCurrentIndex(dwell);
    }
    m_speed->setEnabled(profile.has_value());
    m_dwell->setEnabled(profile.has_value());
    focusPrimary();
}

void CaregiverScreen::showPhase(CaregiverPhase phase)
{
    const int current = session::stepNumber(phase);
    for (std::size_t i = 0; i < m_steps.size(); ++i) {
        const int n = static_cast<int>(i) + 1;
        QString style;
        QString where; // spoken by screen readers, so the steps are not told by colour alone
        if (n == current) {
            style = QStringLiteral("background: #1565c0; color: white; font-weight: bold; border-radius: 6px;");
            where = tr("now");
        } else if (n < current) {
            style = QStringLiteral("color: #2e7d32;");
            where = tr("done");
        } else {
            style = QStringLiteral("color: #555;");
            where = tr("to come");
        }
        m_steps[i]->setStyleSheet(style);
        m_steps[i]->setAccessibleDescription(where);
    }
    if (phase == CaregiverPhase::None)
        m_progress->setValue(0);
    m_lastError.clear();
    refresh();
}

} // namespace spoonbot
