#include "escapestop.h"

#include <QCoreApplication>
#include <QKeyEvent>

namespace spoonbot {

EscapeStop::EscapeStop(QObject *parent)
    : QObject(parent)
{
    QCoreApplication::instance()->installEventFilter(this);
}

EscapeStop::~EscapeStop()
{
    if (QCoreApplication::instance())
        QCoreApplication::instance()->removeEventFilter(this);
}

bool EscapeStop::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::KeyPress || event->type() == QEvent::ShortcutOverride) {
        if (static_cast<QKeyEvent *>(event)->key() == Qt::Key_Escape) {
            // ShortcutOverride is only claimed; the KeyPress that follows does the stop.
            if (event->type() == QEvent::KeyPress)
                emit stopRequested();
            event->accept();
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

} // namespace spoonbot
