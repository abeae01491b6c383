#include "stopguard.h"

#include <QAbstractButton>
#include <QApplication>
#include <QPointerEvent>
#include <QPushButton>
#include <QWindow>

namespace spoonbot {

namespace {

//! Closes every open popup (menus, combo lists), innermost first.
void closePopups()
{
    while (QWidget *popup = QApplication::activePopupWidget()) {
        popup->close();
        if (QApplication::activePopupWidget() == popup)
            break; // it refuses to close; it must not hang STOP
    }
}

} // namespace

StopGuard::StopGuard(QAbstractButton *stop, QObject *parent)
    : QObject(parent)
    , m_stop(stop)
    , m_cover(std::make_unique<QPushButton>())
{
    m_cover->setWindowFlags(Qt::ToolTip | Qt::FramelessWindowHint | Qt::WindowStaysOnTopHint);
    m_cover->setAttribute(Qt::WA_ShowWithoutActivating);
    m_cover->setFocusPolicy(Qt::NoFocus);
    QCoreApplication::instance()->installEventFilter(this);
}

StopGuard::~StopGuard()
{
    if (QCoreApplication::instance())
        QCoreApplication::instance()->removeEventFilter(this);
}

QRect StopGuard::stopRect() const { return QRect(m_stop->mapToGlobal(QPoint(0, 0)), m_stop->size()); }

bool StopGuard::routesToStop(const QWindow *window, const QPoint &globalPos) const
{
    if (!m_stop || !m_stop->isVisible() || !stopRect().contains(globalPos))
        return false;
    if (window == m_cover->windowHandle())
        return true;
    const QWidget *popup = QApplication::activePopupWidget();
    return popup && !popup->geometry().contains(globalPos);
}

void StopGuard::showCover(bool blocked)
{
    if (!blocked || !m_stop || !m_stop->isVisible() || m_stop->window()->isMinimized()) {
        m_cover->hide();
        return;
    }
    // Looks like STOP itself, so nothing seems to change while a dialog is open.
    m_cover->setText(m_stop->text());
    m_cover->setFont(m_stop->font());
    m_cover->setStyleSheet(m_stop->styleSheet());
    m_cover->setAccessibleName(m_stop->accessibleName());
    m_cover->setGeometry(stopRect());
    m_cover->show();
    // Raised again once the dialog is on screen, so the dialog never covers it.
    QMetaObject::invokeMethod(m_cover.get(), &QWidget::raise, Qt::QueuedConnection);
}

bool StopGuard::eventFilter(QObject *watched, QEvent *event)
{
    // Every event of the application passes here: only a few types look further.
    const auto isStopWindow = [this, watched] { return m_stop && watched == m_stop->window()->windowHandle(); };
    switch (event->type()) {
    case QEvent::WindowBlocked:
    case QEvent::WindowUnblocked:
        if (isStopWindow())
            showCover(event->type() == QEvent::WindowBlocked);
        break;
    case QEvent::Move:
    case QEvent::Resize:
        if (m_cover->isVisible() && isStopWindow())
            m_cover->setGeometry(stopRect());
        break;
    case QEvent::MouseButtonPress:
    case QEvent::TouchBegin: {
        // Windows see a press first, before modality, popups and widgets.
        const auto *pointer = static_cast<const QPointerEvent *>(event);
        if (watched->isWindowType() && !pointer->points().isEmpty()
            && routesToStop(static_cast<QWindow *>(watched), pointer->points().front().globalPosition().toPoint())) {
            emit stopRequested();
            closePopups();
            return true;
        }
        break;
    }
    default: break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace spoonbot
