#pragma once
// STOP by touch and mouse while a dialog, message box, file dialog, menu or list is open.
// Qt drops a press on a window that a modal dialog blocks before any widget or event filter
// sees it, and an open popup takes every press for itself (it only closes). So while STOP's
// window is blocked, a copy of STOP covers it in a window no modal dialog blocks (a tool tip
// window, above the others); and a press at STOP's place that an open popup would take stops
// the arm and closes the popups. Everywhere else STOP's own button gets the press.

#include <QObject>
#include <QPointer>

#include <memory>

class QAbstractButton;
class QPushButton;
class QWindow;

namespace spoonbot {

class StopGuard : public QObject
{
    Q_OBJECT

public:
    //! Guards `stop` (the STOP button); installs itself on qApp, removed when destroyed.
    explicit StopGuard(QAbstractButton *stop, QObject *parent = nullptr);
    ~StopGuard() override;

    //! The copy of STOP that is shown while a modal window blocks STOP's window.
    QPushButton *cover() const { return m_cover.get(); }

signals:
    void stopRequested();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    //! STOP's place on the screen [px, global].
    QRect stopRect() const;
    //! True if a press at `globalPos` that `window` received would not reach STOP's button.
    bool routesToStop(const QWindow *window, const QPoint &globalPos) const;
    void showCover(bool blocked);

    QPointer<QAbstractButton> m_stop;
    std::unique_ptr<QPushButton> m_cover;
};

} // namespace spoonbot
