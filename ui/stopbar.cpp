#include "stopbar.h"

#include "stopguard.h"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace spoonbot {

namespace {

//! Height of the STOP button [px]: large enough to hit without looking.
constexpr int kStopHeightPx = 84;
constexpr int kStopWidthPx = 220;

//! A line whose text changes: no fixed accessible name, so a screen reader reads the text
//! itself (and QLabel announces each change); `what` is said after it as the description.
QLabel *statusLabel(const QString &what, QWidget *parent)
{
    auto *label = new QLabel(parent);
    label->setAccessibleDescription(what);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont font = label->font();
    font.setPointSizeF(font.pointSizeF() * 1.25);
    label->setFont(font);
    return label;
}

QString severityStyle(StatusSeverity severity)
{
    switch (severity) {
    case StatusSeverity::Normal: return QStringLiteral("color: #1b5e20;");
    case StatusSeverity::Busy: return QStringLiteral("color: #0d47a1; font-weight: bold;");
    case StatusSeverity::Warning: return QStringLiteral("color: #8a5a00; font-weight: bold;");
    case StatusSeverity::Fault: return QStringLiteral("color: #b71c1c; font-weight: bold;");
    }
    return {};
}

} // namespace

StopBar::StopBar(QWidget *parent)
    : QWidget(parent)
{
    m_stop = new QPushButton(tr("STOP"), this);
    m_stop->setAccessibleName(tr("Stop the robot"));
    m_stop->setToolTip(tr("Stops the arm at once (Esc). It stays stopped until you press Clear stop."));
    m_stop->setMinimumSize(kStopWidthPx, kStopHeightPx);
    m_stop->setFocusPolicy(Qt::StrongFocus);
    m_stop->setStyleSheet(QStringLiteral(
        "QPushButton { background: #d32f2f; color: white; font-size: 30pt; font-weight: bold;"
        " border: 3px solid #7f0000; border-radius: 10px; }"
        "QPushButton:pressed { background: #9a0007; }"
        "QPushButton:focus { border: 4px solid #ffeb3b; }"));

    m_clear = new QPushButton(tr("Clear stop"), this);
    m_clear->setAccessibleName(tr("Clear the stop"));
    m_clear->setToolTip(tr("The arm may move again after this"));
    m_clear->setMinimumSize(kStopWidthPx * 3 / 4, kStopHeightPx * 3 / 4);
    QFont clearFont = m_clear->font();
    clearFont.setPointSizeF(clearFont.pointSizeF() * 1.4);
    clearFont.setBold(true);
    m_clear->setFont(clearFont);
    m_clear->setVisible(false);

    m_connection = statusLabel(tr("Connection"), this);
    m_state = statusLabel(tr("Robot state"), this);
    m_profile = statusLabel(tr("User profile"), this);
    m_state->setWordWrap(true);
    m_connection->setWordWrap(true);

    auto *status = new QGridLayout;
    status->addWidget(new QLabel(tr("Robot:"), this), 0, 0);
    status->addWidget(m_connection, 0, 1);
    status->addWidget(new QLabel(tr("State:"), this), 1, 0);
    status->addWidget(m_state, 1, 1);
    status->addWidget(new QLabel(tr("Profile:"), this), 2, 0);
    status->addWidget(m_profile, 2, 1);
    status->setColumnStretch(1, 1);

    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 4, 6, 4);
    layout->addWidget(m_stop);
    layout->addLayout(status, 1);
    // At the far end: a second press on STOP must never land on it.
    layout->addWidget(m_clear);

    // On press, not on release: sliding off STOP must not cancel it.
    connect(m_stop, &QPushButton::pressed, this, &StopBar::stopClicked);
    m_guard = new StopGuard(m_stop, this);
    connect(m_guard, &StopGuard::stopRequested, this, &StopBar::stopClicked);
    connect(m_clear, &QPushButton::clicked, this, &StopBar::clearClicked);
}

void StopBar::setConnectionText(const QString &text) { m_connection->setText(text); }

void StopBar::setConnectionDetails(const QString &details) { m_connection->setToolTip(details); }

void StopBar::setStateText(const QString &text, StatusSeverity severity)
{
    m_state->setText(text);
    m_state->setStyleSheet(severityStyle(severity));
}

void StopBar::setProfileText(const QString &text) { m_profile->setText(text); }

void StopBar::setLatched(bool latched) { m_clear->setVisible(latched); }

QString StopBar::stateText() const { return m_state->text(); }

QString StopBar::connectionText() const { return m_connection->text(); }

QString StopBar::profileText() const { return m_profile->text(); }

} // namespace spoonbot
