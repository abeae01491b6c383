#include "caregiver/caregiverscreen.h"

#include "plainwords.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace spoonbot {

using session::CaregiverPhase;
using session::SessionState;

namespace {

//! Heights [px] and font factors (× the screen's font) of one layout.
struct Sizes
{
    int bowlPx, feedPx, stepPx, progressPx, pausePx;
    double bowlFont, feedFont, reasonFont, stepFont, pauseFont, optionFont;
};
constexpr Sizes kLarge{96, 150, 40, 28, 64, 2.0, 4.0, 1.6, 1.4, 1.8, 1.3};
//! Fits 800 x 480 under the STOP bar; everything touched stays at least 44 px high.
constexpr Sizes kCompact{52, 80, 28, 12, 80, 1.4, 2.4, 1.2, 1.1, 1.4, 1.0};
constexpr int kTouchHeightPx = 44;
//! Width of an option combo in the compact row [px]: about 11 characters of the choice.
constexpr int kCompactComboWidthPx = 130;
//! A choice of how long the spoon waits at the mouth.
struct MouthWait
{
    double s;        //!< [s] 0 = until Done
    bool unlessDone; //!< Done ends a timed wait early
};
constexpr std::array<MouthWait, 7> kMouthWaits{{{0.0, false}, {2.0, false}, {4.0, false}, {6.0, false},
                                                {4.0, true}, {6.0, true}, {10.0, true}}};
//! What the extra time touch adds to a timed wait [s].
constexpr double kExtraTimeS = 5.0;

//! `bowl` wrapped into 0 .. kBowlCount - 1.
int wrappedBowl(int bowl) { return (bowl % session::kBowlCount + session::kBowlCount) % session::kBowlCount; }

QFont scaled(QFont font, double factor, bool bold = false)
{
    font.setPointSizeF(font.pointSizeF() * factor);
    font.setBold(bold);
    return font;
}

} // namespace

