#include "settings/settingsscreen.h"

#include "ports/portdiscovery.h"
#include "messageline.h"
#include "plainwords.h"
#include "robot/robotconfig.h"
#include "settings/modeltable.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace spoonbot {

SettingsScreen::SettingsScreen(session::AppContext &context, QWidget *parent)
    : QWidget(parent)
    , m_context(context)
{
    m_message = new MessageLine(tr("Settings message"), this);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(buildConnection());
    layout->addWidget(buildRobot());
    layout->addWidget(m_message);
    layout->addStretch(1);
    connect(&context.config(), &RobotConfigStore::modelChanged, this, [this] { fillTable(m_context.config().model()); });
}

QLabel *SettingsScreen::messageLabel() const { return m_message->textLabel(); }

QString SettingsScreen::robotFilePath()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) + QStringLiteral("/robot.json");
}

QString SettingsScreen::savedPortName()
{
    return QSettings().value(QLatin1String(kPortSettingKey), ports::defaultPortName()).toString();
}

QWidget *SettingsScreen::buildConnection()
{
    auto *box = new QGroupBox(tr("Connection"), this);
    m_port = new QComboBox(box);
    m_port->setAccessibleName(tr("Robot port"));
    m_port->setEditable(true); // a pty or device path can be typed
    m_port->setMinimumWidth(320);
    m_port->lineEdit()->setAccessibleName(tr("Robot port")); // the typed path is a field of its own
    auto *rescanButton = new QPushButton(tr("Look again"), box);
    rescanButton->setAccessibleName(tr("Look for robots again"));
    auto *connectButton = new QPushButton(tr("Connect"), box);
    connectButton->setAccessibleName(tr("Connect to the chosen robot"));
    auto *disconnectButton = new QPushButton(tr("Disconnect"), box);
    disconnectButton->setAccessibleName(tr("Disconnect the robot"));
    m_flashButton = new QPushButton(tr("Flash firmware"), box);
    m_flashButton->setAccessibleName(tr("Write the spoonbot firmware to the chosen Arduino"));
    auto *row = new QHBoxLayout(box);
    row->addWidget(new QLabel(tr("Robot:"), box));
    row->addWidget(m_port, 1);
    row->addWidget(rescanButton);
    row->addWidget(connectButton);
    row->addWidget(disconnectButton);
    row->addWidget(m_flashButton);
    connect(rescanButton, &QPushButton::clicked, this, &SettingsScreen::rescan);
    connect(connectButton, &QPushButton::clicked, this, &SettingsScreen::connectChosen);
    connect(disconnectButton, &QPushButton::clicked, &m_context.link(), &link::RobotLink::disconnectFrom);
    connect(m_flashButton, &QPushButton::clicked, this, &SettingsScreen::flashChosen);
    connect(&m_flasher, &flash::FirmwareFlasher::finished, this, [this](const VoidResult &status) {
        m_flashButton->setEnabled(true);
        if (status)
            m_message->say(tr("Firmware written. Press Connect."));
        else
            m_message->say(tr("The firmware was not written. See Details."), true,
                           QString::fromStdString(status.error().message));
    });
    connect(&m_context.link(), &link::RobotLink::errorOccurred, this, &SettingsScreen::showLinkError);
    connect(&m_context.link(), &link::RobotLink::stateChanged, this, &SettingsScreen::showLinkState);
    rescan();
    return box;
}

QWidget *SettingsScreen::buildRobot()
{
    auto *box = new QGroupBox(tr("Robot configuration"), this);
    m_dhTable = new ModelTable(dhColumns(), box);
    m_dhTable->setAccessibleName(tr("DH table: link length a, twist alpha, offset d, angle offset theta"));
    m_table = new ModelTable(limitColumns(), box);
    m_table->setAccessibleName(tr("Joint limits and calibration"));
    auto *apply = new QPushButton(tr("Check and apply"), box);
    apply->setAccessibleName(tr("Check and apply the robot configuration"));
    auto *defaults = new QPushButton(tr("Restore defaults"), box);
    defaults->setAccessibleName(tr("Restore the default robot configuration"));
    for (QPushButton *b : {apply, defaults})
        b->setMinimumHeight(40);
    auto *buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(defaults);
    buttons->addWidget(apply);
    auto *layout = new QVBoxLayout(box);
    layout->addWidget(new QLabel(tr("Geometry (standard DH, paper eq. 9)"), box));
    layout->addWidget(m_dhTable);
    layout->addWidget(new QLabel(tr("Joint limits and servo calibration"), box));
    layout->addWidget(m_table);
    layout->addLayout(buttons);
    connect(apply, &QPushButton::clicked, this, &SettingsScreen::applyTable);
    connect(defaults, &QPushButton::clicked, this, &SettingsScreen::restoreDefaults);
    fillTable(m_context.config().model());
    return box;
}

