#include "messageline.h"

#include <QGridLayout>
#include <QLabel>
#include <QToolButton>

namespace spoonbot {

MessageLine::MessageLine(const QString &context, QWidget *parent)
    : QWidget(parent)
{
    m_text = new QLabel(this);
    m_text->setWordWrap(true);
    m_text->setAccessibleDescription(context);
    m_details = new QLabel(this);
    m_details->setWordWrap(true);
    m_details->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_details->setAccessibleDescription(tr("Details"));
    m_details->setVisible(false);
    m_detailsButton = new QToolButton(this);
    m_detailsButton->setText(tr("Details"));
    m_detailsButton->setCheckable(true);
    m_detailsButton->setMinimumHeight(44);
    m_detailsButton->setVisible(false);
    auto *layout = new QGridLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_text, 0, 0);
    layout->addWidget(m_detailsButton, 0, 1, Qt::AlignTop);
    layout->addWidget(m_details, 1, 0, 1, 2);
    layout->setColumnStretch(0, 1);
    connect(m_detailsButton, &QToolButton::toggled, m_details, &QLabel::setVisible);
}

void MessageLine::say(const QString &text, bool problem, const QString &details)
{
    m_text->setText(text);
    m_text->setToolTip(details);
    m_text->setStyleSheet(problem ? QStringLiteral("color: #b71c1c; font-weight: bold;") : QString());
    m_details->setText(details);
    m_detailsButton->setVisible(!details.isEmpty());
    if (details.isEmpty())
        m_detailsButton->setChecked(false);
}

void MessageLine::clear() { say(QString()); }

} // namespace spoonbot
