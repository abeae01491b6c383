#include "settings/settingsscreen.h"

#include "link/portdiscovery.h"
#include "robot/robotconfig.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>

namespace spoonbot {

namespace {

//! The editable columns: a joint's limits and servo calibration, with their units.
struct Column
{
    const char *title;
    double JointLimits::*limit;
    double ServoCalibration::*servo;
};

const Column kColumns[] = {
    {QT_TRANSLATE_NOOP("SettingsScreen", "Min [°]"), &JointLimits::minDeg, nullptr},
    {QT_TRANSLATE_NOOP("SettingsScreen", "Max [°]"), &JointLimits::maxDeg, nullptr},
    {QT_TRANSLATE_NOOP("SettingsScreen", "Velocity [°/s]"), &JointLimits::maxVelocityDegS, nullptr},
    {QT_TRANSLATE_NOOP("SettingsScreen", "Acceleration [°/s²]"), &JointLimits::maxAccelDegS2, nullptr},
    {QT_TRANSLATE_NOOP("SettingsScreen", "Jerk [°/s³]"), &JointLimits::maxJerkDegS3, nullptr},
    {QT_TRANSLATE_NOOP("SettingsScreen", "Zero pulse [µs]"), nullptr, &ServoCalibration::zeroPulseUs},
    {QT_TRANSLATE_NOOP("SettingsScreen", "µs per °"), nullptr, &ServoCalibration::usPerDeg},
};

} // namespace

SettingsScreen::SettingsScreen(session::AppContext &context, QWidget *parent)
    : QWidget(parent)
    , m_context(context)
{
    m_message = new QLabel(this);
    m_message->setAccessibleName(tr("Settings message"));
    m_message->setWordWrap(true);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(buildConnection());
    layout->addWidget(buildRobot(), 1);
    layout->addWidget(m_message);
    connect(&context.config(), &RobotConfigStore::modelChanged, this, [this] { fillTable(m_context.config().model()); });
}

QString SettingsScreen::robotFilePath()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) + QStringLiteral("/robot.json");
}

QString SettingsScreen::savedPortName()
{
    return QSettings().value(QLatin1String(kPortSettingKey), link::defaultPortName()).toString();
}

QWidget *SettingsScreen::buildConnection()
{
    auto *box = new QGroupBox(tr("Connection"), this);
    m_port = new QComboBox(box);
    m_port->setAccessibleName(tr("Robot port"));
    m_port->setEditable(true); // a pty or device path can be typed
    m_port->setMinimumWidth(320);
    auto *rescanButton = new QPushButton(tr("Look again"), box);
    rescanButton->setAccessibleName(tr("Look for robots again"));
    auto *connectButton = new QPushButton(tr("Connect"), box);
    connectButton->setAccessibleName(tr("Connect to the chosen robot"));
    auto *disconnectButton = new QPushButton(tr("Disconnect"), box);
    disconnectButton->setAccessibleName(tr("Disconnect the robot"));
    auto *row = new QHBoxLayout(box);
    row->addWidget(new QLabel(tr("Robot:"), box));
    row->addWidget(m_port, 1);
    row->addWidget(rescanButton);
    row->addWidget(connectButton);
    row->addWidget(disconnectButton);
    connect(rescanButton, &QPushButton::clicked, this, &SettingsScreen::rescan);
    connect(connectButton, &QPushButton::clicked, this, &SettingsScreen::connectChosen);
    connect(disconnectButton, &QPushButton::clicked, &m_context.link(), &link::RobotLink::disconnectFrom);
    rescan();
    return box;
}

QWidget *SettingsScreen::buildRobot()
{
    auto *box = new QGroupBox(tr("Robot configuration (joint limits and servo calibration)"), this);
    m_table = new QTableWidget(kJointCount, static_cast<int>(std::size(kColumns)), box);
    m_table->setAccessibleName(tr("Joint limits and calibration"));
    QStringList titles;
    for (const Column &c : kColumns)
        titles << tr(c.title);
    m_table->setHorizontalHeaderLabels(titles);
    QStringList rows;
    for (int j = 0; j < kJointCount; ++j)
        rows << tr("Joint %1").arg(j + 1);
    m_table->setVerticalHeaderLabels(rows);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    auto *apply = new QPushButton(tr("Check and apply"), box);
    apply->setAccessibleName(tr("Check and apply the robot configuration"));
    auto *defaults = new QPushButton(tr("Restore defaults"), box);
    defaults->setAccessibleName(tr("Restore the default robot configuration"));
    auto *buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(defaults);
    buttons->addWidget(apply);
    auto *layout = new QVBoxLayout(box);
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
    for (const link::PortEntry &entry : link::discoverPorts())
        m_port->addItem(entry.displayName, entry.portName);
    const int index = m_port->findData(saved);
    if (index >= 0)
        m_port->setCurrentIndex(index);
    else
        m_port->setEditText(saved);
}

void SettingsScreen::connectChosen()
{
    const int index = m_port->findText(m_port->currentText());
    const QString port = index >= 0 ? m_port->itemData(index).toString() : m_port->currentText().trimmed();
    QSettings().setValue(QLatin1String(kPortSettingKey), port);
    m_context.connectTo(port);
    m_message->setText(tr("Connecting to %1…").arg(m_port->currentText()));
}

void SettingsScreen::fillTable(const RobotModel &model)
{
    for (int j = 0; j < kJointCount; ++j) {
        for (int c = 0; c < static_cast<int>(std::size(kColumns)); ++c) {
            const Column &col = kColumns[c];
            const double value = col.limit ? model.limits[static_cast<std::size_t>(j)].*col.limit
                                           : model.calibration[static_cast<std::size_t>(j)].*col.servo;
            m_table->setItem(j, c, new QTableWidgetItem(QString::number(value)));
        }
    }
}

bool SettingsScreen::applyTable()
{
    RobotModel model = m_context.config().model();
    for (int j = 0; j < kJointCount; ++j) {
        for (int c = 0; c < static_cast<int>(std::size(kColumns)); ++c) {
            bool ok = false;
            const double value = m_table->item(j, c)->text().toDouble(&ok);
            if (!ok) {
                m_message->setText(tr("Joint %1, %2: \"%3\" is not a number.")
                                       .arg(j + 1).arg(tr(kColumns[c].title), m_table->item(j, c)->text()));
                return false;
            }
            const Column &col = kColumns[c];
            if (col.limit)
                model.limits[static_cast<std::size_t>(j)].*col.limit = value;
            else
                model.calibration[static_cast<std::size_t>(j)].*col.servo = value;
        }
    }
    Status s = m_context.config().setModel(model);
    if (s) {
        QDir().mkpath(QFileInfo(robotFilePath()).absolutePath());
        s = m_context.config().save(robotFilePath());
    }
    m_message->setText(s ? tr("Applied and saved to %1. Reconnect the robot to send it.").arg(robotFilePath())
                         : tr("Not applied: %1").arg(QString::fromStdString(s.error().message)));
    return s.ok();
}

void SettingsScreen::restoreDefaults()
{
    m_context.config().setModel(defaultRobotModel());
    QFile::remove(robotFilePath());
    m_message->setText(tr("The built-in robot configuration is in use again."));
}

} // namespace spoonbot
