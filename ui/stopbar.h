#pragma once
// The bar at the top of every screen: a large red STOP, the "clear stop" that a latched stop
// needs, and the status a caregiver must always see: connection, robot state, user profile.
// A thin widget: the main window tells it what to show and listens to its two buttons.
// STOP acts on press, also while a dialog or popup is open (stopguard.h); Clear stop sits
// at the other end of the bar.

#include <QWidget>

class QLabel;
class QPushButton;

namespace spoonbot {

//! How serious the robot state line is; colours the line.
enum class StatusSeverity { Normal, Busy, Warning, Fault };

class StopGuard;

class StopBar : public QWidget
{
    Q_OBJECT

public:
    explicit StopBar(QWidget *parent = nullptr);

    //! e.g. "Simulated robot — firmware 1.0.0" or "Not connected".
    void setConnectionText(const QString &text);
    //! The exact technical reason behind the connection text (its tooltip); empty for none.
    void setConnectionDetails(const QString &details);
    //! e.g. "Moving — to mouth", "Stopped — press Clear stop", "Fault: ...".
    void setStateText(const QString &text, StatusSeverity severity);
    //! The current user profile's name.
    void setProfileText(const QString &text);
    //! Shows the Clear stop button while a stop or fault is latched.
    void setLatched(bool latched);

    QPushButton *stopButton() const { return m_stop; }
    QPushButton *clearButton() const { return m_clear; }
    StopGuard *guard() const { return m_guard; }
    QString stateText() const;
    QString connectionText() const;
    QLabel *stateLabel() const { return m_state; }
    QString profileText() const;

signals:
    void stopClicked();
    void clearClicked();

private:
    QPushButton *m_stop = nullptr;
    QPushButton *m_clear = nullptr;
    QLabel *m_connection = nullptr;
    QLabel *m_state = nullptr;
    QLabel *m_profile = nullptr;
    StopGuard *m_guard = nullptr;
};

} // namespace spoonbot