void SettingsScreen::rescan()
{
    const QString saved = savedPortName();
    m_port->clear();
    for (const ports::PortEntry &entry : ports::discoverPorts())
        m_port->addItem(entry.displayName, entry.portName);
    const int index = m_port->findData(saved);
    if (index >= 0)
        m_port->setCurrentIndex(index);
    else
        m_port->setEditText(saved);
}

QString SettingsScreen::chosenPort() const
{
    const int index = m_port->findText(m_port->currentText());
    return index >= 0 ? m_port->itemData(index).toString() : m_port->currentText().trimmed();
}

void SettingsScreen::flashChosen()
{
    const QString port = chosenPort();
    if (port == QLatin1String(ports::kSimulatedPortName)) {
        m_message->say(tr("The simulated robot needs no firmware: choose the Arduino's port."));
        return;
    }
    m_context.link().disconnectFrom(); // avrdude needs the port to itself
    m_flashButton->setEnabled(false);
    m_message->say(tr("Writing the firmware to %1…").arg(port));
    m_flasher.start(flash::FlashRequest{port, flash::FirmwareFlasher::shippedFirmwarePath()});
}

void SettingsScreen::connectChosen()
{
    const QString port = chosenPort();
    QSettings().setValue(QLatin1String(kPortSettingKey), port);
    m_message->clear(); // the link's state and errors say what follows
    m_context.connectTo(port);
}

void SettingsScreen::showLinkState(link::LinkState state)
{
    const link::LinkInfo &info = m_context.link().info();
    if (state == link::LinkState::Connecting)
        m_message->say(tr("Connecting to %1…").arg(info.displayName));
    else if (state == link::LinkState::Ready && m_connecting)
        m_message->say(tr("Connected to %1, firmware %2.").arg(info.displayName, info.firmwareVersion));
    m_connecting = state == link::LinkState::Connecting;
}

void SettingsScreen::showLinkError(const link::LinkError &error)
{
    if (!endsConnection(error.kind))
        return;
    QString text = plainLinkError(error, m_context.link().info().portName);
    // A board without (or with older) spoonbot firmware: point at the button that fixes it.
    if (error.kind == link::LinkErrorKind::NoFirmware || error.kind == link::LinkErrorKind::VersionMismatch)
        text += tr(" Press Flash firmware to install the spoonbot firmware.");
    m_message->say(text, true, error.message);
}

void SettingsScreen::fillTable(const RobotModel &model)
{
    m_dhTable->fill(model);
    m_table->fill(model);
}

bool SettingsScreen::applyTable()
{
    RobotModel model = m_context.config().model();
    for (const ModelTable *table : {m_dhTable, m_table}) {
        if (const QString problem = table->readInto(model); !problem.isEmpty()) {
            m_message->say(tr("Not applied: %1").arg(problem), true);
            return false;
        }
    }
    VoidResult s = m_context.config().setModel(model);
    if (s) {
        QDir().mkpath(QFileInfo(robotFilePath()).absolutePath());
        s = m_context.config().save(robotFilePath());
    }
    if (s)
        m_message->say(tr("Applied and saved to %1. Reconnect the robot to send it.").arg(robotFilePath()));
    else
        m_message->say(tr("Not applied: %1").arg(QString::fromStdString(s.error().message)), true);
    return s.ok();
}

void SettingsScreen::restoreDefaults()
{
    m_context.config().setModel(defaultRobotModel());
    QFile::remove(robotFilePath());
    m_message->say(tr("The built-in robot configuration is in use again."));
}

} // namespace spoonbot
