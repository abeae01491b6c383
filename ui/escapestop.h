#pragma once
// Esc is STOP everywhere: an event filter on the application catches it before any window,
// dialog or field sees it, so it also works while a dialog is open.

#include <QObject>

namespace spoonbot {

class EscapeStop : public QObject
{
    Q_OBJECT

public:
    //! Installs itself on qApp; removed when destroyed.
    explicit EscapeStop(QObject *parent = nullptr);
    ~EscapeStop() override;

signals:
    void stopRequested();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
};

} // namespace spoonbot
