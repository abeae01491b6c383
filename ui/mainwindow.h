#pragma once
// The application window: the STOP bar on top of every screen, and the screens as tabs —
// Feed (caregiver, the default), Teach, Engineering, 3D view, Settings. Esc is STOP
// everywhere, also while a dialog is open.

#include "session/appcontext.h"

#include <QMainWindow>

class QTabWidget;

namespace spoonbot {

class ArmView3D;
class CaregiverScreen;
class EngineeringScreen;
class EscapeStop;
class SettingsScreen;
class StopBar;
class TeachScreen;

//! Screens less tall than this [px] get the Feed screen's compact layout.
inline constexpr int kCompactScreenHeightPx = 700;

class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(session::AppContext &context, QWidget *parent = nullptr);

    StopBar *stopBar() const { return m_stopBar; }
    QTabWidget *tabs() const { return m_tabs; }
    //! Fills `availablePx` (the screen's free area); below kCompactScreenHeightPx the Feed
    //! screen takes its compact layout.
    void fitTo(const QRect &availablePx);
    //! Makes the tab holding `screen` (one of the screens below) the current one.
    void showScreen(QWidget *screen);
    CaregiverScreen *caregiver() const { return m_caregiver; }
    TeachScreen *teach() const { return m_teach; }
    EngineeringScreen *engineering() const { return m_engineering; }
    ArmView3D *armView() const { return m_armView; }
    SettingsScreen *settings() const { return m_settings; }

private:
    void showState();
    void showConnection();
    void showProfile();

    session::AppContext &m_context;
    StopBar *m_stopBar = nullptr;
    QTabWidget *m_tabs = nullptr;
    CaregiverScreen *m_caregiver = nullptr;
    TeachScreen *m_teach = nullptr;
    EngineeringScreen *m_engineering = nullptr;
    ArmView3D *m_armView = nullptr;
    SettingsScreen *m_settings = nullptr;
    EscapeStop *m_escape = nullptr;
    QString m_connectionError;     //!< why the last connection failed or ended, in plain words
    bool m_engineeringMove = false; //!< the running teach move is the engineering screen's Move to start
};

} // namespace spoonbot
