#pragma once
// Settings: which robot to talk to (a serial port, a typed path, or the simulated robot —
// the default when no Arduino is plugged in), and the robot configuration (DH table, joint
// limits, servo calibration) with validation, persisted, and a way back to the built-in defaults.

#include "flash/firmwareflasher.h"
#include "session/appcontext.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace spoonbot {

class MessageLine;
class ModelTable;

//! QSettings key of the chosen port name.
inline constexpr char kPortSettingKey[] = "connection/port";

class SettingsScreen : public QWidget
{
    Q_OBJECT

public:
    explicit SettingsScreen(session::AppContext &context, QWidget *parent = nullptr);

    //! Where the edited robot configuration is kept: <AppConfigLocation>/robot.json.
    static QString robotFilePath();
    //! The port saved last time, or the first Arduino / the simulated robot.
    static QString savedPortName();

    QComboBox *portCombo() const { return m_port; }
    //! Limits and calibration, one row per joint.
    ModelTable *jointTable() const { return m_table; }
    //! a [mm], alpha [deg], d [mm], theta offset [deg], one row per joint.
    ModelTable *dhTable() const { return m_dhTable; }
    QLabel *messageLabel() const;
    MessageLine *messageLine() const { return m_message; }
    QPushButton *flashButton() const { return m_flashButton; }
    //! Validates both tables as a robot model; applies and saves it, or says what is wrong.
    bool applyTable();
    void restoreDefaults();

private:
    QWidget *buildConnection();
    QWidget *buildRobot();
    void rescan();
    void connectChosen();
    //! The port chosen in the list (its device name), or the path typed.
    QString chosenPort() const;
    //! Writes the shipped firmware to the chosen board with avrdude (the port is freed first).
    void flashChosen();
    void fillTable(const RobotModel &model);
    void showLinkState(link::LinkState state);
    void showLinkError(const link::LinkError &error);

    session::AppContext &m_context;
    QComboBox *m_port = nullptr;
    ModelTable *m_dhTable = nullptr;
    ModelTable *m_table = nullptr;
    MessageLine *m_message = nullptr;
    QPushButton *m_flashButton = nullptr;
    flash::FirmwareFlasher m_flasher;
    bool m_connecting = false; //!< the link was Connecting: its next Ready is the connection made
};

} // namespace spoonbot