CaregiverScreen::CaregiverScreen(session::FeedingSession &session, session::MealTracker &meals, QWidget *parent)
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
        button->setStyleSheet(QStringLiteral("QPushButton:checked { background: #1565c0; color: white; }"));
        m_bowlGroup->addButton(button, b);
        bowlRow->addWidget(button);
        m_bowls[static_cast<std::size_t>(b)] = button;
    }
    connect(m_bowlGroup, &QButtonGroup::idClicked, this, &CaregiverScreen::selectBowl);

    m_feed = new QPushButton(tr("Feed"), this);
    m_feed->setAccessibleName(tr("Feed"));
    m_feed->setToolTip(tr("Space or Enter"));
    m_feed->setStyleSheet(QStringLiteral("QPushButton:enabled { background: #2e7d32; color: white; }"));
    connect(m_feed, &QPushButton::clicked, this, &CaregiverScreen::feed);
    // While the arm rests, one big Continue meal stands where Feed was; it feeds the bowl.
    m_continue = new QPushButton(tr("Continue meal"), this);
    m_continue->setAccessibleName(tr("Continue meal"));
    m_continue->setToolTip(tr("Feed again from the rest (Space or Enter)"));
    m_continue->setStyleSheet(m_feed->styleSheet());
    connect(m_continue, &QPushButton::clicked, this, &CaregiverScreen::feed);
    m_extraTime = new QPushButton(tr("+%1 s").arg(kExtraTimeS), this);
    m_extraTime->setAccessibleName(tr("Extra time at the mouth"));
    m_extraTime->setToolTip(tr("%1 seconds more at the mouth").arg(kExtraTimeS));
    connect(m_extraTime, &QPushButton::clicked, this, [this] { m_session.extendMouthWait(kExtraTimeS); });
    connect(&m_session, &session::FeedingSession::mouthWaitTicked, this, [this] {
        if (m_lastError.isEmpty())
            m_reason->setText(atMouthText());
    });
    m_rest = new QPushButton(tr("Rest"), this);
    m_rest->setAccessibleName(tr("Rest: park the arm away from the face"));
    connect(m_rest, &QPushButton::clicked, this,
            [this] { showOutcome(m_session.rest(), tr("The arm cannot rest now. %1")); });

    m_done = new QPushButton(tr("Done"), this);
    m_done->setAccessibleName(tr("Done: take the spoon back"));
    m_done->setToolTip(tr("The person has eaten: the spoon goes back (Space or Enter)"));
    m_done->setStyleSheet(QStringLiteral("QPushButton { background: #f9a825; }"));
    connect(m_done, &QPushButton::clicked, &m_session, &session::FeedingSession::done);

    m_feedRow = new QHBoxLayout;
    m_feedRow->addWidget(m_feed, 2);
    m_feedRow->addWidget(m_continue, 2);
    m_feedRow->addWidget(m_done, 1);
    m_feedRow->addWidget(m_extraTime, 1);
    m_feedRow->addWidget(m_rest, 1);
    buildWayBack(m_feedRow);

    m_reason = new QLabel(this);
    m_reason->setAccessibleDescription(tr("Why Feed is not available")); // the text is read, not a fixed name
    m_reason->setWordWrap(true);

    auto *stepsRow = new QHBoxLayout;
    const std::array<CaregiverPhase, 5> steps{CaregiverPhase::ToBowl, CaregiverPhase::Scooping, CaregiverPhase::ToMouth,
                                              CaregiverPhase::Waiting, CaregiverPhase::Returning};
    for (std::size_t i = 0; i < steps.size(); ++i) {
        auto *label = new QLabel(session::displayName(steps[i]), this);
        label->setAlignment(Qt::AlignCenter);
        label->setAccessibleName(tr("Step %1: %2").arg(i + 1).arg(label->text()));
        stepsRow->addWidget(label);
        m_steps[i] = label;
    }
    m_progress = new QProgressBar(this);
    m_progress->setAccessibleName(tr("Progress of the feeding"));
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);

    m_pause = new QPushButton(tr("Pause"), this);
    m_pause->setAccessibleName(tr("Pause or continue"));
    connect(m_pause, &QPushButton::clicked, this, &CaregiverScreen::togglePause);

    m_meal = new MealPanel(meals, this);
    auto *columns = new QHBoxLayout(this);
    m_layout = new QVBoxLayout;
    columns->addLayout(m_layout, 3);
    columns->addWidget(m_meal, 1);
    m_layout->addLayout(bowlRow);
    m_layout->addLayout(m_feedRow);
    m_layout->addWidget(m_reason);
    m_layout->addLayout(stepsRow);
    m_layout->addWidget(m_progress);
    m_layout->addWidget(m_pause);
    m_layout->addWidget(buildOptions());
    m_layout->addStretch(1);
    applySizes();

    connect(&m_switch, &SwitchInput::activate, this, &CaregiverScreen::activate);
    connect(&m_switch, &SwitchInput::chooseNext, this, [this] { step(+1); });
    connect(&m_switch, &SwitchInput::choosePrevious, this, [this] { step(-1); });
    connect(&m_session, &session::FeedingSession::stateChanged, this, &CaregiverScreen::refresh);
    connect(&m_session, &session::FeedingSession::restingChanged, this, &CaregiverScreen::refresh);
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
                                           VoidResult (session::FeedingSession::*how)()) {
        auto *button = new QPushButton(text, this);
        button->setAccessibleName(text);
        button->setToolTip(tip);
        button->setVisible(false); // sized with Feed and Done by applySizes()
        row->addWidget(button, stretch);
        connect(button, &QPushButton::clicked, this, [this, how] {
            showOutcome((m_session.*how)(), tr("The spoon could not be brought back. %1"));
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
    m_options = box;
    m_speed = new QComboBox(box);
    m_speed->setAccessibleName(tr("Speed"));
    m_speed->addItem(tr("Gentle (slow and calm)"), int(SpeedPreset::Gentle));
    m_speed->addItem(tr("Normal"), int(SpeedPreset::Normal));
    m_speed->addItem(tr("Fast"), int(SpeedPreset::Fast));
    m_dwell = new QComboBox(box);
    m_dwell->setAccessibleName(tr("At the mouth"));
    for (const MouthWait &w : kMouthWaits) {
        m_dwell->addItem(w.s == 0.0       ? tr("Wait until I press Done")
                         : w.unlessDone ? tr("Wait %1 seconds, or until I press Done").arg(w.s)
                                        : tr("Wait %1 seconds, then return").arg(w.s));
    }
    m_controls = new QComboBox(box);
    m_controls->setAccessibleName(tr("Controls"));
    m_controls->addItem(tr("Touch and keyboard (Space = Feed, arrows = bowl)"), int(SwitchMode::Keyboard));
    m_controls->addItem(tr("One switch: bowls light up in turn, press to feed"), int(SwitchMode::OneSwitchScan));
    m_controls->addItem(tr("Two switches: Space = next bowl, Enter = feed"), int(SwitchMode::TwoSwitch));
    m_optionsGrid = new QGridLayout(box);
    const std::array<QString, 3> names{tr("Speed:"), tr("At the mouth:"), tr("Controls:")};
    const std::array<QComboBox *, 3> combos{m_speed, m_dwell, m_controls};
    for (std::size_t i = 0; i < names.size(); ++i) {
        m_optionLabels[i] = new QLabel(names[i], box);
        m_optionLabels[i]->setBuddy(combos[i]);
        combos[i]->setMinimumHeight(kTouchHeightPx);
    }
    connect(m_speed, &QComboBox::activated, this, &CaregiverScreen::editProfile);
    connect(m_dwell, &QComboBox::activated, this, &CaregiverScreen::editProfile);
    connect(m_controls, &QComboBox::activated, this, [this] {
        m_switch.setMode(static_cast<SwitchMode>(m_controls->currentData().toInt()));
        focusPrimary();
    });
    return box;
}

void CaregiverScreen::setCompact(bool compact)
{
    if (compact == m_compact)
        return;
    m_compact = compact;
    applySizes();
}

void CaregiverScreen::applySizes()
{
    const Sizes &z = m_compact ? kCompact : kLarge;
    for (QPushButton *bowl : m_bowls) {
        bowl->setMinimumHeight(z.bowlPx);
        bowl->setFont(scaled(font(), z.bowlFont, true));
    }
    for (QPushButton *big : {m_feed, m_continue, m_done, m_extraTime, m_takeBack, m_goHome}) {
        big->setMinimumHeight(z.feedPx);
        big->setFont(scaled(font(), z.feedFont, true));
    }
    m_reason->setFont(scaled(font(), z.reasonFont));
    for (QLabel *step : m_steps) {
        step->setFont(scaled(font(), z.stepFont));
        step->setMinimumHeight(z.stepPx);
    }
    m_progress->setMinimumHeight(z.progressPx);
    m_pause->setMinimumHeight(z.pausePx);
    m_pause->setFont(scaled(font(), z.pauseFont, true));
    m_rest->setMinimumHeight(z.feedPx);
    m_rest->setFont(scaled(font(), z.pauseFont, true));
    m_meal->setCompact(m_compact);

    // Compact: Pause beside Feed and Done, the options side by side without a title.
    m_layout->removeWidget(m_pause);
    m_feedRow->removeWidget(m_pause);
    if (m_compact)
        m_feedRow->addWidget(m_pause, 1);
    else
        m_layout->insertWidget(m_layout->indexOf(m_progress) + 1, m_pause);
    m_options->setTitle(m_compact ? QString() : tr("Options"));
    m_options->setFont(scaled(font(), z.optionFont)); // the labels as large as the choices
    const std::array<QComboBox *, 3> combos{m_speed, m_dwell, m_controls};
    for (std::size_t i = 0; i < combos.size(); ++i) {
        const int at = static_cast<int>(i);
        m_optionsGrid->removeWidget(m_optionLabels[i]);
        m_optionsGrid->removeWidget(combos[i]);
        m_optionsGrid->addWidget(m_optionLabels[i], m_compact ? 0 : at, m_compact ? 2 * at : 0);
        m_optionsGrid->addWidget(combos[i], m_compact ? 0 : at, m_compact ? 2 * at + 1 : 1);
        m_optionsGrid->setColumnStretch(2 * at + 1, m_compact ? 1 : 0);
        combos[i]->setFont(scaled(font(), z.optionFont));
        // Long choices are cut short in the compact row rather than widen the screen; the
        // size policy, not the combo's own (cached) minimum, sets how narrow it may be.
        combos[i]->setSizePolicy(m_compact ? QSizePolicy::Ignored : QSizePolicy::Preferred, QSizePolicy::Fixed);
        combos[i]->setMinimumWidth(m_compact ? kCompactComboWidthPx : 0);
    }
    m_optionsGrid->setColumnStretch(1, 1);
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

void CaregiverScreen::feed() { showOutcome(m_session.feed(m_bowl), tr("Feed could not start. %1 Teach the poses again on the Teach screen.")); }

void CaregiverScreen::showOutcome(const VoidResult &status, const QString &failedText)
{
    m_lastError = status ? QString() : failedText.arg(plainMoveError(status.error()));
    m_reason->setToolTip(status ? QString() : QString::fromStdString(status.error().message));
    refresh();
}

QPushButton *CaregiverScreen::primaryAction() const
{
    switch (m_session.state()) {
    case SessionState::WaitingForDone: return m_session.doneAllowed() ? m_done : m_extraTime;
    case SessionState::Paused: return m_pause;
    case SessionState::Ready:
        if (m_session.needsWayBack())
            return m_takeBack;
        if (m_session.resting())
            return m_continue->isEnabled() ? m_continue : nullptr;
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
    const MouthWait &wait = kMouthWaits[static_cast<std::size_t>(m_dwell->currentIndex())];
    profile.parameters.dwellS = wait.s;
    profile.doneEndsWait = wait.unlessDone;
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
        m_reason->setText(atMouthText());
    else if (!reason.isEmpty())
        m_reason->setText(reason);
    else if (m_session.resting())
        m_reason->setText(tr("Resting. Press Continue meal when the person is ready."));
    else
        m_reason->setText(tr("Ready. Press Feed for bowl %1.").arg(m_bowl + 1));
    for (int b = 0; b < session::kBowlCount; ++b) {
        QPushButton *button = m_bowls[static_cast<std::size_t>(b)];
        const bool taught = profile && profile->bowlTaught(b);
        button->setToolTip(taught ? tr("Bowl %1").arg(b + 1) : tr("Bowl %1 is not taught yet").arg(b + 1));
        button->setText(taught ? tr("Bowl %1").arg(b + 1) : tr("Bowl %1\n(not taught)").arg(b + 1));
    }
    m_done->setVisible(state == SessionState::WaitingForDone && m_session.doneAllowed());
    m_extraTime->setVisible(state == SessionState::WaitingForDone && m_session.mouthWaitLeftS());
    const bool wayBack = state == SessionState::Ready && m_session.needsWayBack();
    const bool resting = m_session.resting() && !wayBack;
    m_feed->setVisible(!wayBack && !resting);
    m_continue->setVisible(resting);
    m_continue->setEnabled(reason.isEmpty());
    m_rest->setVisible(state == SessionState::Ready && !wayBack && !resting);
    m_rest->setEnabled(profile && (profile->restDeg || profile->homeDeg));
    m_takeBack->setVisible(wayBack);
    m_goHome->setVisible(wayBack);
    m_pause->setEnabled(state == SessionState::Moving || state == SessionState::Paused);
    m_pause->setText(state == SessionState::Paused ? tr("Continue") : tr("Pause"));
    m_switch.setScanning(state == SessionState::Ready);
    if (profile) {
        m_speed->setCurrentIndex(m_speed->findData(int(profile->parameters.preset)));
        const double s = profile->parameters.dwellS;
        const auto wait = std::find_if(kMouthWaits.begin(), kMouthWaits.end(), [&](const MouthWait &w) {
            return w.s == s && (w.unlessDone == profile->doneEndsWait || s == 0.0);
        });
        if (wait != kMouthWaits.end())
            m_dwell->setCurrentIndex(static_cast<int>(wait - kMouthWaits.begin()));
    }
    m_speed->setEnabled(profile.has_value());
    m_dwell->setEnabled(profile.has_value());
    focusPrimary();
}

QString CaregiverScreen::atMouthText() const
{
    const std::optional<double> leftS = m_session.mouthWaitLeftS();
    if (!leftS)
        return tr("The spoon is at the mouth. Press Done when the person has eaten.");
    const QString back = tr("The spoon is at the mouth; it goes back in %1 s.").arg(std::ceil(*leftS));
    return m_session.doneAllowed() ? back + QLatin1Char(' ') + tr("Done sends it back now.") : back;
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
